#include "hydro/waves.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace moonpool::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;
constexpr double kInf = std::numeric_limits<double>::infinity();

WaterDef water(double depth) {
  WaterDef w;
  w.depth = depth;
  return w;
}

SeaDef regularSea(double height, double period, double heading, double phase = 0.0) {
  WaveSystemDef def;
  def.kind = WaveKind::regular;
  def.height = height;
  def.period = period;
  def.heading = heading;
  def.phase = phase;
  SeaDef sea;
  sea.systems = {def};
  return sea;
}

WaveSystemDef jonswap(double hs, double tp, double gamma, double heading = 0.0) {
  WaveSystemDef def;
  def.kind = WaveKind::jonswap;
  def.hs = hs;
  def.tp = tp;
  def.gamma = gamma;
  def.heading = heading;
  return def;
}

// ---------------------------------------------------------------- dispersion

TEST(Waves, DispersionRelationFiniteDepth) {
  for (double h : {1.0, 5.0, 20.0, 100.0, 1000.0}) {
    for (double t : {2.0, 5.0, 8.0, 12.0, 20.0, 60.0}) {
      const double w = 2.0 * kPi / t;
      const double k = waveNumber(w, h, kG);
      // newton to 1e-12 relative; evaluating the residual costs a few roundings
      EXPECT_NEAR(kG * k * std::tanh(k * h) / (w * w), 1.0, 1e-10) << "h " << h << " T " << t;
    }
  }
}

TEST(Waves, DispersionDeepAndShallowLimits) {
  const double w = 2.0 * kPi / 8.0;
  EXPECT_EQ(waveNumber(w, kInf, kG), w * w / kG);
  // k h = 402 at 5000 m: tanh is 1 to the last bit
  EXPECT_NEAR(waveNumber(w, 5000.0, kG) / (w * w / kG), 1.0, 1e-15);
  // shallow: k = w / sqrt(g h) (1 + (kh)^2 / 6 + O((kh)^4)), the next coefficient is below 1
  const double h = 1.0;
  const double ws = 2.0 * kPi / 60.0;
  const double k = waveNumber(ws, h, kG);
  const double kh = k * h;
  EXPECT_LT(kh, 0.05);
  EXPECT_NEAR(k / (ws / std::sqrt(kG * h)), 1.0 + kh * kh / 6.0, kh * kh * kh * kh);
  EXPECT_EQ(waveNumber(0.0, 10.0, kG), 0.0);
}

// ---------------------------------------------------------------- regular waves

struct Airy {
  double a, w, k, beta, phi;
  double theta(double t, double x, double y) const {
    return w * t - k * (x * std::cos(beta) + y * std::sin(beta)) + phi;
  }
};

TEST(Waves, RegularFiniteDepthMatchesAiry) {
  const double h = 30.0, height = 2.0, period = 8.0, beta = 0.4, phi = 0.7;
  const WaveField field(regularSea(height, period, beta, phi), water(h), 1);
  ASSERT_EQ(field.components().size(), 1u);
  const double w = 2.0 * kPi / period;
  const Airy airy{0.5 * height, w, waveNumber(w, h, kG), beta, phi};
  const double rho_g = 1025.0 * kG;
  for (double t : {0.0, 1.3, 5.9}) {
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, -1.5), Eigen::Vector3d(12, -7, -10),
                                     Eigen::Vector3d(-40, 3, -29)}) {
      const double th = airy.theta(t, p.x(), p.y());
      const double eta = airy.a * std::cos(th);
      // closed forms at the stretched height z' = (z - eta) h / (h + eta)
      const double zs = (p.z() - eta) * h / (h + eta);
      const double ch = std::cosh(airy.k * (zs + h)) / std::sinh(airy.k * h);
      const double sh = std::sinh(airy.k * (zs + h)) / std::sinh(airy.k * h);
      const double cp = std::cosh(airy.k * (zs + h)) / std::cosh(airy.k * h);
      const double uh = airy.a * w * ch * std::cos(th);
      const double ah = -airy.a * w * w * ch * std::sin(th);
      const WavePoint q = field.point(t, p);
      ASSERT_TRUE(q.wet);
      const double u_scale = airy.a * w / std::tanh(airy.k * h);
      // closed forms written with cosh/sinh against the code's exponentials: round-off only
      EXPECT_NEAR(q.eta, eta, 1e-14);
      EXPECT_NEAR(q.u_W.x(), uh * std::cos(beta), 1e-13 * u_scale);
      EXPECT_NEAR(q.u_W.y(), uh * std::sin(beta), 1e-13 * u_scale);
      EXPECT_NEAR(q.u_W.z(), -airy.a * w * sh * std::sin(th), 1e-13 * u_scale);
      EXPECT_NEAR(q.a_W.x(), ah * std::cos(beta), 1e-13 * u_scale * w);
      EXPECT_NEAR(q.a_W.y(), ah * std::sin(beta), 1e-13 * u_scale * w);
      EXPECT_NEAR(q.a_W.z(), -airy.a * w * w * sh * std::cos(th), 1e-13 * u_scale * w);
      EXPECT_NEAR(q.p_dynamic, rho_g * airy.a * cp * std::cos(th), 1e-13 * rho_g * airy.a);
    }
  }
  // the elevation's extremes over a period are +-H/2: sample 2000 instants, the sampled
  // maximum misses the crest by at most a (1 - cos(pi / 2000)) = 1.2e-6 a
  double eta_max = -1e9, eta_min = 1e9;
  for (int j = 0; j < 2000; ++j) {
    const double e = field.elevation(period * j / 2000.0, 5.0, 5.0);
    eta_max = std::max(eta_max, e);
    eta_min = std::min(eta_min, e);
  }
  EXPECT_NEAR(eta_max, 1.0, 2e-6);
  EXPECT_NEAR(eta_min, -1.0, 2e-6);
}

