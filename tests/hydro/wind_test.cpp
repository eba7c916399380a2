#include "hydro/wind.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace moonpool::hydro {
namespace {

// integral of density(f) over [f0, f1] by Simpson's rule in ln f, independent of the library's
template <typename Density>
double simpsonLog(const Density& density, double f0, double f1, int steps) {
  const double s0 = std::log(f0), h = (std::log(f1) - s0) / steps;
  double sum = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double f = std::exp(s0 + k * h);
    sum += (k == 0 || k == steps ? 1.0 : (k % 2 ? 4.0 : 2.0)) * density(f) * f;
  }
  return sum * h / 3.0;
}

WindDef npdWind(double u0, double z, std::uint64_t seed, int components) {
  WindDef d;
  d.speed = u0;
  d.profile = WindProfile::npd;
  d.gust = GustSpectrum::npd;
  d.gust_height = z;
  d.seed = seed;
  d.n_components = components;
  return d;
}

TEST(Wind, PowerLawProfileClosedForm) {
  WindDef d;
  d.speed = 8.0;
  d.alpha = 0.11;
  ASSERT_TRUE(d.validate().empty());
  const WindField w(d);
  EXPECT_DOUBLE_EQ(w.meanSpeed(10.0), 8.0);
  // 11.9^0.11 = 1.3131374, 0.1^0.11 = 0.7762471 (computed apart, in Python, to 8 digits)
  EXPECT_NEAR(w.meanSpeed(119.0), 8.0 * 1.3131374, 8.0 * 1e-7);
  // below the minimum height the profile holds its value at 1 m
  EXPECT_NEAR(w.meanSpeed(-3.0), 8.0 * 0.7762471, 8.0 * 1e-7);
  EXPECT_DOUBLE_EQ(w.meanSpeed(-3.0), w.meanSpeed(kMinWindHeight));
  // direction: towards +y
  d.direction = std::numbers::pi / 2;
  const Eigen::Vector3d v = WindField(d).velocity(10.0, 3.0);
  EXPECT_NEAR(v.x(), 0.0, 1e-15);  // cos(pi/2) is 6e-17
  EXPECT_DOUBLE_EQ(v.y(), 8.0);
  EXPECT_EQ(v.z(), 0.0);
}

TEST(Wind, NpdProfileClosedForm) {
  // U0 = 10: C = 0.0573 sqrt(2.48) = 0.0902361; U(119) = 10 (1 + C ln 11.9) = 12.234732,
  // U(50) = 10 (1 + C ln 5) = 11.452294 (computed apart, in Python, to 8 digits)
  WindDef d;
  d.speed = 10.0;
  d.profile = WindProfile::npd;
  const WindField w(d);
  EXPECT_DOUBLE_EQ(w.meanSpeed(10.0), 10.0);
  EXPECT_NEAR(w.meanSpeed(119.0), 12.234732, 1e-6);  // the 8 digits quoted
  EXPECT_NEAR(w.meanSpeed(50.0), 11.452294, 1e-6);
  EXPECT_DOUBLE_EQ(npdMeanSpeed(10.0, 119.0), w.meanSpeed(119.0));
}

TEST(Wind, NpdSpectrumIntegratesToItsClosedFormVariance) {
  for (const auto& [u0, z] : {std::pair{10.0, 10.0}, std::pair{8.0, 119.0}, std::pair{25.0, 40.0}}) {
    const auto s = [u0 = u0, z = z](double f) { return npdGustDensity(u0, z, f); };
    // the high-frequency tail goes as f^(-5/3); beyond f1 it holds 3/2 f1 S(f1) (the asymptotic
    // power law), which the sum adds; below 1e-7 Hz the density is flat: f0 S(f0)
    const double f0 = 1e-7, f1 = 1e5;
    const double numeric = s(f0) * f0 + simpsonLog(s, f0, f1, 200000) + 1.5 * f1 * s(f1);
    // Simpson on 200000 log steps is exact to ~1e-12; the tail estimates to ~1e-6 relative
    EXPECT_NEAR(numeric / npdGustVariance(u0, z), 1.0, 1e-5) << "u0 " << u0 << " z " << z;
  }
  // U0 = 10 at 10 m: sigma^2 = 320 / 172 B(1/n, 2/(3n)) / n = 1.0553 m^2/s^2 (turbulence
  // intensity 10.3 %); 4 digits from tabulated gamma functions
  EXPECT_NEAR(npdGustVariance(10.0, 10.0), 1.0553, 1e-4);
}

TEST(Wind, ApiSpectrumIntegratesToSigmaSquared) {
  const double uz = 12.0, z = 50.0, a = 0.025;
  const auto s = [&](double f) { return apiGustDensity(uz, z, a, f); };
  const double fp = a * uz / z, f0 = 1e-9, f1 = 1e6;
  // tails: flat below f0 (f0 S(f0)); above f1 S ~ f^(-5/3) holds 3/2 f1 S(f1)
  const double numeric = s(f0) * f0 + simpsonLog(s, f0, f1, 200000) + 1.5 * f1 * s(f1);
  const double sigma = 0.15 * std::pow(z / 20.0, -0.275) * uz;
  EXPECT_NEAR(numeric / (sigma * sigma), 1.0, 1e-5);  // Simpson ~1e-12, tails ~1e-6
  EXPECT_GT(fp, f0);
  EXPECT_NEAR(apiTurbulenceIntensity(20.0), 0.15, 1e-15);
  EXPECT_NEAR(apiTurbulenceIntensity(10.0), 0.15 * std::pow(0.5, -0.125), 1e-15);
}

