#pragma once
// Linear (Airy) waves: the dispersion relation, and the wave field of one or several sea
// systems as a sum of regular components, with Wheeler stretching above the mean level.
//
// Conventions. World frame W: right-handed, z up, still water at z = 0, seabed at z = -depth.
// Heading: a component with heading beta travels TOWARDS (cos beta, sin beta) in the x-y plane
// (beta = 0 travels along +x). Component i has elevation
//   eta_i(x, y, t) = a_i cos(theta_i),
//   theta_i = omega_i t - k_i (x cos beta_i + y sin beta_i) + phi_i,
// i.e. eta_i = Re{a_i e^{i phi_i} e^{i (omega_i t - k_i.x)}}, the phase convention of the hydro
// databases (WAMIT's: Re{a e^{i omega t}} at the origin for phi = 0).
//
// Kinematics at a point below the local surface, Wheeler-stretched: the linear profiles are
// evaluated at z' = (z - eta) h / (h + eta) (finite depth h) or z' = z - eta (deep water), so
// z' = 0 at the instantaneous surface and z' = -h at the seabed. Above the local surface and
// below the seabed velocity, acceleration and dynamic pressure are zero. Per component, with the
// horizontal part along the heading:
//   u_h = a omega cosh(k(z'+h)) / sinh(kh) cos(theta),
//   w = -a omega sinh(k(z'+h)) / sinh(kh) sin(theta),
//   p_d = rho g a cosh(k(z'+h)) / cosh(kh) cos(theta)   (deep water: every ratio is e^{k z'}).
// Accelerations are the local time derivative of these at fixed z' (linear theory).
//
// Ramp-in: every wave quantity is scaled by r(t) = (1 - cos(pi t / T_r)) / 2 for 0 <= t < T_r
// (0 before, 1 after); accelerations include r'(t) u so they stay the time derivative of the
// ramped velocity.

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydro/spectrum.hpp"

namespace moonpool::hydro {

struct WaterDef {
  double depth = std::numeric_limits<double>::infinity();  // [m]; +infinity = deep water
  double gravity = 9.81;   // g [m/s^2]
  double density = 1025.0; // rho [kg/m^3]

  bool deep() const { return std::isinf(depth); }
  // problems with the definition, each naming the field; empty when valid
  std::vector<std::string> validate() const;
};

// Wave number k [rad/m] of omega [rad/s] in water of the given depth [m] (+infinity = deep):
// omega^2 = g k tanh(k h) solved by Newton's method to 1e-12 relative; deep: k = omega^2 / g.
double waveNumber(double omega, double depth, double gravity);

struct SeaDef {
  std::vector<WaveSystemDef> systems;  // wind sea, swell, regular waves ... summed
  double ramp_time = 0.0;              // half-cosine ramp-in duration T_r [s]; 0 = none

  // problems with the definition, each naming the field ("systems[1].hs: ..."); empty when valid
  std::vector<std::string> validate() const;
};

// One regular component of the field.
struct WaveComponent {
  double amplitude = 0.0;  // a [m]
  double omega = 0.0;      // [rad/s]
  double k = 0.0;          // wave number [rad/m]
  double heading = 0.0;    // direction of travel [rad]
  double phase = 0.0;      // phi [rad]
  int system = 0;          // index of the SeaDef system it belongs to
};

// Variance bookkeeping of one irregular system (regular systems: all equal a^2 / 2).
struct SystemVariance {
  double m0_target = 0.0;       // integral of the target spectrum [m^2]
  double m0_in_range = 0.0;     // target variance inside [omega_min, omega_max] [m^2]
  double m0_discretised = 0.0;  // sum of a_i^2 / 2 of its components [m^2]
  double omega_min = 0.0;       // discretised range [rad/s]
  double omega_max = 0.0;       // [rad/s]
};

// Wave quantities at one point.
struct WavePoint {
  double eta = 0.0;                               // local surface elevation [m]
  Eigen::Vector3d u_W = Eigen::Vector3d::Zero();  // particle velocity [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  // particle acceleration du/dt [m/s^2]
  double p_dynamic = 0.0;                         // linear dynamic pressure p_d [Pa]
  bool wet = false;                               // point between seabed and local surface
};

// The time-dependent part of the field at one time t, computed once and shared by all points:
// per component the time phasor (cos, sin) of omega_i t + phi_i, by exact cos/sin per
// component (path-independent: any t gives bit-identical values however it was reached, so a
// renderer replaying a run sees the same sea), and the ramp.
struct WaveTime {
  double t = 0.0;          // [s]
  double ramp = 0.0;       // r(t) [-]
  double ramp_rate = 0.0;  // r'(t) [1/s]
  std::vector<double> cos_tau;  // cos(omega_i t + phi_i) per component [-]
  std::vector<double> sin_tau;  // sin(omega_i t + phi_i) per component [-]
};

// A wave field: built once, then evaluated at any time and point; immutable and safe to share
// between threads. Cost: at(t) one sincos per component; at a point, one sincos per
// component for eta, and for the kinematics and pressure one or two exps more, four components
// at a time (hydro/simd_math.hpp; figures in docs/performance.md). Every call sums in the same
// order, so a point gives the same bits whichever call evaluates it. Use the batch calls in loops: the single-point point()
// allocates its scratch per call.
class WaveField {
 public:
  // Discretise the sea: each irregular system gets n_directions x n_components components
  // (bin variance times direction weight; frequency drawn inside its bin; phase uniform on
  // [0, 2 pi); optional Rayleigh amplitude), each regular system one component. Every system
  // draws from its own stream of the seed. sea and water must validate() empty (asserted).
  //
  // No repetition within any run duration: with equal-width bins at fixed centres the record
  // would repeat after 2 pi / d_omega. Every frequency is drawn at random inside its bin, so the
  // component frequencies have no common period at all and the record length does not enter
  // the discretisation; the autocorrelation of the record follows the target spectrum's and
  // stays at the sampling-noise level 1 / sqrt(2 N_eff), N_eff = (sum v_i)^2 / sum v_i^2 with
  // v_i = a_i^2 / 2 (= N for equal_energy), at long lags (measured in the tests on a 3-hour
  // record: equal_energy gives N_eff = N, jittered bins on a peaked spectrum far less).
  WaveField(const SeaDef& sea, const WaterDef& water, std::uint64_t seed);
  // Rebuild a field from recorded components (e.g. to render a run later); no target spectra.
  WaveField(std::vector<WaveComponent> components, const WaterDef& water, double ramp_time);

