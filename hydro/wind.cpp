#include "hydro/wind.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <random>

#include "hydro/rng.hpp"

namespace moonpool::hydro {

namespace {

constexpr double kPi = std::numbers::pi;
// the wind's random stream, apart from the sea systems' (0, 1, ...)
constexpr std::uint64_t kWindStream = 1000;
// cdf grid of the equal-energy discretisation: log-spaced intervals over f_min..f_max
constexpr int kCdfIntervals = 8192;
// simpson sub-intervals (even) per jittered bin, in log f
constexpr int kBinSteps = 32;

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

// integral of S(f) df over [f0, f1] by Simpson's rule in s = ln f (S(f) df = S(e^s) e^s ds)
template <typename Density>
double integrateLog(const Density& density, double f0, double f1, int steps) {
  const double s0 = std::log(f0), h = (std::log(f1) - s0) / steps;
  double sum = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double f = std::exp(s0 + k * h);
    const double w = (k == 0 || k == steps) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += w * density(f) * f;
  }
  return sum * h / 3.0;
}

}  // namespace

std::vector<std::string> WindDef::validate() const {
  std::vector<std::string> out;
  if (!(std::isfinite(speed) && speed >= 0.0))
    out.push_back("speed: must be >= 0 [m/s] (turn direction to reverse it)");
  if (!std::isfinite(direction)) out.push_back("direction: must be finite [rad]");
  if (profile == WindProfile::power_law && !(std::isfinite(alpha) && alpha >= 0.0 && alpha < 1.0))
    out.push_back("alpha: must be in [0, 1)");
  if (!positiveFinite(air_density)) out.push_back("air_density: must be > 0 [kg/m^3]");
  if (gust != GustSpectrum::none) {
    if (!(positiveFinite(gust_height) && gust_height >= kMinWindHeight))
      out.push_back("gust_height: must be >= 1 [m]");
    if (gust == GustSpectrum::api && !(api_a >= 0.01 && api_a <= 0.1))
      out.push_back("api_a: must be in [0.01, 0.1] (API RP 2A; 0.025 is typical)");
    if (n_components < 1) out.push_back("n_components: must be >= 1");
    if (!positiveFinite(f_min)) out.push_back("f_min: must be > 0 [Hz]");
    if (!(positiveFinite(f_max) && f_max > f_min)) out.push_back("f_max: must be > f_min [Hz]");
  }
  return out;
}

double npdMeanSpeed(double u0, double z) {
  const double c = 5.73e-2 * std::sqrt(1.0 + 0.148 * u0);
  return u0 * (1.0 + c * std::log(z / 10.0));
}

double powerLawMeanSpeed(double u10, double z, double alpha) { return u10 * std::pow(z / 10.0, alpha); }

double npdGustDensity(double u0, double z, double f) {
  const double n = kNpdExponent;
  const double ft = 172.0 * f * std::pow(z / 10.0, 2.0 / 3.0) * std::pow(u0 / 10.0, -0.75);
  return 320.0 * (u0 / 10.0) * (u0 / 10.0) * std::pow(z / 10.0, 0.45) /
         std::pow(1.0 + std::pow(ft, n), 5.0 / (3.0 * n));
}

double npdGustVariance(double u0, double z) {
  const double n = kNpdExponent;
  const double a = 1.0 / n, b = 2.0 / (3.0 * n);
  const double beta = std::exp(std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b));
  const double scale = 172.0 * std::pow(z / 10.0, 2.0 / 3.0) * std::pow(u0 / 10.0, -0.75);
  return 320.0 * (u0 / 10.0) * (u0 / 10.0) * std::pow(z / 10.0, 0.45) * beta / n / scale;
}

double apiTurbulenceIntensity(double z) {
  constexpr double zs = 20.0;
  return 0.15 * std::pow(z / zs, z <= zs ? -0.125 : -0.275);
}

