#include "hydro/waves.hpp"

#include <algorithm>
#include <cassert>
#include <numbers>
#include <random>

#include "hydro/rng.hpp"
#include "hydro/simd_math.hpp"

namespace moonpool::hydro {

namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

std::vector<std::string> WaterDef::validate() const {
  std::vector<std::string> out;
  if (!(depth > 0.0)) out.push_back("depth: must be > 0 [m] (infinity for deep water)");
  if (!(std::isfinite(gravity) && gravity > 0.0)) out.push_back("gravity: must be > 0 [m/s^2]");
  if (!(std::isfinite(density) && density > 0.0)) out.push_back("density: must be > 0 [kg/m^3]");
  return out;
}

double waveNumber(double omega, double depth, double gravity) {
  if (!(omega > 0.0)) return 0.0;
  const double k_deep = omega * omega / gravity;
  if (std::isinf(depth)) return k_deep;
  // solve y tanh(y) = x for y = k h, x = omega^2 h / g, by newton from eckart's approximation
  // y = x / sqrt(tanh x) (within a few per cent everywhere); once a step is below 1e-14 y the
  // next error is below 1e-28, so stopping there leaves only round-off
  const double x = k_deep * depth;
  double y = x / std::sqrt(std::tanh(x));
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(y);
    const double dy = (y * t - x) / (t + y * (1.0 - t * t));
    y -= dy;
    if (std::abs(dy) <= 1e-14 * y) break;
  }
  return y / depth;
}

std::vector<std::string> SeaDef::validate() const {
  std::vector<std::string> out;
  if (!(std::isfinite(ramp_time) && ramp_time >= 0.0))
    out.push_back("ramp_time: must be >= 0 [s]");
  for (std::size_t i = 0; i < systems.size(); ++i)
    for (const std::string& p : systems[i].validate())
      out.push_back("systems[" + std::to_string(i) + "]." + p);
  return out;
}

WaveField::WaveField(const SeaDef& sea, const WaterDef& water, std::uint64_t seed)
    : water_(water), ramp_time_(sea.ramp_time), systems_(sea.systems) {
  assert(sea.validate().empty() && water.validate().empty());
  for (std::size_t si = 0; si < sea.systems.size(); ++si) {
    const WaveSystemDef& def = sea.systems[si];
    const int system = static_cast<int>(si);
    SystemVariance sv;
    if (def.kind == WaveKind::regular) {
      WaveComponent c;
      c.amplitude = 0.5 * def.height;
      c.omega = 2.0 * kPi / def.period;
      c.k = waveNumber(c.omega, water.depth, water.gravity);
      c.heading = def.heading;
      c.phase = def.phase;
      c.system = system;
      components_.push_back(c);
      sv.m0_target = sv.m0_in_range = sv.m0_discretised = 0.5 * c.amplitude * c.amplitude;
      sv.omega_min = sv.omega_max = c.omega;
      system_variances_.push_back(sv);
      continue;
    }
    std::mt19937_64 rng(mixSeed(seed, si));
    const SpectrumCdf cdf(def);
    const FrequencyRange range = frequencyRange(def, cdf);
    const std::vector<FrequencyBin> bins = frequencyBins(def, cdf);
    const std::vector<DirectionBin> directions = directionBins(def);
    sv.m0_target = cdf.total();
    sv.m0_in_range = cdf.cumulative(range.omega_max) - cdf.cumulative(range.omega_min);
    sv.omega_min = range.omega_min;
    sv.omega_max = range.omega_max;
    for (const DirectionBin& dir : directions) {
      for (const FrequencyBin& bin : bins) {
        // draws in a fixed order: frequency, phase, amplitude
        const double u_freq = uniform01(rng);
        const double u_phase = uniform01(rng);
        const double u_amp = def.rayleigh_amplitudes ? uniformOpen01(rng) : 0.0;
        // equal_energy: a sample of the spectrum inside the bin (inverse cdf);
        // jittered: uniform inside the equal-width bin
        const double omega =
            def.discretisation == Discretisation::equal_energy
                ? cdf.quantile((cdf.cumulative(bin.omega_lo) + u_freq * bin.variance) / cdf.total())
                : bin.omega_lo + u_freq * (bin.omega_hi - bin.omega_lo);
        const double var = bin.variance * dir.weight;
        if (!(var > 0.0) || !(omega > 0.0)) continue;
        // rayleigh amplitude with mean square 2 var: a = sqrt(-2 var ln u)
        const double amplitude = def.rayleigh_amplitudes
                                     ? std::sqrt(-2.0 * var * std::log(u_amp))
                                     : std::sqrt(2.0 * var);
        WaveComponent c;
        c.amplitude = amplitude;
        c.omega = omega;
        c.k = waveNumber(omega, water.depth, water.gravity);
        c.heading = dir.heading;
        c.phase = 2.0 * kPi * u_phase;
        c.system = system;
        components_.push_back(c);
        sv.m0_discretised += 0.5 * amplitude * amplitude;
      }
    }
    system_variances_.push_back(sv);
  }
  cache();
}

