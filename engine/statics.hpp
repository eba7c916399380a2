#pragma once
// Static equilibrium of the whole system before the dynamics start: every free DOF of every
// dynamic body under the same force models the step uses (weight, hydrostatics, mooring, lines,
// couplings, current, mean wind), evaluated through Simulation::evaluateWrenches() at rest.
//
// Method: Newton's method on the 6N pose residual (net force and moment about each centre of
// gravity), with a central-difference Jacobian of those force models, a pseudo-inverse step (a
// free-floating body has no stiffness in surge, sway and yaw: those directions get no step), a
// limit on the step size and a backtracking line search on the residual norm, falling back to
// Levenberg-Marquardt steps where the Newton direction finds no descent. Newton rather
// than a pseudo-dynamic relaxation: the scenes couple soft modes (a vessel's surge through a
// hanging hook, a spar's yaw on catenaries) with stiff ones (steel wires, lifting arms), so a
// relaxation needs a step for the stiffest and thousands of them for the softest, where Newton
// takes each mode at its own stiffness and converges quadratically to round-off.
//
// Resting contact: Bullet's contacts exist only inside a step, so a body that starts within
// rest_gap of another (a payload on a deck) rests on it: it is moved along the contact normal
// onto it (overlapping by rest_overlap, so that Bullet holds it from the first step) and moves
// with it as one rigid group; its contact force is what its other forces leave. A contact that
// would pull is released and the solve repeats; one that needs more friction than the pair has is
// an error. A body resting on a static body is held.

#include <array>
#include <string>
#include <vector>

#include "engine/forces.hpp"
#include "engine/simulation.hpp"

namespace moonpool {

struct StaticsBodyDef {
  std::array<bool, 6> held{};  // world DOFs x, y, z, rx, ry, rz kept as given (locked, on DP)
  double friction = 0.5;       // Coulomb coefficient of the body's contacts [-]
};

struct StaticsSettings {
  std::vector<StaticsBodyDef> bodies;  // per body of the world; missing ones are free
  // converged when every group's free residual force / weight and moment / (weight * size)
  // are below this [-]
  double tolerance = 1e-9;
  int max_iterations = 100;
  double rest_gap = 0.05;        // [m] a body this close to one below it starts resting on it
  double rest_overlap = 1e-4;    // [m] how far a resting body is placed into its support
  double max_step = 2.0;         // [m] largest translation of a Newton step
  double max_rotation = 0.1;     // [rad] largest rotation of a Newton step
};

struct StaticsBody {
  std::string name;
  bool dynamic = false;
  double weight = 0.0;       // [N]
  double size = 1.0;         // [m] the moment scale: radius of gyration, at least 1 m
  // net force and moment on the free DOFs [N, N m], about the centre of gravity, W; a resting
  // body's contact is included (its support carries the rest)
  Vec3 residual_F_W = Vec3::Zero(), residual_M_W = Vec3::Zero();
  // net force and moment on the held DOFs: what the locks or the DP take [N, N m]
  Vec3 held_F_W = Vec3::Zero(), held_M_W = Vec3::Zero();
  double moved = 0.0;        // [m] translation of the centre of gravity from the given pose
  double rotated = 0.0;      // [rad] rotation from the given pose
  std::string rests_on;      // the support's name, empty when not resting
  Vec3 contact_F_W = Vec3::Zero();  // force on the body from its support [N]
  Pose X_WB = Pose::Identity();     // the equilibrium pose
};

struct StaticsResult {
  int iterations = 0;   // Newton iterations, over every pass
  int evaluations = 0;  // force evaluations
  double wall_time = 0.0;  // [s]
  std::vector<StaticsBody> bodies;  // per body of the world (static bodies: name only)
  std::vector<std::pair<BodyId, BodyId>> resting;  // (payload, support)
};

// Move the dynamic bodies of sim's world to their equilibrium (sim must not have stepped; its
// time and velocities are the ones the forces see). Throws Error naming the body when there is
// no equilibrium (a body that sinks, a line that cannot hold it) or a force model fails.
StaticsResult solveStatics(Simulation& sim, const StaticsSettings& settings);

// Section "statics" of the summary: subject "solver" (iterations, evaluations, tolerance) and
// one subject per dynamic body (residual_force_N, residual_moment_N_m, moved_m, rotated_rad,
// weight_N; held_force_N, held_moment_N_m when DOFs are held; rests_on, contact_force_N).
class StaticsReport : public Inspector {
 public:
  StaticsReport(StaticsResult result, double tolerance) : result_(std::move(result)), tolerance_(tolerance) {}
  void observe(double, std::vector<Event>&) override {}
  void summarize(std::vector<SummaryItem>& out, std::span<const Event>) const override;

 private:
  StaticsResult result_;
  double tolerance_;
};

}  // namespace moonpool
