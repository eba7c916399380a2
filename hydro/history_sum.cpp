#include "hydro/history_sum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace moonpool::hydro {

HistorySum::HistorySum(const Eigen::MatrixXd& kernel, int n, int block_size) : n_(n) {
  if (n <= 0 || kernel.rows() != n || kernel.cols() % n != 0 || kernel.cols() == 0)
    throw std::invalid_argument("HistorySum: the kernel must be n x (n L), L >= 1");
  lags_ = static_cast<int>(kernel.cols() / n);
  b_ = block_size > 0 ? block_size
                      : std::max(16, 1 << static_cast<int>(std::lround(std::log2(2.0 * std::sqrt(lags_)))));
  parts_ = (lags_ + b_ - 1) / b_;
  const int nn = n_ * n_;
  // lags 0 .. B-1, zero beyond L
  near_ = Eigen::MatrixXd::Zero(n_, n_ * b_);
  const int near_lags = std::min(lags_, b_);
  near_.leftCols(n_ * near_lags) = kernel.leftCols(n_ * near_lags);
  // partition p >= 1: lags (p-1)B .. (p+1)B - 1 of each dof pair, scaled by the inverse FFT's 1/2B
  fft_.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  fft_.SetFlag(Eigen::FFT<double>::Unscaled);
  real_.assign(2 * b_, 0.0);
  kernel_f_.assign(static_cast<std::size_t>(parts_) * nn, Spectrum(b_ + 1));
  for (int p = 1; p <= parts_; ++p) {
    for (int d = 0; d < n_; ++d) {
      for (int e = 0; e < n_; ++e) {
        for (int q = 0; q < 2 * b_; ++q) {
          const int j = (p - 1) * b_ + q;
          real_[q] = j < lags_ ? kernel(d, j * n_ + e) / (2.0 * b_) : 0.0;
        }
        fft_.fwd(kernel_f_[(p - 1) * nn + d * n_ + e].data(), real_.data(), 2 * b_);
      }
    }
  }
  acc_.resize(b_ + 1);
  reset();
}

void HistorySum::reset() {
  input_f_.assign(static_cast<std::size_t>(parts_) * n_, Spectrum(b_ + 1));
  newest_ = parts_ - 1;
  completed_ = 0;
  block_ = Eigen::VectorXd::Zero(n_ * b_);
  offset_ = 0;
  far_ = Eigen::MatrixXd::Zero(n_, b_);
}

Eigen::VectorXd HistorySum::push(const Eigen::VectorXd& v) {
  // the block is stored newest first, so lags 0 .. r are one contiguous segment
  const int r = offset_;
  block_.segment((b_ - 1 - r) * n_, n_) = v;
  Eigen::VectorXd y = far_.col(r) + near_.leftCols(n_ * (r + 1)) * block_.segment((b_ - 1 - r) * n_, n_ * (r + 1));
  if (++offset_ == b_) completeBlock();
  return y;
}

void HistorySum::completeBlock() {
  const int nn = n_ * n_;
  // the completed block's spectra, one per dof, into the ring's next slot
  newest_ = (newest_ + 1) % parts_;
  for (int e = 0; e < n_; ++e) {
    for (int s = 0; s < b_; ++s) real_[s] = block_((b_ - 1 - s) * n_ + e);
    std::fill(real_.begin() + b_, real_.end(), 0.0);
    fft_.fwd(input_f_[newest_ * n_ + e].data(), real_.data(), 2 * b_);
  }
  completed_ = std::min(completed_ + 1, parts_);
  // the next block's outputs from the history: block p-1 back from the newest meets partition p;
  // of the circular convolution of 2B, samples B .. 2B-1 are the linear one
  for (int d = 0; d < n_; ++d) {
    std::fill(acc_.begin(), acc_.end(), std::complex<double>(0.0, 0.0));
    for (int p = 1; p <= completed_; ++p) {
      const int slot = (newest_ - (p - 1) + parts_) % parts_;
      for (int e = 0; e < n_; ++e) {
        // complex multiply-add written out (std::complex's operator* guards against NaN per bin)
        const double* k = reinterpret_cast<const double*>(kernel_f_[(p - 1) * nn + d * n_ + e].data());
        const double* u = reinterpret_cast<const double*>(input_f_[slot * n_ + e].data());
        double* a = reinterpret_cast<double*>(acc_.data());
        for (int q = 0; q <= b_; ++q) {
          a[2 * q] += k[2 * q] * u[2 * q] - k[2 * q + 1] * u[2 * q + 1];
          a[2 * q + 1] += k[2 * q] * u[2 * q + 1] + k[2 * q + 1] * u[2 * q];
        }
      }
    }
    fft_.inv(real_.data(), acc_.data(), 2 * b_);
    for (int r = 0; r < b_; ++r) far_(d, r) = real_[b_ + r];
  }
  offset_ = 0;
}

}  // namespace moonpool::hydro