TEST(Waves, RegularDeepWaterMatchesAiry) {
  const double height = 3.0, period = 10.0;
  const WaveField field(regularSea(height, period, 0.0), water(kInf), 1);
  const double w = 2.0 * kPi / period, k = w * w / kG, a = 1.5;
  const double t = 2.2, x = 17.0, z = -20.0;
  const double th = w * t - k * x;
  const double eta = a * std::cos(th);
  const double e = std::exp(k * (z - eta));  // deep stretching z' = z - eta
  const WavePoint q = field.point(t, {x, 0.0, z});
  // round-off of a few products
  EXPECT_NEAR(q.eta, eta, 1e-14);
  EXPECT_NEAR(q.u_W.x(), a * w * e * std::cos(th), 1e-14);
  EXPECT_NEAR(q.u_W.z(), -a * w * e * std::sin(th), 1e-14);
  EXPECT_NEAR(q.a_W.x(), -a * w * w * e * std::sin(th), 1e-14);
  EXPECT_NEAR(q.a_W.z(), -a * w * w * e * std::cos(th), 1e-14);
  // p_d ~ 1e4 Pa: the same round-off, relative
  EXPECT_NEAR(q.p_dynamic, 1025.0 * kG * a * e * std::cos(th), 1e-10);
}

TEST(Waves, WheelerStretchingAtTheCrest) {
  // a steep wave: unstretched linear kinematics would grow by e^{ka} above z = 0
  const double h = 40.0, height = 8.0, period = 9.0;
  const WaveField field(regularSea(height, period, 0.0), water(h), 1);
  const double w = 2.0 * kPi / period, k = waveNumber(w, h, kG), a = 4.0;
  // crest at x = 0, t = 0 (phase 0)
  const WavePoint crest = field.point(0.0, {0.0, 0.0, a});
  ASSERT_TRUE(crest.wet);
  EXPECT_NEAR(crest.eta, a, 1e-14);  // round-off
  // z' = 0 at the crest: u = a w cosh(kh) / sinh(kh), w = 0, p_d = rho g a; round-off only
  EXPECT_NEAR(crest.u_W.x(), a * w / std::tanh(k * h), 1e-13);
  EXPECT_NEAR(crest.u_W.z(), 0.0, 1e-13);
  EXPECT_NEAR(crest.p_dynamic, 1025.0 * kG * a, 1e-9);  // 4e4 Pa, relative round-off
  EXPECT_TRUE(std::isfinite(crest.a_W.norm()));
  // above the local surface everything is zero
  const WavePoint air = field.point(0.0, {0.0, 0.0, a + 1e-9});
  EXPECT_FALSE(air.wet);
  EXPECT_EQ(air.u_W.norm(), 0.0);
  EXPECT_EQ(air.p_dynamic, 0.0);
  // total pressure -rho g z + p_d vanishes on the surface anywhere (z' = 0 gives p_d = rho g eta)
  for (double x : {3.0, 11.0, 25.0}) {
    const double eta = field.elevation(0.0, x, 0.0);
    const WavePoint s = field.point(0.0, {x, 0.0, eta});
    // p_d ~ 4e4 Pa: relative round-off
    EXPECT_NEAR(-1025.0 * kG * eta + s.p_dynamic, 0.0, 1e-9);
  }
  // below the seabed: dry
  EXPECT_FALSE(field.point(0.0, {0.0, 0.0, -h - 0.1}).wet);
}