TEST(Wind, SynthesisHoldsTheBandVarianceExactly) {
  for (Discretisation disc : {Discretisation::equal_energy, Discretisation::jittered}) {
    WindDef d = npdWind(10.0, 10.0, 7, 400);
    d.discretisation = disc;
    const WindField w(d);
    double sum = 0.0;
    for (const WindComponent& c : w.components()) {
      sum += 0.5 * c.amplitude * c.amplitude;
      EXPECT_GE(c.omega, 2 * std::numbers::pi * d.f_min);
      EXPECT_LE(c.omega, 2 * std::numbers::pi * d.f_max);
    }
    const auto s = [](double f) { return npdGustDensity(10.0, 10.0, f); };
    const double band = simpsonLog(s, d.f_min, d.f_max, 100000);
    // the library's bins integrate the same density on its own grid: Simpson on >= 8192 log
    // steps over 3.5 decades agrees to ~1e-10
    EXPECT_NEAR(sum / band, 1.0, 1e-8);
    EXPECT_NEAR(w.gustVariance() / band, 1.0, 1e-8);
    // the band holds 88 % of the whole variance: 7 % lies below 1/3600 Hz (the hour's mean),
    // 5 % above 1 Hz
    EXPECT_NEAR(band / npdGustVariance(10.0, 10.0), 0.879, 0.002);  // 3 digits by the same Simpson
  }
}

// The 1-hour variance of a record, averaged over seeds. One record cannot hold the spectrum's
// variance to 3 %: the NPD spectrum has so much energy at long periods that a Gaussian process's
// one-hour sample variance scatters with relative standard deviation
// sqrt(int S^2 df / T) / sigma^2 (Bendat & Piersol), 9 % at 10 m for U0 = 10 m/s; this test
// measures that scatter too.
TEST(Wind, NpdOneHourVarianceMatchesTheSpectrum) {
  constexpr int kSeeds = 100;
  constexpr double kT = 3600.0, kDt = 1.0;
  const int samples = static_cast<int>(kT / kDt);
  double mean_ratio = 0.0, mean_ratio2 = 0.0, band = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const WindField w(npdWind(10.0, 10.0, seed, 200));
    band = w.gustVariance();
    double m = 0.0, m2 = 0.0;
    for (int k = 0; k < samples; ++k) {
      const double g = w.gust(k * kDt);
      m += g;
      m2 += g * g;
    }
    m /= samples;
    const double ratio = (m2 / samples - m * m) / band;
    mean_ratio += ratio / kSeeds;
    mean_ratio2 += ratio * ratio / kSeeds;
  }
  const double scatter = std::sqrt(mean_ratio2 - mean_ratio * mean_ratio);
  const auto s2 = [](double f) { return std::pow(npdGustDensity(10.0, 10.0, f), 2); };
  const WindDef d = npdWind(10.0, 10.0, 1, 200);
  const double predicted = std::sqrt(simpsonLog(s2, d.f_min, d.f_max, 20000) / kT) / band;
  // sampling every 1 s aliases frequencies above 0.5 Hz but keeps each component's mean square
  // a^2/2 (no frequency is a multiple of the sampling rate), so the expected 1-hour variance is
  // the band variance less the share of the hour's own mean (under 0.5 % for f >= 1/3600 Hz).
  // Over 100 seeds the mean's standard error is 9 % / 10 = 0.9 %: 3 % is over 3 of them.
  EXPECT_NEAR(mean_ratio, 1.0, 0.03) << "scatter " << scatter << " predicted " << predicted;
  // the scatter of 100 one-hour variances estimates its own standard deviation to
  // 1/sqrt(2 * 100) = 7 %; 25 % is 3.5 of those
  EXPECT_NEAR(scatter / predicted, 1.0, 0.25) << "scatter " << scatter << " predicted " << predicted;
  EXPECT_NEAR(predicted, 0.09, 0.005);  // the figure quoted above, to 1 digit
}

TEST(Wind, GustIsUniformInRelativeTermsAndDeterministic) {
  WindDef d = npdWind(10.0, 119.0, 42, 300);
  d.profile = WindProfile::power_law;
  const WindField a(d), b(d);
  for (double t : {0.0, 13.7, 1234.5}) {
    EXPECT_EQ(a.gust(t), b.gust(t));  // same seed: bit-identical
    const double rel = a.speed(119.0, t) / a.meanSpeed(119.0);
    // the one series scales the mean profile at every height: same ratio to rounding
    EXPECT_NEAR(a.speed(30.0, t) / a.meanSpeed(30.0), rel, 1e-14);
    EXPECT_NEAR(rel - 1.0, a.gust(t) / a.meanSpeed(119.0), 1e-14);
  }
  d.seed = 43;
  EXPECT_NE(WindField(d).gust(13.7), a.gust(13.7));
}

TEST(Wind, ValidateNamesTheField) {
  WindDef d;
  d.speed = -1.0;
  d.gust = GustSpectrum::api;
  d.api_a = 0.5;
  d.f_max = 0.0;
  const auto p = d.validate();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].rfind("speed:", 0), 0u);
  EXPECT_EQ(p[1].rfind("api_a:", 0), 0u);
  EXPECT_EQ(p[2].rfind("f_max:", 0), 0u);
}

}  // namespace
}  // namespace moonpool::hydro
