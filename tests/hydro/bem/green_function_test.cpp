#include "hydro/bem/green_function.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hydro/rng.hpp"

namespace moonpool::hydro::bem {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// one table for the whole file (building it takes a fraction of a second)
const WaveGreenFunction& table() {
  static const WaveGreenFunction g;
  return g;
}

double distance(double r, double z) { return std::sqrt(r * r + z * z); }

// the natural scale of dGw/dr where it vanishes (r = 0): |Gw| over the distance
double derivativeScale(const WaveTerm& w, double r, double z) {
  return std::abs(w.d_dr) + std::abs(w.value) / (1.0 + distance(r, z));
}

TEST(ScaledExpIntegralE1, RealAxesMatchReferences) {
  // positive axis: e^x E1(x) from mpmath 1.3 (30 digits); libstdc++'s std::expint(-x) is not
  // accurate enough at large x to serve here
  const std::vector<std::array<double, 2>> positive = {
      {0.1, 2.0146425447084516}, {1.0, 0.59634736232319407}, {4.9, 0.17343301624454636},
      {5.1, 0.16751559161707761}, {20.0, 0.047718545495960842}, {39.0, 0.025014922279330022},
      {41.0, 0.023822440372451853}, {100.0, 0.0099019422867330184}, {250.0, 0.0039841264880959564}};
  for (const auto& [x, ref] : positive) {
    const Complex v = scaledExpIntegralE1(Complex(x, 0.0));
    // 1e-13: the series, continued fraction and asymptotic series all reach ~1e-15
    EXPECT_NEAR(v.real(), ref, 1e-13 * ref) << "x = " << x;
    EXPECT_NEAR(v.imag(), 0.0, 1e-13 * ref) << "x = " << x;
  }
  for (double x : {0.1, 1.0, 4.9, 5.1, 20.0, 39.0, 41.0, 100.0, 250.0}) {
    // on the cut from above: E1(-x + i0) = -Ei(x) - i pi (std::expint(x) = Ei(x))
    const Complex neg = scaledExpIntegralE1(Complex(-x, 0.0));
    const double ref = -std::exp(-x) * std::expint(x);
    EXPECT_NEAR(neg.real(), ref, 1e-13 * std::abs(ref)) << "x = " << -x;
    // the asymptotic series (|zeta| >= 40) drops i pi e^-x < 1e-17 there
    EXPECT_NEAR(neg.imag(), -kPi * std::exp(-x), 1e-13 * std::abs(ref) + 1e-16) << "x = " << -x;
  }
}

TEST(ScaledExpIntegralE1, ComplexValuesMatchMpmath) {
  // e^zeta E1(zeta) from mpmath 1.3 (exp(z) * e1(z), 30 digits), one point in each region of
  // the implementation and near their borders
  struct Ref {
    Complex zeta, value;
  };
  const std::vector<Ref> refs = {
      {{0.0, 1.0}, {0.34337796155642703, -0.62144962423581336}},
      {{-3.0, 2.0}, {-0.21166423739351362, -0.25058913283500536}},
      {{0.5, 7.0}, {0.02750788434597139, -0.13497213469173192}},
      {{-10.0, 0.5}, {-0.11268668384751484, -0.0066748616728765081}},
      {{-2.0, 12.0}, {-0.0068463627193028521, -0.082205646830538994}},
      {{-30.0, 20.0}, {-0.023361646891924887, -0.016139119399037166}},
      {{-45.0, 1.0}, {-0.022727834432372577, -0.00051711683877248785}},
      {{-100.0, 5.0}, {-0.010076346589952556, -0.00050901329561940641}},
      {{3.0, 45.0}, {0.001956547309238501, -0.022037758668342908}},
      {{-6.0, 4.0}, {-0.11868992530262643, -0.10053332080642491}},
      {{-7.0, 3.0}, {-0.13259228141269735, -0.07086224130139728}},
      {{-39.0, 0.1}, {-0.026334920856372512, -6.9407346111595194e-5}},
      {{-20.0, 15.0}, {-0.032387175629916716, -0.025663407474329195}},
      {{0.01, 0.02}, {3.2871141734621197, -1.0326444800528526}},
  };
  for (const Ref& ref : refs) {
    const Complex v = scaledExpIntegralE1(ref.zeta);
    // 1e-13 relative: the brief asks ~1e-12; the worst measured is a few 1e-15
    EXPECT_LT(std::abs(v - ref.value), 1e-13 * std::abs(ref.value)) << "zeta = " << ref.zeta;
    // conjugate symmetry off the cut
    EXPECT_LT(std::abs(scaledExpIntegralE1(std::conj(ref.zeta)) - std::conj(v)), 1e-13 * std::abs(v));
  }
}

TEST(WaveTermByQuadrature, MatchesIndependentClosedForms) {
  // on the axis r = 0 the theta integrand is constant: Gw = -2 e^z Ei(-z) + 2 pi i e^z
  for (double z : {-1e-6, -0.01, -0.7, -3.0, -20.0, -100.0}) {
    const WaveTerm q = waveTermByQuadrature(0.0, z);
    const double ref = -2.0 * std::exp(z) * std::expint(-z);
    // 1e-12: quadrature tolerance 1e-14 times at most a few intervals, plus E1's 1e-15
    EXPECT_NEAR(q.value.real(), ref, 1e-12 * std::abs(ref)) << "z = " << z;
    EXPECT_NEAR(q.value.imag(), 2.0 * kPi * std::exp(z), 1e-12) << "z = " << z;
    EXPECT_NEAR(std::abs(q.d_dr), 0.0, 1e-12) << "z = " << z;
  }
  // on the free surface: Re Gw(r, 0) = 2 PV int J0(t r) / (t - 1) dt = -pi (H0(r) + Y0(r));
  // values from mpmath (struveh, bessely, 30 digits). The theta integrand has a logarithmic
  // singularity at theta = pi/2 here.
  const std::vector<std::array<double, 2>> surface = {
      {0.5, 0.42399820043611503}, {3.0, -2.9881452009881828}, {12.0, 1.2496358580728427},
      {40.0, -0.84125076841412157}, {99.0, 0.34954712722313536}};
  for (const auto& [r, ref] : surface) {
    const WaveTerm q = waveTermByQuadrature(r, 0.0);
    // 1e-11 absolute: the adaptive rule around the logarithmic singularity
    EXPECT_NEAR(q.value.real(), ref, 1e-11) << "r = " << r;
    EXPECT_NEAR(q.value.imag(), 2.0 * kPi * std::cyl_bessel_j(0.0, r), 1e-11) << "r = " << r;
  }
  // inside the fluid: e^z Gw(r, 0) - 2 int_z^0 e^{z-s} / sqrt(r^2 + s^2) ds (the solution of
  // dGw/dz - Gw = 2/R from the surface values), evaluated by mpmath
  const std::vector<std::array<double, 3>> inside = {{2.0, -0.5, -2.8684484787186636},
                                                     {5.0, -3.0, -0.26985634863200702},
                                                     {0.1, -1.0, -1.4008349530043008},
                                                     {20.0, -0.2, -0.42203742542312319}};
  for (const auto& [r, z, ref] : inside) {
    const WaveTerm q = waveTermByQuadrature(r, z);
    // 1e-12 absolute: smooth integrands, tolerance 1e-14
    EXPECT_NEAR(q.value.real(), ref, 1e-12) << "r = " << r << " z = " << z;
  }
}

TEST(WaveTermByQuadrature, FreeSurfaceIdentityHoldsByFiniteDifference) {
  // the quadrature computes Gw without the identity: check dGw/dz = Gw + 2/R by a central
  // difference of its values
  for (const auto& [r, z] : std::vector<std::array<double, 2>>{{0.3, -0.4}, {4.0, -1.0}, {30.0, -2.0}}) {
    const double h = 1e-4;
    const Complex fd = (waveTermByQuadrature(r, z + h).value - waveTermByQuadrature(r, z - h).value) / (2.0 * h);
    const WaveTerm q = waveTermByQuadrature(r, z);
    // 1e-7: the difference's truncation h^2 |f'''| / 6 ~ 1e-9 and round-off 1e-14 / h = 1e-10
    EXPECT_LT(std::abs(fd - q.d_dz), 1e-7 * std::abs(q.d_dz)) << "r = " << r << " z = " << z;
    const Complex fdr = (waveTermByQuadrature(r + h, z).value - waveTermByQuadrature(r - h, z).value) / (2.0 * h);
    EXPECT_LT(std::abs(fdr - q.d_dr), 1e-7 * std::abs(q.d_dr)) << "r = " << r << " z = " << z;
  }
}

// the sample of (r, z) for the table checks: log-spread from the singular corner to the table
// edges and past them, on the free surface and the axis
std::vector<std::array<double, 2>> samplePoints() {
  const std::vector<double> rs = {0.0, 1e-6, 5e-5, 1.2e-4, 1e-3, 0.03, 0.2, 0.7, 1.5,
                                  3.3, 7.0, 15.0, 31.0, 64.0, 99.9, 100.1, 140.0};
  const std::vector<double> zs = {0.0,  -1e-6, -5e-5, -1.2e-4, -1e-3, -0.03, -0.3, -1.0,
                                  -2.5, -5.0,  -12.0, -40.0,  -150.0, -250.9, -251.1, -400.0};
  std::vector<std::array<double, 2>> points;
  for (double r : rs)
    for (double z : zs)
      if (r > 0.0 || z < 0.0) points.push_back({r, z});
  return points;
}

TEST(WaveGreenFunction, TableMatchesQuadrature) {
  double worst_value = 0.0, worst_d_dr = 0.0;
  std::array<double, 2> at_value{}, at_d_dr{};
  for (const auto& [r, z] : samplePoints()) {
    const WaveTerm t = table()(r, z);
    const WaveTerm q = waveTermByQuadrature(r, z);
    const double ev = std::abs(t.value - q.value) / std::abs(q.value);
    const double ed = std::abs(t.d_dr - q.d_dr) / derivativeScale(q, r, z);
    if (ev > worst_value) worst_value = ev, at_value = {r, z};
    if (ed > worst_d_dr) worst_d_dr = ed, at_d_dr = {r, z};
  }
  std::printf("table vs quadrature: worst relative error of Gw %.2e at (%g, %g), of dGw/dr %.2e at (%g, %g)\n",
              worst_value, at_value[0], at_value[1], worst_d_dr, at_d_dr[0], at_d_dr[1]);
  // the brief's target is 1e-6; cubic interpolation on 4 % (r) and 5 % (z) geometric steps
  // measures a few 1e-8 (value) and 1e-7 (d/dr, next to the corner expansion)
  EXPECT_LT(worst_value, 1e-7);
  EXPECT_LT(worst_d_dr, 1e-6);
}

TEST(WaveGreenFunction, DenseScanAgainstQuadrature) {
  // a deterministic random scan in log-uniform r and depth, between the sample's grid lines
  std::mt19937_64 rng(mixSeed(5, 0));
  double worst = 0.0;
  for (int n = 0; n < 150; ++n) {
    const double r = std::pow(10.0, -5.0 + 7.0 * uniform01(rng));
    const double z = -std::pow(10.0, -5.0 + 7.4 * uniform01(rng));
    const WaveTerm t = table()(r, z);
    const WaveTerm q = waveTermByQuadrature(r, z);
    worst = std::max(worst, std::abs(t.value - q.value) / std::abs(q.value));
  }
  std::printf("random scan r in [1e-5, 100], -z in [1e-5, 250]: worst relative error of Gw %.2e\n", worst);
  // as above: measured a few 1e-8
  EXPECT_LT(worst, 2e-7);
}

TEST(WaveGreenFunction, ImaginaryPartIsTheRadiatingBesselTerm) {
  for (const auto& [r, z] : samplePoints()) {
    const WaveTerm t = table()(r, z);
    const double ez = std::exp(z);
    // 1e-8 absolute (|Im Gw| <= 2 pi): 1D cubic table of J0 at steps 0.0125, Hankel's series
    // beyond r = 100, and the O(R^2) corner expansion below R = 1e-4
    EXPECT_NEAR(t.value.imag(), 2.0 * kPi * ez * std::cyl_bessel_j(0.0, r), 1e-8) << r << " " << z;
    EXPECT_NEAR(t.d_dr.imag(), -2.0 * kPi * ez * std::cyl_bessel_j(1.0, r), 1e-8) << r << " " << z;
  }
}

TEST(WaveGreenFunction, FarFieldIsContinuousAtTheTableEdges) {
  const double eps = 1e-9;
  double worst = 0.0;
  for (double z : {0.0, -1e-3, -0.3, -2.0, -8.0, -40.0, -200.0}) {
    const WaveTerm in = table()(100.0 - eps, z), out = table()(100.0 + eps, z);
    worst = std::max(worst, std::abs(in.value - out.value) / std::abs(in.value));
    worst = std::max(worst, std::abs(in.d_dr - out.d_dr) / derivativeScale(in, 100.0, z));
  }
  for (double r : {0.0, 1e-3, 0.5, 5.0, 50.0, 99.0}) {
    const WaveTerm in = table()(r, -251.0 + eps), out = table()(r, -251.0 - eps);
    worst = std::max(worst, std::abs(in.value - out.value) / std::abs(in.value));
    worst = std::max(worst, std::abs(in.d_dr - out.d_dr) / derivativeScale(in, r, -251.0));
  }
  std::printf("jump at the table edges r = 100, z = -251: %.2e relative\n", worst);
  // the far-field side is exact to ~1e-13 (expansion in 1/R, R >= 100); the table side carries
  // its interpolation error, ~1e-9 absolute, which is a few 1e-7 of the small dGw/dr there
  EXPECT_LT(worst, 1e-6);
  // the far field against the quadrature well outside the table
  for (const auto& [r, z] : std::vector<std::array<double, 2>>{{150.0, -1.0}, {400.0, -0.1}, {50.0, -300.0},
                                                                {0.0, -400.0}, {120.0, -260.0}}) {
    const WaveTerm t = table()(r, z), q = waveTermByQuadrature(r, z);
    // 1e-9: the expansions' truncation is below 1e-12; the quadrature of the oscillating
    // integrand at r = 400 limits this
    EXPECT_LT(std::abs(t.value - q.value), 1e-9 * std::abs(q.value)) << r << " " << z;
    EXPECT_LT(std::abs(t.d_dr - q.d_dr), 1e-9 * derivativeScale(q, r, z)) << r << " " << z;
  }
}

TEST(WaveGreenFunction, FarFieldAgreesWithTheNotesLeadingOrderAsymptotics) {
  // notes sec. 2.1: I1 ~ -2 e^z sqrt(2 pi / r) sin(r - pi/4) + 2 z / R^3 - 2 / R,
  // I3 ~ 2 e^z sqrt(2 pi / r) cos(r - pi/4), I4 ~ -2 e^z sqrt(2 pi / r) (cos - sin / 2r) + 2 r / R^3,
  // I5 ~ -2 e^z sqrt(2 pi / r) (sin + cos / 2r); they agree with ours up to the first terms
  // they leave out
  for (double r : {100.5, 150.0, 300.0}) {
    for (double z : {0.0, -1.0, -3.0}) {
      const double rho = distance(r, z), amp = 2.0 * std::exp(z) * std::sqrt(2.0 * kPi / r);
      const double s = std::sin(r - 0.25 * kPi), c = std::cos(r - 0.25 * kPi);
      const Complex value(-amp * s + 2.0 * z / std::pow(rho, 3) - 2.0 / rho, amp * c);
      const Complex d_dr(-amp * (c - s / (2.0 * r)) + 2.0 * r / std::pow(rho, 3), -amp * (s + c / (2.0 * r)));
      const WaveTerm t = table()(r, z);
      // left out: the 1/(8 r) terms of Hankel's series (amp / (8 r) each) and -2 2! P_2 / R^3
      EXPECT_LT(std::abs(t.value - value), amp / (4.0 * r) + 4.5 / std::pow(rho, 3)) << r << " " << z;
      EXPECT_LT(std::abs(t.d_dr - d_dr), amp / (2.0 * r) + 30.0 * r / std::pow(rho, 5)) << r << " " << z;
    }
  }
}

TEST(WaveGreenFunction, DerivativesMatchFiniteDifferencesOfTheValue) {
  double worst_r = 0.0, worst_z = 0.0;
  for (const auto& [r, z] : samplePoints()) {
    if (distance(r, z) < 1e-3) continue;  // steps below need a scale of their own; see below
    const double h = 1e-5 * distance(r, z);
    const WaveTerm t = table()(r, z);
    if (r > h) {
      const Complex fd = (table()(r + h, z).value - table()(r - h, z).value) / (2.0 * h);
      worst_r = std::max(worst_r, std::abs(fd - t.d_dr) / derivativeScale(t, r, z));
    }
    if (z < -h) {
      const Complex fd = (table()(r, z + h).value - table()(r, z - h).value) / (2.0 * h);
      worst_z = std::max(worst_z, std::abs(fd - t.d_dz) / std::abs(t.d_dz));
    }
  }
  std::printf("finite differences of the table's value: worst relative error of d/dr %.2e, d/dz %.2e\n",
              worst_r, worst_z);
  // step 1e-5 R: truncation (h/R)^2 |G| ~ 1e-10 of the scale, round-off 1e-15 |G| / h; the
  // value and d/dr are interpolated separately, each to ~1e-8, and the difference quotient of
  // the piecewise-cubic interpolant differs from the interpolated derivative by up to ~1e-5
  // (measured 7e-6 in r, 1e-5 in z)
  EXPECT_LT(worst_r, 3e-5);
  EXPECT_LT(worst_z, 3e-5);
  // the singular corner: Gw + 2 ln(R - z) tends to 2 ln 2 - 2 gamma + 2 pi i at the origin
  const Complex limit(2.0 * std::numbers::ln2 - 2.0 * std::numbers::egamma, 2.0 * kPi);
  for (double rho : {1e-7, 1e-6, 1e-5}) {
    for (double angle : {0.0, 0.7, 1.5, 0.5 * kPi}) {
      const double r = rho * std::sin(angle), z = -rho * std::cos(angle);
      const Complex rest = table()(r, z).value + 2.0 * std::log(rho - z);
      // the next terms, -2 R - 2 z ln(R - z) + C z - 2 pi i |z|, are below R (2 |ln R| + 9)
      EXPECT_LT(std::abs(rest - limit), rho * (2.0 * std::abs(std::log(rho)) + 9.0)) << rho << " " << angle;
    }
  }
}

TEST(WaveGreenFunction, BuildIsDeterministicAndBenchmark) {
  const auto t0 = std::chrono::steady_clock::now();
  const WaveGreenFunction other;
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& [r, z] : samplePoints()) {
    const WaveTerm a = table()(r, z), b = other(r, z);
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.d_dr, b.d_dr);
  }
  // a solver-like spread: r and z of panel pairs of a hull for k in [0.01, 2] 1/m
  std::mt19937_64 rng(mixSeed(7, 1));
  std::vector<std::array<double, 2>> points(1 << 16);
  for (auto& p : points) {
    const double k = 0.01 + 2.0 * uniform01(rng);
    p = {k * 120.0 * uniform01(rng), -k * 2.0 * (0.05 + 10.0 * uniform01(rng))};
  }
  // processor time, not wall time: the machine is shared
  Complex sink = 0.0;
  const std::clock_t t1 = std::clock();
  const int repeats = 10;
  for (int rep = 0; rep < repeats; ++rep)
    for (const auto& [r, z] : points) {
      const WaveTerm w = other(r, z);
      sink += w.value + w.d_dr + w.d_dz;
    }
  const double per_call = static_cast<double>(std::clock() - t1) / CLOCKS_PER_SEC / (repeats * points.size());
  std::printf("wave term: table built in %.3f s (wall); %.1f ns of processor time per call (checksum %.3g)\n",
              build, 1e9 * per_call, std::abs(sink));
  EXPECT_TRUE(std::isfinite(std::abs(sink)));
}

}  // namespace
}  // namespace moonpool::hydro::bem