TEST(Waves, ContinuityOfTheVelocityField) {
  // small amplitude, so the O(ka) divergence that stretching adds stays below 1e-4
  const double h = 25.0;
  const WaveField field(regularSea(0.02, 7.0, 0.6), water(h), 1);
  const double w = 2.0 * kPi / 7.0, k = waveNumber(w, h, kG);
  const double d = 0.01;  // central differences, error (k d)^2 / 6 ~ 1e-6 relative
  const double t = 1.7;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(3, 4, -2), Eigen::Vector3d(-8, 1, -12), Eigen::Vector3d(0, 0, -24)}) {
    auto u = [&](const Eigen::Vector3d& q) { return field.point(t, q).u_W; };
    const Eigen::Vector3d ex(d, 0, 0), ey(0, d, 0), ez(0, 0, d);
    const double div = (u(p + ex).x() - u(p - ex).x()) / (2 * d) +
                       (u(p + ey).y() - u(p - ey).y()) / (2 * d) +
                       (u(p + ez).z() - u(p - ez).z()) / (2 * d);
    const double scale = k * 0.01 * w / std::tanh(k * h);  // k |u|max
    // stretching O(ka) = 4e-4 relative, differencing 1e-6 and round-off 1e-14 / (2 d)
    EXPECT_LT(std::abs(div), 1e-3 * scale) << p.transpose();
  }
}

TEST(Waves, HeadingIsTheDirectionOfTravel) {
  // heading pi/2: the crest moves towards +y at the phase speed
  const double h = 50.0, period = 6.0;
  const WaveField field(regularSea(1.0, period, kPi / 2), water(h), 1);
  const double w = 2.0 * kPi / period, c = w / waveNumber(w, h, kG);
  for (double dt : {0.3, 1.1}) {
    // round-off in the phases
    EXPECT_NEAR(field.elevation(dt, 0.0, c * dt), field.elevation(0.0, 0.0, 0.0), 1e-13);
    // along x the wave does not change (cos(pi/2) k x ~ 1e-17 k x)
    EXPECT_NEAR(field.elevation(dt, 30.0, 0.0), field.elevation(dt, 0.0, 0.0), 1e-13);
  }
  // and the particle velocity under the crest points along +y
  const WavePoint q = field.point(0.0, {0.0, 0.0, -1.0});
  EXPECT_GT(q.u_W.y(), 0.0);
  EXPECT_NEAR(q.u_W.x(), 0.0, 1e-15);  // cos(pi / 2) = 6e-17
}

TEST(Waves, RampInScalesAllQuantities) {
  SeaDef sea = regularSea(2.0, 8.0, 0.0);
  const WaveField full(sea, water(kInf), 1);
  sea.ramp_time = 20.0;
  const WaveField ramped(sea, water(kInf), 1);
  const Eigen::Vector3d p(4.0, 0.0, -6.0);
  EXPECT_EQ(ramped.elevation(-1.0, 4.0, 0.0), 0.0);
  EXPECT_EQ(ramped.elevation(25.0, 4.0, 0.0), full.elevation(25.0, 4.0, 0.0));
  // t = 10 s: r = 1/2, r' = pi / (2 T_r); with eta halved the stretched height changes, so the
  // ramped kinematics are compared at the same stretched height: deep, z' = z - eta
  const double t = 10.0;
  const WavePoint q = ramped.point(t, p);
  const double eta = full.elevation(t, p.x(), p.y());
  EXPECT_NEAR(q.eta, 0.5 * eta, 1e-15);  // one halving
  const WavePoint f = full.point(t, {p.x(), p.y(), p.z() - 0.5 * eta + eta});
  const double rate = 0.5 * kPi / 20.0;
  // same z', so the sums agree to round-off
  EXPECT_NEAR(q.u_W.x(), 0.5 * f.u_W.x(), 1e-14);
  EXPECT_NEAR(q.a_W.x(), 0.5 * f.a_W.x() + rate * f.u_W.x(), 1e-14);
  EXPECT_NEAR(q.a_W.z(), 0.5 * f.a_W.z() + rate * f.u_W.z(), 1e-14);
  EXPECT_NEAR(q.p_dynamic, 0.5 * f.p_dynamic, 1e-9);  // 1e4 Pa, relative round-off
}

// ---------------------------------------------------------------- irregular seas

// in-place radix-2 fft
void fft(std::vector<std::complex<double>>& x) {
  const std::size_t n = x.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> wl = std::polar(1.0, -2.0 * kPi / static_cast<double>(len));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> wk = 1.0;
      for (std::size_t j = 0; j < len / 2; ++j) {
        const std::complex<double> u = x[i + j], v = x[i + j + len / 2] * wk;
        x[i + j] = u + v;
        x[i + j + len / 2] = u - v;
        wk *= wl;
      }
    }
  }
}

