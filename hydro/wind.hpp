#pragma once
// Wind: a mean profile over height and a turbulent gust time series from a spectrum.
//
// Direction convention (same as waves and current): direction beta is where the wind blows
// TOWARDS, (cos beta, sin beta) in the world x-y plane; beta = 0 blows along +x. The wind is
// horizontal.
//
// Mean profile U(z), with U0 the mean speed at 10 m:
//   power_law: U(z) = U0 (z / 10)^alpha                         (seed 002 eq. 3, alpha 0.11)
//   npd:       U(z) = U0 (1 + C ln(z / 10)), C = 5.73e-2 sqrt(1 + 0.148 U0)  (DNV-RP-C205,
//              U0 the 1-hour mean at 10 m)
// Heights below kMinWindHeight use the profile at kMinWindHeight (neither law holds in the
// wave zone).
//
// Gust: one single-point time series u'(t) synthesised at gust_height z_g from the one-sided
// spectrum S(f) [m^2/s^2 per Hz], as a sum of cosines with random phases from the seed,
//   u'(t) = sum_i a_i cos(2 pi f_i t + phi_i),   a_i = sqrt(2 * variance of bin i),
// over f_min..f_max. The series is applied uniformly over every body with the same relative
// intensity at every height: u(z, t) = U(z) (1 + u'(t) / U(z_g)). Frequencies are drawn at
// random inside their bins, so they share no common period and the record does not repeat.
//   npd (Froya, DNV-RP-C205, seed 002 eq. 2):
//     S(f) = 320 (U0/10)^2 (z/10)^0.45 / (1 + f~^n)^(5/(3n)),
//     f~ = 172 f (z/10)^(2/3) (U0/10)^-0.75, n = 0.468
//   api (API RP 2A): S(f) = sigma^2 / (f_p (1 + 1.5 f / f_p)^(5/3)), f_p = a U(z) / z,
//     sigma = I(z) U(z), I = 0.15 (z/20)^-0.125 for z <= 20 m, 0.15 (z/20)^-0.275 above;
//     it integrates to sigma^2 exactly. U(z) is the field's own mean profile.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydro/spectrum.hpp"

namespace moonpool::hydro {

enum class WindProfile { power_law, npd };
enum class GustSpectrum { none, npd, api };

// lowest height at which the mean profile is evaluated [m]
inline constexpr double kMinWindHeight = 1.0;
// the NPD spectrum's exponent n [-]
inline constexpr double kNpdExponent = 0.468;
// air at 15 C (DNV-RP-C205) [kg/m^3]
inline constexpr double kAirDensity = 1.226;

struct WindDef {
  double speed = 0.0;      // mean speed U0 at 10 m (the 1-hour mean for npd) [m/s]
  double direction = 0.0;  // direction the wind blows towards [rad]
  WindProfile profile = WindProfile::power_law;
  double alpha = 0.11;     // power-law exponent [-]; 0 = uniform over height
  double air_density = kAirDensity;  // for the wind loads [kg/m^3]

  GustSpectrum gust = GustSpectrum::none;
  double gust_height = 10.0;  // height z_g the gust spectrum is evaluated at [m]
  double api_a = 0.025;       // API peak-frequency factor a in f_p = a U(z) / z [-]
  int n_components = 200;     // frequency components of the gust series
  double f_min = 1.0 / 3600.0;  // lowest frequency [Hz]: below it belongs to the 1-hour mean
  double f_max = 1.0;           // highest frequency [Hz]
  // equal_energy: bins of equal variance, each frequency drawn from the spectrum inside its
  // bin; jittered: bins of equal width in log f, each frequency drawn uniformly in log f
  Discretisation discretisation = Discretisation::equal_energy;
  std::uint64_t seed = 1;     // gust phases and frequencies (mixed with the wind's own stream)

  // problems with the definition, each naming the field; empty when valid
  std::vector<std::string> validate() const;
};

// NPD mean speed [m/s] at height z [m] for the 1-hour mean u0 [m/s] at 10 m
double npdMeanSpeed(double u0, double z);
// power-law mean speed [m/s] at height z [m] for u10 [m/s] at 10 m
double powerLawMeanSpeed(double u10, double z, double alpha);
// NPD (Froya) gust density [m^2/s^2 per Hz] at frequency f [Hz], height z [m], u0 [m/s]
double npdGustDensity(double u0, double z, double f);
// its variance over 0 < f < infinity in closed form [m^2/s^2]: with x = f~, u = x^n the
// integral of (1 + x^n)^(-5/(3n)) dx is B(1/n, 2/(3n)) / n, and df = dx / (172 (z/10)^(2/3)
// (U0/10)^-0.75)
double npdGustVariance(double u0, double z);
// API turbulence intensity I(z) [-] at height z [m]
double apiTurbulenceIntensity(double z);
// API gust density [m^2/s^2 per Hz] at f [Hz], height z [m], mean speed u_z [m/s] at z, factor a
double apiGustDensity(double u_z, double z, double a, double f);

struct WindComponent {
  double omega = 0.0;      // [rad/s]
  double amplitude = 0.0;  // [m/s]
  double phase = 0.0;      // [rad]
};

class WindField {
 public:
  // def.validate() must be empty (asserted)
  explicit WindField(const WindDef& def);

  const WindDef& def() const { return def_; }
  // mean speed at height z [m] [m/s]
  double meanSpeed(double z) const;
  // target gust density at gust_height [m^2/s^2 per Hz] at f [Hz] (0 without gusts)
  double gustDensity(double f) const;
  // gust u'(t) at gust_height [m/s] at time t [s]; the last time's value is kept, so calls for
  // the same t (several bodies in one step) sum the components once
  double gust(double t) const;
  // wind speed along the mean direction at height z [m], time t [s] [m/s]
  double speed(double z, double t) const;
  // wind velocity at height z [m], time t [s], horizontal [m/s]
  Eigen::Vector3d velocity(double z, double t) const;

  const std::vector<WindComponent>& components() const { return components_; }
  // variance of the synthesised gust, sum a_i^2 / 2 = the spectrum's variance between f_min
  // and f_max [m^2/s^2]
  double gustVariance() const { return variance_; }

 private:
  WindDef def_;
  Eigen::Vector3d direction_W_;
  std::vector<WindComponent> components_;
  double variance_ = 0.0;
  double gust_scale_ = 0.0;  // 1 / U(z_g) [s/m]
  mutable double last_t_ = 0.0;
  mutable double last_gust_ = 0.0;
  mutable bool has_last_ = false;
};

}  // namespace moonpool::hydro