  const std::vector<WaveComponent>& components() const { return components_; }
  const WaterDef& water() const { return water_; }
  double rampTime() const { return ramp_time_; }

  // Discretised variance sum a_i^2 / 2 of all components [m^2].
  double variance() const;
  // Per SeaDef system (empty for a field rebuilt from components).
  const std::vector<SystemVariance>& systemVariances() const { return system_variances_; }
  // Target density of all irregular systems summed, directionally integrated [m^2 s/rad].
  double targetDensity(double omega) const;

  // the time phasors at t [s]
  WaveTime at(double t) const;

  // elevation eta [m] at (x, y) [m]
  double elevation(const WaveTime& time, double x, double y) const;
  // convenience overloads taking t [s] compute at(t) on every call
  double elevation(double t, double x, double y) const { return elevation(at(t), x, y); }
  // eta at many points (x, y) [m]; eta_out.size() == p_xy.size()
  void elevations(const WaveTime& time, std::span<const Eigen::Vector2d> p_xy,
                  std::span<double> eta_out) const;

  // all quantities at p_W [m]
  WavePoint point(const WaveTime& time, const Eigen::Vector3d& p_W) const;
  WavePoint point(double t, const Eigen::Vector3d& p_W) const { return point(at(t), p_W); }
  // at many points; out.size() == p_W.size()
  void points(const WaveTime& time, std::span<const Eigen::Vector3d> p_W,
              std::span<WavePoint> out) const;

  // eta [m] and p_d [Pa] alone at many points (p_d = 0 where the point is not wet), what a
  // mesh's buoyancy and Froude-Krylov need: the sums of points() without the velocity and
  // acceleration ones. eta_out and p_out sized as p_W.
  void surfacePressures(const WaveTime& time, std::span<const Eigen::Vector3d> p_W,
                        std::span<double> eta_out, std::span<double> p_out) const;

 private:
  void cache();
  // per call: cos and sin of theta per component (padded like the constants)
  struct Scratch {
    std::vector<double> cth, sth;
  };
  Scratch scratch() const;
  // eta at (x, y), leaving cos and sin of theta per component in cth and sth when not null
  double elevationAt(const WaveTime& time, double x, double y, double* cth, double* sth) const;
  // eta and the kinematics at p_W
  WavePoint evaluate(const WaveTime& time, const Eigen::Vector3d& p_W, Scratch& s) const;

  WaterDef water_;
  double ramp_time_ = 0.0;
  std::vector<WaveComponent> components_;
  std::vector<SystemVariance> system_variances_;
  std::vector<WaveSystemDef> systems_;

  // per-component constants, structure of arrays padded with zero components to a multiple of
  // 4 (the vector loops take four components at a time)
  std::vector<double> kx_, ky_;           // k cos beta, k sin beta [rad/m]
  std::vector<double> cos_b_, sin_b_;     // direction of travel [-]
  std::vector<double> amp_;               // a [m]
  std::vector<double> vel_, acc_, pre_;   // a omega [m/s], a omega^2 [m/s^2], rho g a [Pa]
  std::vector<double> k_;                 // [rad/m]
  std::vector<double> inv_sinh_, inv_cosh_;  // 1 / (1 - e^{-2kh}), 1 / (1 + e^{-2kh}) [-]
};

}  // namespace moonpool::hydro