// welch estimate of the one-sided density [m^2 s/rad] on omega_j = j 2 pi / (n dt)
std::vector<double> welch(const std::vector<double>& x, double dt, std::size_t n) {
  std::vector<double> s(n / 2 + 1, 0.0);
  std::vector<double> win(n);
  double w2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    win[i] = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n)));
    w2 += win[i] * win[i];
  }
  int segments = 0;
  for (std::size_t start = 0; start + n <= x.size(); start += n / 2, ++segments) {
    std::vector<std::complex<double>> buf(n);
    for (std::size_t i = 0; i < n; ++i) buf[i] = win[i] * x[start + i];
    fft(buf);
    for (std::size_t j = 0; j <= n / 2; ++j) s[j] += std::norm(buf[j]);
  }
  // |X|^2 dt / (sum w^2) is the two-sided density per Hz; one-sided per rad/s: x 2 / (2 pi)
  for (double& v : s) v *= dt / (w2 * segments * kPi);
  return s;
}

double sampleMean(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m += v;
  return m / static_cast<double>(x.size());
}

double sampleVariance(const std::vector<double>& x) {
  const double m = sampleMean(x);
  double v = 0.0;
  for (double e : x) v += (e - m) * (e - m);
  return v / static_cast<double>(x.size());
}

std::vector<double> record(const WaveField& field, double duration, double dt, double x = 0.0,
                           double y = 0.0) {
  std::vector<double> eta;
  for (std::size_t i = 0; static_cast<double>(i) * dt < duration; ++i)
    eta.push_back(field.elevation(static_cast<double>(i) * dt, x, y));
  return eta;
}

struct Autocorrelation {
  double max_abs = 0.0;  // largest |rho| [-]
  double rms = 0.0;      // root mean square of rho [-]
};

// normalised autocorrelation over lags in [lag_lo, lag_hi] samples
Autocorrelation autocorrelation(const std::vector<double>& x, std::size_t lag_lo,
                                std::size_t lag_hi) {
  const double m = sampleMean(x);
  const double v = sampleVariance(x);
  Autocorrelation out;
  for (std::size_t lag = lag_lo; lag <= lag_hi; ++lag) {
    double r = 0.0;
    for (std::size_t i = 0; i + lag < x.size(); ++i) r += (x[i] - m) * (x[i + lag] - m);
    r /= static_cast<double>(x.size() - lag) * v;
    out.max_abs = std::max(out.max_abs, std::abs(r));
    out.rms += r * r;
  }
  out.rms = std::sqrt(out.rms / static_cast<double>(lag_hi - lag_lo + 1));
  return out;
}

// the long-lag noise level of the autocorrelation of a sum of lines with random frequencies
// and phases: rho(tau) = sum v_i cos(w_i tau + ...) / sum v_i has rms 1 / sqrt(2 N_eff),
// N_eff = (sum v_i)^2 / sum v_i^2 (v_i = a_i^2 / 2)
double autocorrelationNoise(const WaveField& field) {
  double s1 = 0.0, s2 = 0.0;
  for (const WaveComponent& c : field.components()) {
    const double v = 0.5 * c.amplitude * c.amplitude;
    s1 += v;
    s2 += v * v;
  }
  return std::sqrt(s2 / (2.0 * s1 * s1));
}

class ThreeHourJonswap : public ::testing::Test {
 protected:
  static constexpr double kDuration = 3 * 3600.0;  // [s]
  static constexpr double kDt = 0.5;               // nyquist 6.3 rad/s above omega_max 4.0
  ThreeHourJonswap() {
    sea.systems = {jonswap(4.0, 10.0, 3.3)};
    sea.systems[0].n_components = 200;
  }
  SeaDef sea;
};

