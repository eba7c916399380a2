// The Gumbel fit of seed maxima against closed forms.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "study/extremes.hpp"

namespace moonpool::study {
namespace {

// Exact Gumbel quantiles at the plotting positions i / (n + 1): a sample with no sampling noise,
// so the fit must return the distribution it came from, to the bias of the positions.
TEST(Gumbel, RecoversTheDistributionOfItsQuantiles) {
  const GumbelFit truth{12.0, 1.5};
  std::vector<double> x;
  const int n = 2000;
  for (int i = 1; i <= n; ++i) x.push_back(truth.quantile(static_cast<double>(i) / (n + 1)));
  const GumbelFit fit = fitGumbel(x);
  // the plotting positions trim the tails by 1/(n+1): 1 % on the scale, 0.2 % on the mode
  EXPECT_NEAR(fit.scale, truth.scale, 0.01 * truth.scale);
  EXPECT_NEAR(fit.location, truth.location, 0.002 * truth.location);
}

// The maximum of N independent Rayleigh peaks of scale sigma has, for large N, the most
// probable value sigma * sqrt(2 ln N) (the classic MPM of a narrow-band sea state). The fit of
// the maxima of many such realisations must find it.
TEST(Gumbel, MostProbableMaximumOfRayleighPeaks) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double sigma = 2.0;
  const int peaks = 1000, realisations = 400;
  std::vector<double> maxima;
  for (int r = 0; r < realisations; ++r) {
    double m = 0.0;
    for (int k = 0; k < peaks; ++k) m = std::max(m, sigma * std::sqrt(-2.0 * std::log(1.0 - u(rng))));
    maxima.push_back(m);
  }
  const GumbelFit fit = fitGumbel(maxima);
  const double mpm = sigma * std::sqrt(2.0 * std::log(static_cast<double>(peaks)));
  // the mode of the exact maximum distribution is sigma sqrt(2 ln N) to O(1/ln N) ~ 1 %;
  // 400 realisations give the fitted mode to about beta/sqrt(400) * 1.1 ~ 0.3 %: 2 % together
  EXPECT_NEAR(fit.location, mpm, 0.02 * mpm);
  // its scale: sigma / sqrt(2 ln N), within 10 % (the sampling error of a scale from 400 values
  // is about 4 %, the asymptotic form another few %)
  EXPECT_NEAR(fit.scale, sigma / std::sqrt(2.0 * std::log(static_cast<double>(peaks))), 0.1 * fit.scale);
}

TEST(Gumbel, DegenerateSamples) {
  EXPECT_EQ(fitGumbel({}).scale, 0.0);
  const GumbelFit one = fitGumbel({3.5});
  EXPECT_EQ(one.location, 3.5);
  EXPECT_EQ(one.scale, 0.0);
  const GumbelFit same = fitGumbel({2.0, 2.0, 2.0});
  EXPECT_EQ(same.location, 2.0);
  EXPECT_EQ(same.scale, 0.0);
  // two values: the fit still exists and its mode lies between them
  const GumbelFit two = fitGumbel({1.0, 3.0});
  EXPECT_GT(two.scale, 0.0);
  EXPECT_GT(two.location, 1.0);
  EXPECT_LT(two.location, 3.0);
}

}  // namespace
}  // namespace moonpool::study