WaveField::WaveField(std::vector<WaveComponent> components, const WaterDef& water,
                     double ramp_time)
    : water_(water), ramp_time_(ramp_time), components_(std::move(components)) {
  assert(water.validate().empty() && ramp_time >= 0.0);
  cache();
}

void WaveField::cache() {
  const std::size_t n = components_.size(), n4 = (n + 3) / 4 * 4;
  for (auto* v : {&kx_, &ky_, &cos_b_, &sin_b_, &amp_, &vel_, &acc_, &pre_, &k_, &inv_sinh_,
                  &inv_cosh_})
    v->assign(n4, 0.0);
  const double rho_g = water_.density * water_.gravity;
  for (std::size_t i = 0; i < n; ++i) {
    const WaveComponent& c = components_[i];
    cos_b_[i] = std::cos(c.heading);
    sin_b_[i] = std::sin(c.heading);
    kx_[i] = c.k * cos_b_[i];
    ky_[i] = c.k * sin_b_[i];
    amp_[i] = c.amplitude;
    vel_[i] = c.amplitude * c.omega;
    acc_[i] = c.amplitude * c.omega * c.omega;
    pre_[i] = rho_g * c.amplitude;
    k_[i] = c.k;
    // depth profiles written with decaying exponentials only, so no cosh/sinh overflows:
    // cosh(k(z'+h)) / sinh(kh) = e^{kz'} (1 + e^{-2k(z'+h)}) / (1 - e^{-2kh}), and likewise
    const double e2kh = water_.deep() ? 0.0 : std::exp(-2.0 * c.k * water_.depth);
    inv_sinh_[i] = 1.0 / (1.0 - e2kh);
    inv_cosh_[i] = 1.0 / (1.0 + e2kh);
  }
}

double WaveField::variance() const {
  double m0 = 0.0;
  for (const WaveComponent& c : components_) m0 += 0.5 * c.amplitude * c.amplitude;
  return m0;
}

double WaveField::targetDensity(double omega) const {
  double s = 0.0;
  for (const WaveSystemDef& def : systems_) s += spectralDensity(def, omega);
  return s;
}

WaveTime WaveField::at(double t) const {
  WaveTime time;
  time.t = t;
  if (ramp_time_ <= 0.0 || t >= ramp_time_) {
    time.ramp = 1.0;
  } else if (t > 0.0) {
    const double arg = kPi * t / ramp_time_;
    time.ramp = 0.5 * (1.0 - std::cos(arg));
    time.ramp_rate = 0.5 * kPi / ramp_time_ * std::sin(arg);
  }
  const std::size_t n = components_.size();
  time.cos_tau.resize(n);
  time.sin_tau.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double tau = components_[i].omega * t + components_[i].phase;
    time.cos_tau[i] = std::cos(tau);
    time.sin_tau[i] = std::sin(tau);
  }
  return time;
}

double WaveField::elevation(const WaveTime& time, double x, double y) const {
  return elevationAt(time, x, y, nullptr, nullptr);
}

void WaveField::elevations(const WaveTime& time, std::span<const Eigen::Vector2d> p_xy,
                           std::span<double> eta_out) const {
  assert(eta_out.size() == p_xy.size());
  for (std::size_t j = 0; j < p_xy.size(); ++j) eta_out[j] = elevationAt(time, p_xy[j].x(), p_xy[j].y(), nullptr, nullptr);
}

WaveField::Scratch WaveField::scratch() const { return Scratch{std::vector<double>(kx_.size()), std::vector<double>(kx_.size())}; }

double WaveField::elevationAt(const WaveTime& time, double x_W, double y_W, double* cth_out, double* sth_out) const {
  using simd::Vec4d;
  const std::size_t n = components_.size();
  const Vec4d x = simd::splat(x_W), y = simd::splat(y_W);
  // eta = r sum a cos(theta), theta = tau - psi, psi = k.x:
  // cos(theta) = cos(tau) cos(psi) + sin(tau) sin(psi), sin(theta) = sin(tau) cos(psi) - cos(tau) sin(psi)
  Vec4d eta = simd::splat(0.0);
  for (std::size_t i = 0; i < kx_.size(); i += 4) {
    Vec4d ct, st;
    if (i + 4 <= n) {
      ct = simd::load(&time.cos_tau[i]);
      st = simd::load(&time.sin_tau[i]);
    } else {  // the last, padded group
      double c4[4] = {0, 0, 0, 0}, s4[4] = {0, 0, 0, 0};
      for (std::size_t m = i; m < n; ++m) {
        c4[m - i] = time.cos_tau[m];
        s4[m - i] = time.sin_tau[m];
      }
      ct = simd::load(c4);
      st = simd::load(s4);
    }
    Vec4d sn, cs;
    simd::sincos4(simd::load(&kx_[i]) * x + simd::load(&ky_[i]) * y, sn, cs);
    const Vec4d cth = ct * cs + st * sn;
    if (cth_out) simd::store(cth_out + i, cth);
    if (sth_out) simd::store(sth_out + i, st * cs - ct * sn);
    eta += simd::load(&amp_[i]) * cth;
  }
  return time.ramp * simd::sum(eta);
}