TEST_F(ThreeHourJonswap, HsVarianceAndPeriodogram) {
  const WaveField field(sea, water(kInf), 42);
  ASSERT_EQ(field.components().size(), 200u);
  const SystemVariance& sv = field.systemVariances()[0];
  // the discretised variance is the target's inside the range: equal shares summed, round-off
  EXPECT_NEAR(sv.m0_discretised / sv.m0_in_range, 1.0, 1e-12);
  EXPECT_NEAR(sv.m0_in_range / sv.m0_target, 1.0 - kEnergyCut, 1e-12);
  EXPECT_NEAR(field.variance(), sv.m0_discretised, 1e-14);

  const std::vector<double> eta = record(field, kDuration, kDt);
  const double hs = 4.0 * std::sqrt(sampleVariance(eta));
  std::printf("3-hour JONSWAP Hs 4 Tp 10: sampled Hs %.4f m (target m0 gives %.4f m)\n", hs,
              4.0 * std::sqrt(sv.m0_target));
  // the brief's acceptance band on a 3-hour record
  EXPECT_NEAR(hs / 4.0, 1.0, 0.02);

  // welch: 512 s hann segments, 50 % overlap (41 segments), compared on 0.1 rad/s bands
  const std::size_t n = 1024;
  const std::vector<double> s = welch(eta, kDt, n);
  const double dw = 2.0 * kPi / (static_cast<double>(n) * kDt);
  double worst = 0.0;
  int bands = 0;
  for (double lo = 0.40; lo < 2.0; lo += 0.1) {
    double measured = 0.0, target = 0.0;
    for (std::size_t j = 1; j < s.size(); ++j) {
      const double w = static_cast<double>(j) * dw;
      if (w < lo || w >= lo + 0.1) continue;
      measured += s[j] * dw;
      target += field.targetDensity(w) * dw;
    }
    // bands holding at least 2 % of m0: smaller ones are dominated by window leakage
    if (target < 0.02 * sv.m0_target) continue;
    ++bands;
    worst = std::max(worst, std::abs(measured / target - 1.0));
  }
  std::printf("welch band variance vs target: worst %.1f %% over %d bands\n", 100 * worst, bands);
  EXPECT_GE(bands, 6);
  // a 0.1 rad/s band holds ~10 to 40 components whose in-bin frequencies are random, and the
  // hann window spreads 0.025 rad/s across band edges where the spectrum is steep: 15 %
  EXPECT_LT(worst, 0.15);
}

TEST_F(ThreeHourJonswap, NoRepetitionWithinTheRecord) {
  // every lag from 10 peak periods to half the record
  const auto lag_lo = static_cast<std::size_t>(100.0 / kDt);
  const auto lag_hi = static_cast<std::size_t>(0.5 * kDuration / kDt);
  for (Discretisation d : {Discretisation::equal_energy, Discretisation::jittered}) {
    sea.systems[0].discretisation = d;
    const WaveField field(sea, water(kInf), 7);
    const Autocorrelation rho = autocorrelation(record(field, kDuration, kDt), lag_lo, lag_hi);
    const double noise = autocorrelationNoise(field);
    std::printf("%s: autocorrelation over 100 s .. 1.5 h: rms %.3f (noise level %.3f), max %.3f\n",
                d == Discretisation::equal_energy ? "equal_energy" : "jittered", rho.rms, noise,
                rho.max_abs);
    // the target's own autocorrelation is below 3e-3 beyond 100 s, so what is left is the
    // noise of the random frequencies: its rms estimated over ~10^4 lags (a few hundred
    // independent ones) within 30 %
    EXPECT_NEAR(rho.rms / noise, 1.0, 0.3);
    // and no lag stands out: the largest of ~10^4 near-gaussian values stays below 5 sigma
    EXPECT_LT(rho.max_abs, 5.0 * noise);
  }

  // the same components at equal-width bin centres: a record that repeats every 2 pi / d_omega
  const WaveField field(sea, water(kInf), 7);
  const SystemVariance& sv = field.systemVariances()[0];
  const double bin = (sv.omega_max - sv.omega_min) / 200.0;
  std::vector<WaveComponent> centred = field.components();
  for (std::size_t i = 0; i < centred.size(); ++i)
    centred[i].omega = sv.omega_min + (static_cast<double>(i) + 0.5) * bin;
  const WaveField periodic(centred, water(kInf), 0.0);
  const double repeat = 2.0 * kPi / bin;  // [s]
  const auto lag = static_cast<std::size_t>(std::lround(repeat / kDt));
  const Autocorrelation rho_periodic =
      autocorrelation(record(periodic, kDuration, kDt), lag - 2, lag + 2);
  std::printf("centred bins: autocorrelation %.3f at the %.0f s repeat\n", rho_periodic.max_abs,
              repeat);
  // the check above can tell a repeating record: centred bins correlate fully at the repeat
  EXPECT_GT(rho_periodic.max_abs, 0.9);
  EXPECT_GT(rho_periodic.max_abs, 5.0 * autocorrelationNoise(periodic));
}

TEST(Waves, ShortCrestedEnergySplitByDirection) {
  WaveSystemDef def = jonswap(3.0, 9.0, 3.3, 0.5);
  def.spreading = Spreading::cos2s;
  def.s = 1.0;
  def.n_directions = 11;
  def.n_components = 40;
  SeaDef sea;
  sea.systems = {def};
  const WaveField field(sea, water(200.0), 3);
  ASSERT_EQ(field.components().size(), 11u * 40u);
  const double m0 = field.variance();
  const double w = 2.0 * kPi / 11;
  for (int j = 0; j < 11; ++j) {
    const double a0 = -kPi + j * w, a1 = a0 + w;
    double var = 0.0;
    for (const WaveComponent& c : field.components())
      if (std::abs(c.heading - (0.5 + a0 + 0.5 * w)) < 1e-12) {
        var += 0.5 * c.amplitude * c.amplitude;
      }
    // cos-2s with s = 1 closed form; simpson's error ~1e-11
    EXPECT_NEAR(var / m0, (w + std::sin(a1) - std::sin(a0)) / (2.0 * kPi), 1e-10) << j;
  }
}

