#pragma once
// Extreme values over seeds: a Gumbel (type I extreme value) distribution fitted to the maxima
// of several independent realisations, F(x) = exp(-exp(-(x - mu) / beta)). Its mode mu is the
// most probable maximum (MPM) of one realisation of the same length.

#include <vector>

namespace moonpool::study {

struct GumbelFit {
  double location = 0.0;  // mu, the mode: the most probable maximum
  double scale = 0.0;     // beta > 0; 0 when the maxima are all equal
  double mean() const;    // mu + gamma * beta
  double quantile(double p) const;  // x with F(x) = p, 0 < p < 1
};

// Maximum-likelihood fit (Newton on the scale equation, started from the method of moments).
// Needs at least two values; with fewer, or all equal, the scale is 0 and the location the mean.
GumbelFit fitGumbel(const std::vector<double>& maxima);

}  // namespace moonpool::study
