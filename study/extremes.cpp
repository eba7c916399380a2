#include "study/extremes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace moonpool::study {
namespace {

constexpr double kEulerGamma = 0.57721566490153286;

}  // namespace

double GumbelFit::mean() const { return location + kEulerGamma * scale; }

double GumbelFit::quantile(double p) const { return location - scale * std::log(-std::log(p)); }

GumbelFit fitGumbel(const std::vector<double>& x) {
  GumbelFit fit;
  const double n = static_cast<double>(x.size());
  if (x.empty()) return fit;
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  fit.location = mean;
  if (x.size() < 2) return fit;
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  var /= n - 1.0;
  if (!(var > 0.0)) return fit;
  // method of moments: var = pi^2 beta^2 / 6, mean = mu + gamma beta
  double beta = std::sqrt(6.0 * var) / M_PI;
  // maximum likelihood: beta solves g(beta) = mean - sum(x e^{-x/beta}) / sum(e^{-x/beta}) - beta = 0;
  // shifted by the largest value so the exponentials cannot overflow
  const double top = *std::max_element(x.begin(), x.end());
  for (int it = 0; it < 100; ++it) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (double v : x) {
      const double w = std::exp(-(v - top) / beta);
      s0 += w;
      s1 += v * w;
      s2 += v * v * w;
    }
    const double a = s1 / s0;
    const double g = mean - a - beta;
    // d a / d beta = (s2/s0 - a^2) / beta^2
    const double dg = -(s2 / s0 - a * a) / (beta * beta) - 1.0;
    double next = beta - g / dg;
    if (!(next > 0.0)) next = beta / 2.0;
    const bool done = std::abs(next - beta) <= 1e-12 * beta;
    beta = next;
    if (done) break;
  }
  double s0 = 0.0;
  for (double v : x) s0 += std::exp(-(v - top) / beta);
  fit.scale = beta;
  fit.location = top - beta * std::log(s0 / n);
  return fit;
}

}  // namespace moonpool::study