TEST(Waves, PiersonMoskowitzEqualsJonswapGammaOne) {
  SeaDef pm;
  pm.systems = {jonswap(2.5, 8.0, 1.0)};
  pm.systems[0].kind = WaveKind::pierson_moskowitz;
  SeaDef js;
  js.systems = {jonswap(2.5, 8.0, 1.0)};
  const WaveField a(pm, water(80.0), 11);
  const WaveField b(js, water(80.0), 11);
  ASSERT_EQ(a.components().size(), b.components().size());
  for (std::size_t i = 0; i < a.components().size(); ++i) {
    // identical spectra bit for bit, so identical components
    EXPECT_EQ(a.components()[i].amplitude, b.components()[i].amplitude);
    EXPECT_EQ(a.components()[i].omega, b.components()[i].omega);
  }
  EXPECT_EQ(a.elevation(100.0, 3.0, 4.0), b.elevation(100.0, 3.0, 4.0));
}

TEST(Waves, TwoSystemsAddTheirVariances) {
  WaveSystemDef wind = jonswap(2.0, 7.0, 3.3, 0.0);
  WaveSystemDef swell = jonswap(1.5, 14.0, 5.0, 1.2);
  swell.spreading = Spreading::cos2s;
  swell.s = 20.0;
  swell.n_directions = 5;
  SeaDef both;
  both.systems = {wind, swell};
  SeaDef only_wind;
  only_wind.systems = {wind};
  SeaDef only_swell;
  only_swell.systems = {swell};
  const WaveField f(both, water(kInf), 5);
  const WaveField fw(only_wind, water(kInf), 5);
  const WaveField fs(only_swell, water(kInf), 5);
  // the sum is over the same component values, in another order
  EXPECT_NEAR(f.variance(), fw.variance() + fs.variance(), 1e-14);
  // system 0 draws from the same stream in both fields
  for (std::size_t i = 0; i < fw.components().size(); ++i)
    EXPECT_EQ(f.components()[i].phase, fw.components()[i].phase);
  // each system keeps its target variance less the energy cut: equal shares summed, round-off
  const double m0_wind = f.systemVariances()[0].m0_target;
  const double m0_swell = f.systemVariances()[1].m0_target;
  EXPECT_NEAR(f.variance() / ((m0_wind + m0_swell) * (1.0 - kEnergyCut)), 1.0, 1e-12);
  // and the targets are the JONSWAP variances Hs^2 / 16 up to the A_gamma normalisation (< 1 %)
  EXPECT_NEAR(m0_wind / (2.0 * 2.0 / 16.0), 1.0, 0.01);
  EXPECT_NEAR(m0_swell / (1.5 * 1.5 / 16.0), 1.0, 0.01);
  const std::vector<double> eta = record(f, 3 * 3600.0, 0.5, 10.0, -20.0);
  const double v = sampleVariance(eta);
  std::printf("wind sea + swell: sampled m0 %.4f, discretised %.4f m^2\n", v, f.variance());
  // with fixed amplitudes the 3-hour sample variance differs from sum a_i^2 / 2 only by the
  // cross terms of components closer than ~2 pi / 3 h in frequency: a few per cent at most
  EXPECT_NEAR(v / f.variance(), 1.0, 0.05);
}

TEST(Waves, SeedsAreReproducibleAndDistinct) {
  WaveSystemDef def = jonswap(3.0, 9.0, 3.3);
  def.rayleigh_amplitudes = true;
  def.spreading = Spreading::cosn;
  def.n = 4.0;
  def.n_directions = 3;
  SeaDef sea;
  sea.systems = {def};
  const WaveField a(sea, water(60.0), 123);
  const WaveField b(sea, water(60.0), 123);
  const WaveField c(sea, water(60.0), 124);
  ASSERT_EQ(a.components().size(), b.components().size());
  for (std::size_t i = 0; i < a.components().size(); ++i) {
    const WaveComponent &p = a.components()[i], &q = b.components()[i];
    EXPECT_EQ(p.amplitude, q.amplitude);
    EXPECT_EQ(p.omega, q.omega);
    EXPECT_EQ(p.k, q.k);
    EXPECT_EQ(p.heading, q.heading);
    EXPECT_EQ(p.phase, q.phase);
  }
  std::size_t same_phase = 0;
  for (std::size_t i = 0; i < a.components().size(); ++i)
    same_phase += a.components()[i].phase == c.components()[i].phase;
  EXPECT_EQ(same_phase, 0u);
  EXPECT_NE(a.elevation(50.0, 0.0, 0.0), c.elevation(50.0, 0.0, 0.0));
}

