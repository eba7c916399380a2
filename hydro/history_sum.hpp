#pragma once
// The history sum of a discrete convolution with a matrix kernel, one output per pushed sample:
//   y_n = sum_{j=0}^{L-1} K_j v_{n-j},   K_j n x n,  v_n in R^n,  v = 0 before the first push,
// evaluated by uniformly partitioned overlap-save (blocks of B samples, FFTs of 2B):
//   - lags to the samples of the current block (at most B) are summed directly every step;
//   - the samples of all completed blocks reach the next B outputs through the kernel cut into
//     partitions of B lags: each completed block is transformed once (n real FFTs), and at every
//     block boundary the next B outputs of the whole older history are one sum of spectrum
//     products over partitions and dof pairs and n inverse FFTs.
// Cost per step about n^2 (4 L / B + B) flops against 2 n^2 L for the direct sum (B = 128 at
// L = 6001: about 25 times fewer), the same sum to round-off (FFT round-off, about 1e-15 of
// sum |K_j| |v|; tests/hydro/history_sum_test.cpp). Memory: n^2 (L / B + 2) (B + 1) complex
// kernel spectra, about twice the kernel's own samples. Deterministic: the same pushes give the
// same bits.

#include <complex>
#include <vector>

#include <Eigen/Core>
#include <unsupported/Eigen/FFT>

namespace moonpool::hydro {

class HistorySum {
 public:
  // kernel: n x (n L), block j (columns j n .. j n + n - 1) is K_j; block_size B > 0, or 0 for
  // the power of two nearest 2 sqrt(L) (the cost's minimum), at least 16
  HistorySum(const Eigen::MatrixXd& kernel, int n, int block_size = 0);
  int dofCount() const { return n_; }
  int lagCount() const { return lags_; }
  int blockSize() const { return b_; }
  // forget the history (v = 0 before the next push)
  void reset();
  // push v_n and return y_n
  Eigen::VectorXd push(const Eigen::VectorXd& v);

 private:
  using Spectrum = std::vector<std::complex<double>>;  // B + 1 bins of a real signal of 2B
  void completeBlock();

  int n_ = 0, lags_ = 0, b_ = 0, parts_ = 0;
  Eigen::MatrixXd near_;           // n x (n B): K_0 .. K_{B-1}
  std::vector<Spectrum> kernel_f_; // [p][d][e]: spectrum of K_{(p-1)B + q}(d, e), q < 2B, p >= 1; 1/2B in it
  std::vector<Spectrum> input_f_;  // ring of completed blocks' spectra: [slot][e]
  int newest_ = 0;                 // slot of the newest completed block
  int completed_ = 0;              // completed blocks so far (up to parts_)
  Eigen::VectorXd block_;          // the current block's samples, newest first: n B
  int offset_ = 0;                 // samples in the current block
  Eigen::MatrixXd far_;            // n x B: the older history's part of the current block's outputs
  Eigen::FFT<double> fft_;
  std::vector<double> real_;       // 2B scratch
  Spectrum acc_;                   // B + 1 scratch
};

}  // namespace moonpool::hydro
