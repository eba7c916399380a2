#include "hydro/history_sum.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace moonpool::hydro {
namespace {

// a kernel like a radiation memory: decaying oscillations, coupled dofs, random amplitudes
Eigen::MatrixXd testKernel(int n, int lags, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, n), w(n, n);
  for (int d = 0; d < n; ++d)
    for (int e = 0; e < n; ++e) {
      a(d, e) = g(rng);
      w(d, e) = 0.5 + std::abs(g(rng));
    }
  Eigen::MatrixXd k(n, n * lags);
  for (int j = 0; j < lags; ++j)
    for (int d = 0; d < n; ++d)
      for (int e = 0; e < n; ++e) k(d, j * n + e) = a(d, e) * std::exp(-2e-3 * j) * std::cos(0.01 * w(d, e) * j);
  return k;
}

// the partitioned FFT sum against the direct sum sum_j K_j v_{n-j}, over three memory lengths,
// for block sizes from below to above the lag count (L not a multiple of B), after a reset too
TEST(HistorySum, MatchesTheDirectSum) {
  for (const auto& [n, lags, block] : std::vector<std::tuple<int, int, int>>{
           {3, 1001, 0}, {2, 1001, 16}, {4, 300, 512}, {1, 1, 0}, {6, 257, 64}}) {
    const Eigen::MatrixXd k = testKernel(n, lags, 7 + n);
    HistorySum sum(k, n, block);
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    const int steps = 3 * lags + 2 * sum.blockSize() + 5;
    std::vector<Eigen::VectorXd> v;
    for (int pass = 0; pass < 2; ++pass) {
      v.clear();
      double max_err = 0.0, scale = 0.0;
      for (int t = 0; t < steps; ++t) {
        // a velocity with a slow part, a fast part and noise
        Eigen::VectorXd vt(n);
        for (int d = 0; d < n; ++d) vt(d) = std::sin(0.003 * t + d) + 0.3 * std::cos(0.9 * t) + 0.1 * g(rng);
        v.push_back(vt);
        const Eigen::VectorXd y = sum.push(vt);
        Eigen::VectorXd ref = Eigen::VectorXd::Zero(n);
        double mag = 0.0;  // sum |K_j| |v|: the size round-off scales with
        for (int j = 0; j < lags && j <= t; ++j) {
          ref += k.middleCols(j * n, n) * v[t - j];
          mag += k.middleCols(j * n, n).cwiseAbs().sum() * v[t - j].cwiseAbs().maxCoeff();
        }
        max_err = std::max(max_err, (y - ref).cwiseAbs().maxCoeff());
        scale = std::max(scale, mag);
      }
      // FFT of 2B and the direct sum both round to about 1e-16 per term: 1e-13 of sum |K| |v|
      // leaves room for log2(2B) stages; an off-by-one lag or block shows as 1e-3 and more
      std::printf("n %d, %d lags, block %d: largest difference %.1e of sum |K| |v|\n", n, lags, sum.blockSize(),
                  max_err / scale);
      EXPECT_LT(max_err, 1e-13 * scale) << "n " << n << " lags " << lags << " block " << sum.blockSize()
                                        << " pass " << pass;
      sum.reset();
    }
  }
}

TEST(HistorySum, BlockSizeNearTheCostMinimum) {
  // 2 sqrt(6001) = 155: the nearest power of two is 128
  EXPECT_EQ(HistorySum(Eigen::MatrixXd::Zero(2, 2 * 6001), 2).blockSize(), 128);
  EXPECT_EQ(HistorySum(Eigen::MatrixXd::Zero(1, 10), 1).blockSize(), 16);
  EXPECT_THROW(HistorySum(Eigen::MatrixXd::Zero(2, 5), 2), std::invalid_argument);
}

}  // namespace
}  // namespace moonpool::hydro