TEST(Waves, RayleighAmplitudesKeepTheMeanVariance) {
  WaveSystemDef def = jonswap(3.0, 9.0, 3.3);
  def.n_components = 5000;
  def.rayleigh_amplitudes = true;
  SeaDef sea;
  sea.systems = {def};
  const WaveField field(sea, water(kInf), 99);
  const SystemVariance& sv = field.systemVariances()[0];
  // a^2 / 2 is exponential about each bin's share (coefficient of variation 1): the sum of
  // 5000 has 1.4 % spread; 4 sigma
  EXPECT_NEAR(sv.m0_discretised / sv.m0_in_range, 1.0, 0.06);
  // and the spread is there: the largest a^2 / (2 share) of 5000 exponentials is ~ln 5000 = 8.5
  double largest = 0.0;
  for (const WaveComponent& c : field.components())
    largest = std::max(largest, 0.5 * c.amplitude * c.amplitude / (sv.m0_in_range / 5000));
  EXPECT_GT(largest, 5.0);
}

TEST(Waves, BatchAndReplayMatchSinglePoints) {
  WaveSystemDef def = jonswap(2.0, 8.0, 3.3);
  def.spreading = Spreading::cos2s;
  def.n_directions = 5;
  def.n_components = 30;
  SeaDef sea;
  sea.systems = {def};
  sea.ramp_time = 30.0;
  const WaveField field(sea, water(50.0), 8);
  const WaveField replay(field.components(), field.water(), field.rampTime());
  const std::vector<Eigen::Vector3d> pts = {{0, 0, -1}, {10, 5, -20}, {-7, 2, 0.5}, {1, 1, -49}};
  const WaveTime time = field.at(12.5);
  std::vector<WavePoint> batch(pts.size());
  field.points(time, pts, batch);
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : pts) xy.emplace_back(p.x(), p.y());
  std::vector<double> etas(pts.size());
  field.elevations(time, xy, etas);
  for (std::size_t j = 0; j < pts.size(); ++j) {
    const WavePoint single = field.point(12.5, pts[j]);
    const WavePoint again = replay.point(12.5, pts[j]);
    // same arithmetic in the same order: identical bits
    EXPECT_EQ(batch[j].eta, single.eta);
    EXPECT_EQ(etas[j], single.eta);
    EXPECT_EQ(batch[j].u_W, single.u_W);
    EXPECT_EQ(batch[j].a_W, single.a_W);
    EXPECT_EQ(batch[j].p_dynamic, single.p_dynamic);
    EXPECT_EQ(again.u_W, single.u_W);
    EXPECT_EQ(again.p_dynamic, single.p_dynamic);
  }
}

// the direct sum of the header's formulas, one component after the other in plain scalar code:
// the reference for the vectorised sums of points() and surfacePressures()
WavePoint directSum(const WaveField& field, double t, const Eigen::Vector3d& p) {
  const WaterDef& w = field.water();
  const double h = w.depth;
  const double r = field.rampTime() > 0.0 && t < field.rampTime()
                       ? 0.5 * (1.0 - std::cos(kPi * t / field.rampTime())) : 1.0;
  const double dr = field.rampTime() > 0.0 && t < field.rampTime()
                        ? 0.5 * kPi / field.rampTime() * std::sin(kPi * t / field.rampTime()) : 0.0;
  WavePoint out;
  for (const WaveComponent& c : field.components()) {
    const double theta = c.omega * t - c.k * (p.x() * std::cos(c.heading) + p.y() * std::sin(c.heading)) + c.phase;
    out.eta += r * c.amplitude * std::cos(theta);
  }
  if (p.z() > out.eta || (!w.deep() && (p.z() < -h || h + out.eta <= 0.0))) return out;
  out.wet = true;
  const double zs = w.deep() ? p.z() - out.eta : std::max((p.z() - out.eta) * h / (h + out.eta), -h);
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
  for (const WaveComponent& c : field.components()) {
    const double theta = c.omega * t - c.k * (p.x() * std::cos(c.heading) + p.y() * std::sin(c.heading)) + c.phase;
    const double e = std::exp(c.k * zs), b = w.deep() ? 0.0 : std::exp(-2.0 * c.k * (zs + h));
    const double e2kh = w.deep() ? 0.0 : std::exp(-2.0 * c.k * h);
    const double f_cosh = e * (1.0 + b) / (1.0 - e2kh), f_sinh = e * (1.0 - b) / (1.0 - e2kh);
    const Eigen::Vector3d along(std::cos(c.heading), std::sin(c.heading), 0.0);
    const double aw = c.amplitude * c.omega, aww = aw * c.omega;
    u += aw * f_cosh * std::cos(theta) * along - aw * f_sinh * std::sin(theta) * Eigen::Vector3d::UnitZ();
    a += -aww * f_cosh * std::sin(theta) * along - aww * f_sinh * std::cos(theta) * Eigen::Vector3d::UnitZ();
    out.p_dynamic += r * w.density * w.gravity * c.amplitude * e * (1.0 + b) / (1.0 + e2kh) * std::cos(theta);
  }
  out.u_W = r * u;
  out.a_W = r * a + dr * u;
  return out;
}