WavePoint WaveField::point(const WaveTime& time, const Eigen::Vector3d& p_W) const {
  Scratch s = scratch();
  return evaluate(time, p_W, s);
}

void WaveField::points(const WaveTime& time, std::span<const Eigen::Vector3d> p_W,
                       std::span<WavePoint> out) const {
  assert(out.size() == p_W.size());
  Scratch s = scratch();
  for (std::size_t j = 0; j < p_W.size(); ++j) out[j] = evaluate(time, p_W[j], s);
}

WavePoint WaveField::evaluate(const WaveTime& time, const Eigen::Vector3d& p_W, Scratch& s) const {
  using simd::Vec4d;
  WavePoint out;
  out.eta = elevationAt(time, p_W.x(), p_W.y(), s.cth.data(), s.sth.data());
  const double z = p_W.z();
  const bool deep = water_.deep();
  const double h = water_.depth;
  if (z > out.eta || (!deep && (z < -h || h + out.eta <= 0.0))) return out;
  out.wet = true;
  // wheeler stretching: the surface maps to z' = 0, the seabed stays at z' = -h
  const double zs = deep ? z - out.eta : std::max((z - out.eta) * h / (h + out.eta), -h);
  const Vec4d zv = simd::splat(zs), zb = simd::splat(-2.0 * (zs + h));
  // linear profiles at z'
  Vec4d ux = simd::splat(0.0), uy = ux, uz = ux, ax = ux, ay = ux, az = ux, p = ux;
  for (std::size_t i = 0; i < kx_.size(); i += 4) {
    const Vec4d k = simd::load(&k_[i]);
    const Vec4d e = simd::exp4(k * zv);
    // seabed image term e^{-2k(z'+h)}
    const Vec4d b = deep ? simd::splat(0.0) : simd::exp4(k * zb);
    const Vec4d f_cosh = e * (1.0 + b) * simd::load(&inv_sinh_[i]);  // cosh(k(z'+h)) / sinh(kh)
    const Vec4d f_sinh = e * (1.0 - b) * simd::load(&inv_sinh_[i]);  // sinh(k(z'+h)) / sinh(kh)
    const Vec4d f_pres = e * (1.0 + b) * simd::load(&inv_cosh_[i]);  // cosh(k(z'+h)) / cosh(kh)
    // u_h = a w f_cosh cos(theta) along the heading, w = -a w f_sinh sin(theta);
    // d/dt cos(theta) = -w sin(theta), d/dt sin(theta) = w cos(theta)
    const Vec4d cth = simd::load(&s.cth[i]), sth = simd::load(&s.sth[i]);
    const Vec4d vel = simd::load(&vel_[i]), acc = simd::load(&acc_[i]);
    const Vec4d cb = simd::load(&cos_b_[i]), sb = simd::load(&sin_b_[i]);
    const Vec4d uh = vel * f_cosh * cth;
    const Vec4d ah = -acc * f_cosh * sth;
    ux += uh * cb;
    uy += uh * sb;
    uz -= vel * f_sinh * sth;
    ax += ah * cb;
    ay += ah * sb;
    az -= acc * f_sinh * cth;
    p += simd::load(&pre_[i]) * f_pres * cth;
  }
  const Eigen::Vector3d u(simd::sum(ux), simd::sum(uy), simd::sum(uz));
  out.u_W = time.ramp * u;
  out.a_W = time.ramp * Eigen::Vector3d(simd::sum(ax), simd::sum(ay), simd::sum(az)) + time.ramp_rate * u;
  out.p_dynamic = time.ramp * simd::sum(p);
  return out;
}

void WaveField::surfacePressures(const WaveTime& time, std::span<const Eigen::Vector3d> p_W,
                                 std::span<double> eta_out, std::span<double> p_out) const {
  assert(eta_out.size() == p_W.size() && p_out.size() == p_W.size());
  using simd::Vec4d;
  Scratch s = scratch();
  const bool deep = water_.deep();
  const double h = water_.depth;
  for (std::size_t j = 0; j < p_W.size(); ++j) {
    const double e = eta_out[j] = elevationAt(time, p_W[j].x(), p_W[j].y(), s.cth.data(), nullptr);
    p_out[j] = 0.0;
    const double z = p_W[j].z();
    if (z > e || (!deep && (z < -h || h + e <= 0.0))) continue;
    // as in evaluate(): p_d = rho g a e^{kz'} (1 + e^{-2k(z'+h)}) / (1 + e^{-2kh}) cos(theta)
    const double zs = deep ? z - e : std::max((z - e) * h / (h + e), -h);
    const Vec4d zv = simd::splat(zs), zb = simd::splat(-2.0 * (zs + h));
    Vec4d p = simd::splat(0.0);
    for (std::size_t i = 0; i < kx_.size(); i += 4) {
      const Vec4d k = simd::load(&k_[i]);
      Vec4d f = simd::exp4(k * zv);
      if (!deep) f = f + f * simd::exp4(k * zb);
      p += simd::load(&pre_[i]) * simd::load(&inv_cosh_[i]) * f * simd::load(&s.cth[i]);
    }
    p_out[j] = time.ramp * simd::sum(p);
  }
}

}  // namespace moonpool::hydro
