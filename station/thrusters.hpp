#pragma once
// Thrusters and thrust allocation of a dynamically positioned vessel, in the vessel frame V
// (the vessel body's frame B: x forward, y to port, z up; thrust horizontal in V).
//
// Allocation: the commanded force tau = (Fx [N], Fy [N], Mz [N m] about V's origin) is shared
// among the thrusters by a quadratic program in the extended thrust formulation (Fossen,
// Handbook of Marine Craft Hydrodynamics and Motion Control, 2011, ch. 12): a tunnel or fixed
// thruster is one signed thrust along its direction, an azimuth thruster two orthogonal
// components (ux, uy). The program is
//   minimise  sum_i w_i |u_i|^2 + K |S (B u - tau)|^2  over u in the thrusters' limits,
// with the power proxy w_i = 1 / sqrt(T_max,i): a propeller's power grows as T^(3/2), and
// T^2 / sqrt(T_max) equals T^(3/2) at full thrust and lies below it elsewhere. The second term
// is Fossen's slack on the force balance with K >> w (K = 1e4 on forces normalised by the
// largest max thrust): beyond the limits the delivered force is the nearest achievable one in
// that weighted least-squares sense (saturation, reported); within them the program's active
// set is solved once more with B u = tau as an equality, so the command is met exactly. S weighs
// the yaw moment by one over the largest thruster arm so the three axes count alike.
//
// Limits per step of dt from the previous state: |T| <= T_max (tunnel both ways; fixed forwards
// up to T_max and backwards up to reverse_fraction T_max), |dT| <= max_thrust_rate dt, and for
// an azimuth thruster |d azimuth| <= max_azimuth_rate dt. The disc |u| <= min(T_max, T + dT)
// is an inscribed 48-gon with a vertex at the previous azimuth (1 - cos(pi/48) = 0.21 % of the
// radius lost at most), the azimuth rate a wedge about the previous azimuth (at most a half
// plane), the lower thrust rate a half plane u . e_prev >= T - dT; the previous state always
// satisfies them, so the program is always feasible. It is solved by a primal active-set method
// started there; the result is clamped once more in thrust and azimuth so no limit is exceeded
// even by round-off. An azimuth thruster left idle turns (at its rate) towards the direction the
// unconstrained program gives it, so it can push there later. A command beyond twice the
// thrusters' summed capacity per axis is clipped to that before solving (it cannot be met either
// way; this bounds the round-off of the solve).

#include <limits>
#include <string>
#include <vector>

#include "engine/math.hpp"

namespace moonpool::station {

enum class ThrusterKind { Tunnel, Azimuth, Fixed };

struct ThrusterDef {
  std::string name = "thruster";
  ThrusterKind kind = ThrusterKind::Azimuth;
  Vec3 p_VT = Vec3::Zero();   // position in the vessel frame [m] (the force acts here)
  double direction = 0.0;     // tunnel, fixed: direction of positive thrust from +x of V [rad]
  double max_thrust = 1e5;    // [N], > 0
  double reverse_fraction = 1.0;  // fixed: backward limit as a fraction of max_thrust [-], in [0, 1]
  double max_thrust_rate = std::numeric_limits<double>::infinity();   // [N/s], > 0
  double max_azimuth_rate = std::numeric_limits<double>::infinity();  // azimuth [rad/s], > 0
  double azimuth = 0.0;       // azimuth: initial direction of thrust from +x of V [rad]
  std::vector<std::string> validate() const;
};

// one thruster's state
struct ThrusterState {
  double thrust = 0.0;   // [N]: signed along the direction (tunnel, fixed), >= 0 (azimuth)
  double azimuth = 0.0;  // direction of the thrust from +x of V [rad] (fixed ones: their direction)
};

struct Allocation {
  std::vector<ThrusterState> thrusters;      // in the order of the definitions
  Vec3 commanded_V = Vec3::Zero();           // (Fx [N], Fy [N], Mz [N m])
  Vec3 delivered_V = Vec3::Zero();           // what the thrusters give, same units
  bool saturated = false;  // delivered differs from commanded by more than 1e-6 of the capacity
  double power_proxy = 0.0;  // sum T^2 / sqrt(T_max) [N^1.5]
};

class ThrustAllocator {
 public:
  // throws Error when a definition has problems or there is no thruster
  explicit ThrustAllocator(std::vector<ThrusterDef> thrusters);

  // allocate tau_V = (Fx [N], Fy [N], Mz [N m]) over a step dt [s] from the present state,
  // without changing it
  Allocation solve(const Vec3& tau_V, double dt) const;
  // solve and take the result as the new state
  const Allocation& allocate(const Vec3& tau_V, double dt);

  const std::vector<ThrusterDef>& thrusters() const { return defs_; }
  const std::vector<ThrusterState>& state() const { return state_; }
  const Allocation& last() const { return last_; }
  // force in V [N] of a thruster in a state (thrust along its azimuth or direction)
  static Vec3 force_V(const ThrusterState& s);

 private:
  std::vector<ThrusterDef> defs_;
  std::vector<ThrusterState> state_;
  std::vector<int> column_;  // first variable of each thruster
  int variables_ = 0;
  double force_scale_ = 1.0;   // largest max thrust [N]
  double arm_scale_ = 1.0;     // largest horizontal arm [m]
  Vec3 capacity_ = Vec3::Zero();  // sum of max thrusts per axis, normalised [-]
  Allocation last_;
};

}  // namespace moonpool::station