// the vectorised sums against the direct sum, in R4's sea (JONSWAP Hs 1 m, Tp 10 s, 200
// components, here over 5 directions) in its 320 m, in deep water and in 15 m (the seabed term
// large), during the ramp and after it, at points from above the crests to 130 m down
TEST(Waves, VectorSumsMatchTheDirectSum) {
  WaveSystemDef def = jonswap(1.0, 10.0, 3.3);
  def.spreading = Spreading::cos2s;
  def.n_directions = 5;
  def.n_components = 40;
  SeaDef sea;
  sea.systems = {def};
  sea.ramp_time = 20.0;
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 400; ++i) {
    const double z = 1.5 - 131.5 * std::pow((i % 40) / 39.0, 2.0);
    pts.emplace_back(-150.0 + 0.75 * i, 30.0 * std::sin(0.1 * i), z);
  }
  for (const double depth : {320.0, kInf, 15.0}) {
    const WaveField field(sea, water(depth), 3);
    ASSERT_EQ(field.components().size(), 200u);
    // scales of the sums: sum a, sum a omega, sum a omega^2, rho g sum a
    double sa = 0.0, sv = 0.0, sac = 0.0;
    for (const WaveComponent& c : field.components()) {
      sa += c.amplitude;
      sv += c.amplitude * c.omega;
      sac += c.amplitude * c.omega * c.omega;
    }
    const double sp = 1025.0 * kG * sa;
    for (const double t : {7.3, 250.0}) {
      const WaveTime time = field.at(t);
      std::vector<WavePoint> batch(pts.size());
      field.points(time, pts, batch);
      std::vector<double> eta(pts.size()), p(pts.size());
      field.surfacePressures(time, pts, eta, p);
      int wet = 0;
      for (std::size_t j = 0; j < pts.size(); ++j) {
        const WavePoint ref = directSum(field, t, pts[j]);
        // 200 terms each rounded to about 1e-16 of its size, the phases omega t - k.x (up to
        // 2e3 rad) to about 4e-13 rad: 1e-12 of each sum's scale bounds both with room
        const std::string at = "depth " + std::to_string(depth) + " t " + std::to_string(t) + " point " +
                               std::to_string(j);
        EXPECT_NEAR(batch[j].eta, ref.eta, 1e-12 * sa) << at;
        EXPECT_NEAR(eta[j], ref.eta, 1e-12 * sa) << at;
        ASSERT_EQ(batch[j].wet, ref.wet) << at;
        EXPECT_NEAR((batch[j].u_W - ref.u_W).norm(), 0.0, 1e-12 * sv) << at;
        EXPECT_NEAR((batch[j].a_W - ref.a_W).norm(), 0.0, 1e-12 * (sac + sv)) << at;
        EXPECT_NEAR(batch[j].p_dynamic, ref.p_dynamic, 1e-12 * sp) << at;
        EXPECT_NEAR(p[j], ref.p_dynamic, 1e-12 * sp) << at;
        wet += ref.wet;
      }
      // the comparison covers wet points (in 15 m water the 91 above the seabed) and dry ones
      // above the surface or below the seabed
      EXPECT_GT(wet, 80);
      EXPECT_LT(wet, static_cast<int>(pts.size()));
    }
  }
}

TEST(Waves, ValidateNamesFields) {
  SeaDef sea;
  sea.ramp_time = -1.0;
  sea.systems = {jonswap(2.0, 8.0, 3.3), jonswap(2.0, -8.0, 3.3)};
  const std::vector<std::string> p = sea.validate();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].rfind("ramp_time:", 0), 0u);
  EXPECT_EQ(p[1].rfind("systems[1].tp:", 0), 0u);
  WaterDef w;
  w.depth = -3.0;
  w.gravity = 0.0;
  ASSERT_EQ(w.validate().size(), 2u);
  EXPECT_EQ(w.validate()[0].rfind("depth:", 0), 0u);
  EXPECT_TRUE(WaterDef{}.validate().empty());
}

}  // namespace
}  // namespace moonpool::hydro
