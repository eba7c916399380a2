#include "hydro/simd_math.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace moonpool::hydro::simd {
namespace {

// sin and cos against the C library's (correctly rounded to within 1 ulp) over the phases the
// wave field meets (k x up to ~1e5 rad), the quadrant boundaries included
TEST(SimdMath, SinCosMatchTheLibrary) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> wide(-1e5, 1e5), narrow(-10.0, 10.0);
  double err = 0.0;
  for (int i = 0; i < 200000; ++i) {
    double x[4] = {wide(rng), narrow(rng), (i % 64 - 32) * 1.5707963267948966, 1e-3 * narrow(rng)};
    Vec4d s, c;
    sincos4(load(x), s, c);
    for (int k = 0; k < 4; ++k) {
      err = std::max(err, std::abs(s[k] - std::sin(x[k])));
      err = std::max(err, std::abs(c[k] - std::cos(x[k])));
    }
  }
  // measured 2.2e-16 (one ulp of 1); the reduction's error grows like |x| 1e-32: 4e-16 is
  // round-off, a wrong coefficient or quadrant would show as 1e-10 or more
  EXPECT_LT(err, 4e-16);
}

TEST(SimdMath, ExpMatchesTheLibraryAndClamps) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> range(-708.0, 709.0), small(-1.0, 1.0);
  double err = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x[4] = {range(rng), small(rng), -0.0035 * i, 0.0};
    const Vec4d e = exp4(load(x));
    for (int k = 0; k < 4; ++k) err = std::max(err, std::abs(e[k] - std::exp(x[k])) / std::exp(x[k]));
  }
  // measured 2.2e-16 relative; 4e-16 is two ulp, a wrong Taylor term shows as 1e-12 or more
  EXPECT_LT(err, 4e-16);
  // below -708 the clamp: e^-708, tiny and finite, never NaN or infinite
  const Vec4d low = exp4(Vec4d{-1e4, -709.0, -std::numeric_limits<double>::infinity(), 1e4});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(low[k], std::exp(-708.0), 1e-3 * std::exp(-708.0));
  EXPECT_TRUE(std::isfinite(low[3]));
}

}  // namespace
}  // namespace moonpool::hydro::simd