double apiGustDensity(double u_z, double z, double a, double f) {
  const double sigma = apiTurbulenceIntensity(z) * u_z;
  const double fp = a * u_z / z;
  return sigma * sigma / (fp * std::pow(1.0 + 1.5 * f / fp, 5.0 / 3.0));
}

WindField::WindField(const WindDef& def)
    : def_(def), direction_W_(std::cos(def.direction), std::sin(def.direction), 0.0) {
  assert(def.validate().empty());
  if (def_.gust == GustSpectrum::none || def_.speed == 0.0) return;
  gust_scale_ = 1.0 / meanSpeed(def_.gust_height);
  const auto density = [this](double f) { return gustDensity(f); };
  const int n = def_.n_components;
  std::mt19937_64 rng(mixSeed(def_.seed, kWindStream));
  std::vector<double> f(n), var(n);
  if (def_.discretisation == Discretisation::jittered) {
    const double ratio = std::log(def_.f_max / def_.f_min);
    for (int i = 0; i < n; ++i) {
      const double lo = def_.f_min * std::exp(ratio * i / n), hi = def_.f_min * std::exp(ratio * (i + 1) / n);
      var[i] = integrateLog(density, lo, hi, kBinSteps);
      f[i] = lo * std::exp(uniform01(rng) * std::log(hi / lo));
    }
  } else {
    // cumulative variance on a log grid, then each bin's frequency at a random fraction of its
    // share, linear in f between grid nodes
    std::vector<double> node(kCdfIntervals + 1), cum(kCdfIntervals + 1, 0.0);
    const double ratio = std::log(def_.f_max / def_.f_min);
    for (int k = 0; k <= kCdfIntervals; ++k) node[k] = def_.f_min * std::exp(ratio * k / kCdfIntervals);
    for (int k = 0; k < kCdfIntervals; ++k) cum[k + 1] = cum[k] + integrateLog(density, node[k], node[k + 1], 2);
    const double total = cum.back();
    for (int i = 0; i < n; ++i) {
      var[i] = total / n;
      const double target = total * (i + uniform01(rng)) / n;
      const auto hi = std::upper_bound(cum.begin(), cum.end(), target);
      const std::size_t k = std::clamp<std::size_t>(hi - cum.begin(), 1, kCdfIntervals) - 1;
      const double share = cum[k + 1] > cum[k] ? (target - cum[k]) / (cum[k + 1] - cum[k]) : 0.0;
      f[i] = node[k] + share * (node[k + 1] - node[k]);
    }
  }
  components_.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double phase = 2.0 * kPi * uniform01(rng);
    components_.push_back({2.0 * kPi * f[i], std::sqrt(2.0 * var[i]), phase});
    variance_ += var[i];
  }
}

double WindField::meanSpeed(double z) const {
  const double h = std::max(z, kMinWindHeight);
  return def_.profile == WindProfile::npd ? npdMeanSpeed(def_.speed, h) : powerLawMeanSpeed(def_.speed, h, def_.alpha);
}

double WindField::gustDensity(double f) const {
  switch (def_.gust) {
    case GustSpectrum::none:
      return 0.0;
    case GustSpectrum::npd:
      return npdGustDensity(def_.speed, def_.gust_height, f);
    case GustSpectrum::api:
      return apiGustDensity(meanSpeed(def_.gust_height), def_.gust_height, def_.api_a, f);
  }
  return 0.0;
}

double WindField::gust(double t) const {
  if (has_last_ && t == last_t_) return last_gust_;
  double sum = 0.0;
  for (const WindComponent& c : components_) sum += c.amplitude * std::cos(c.omega * t + c.phase);
  last_t_ = t;
  last_gust_ = sum;
  has_last_ = true;
  return sum;
}

double WindField::speed(double z, double t) const {
  const double mean = meanSpeed(z);
  if (components_.empty()) return mean;
  return mean * (1.0 + gust(t) * gust_scale_);
}

Eigen::Vector3d WindField::velocity(double z, double t) const { return speed(z, t) * direction_W_; }

}  // namespace moonpool::hydro
