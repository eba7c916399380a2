#pragma once
// Radiation memory of the Cummins equation from a frequency-domain database:
//   K(t) = (2/pi) integral_0^inf B(omega) cos(omega t) d omega      [kg/s^2, kg m/s^2, ...]
//   A(omega) = A(inf) - (1/omega) integral_0^inf K(t) sin(omega t) dt   (Ogilvie 1964)
//   F_rad(t) = -integral_0^T_mem K(tau) v(t - tau) d tau                  [N, N m]
//
// Treatment of the band limits: B is taken piecewise linear between the database frequencies,
// so each segment's cosine transform is integrated exactly (no aliasing whatever t is, and K can
// be sampled at any time step, independent of the database's frequency step). Below the first
// frequency B ramps linearly from 0 at omega = 0 (B(0) = 0 for a floating body). Above the last
// frequency Omega, B ramps linearly to 0 over [Omega, (1 + tail_extension) Omega]: a sharp cut
// at Omega would add a ringing ~ (2/pi) B(Omega) sin(Omega t) / t that decays only like 1/t; the
// ramp makes B continuous, so the ripple decays like 1/t^2 and stays small in amplitude, and it
// stands in for the part of the tail just above the band (a fitted power law was rejected because
// B near the top of BEM bands is often not monotone: irregular frequencies, generalized modes).
// The ramp error is small when B has decayed at Omega; kernelTruncationRatio() reports it.
// Omega is the top of the database's valid band: the runs (DatabaseBodyModel) build the kernel
// from the frequencies up to the last one where B is symmetric and positive semi-definite
// (hydro/database_checks.hpp), so a band the panels did not resolve never enters K(t).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydro/database.hpp"
#include "hydro/history_sum.hpp"

namespace moonpool::hydro {

struct RetardationDef {
  double tail_extension = 0.25;  // width of the ramp above the band, relative to Omega [-]
  std::vector<std::string> validate() const;
};

// K(t) of all dof pairs, evaluated by the exact piecewise-linear quadrature. t >= 0 [s]
class RetardationKernel {
 public:
  RetardationKernel(const HydroDatabase& db, const RetardationDef& def = {});
  int dofCount() const { return n_; }
  double bandLimit() const { return omega_top_; }  // top of the ramp [rad/s]
  Eigen::MatrixXd at(double t) const;

 private:
  int n_ = 0;
  double omega_top_ = 0.0;
  std::vector<double> centre_, half_width_;  // per segment [rad/s]
  Eigen::MatrixXd mean_, diff_;              // per segment: columns are vec(B) mean / half jump
};

// largest |B_ii(Omega)| / max_omega |B_ii| over the diagonal: size of the tail left out [-]
double kernelTruncationRatio(const HydroDatabase& db);

// A(omega) rebuilt from K by Ogilvie's relation, with A(inf) given, K integrated over [0, t_max]
// by Simpson's rule on a step fine against the band limit. [kg, ...]
Eigen::MatrixXd ogilvieAddedMass(const RetardationKernel& kernel, const Eigen::MatrixXd& ainf, double w,
                                 double t_max);
// one pass of Ogilvie rebuilding at several frequencies (shares the K samples) [kg, ...]
std::vector<Eigen::MatrixXd> ogilvieAddedMass(const RetardationKernel& kernel, const Eigen::MatrixXd& ainf,
                                              const std::vector<double>& w, double t_max);

// A(inf): the database's when present, else A(omega) + (1/omega) integral_0^t_max K sin(omega t) dt
// averaged over the upper third of the band [kg, ...]
Eigen::MatrixXd infiniteFrequencyAddedMass(const HydroDatabase& db, double t_max = 60.0,
                                           const RetardationDef& def = {});

// Truncating K at T_mem multiplies it by a rectangle, whose Fourier transform (a sinc) has
// negative lobes: the truncated kernel's damping, B convolved with that sinc, goes negative
// where B has a sharp peak whose ringing outlasts T_mem (the gap resonance between two hulls),
// and the convolution then feeds energy into the bodies. The triangle (Bartlett) window
// 1 - t / T_mem has a non-negative transform (Fejer's kernel), so the windowed kernel's damping
// is B smoothed by a positive weight of width ~ 2 pi / T_mem: positive semi-definite wherever
// B is. Passive by construction, at the price of that smoothing (and of K(t) scaled down by
// 1 - t / T_mem). automatic: the rectangle unless the truncation makes the kernel less passive
// than its data, i.e. unless the smallest eigenvalue of S (H + H^*) S / 2 over 0..1.5 times the
// band top is more than the checks' tolerance (1 %) below the smallest of S sym(B) S over the
// database's frequencies (S the metric of hydro/database_checks.hpp); then the triangle.
enum class KernelWindow { automatic, rectangular, bartlett };

struct ConvolutionDef {
  double dt = 0.01;       // simulation time step [s]
  double memory = 60.0;   // memory length T_mem [s]
  RetardationDef kernel;
  KernelWindow window = KernelWindow::automatic;
  std::vector<std::string> validate() const;
};

// convolution of the velocity history of all coupled dofs with K sampled at t_j = j dt:
// F(t_n) = -dt sum_j w_j W(t_j) K(t_j) v(t_n - t_j), trapezoidal weights (w_0 = w_L = 1/2),
// W the window (1, or 1 - t_j / T_mem), v = 0 before the first step; the sum evaluated by
// partitioned FFT (HistorySum, equal to the direct sum to round-off, at about 1/25 of its cost
// for 6,001 lags).
class RadiationConvolution {
 public:
  RadiationConvolution(const HydroDatabase& db, const ConvolutionDef& def);
  int dofCount() const { return n_; }
  int lagCount() const { return lags_; }  // L + 1 samples of K
  double dt() const { return dt_; }
  void reset();
  // push v(t_n) [m/s, rad/s] and return F_rad(t_n) [N, N m]
  Eigen::VectorXd step(const Eigen::VectorXd& v);
  // the discrete kernel's transfer function H(w) = dt sum_j w_j K(t_j) e^{-i w t_j}: the force is
  // -H v for v = Re{v e^{i w t}} [kg/s, ...]. Passive when H + H^* is positive semi-definite.
  Eigen::MatrixXcd transfer(double w) const;
  std::vector<Eigen::MatrixXcd> transfers(const std::vector<double>& ws) const;  // at many w at once
  bool windowed() const { return windowed_; }          // the triangle window is applied
  double passivityMargin() const { return margin_; }  // smallest scaled eigenvalue of the rectangle's kernel [-]
  double dataMargin() const { return data_margin_; }   // smallest scaled eigenvalue of the data's B [-]

 private:
  int n_ = 0;
  int lags_ = 0;
  double dt_ = 0.0;
  bool windowed_ = false;
  double margin_ = 0.0;
  double data_margin_ = 0.0;
  Eigen::MatrixXd kernel_;         // n x (n lags): block j = -dt w_j W(t_j) K(t_j)
  std::optional<HistorySum> sum_;  // the history sum over those blocks
};

}  // namespace moonpool::hydro
