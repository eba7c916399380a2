#pragma once
// Couplings between bodies besides the lifting lines, as one force model: docking cones (guide
// pins), grippers, bumpers and fenders (also the soil under a landed payload), lifting arms,
// generic spring-dampers and sea fastenings. Each is an explicit penalty element between a
// point (or points) on body a and a point or surface on body b; either body may be left empty,
// which fixes that side in W. Every element applies equal and opposite forces to its two bodies
// at the same point (a spring: along the line between its points), so it adds no net force or
// moment to the pair.
//
// Force laws: a stiffness k [N/m] (force k x) or a curve of (x, force) pairs, linear between
// the points and along the end segments beyond them; x is the compression (bumper, arm, cone
// wall), the horizontal offset (gripper) or the extension (spring). Contact-like elements
// (cone, bumper, arm) push only: force = max(0, law(x) + c dx/dt) while x > 0, else 0.
// Velocities are the mid-step point velocities the other force models use.
//
// Stability: the forces are explicit, so each dynamic body needs omega dt < 1 with
// omega = sqrt(sum k / m) over the elements on it (k: the stiffness, or the steepest slope of
// the curve) and c dt / m < 1 for the dampers; the constructor checks this with the body's dry
// mass and throws Error naming the element and the dt it needs.
//
// Sources (accumulators): "docking_cone", "gripper", "bumper", "lifting_arm", "spring",
// "sea_fastening" (only those present). Every element has the channel <name>.force [N] (a
// magnitude) and its maximum in the summary (section "couplings": max_force_N, max_force_time_s).

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/forces.hpp"
#include "engine/world.hpp"

namespace moonpool::crane {

// A force-against-displacement table of (x [m], force [N]) pairs with x strictly increasing:
// linear between the points, and beyond the first or last point along the first or last segment.
struct CurveDef {
  std::vector<std::pair<double, double>> points;
  bool empty() const { return points.empty(); }
  double operator()(double x) const;  // [N]
  double steepestSlope() const;       // largest |dF/dx| of a segment [N/m]
  // problems, naming field ("curve: x must increase"); empty when valid
  std::vector<std::string> validate(const std::string& field) const;
};

// A guide pin P on body a entering a cone on body b. The cone's axis runs through its bottom
// point C along axis_B (unit, towards the mouth); the pin is inside while its height s above C
// along the axis is at most capture_length and it entered within capture_radius of the axis.
// The cone wall is at radius bottom_radius at C, widening linearly to mouth_radius at the mouth;
// x = radial offset - wall radius (with both radii 0: x = the radial offset, a plain centring
// curve). Radial force max(0, law(x) + c dr/dt) on the pin towards the axis; none axially.
struct DockingConeDef {
  std::string name = "docking_cone";
  std::string pin_body;              // a; empty: fixed in W
  Vec3 p_AP = Vec3::Zero();          // pin point in a's frame [m]
  std::string cone_body;             // b; empty: fixed in W
  Vec3 p_BC = Vec3::Zero();          // bottom point of the cone on its axis, b's frame [m]
  Vec3 axis_B = Vec3::UnitZ();       // unit axis, bottom towards mouth, b's frame [-]
  double capture_length = 1.0;       // axial length from the bottom to the mouth [m]
  double capture_radius = 1e9;       // a pin entering farther from the axis misses the cone [m]
  double mouth_radius = 0.0;         // wall radius at the mouth [m]
  double bottom_radius = 0.0;        // wall radius at the bottom [m]
  double stiffness = 1e6;            // radial [N/m], used when curve is empty
  CurveDef curve;                    // radial force [N] against x [m]
  double damping = 0.0;              // radial [N s/m]
  std::vector<std::string> validate() const;
};

// A horizontal spring-damper between a point on a and a point on b (x and y in W), free
// vertically; it pulls b's point onto a's point horizontally while engaged.
struct GripperDef {
  std::string name = "gripper";
  std::string body_a;                // empty: fixed in W
  Vec3 p_AG = Vec3::Zero();          // gripper point in a's frame [m]
  std::string body_b;                // empty: fixed in W
  Vec3 p_BG = Vec3::Zero();          // gripped point in b's frame [m]
  double stiffness = 1e6;            // [N/m], used when curve is empty
  CurveDef curve;                    // force [N] against horizontal offset [m]
  double damping = 0.0;              // horizontal [N s/m]
  bool engaged = true;               // at the start; the script engages and releases
  std::vector<std::string> validate() const;
};

enum class BumperSurface { Plane, Point };

// Points on a (a bumper's contact points, a payload's bottom face) against a surface of b: a
// plane through p_BS with outward unit normal n_B (optionally a rectangle of half-lengths along
// u_B and n_B x u_B), or the point p_BS itself. Each point has a contact radius; its compression
// is radius - distance to the surface (signed, along the normal, for the plane). Normal force
// per point max(0, law(x) + c dx/dt) while x > 0: never pulling. Stiffness, curve and damping
// are per point (a soil: k = soil stiffness per area [N/m^3] times the area each point carries).
struct BumperDef {
  std::string name = "bumper";
  std::string body_a;                // empty: fixed in W
  std::vector<Vec3> points_A{Vec3::Zero()};  // contact points in a's frame [m]
  std::string body_b;                // empty: fixed in W
  BumperSurface surface = BumperSurface::Plane;
  Vec3 p_BS = Vec3::Zero();          // a point of the surface (or the point), b's frame [m]
  Vec3 n_B = Vec3::UnitZ();          // plane: outward unit normal, b's frame [-]
  Vec3 u_B = Vec3::UnitX();          // plane: in-plane axis of the extent, b's frame [-]
  double half_length_u = 1e9;        // plane: extent along u_B [m]
  double half_length_v = 1e9;        // plane: extent along n_B x u_B [m]
  double radius = 0.0;               // contact radius of each point [m]
  double stiffness = 1e6;            // per point [N/m], used when curve is empty
  CurveDef curve;                    // per point: force [N] against compression [m]
  double damping = 0.0;              // per point [N s/m]
  std::vector<std::string> validate() const;
};

// A lifting arm with passive vertical compensation between a support point on a vessel (a, the
// arm's top when unloaded) and a contact point on the lifted module (b): vertical compression
// x = z of the support point - z of the contact point; upward force on the module
// max(0, law(x) + c dx/dt) while x > 0 (an arm pushes, never pulls); while in contact a lateral
// spring-damper (x, y in W) between the two points; no moment at the contact.
struct LiftingArmDef {
  std::string name = "lifting_arm";
  std::string support_body;          // a; empty: fixed in W
  Vec3 p_AS = Vec3::Zero();          // support point (unloaded top) in a's frame [m]
  std::string module_body;           // b; empty: fixed in W
  Vec3 p_BM = Vec3::Zero();          // contact point in b's frame [m]
  double stiffness = 1e7;            // vertical [N/m], used when curve is empty
  CurveDef curve;                    // vertical force [N] against compression [m]
  double damping = 0.0;              // vertical [N s/m]
  double lateral_stiffness = 0.0;    // [N/m]
  double lateral_damping = 0.0;      // [N s/m]
  std::vector<std::string> validate() const;
};

enum class SpringMode { Both, TensionOnly, CompressionOnly };

// A spring-damper between a point on a and a point on b along the line between them:
// extension x = distance - rest_length, tension T = law(x) + c dx/dt (positive pulls the points
// together); tension-only gives max(0, T) while x > 0, compression-only min(0, T) while x < 0.
struct SpringDamperDef {
  std::string name = "spring";
  std::string body_a;                // empty: fixed in W
  Vec3 p_A = Vec3::Zero();           // [m], a's frame
  std::string body_b;                // empty: fixed in W
  Vec3 p_B = Vec3::Zero();           // [m], b's frame
  double rest_length = 0.0;          // [m]
  double stiffness = 1e5;            // [N/m], used when curve is empty; 0: a pure dashpot
  CurveDef curve;                    // tension [N] against extension [m], both signs
  double damping = 0.0;              // [N s/m]
  SpringMode mode = SpringMode::Both;
  std::vector<std::string> validate() const;
};

// Holds body b fixed to body a (or to W) at their relative pose at the start with a stiff
// 6-DOF spring-damper at b's centre of gravity, until released. The automatic stiffness
// (stiffness = 0) gives omega dt = 0.5 for the lighter dynamic body, k = m omega^2, and in
// rotation for its smallest principal inertia; the damping is damping_ratio of critical,
// c = 2 zeta sqrt(k m), so c dt / m = zeta < 1. Under a steady load F it deflects F / k: the
// weight alone sags g / omega^2 = 4 g dt^2 (3.9 mm at dt = 0.01 s, 0.16 mm at 0.002 s).
struct SeaFasteningDef {
  std::string name = "sea_fastening";
  std::string body_a;                // the carrier (barge deck); empty: fixed in W
  std::string body_b;                // the fastened body, required
  double stiffness = 0.0;            // translational [N/m]; 0: automatic
  double rotational_stiffness = 0.0; // [N m/rad]; 0: automatic
  double damping_ratio = 0.7;        // fraction of critical damping [-], in [0, 1)
  std::vector<std::string> validate() const;
};

struct CouplingsDef {
  std::vector<DockingConeDef> docking_cones;
  std::vector<GripperDef> grippers;
  std::vector<BumperDef> bumpers;
  std::vector<LiftingArmDef> lifting_arms;
  std::vector<SpringDamperDef> springs;
  std::vector<SeaFasteningDef> sea_fastenings;
  bool empty() const;
  // problems of every element and names used twice
  std::vector<std::string> validate() const;
};

enum class CouplingKind { DockingCone, Gripper, Bumper, LiftingArm, Spring, SeaFastening };

// Channels, besides <name>.force [N]:
//   docking cone: .radial_offset [m] (pin from the axis), .axial_position [m] (above the
//     bottom), .engaged [-] (1 while the pin is inside); event "docking_entry" (radial_offset_m,
//     axial_speed_m_s) at every entry;
//   gripper: .fx, .fy [N] (on b, W), .offset [m] (horizontal), .engaged [-];
//   bumper: .compression [m] (largest of its points), events "bumper_contact_start"
//     (impact_speed_m_s) and "bumper_impact" at the end of each contact (peak_force_N,
//     impact_speed_m_s, duration_s);
//   lifting arm: .vertical_force [N] (up on the module), .lateral_force [N], .compression [m];
//   spring: .tension [N] (signed, positive pulling), .extension [m];
//   sea fastening: .fx, .fy, .fz [N] (on b, W), .moment [N m], .engaged [-].
class Couplings : public ForceModel {
 public:
  // Throws Error when the definition has problems, a body is unknown, or dt [s] is too large
  // for the stiffest elements on a body.
  Couplings(const CouplingsDef& def, const World& world, double dt);
  ~Couplings() override;

  std::vector<std::string> sources() const override;
  void compute(const StepContext& ctx, std::span<ForceAccumulator> out) override;
  void addChannels(ChannelSet& channels) const override;
  void summarize(std::vector<SummaryItem>& out) const override;
  // grippers, arms, springs and engaged cones between their points, bumpers' compressed points
  void lines(const World& world, std::vector<std::vector<Vec3>>& out) const override;

  // for the operation script; throw Error on an unknown name or the wrong kind
  CouplingKind kind(const std::string& name) const;
  void release(const std::string& name);  // a sea fastening or a gripper
  void engage(const std::string& name);   // a gripper
  double force(const std::string& name) const;  // last computed magnitude [N]

 private:
  struct Element;
  struct Cone;
  struct Gripper;
  struct Bumper;
  struct Arm;
  struct Spring;
  struct Fastening;
  void checkStability(const World& world, double dt) const;
  Element& find(const std::string& name) const;

  std::vector<std::unique_ptr<Cone>> cones_;
  std::vector<std::unique_ptr<Gripper>> grippers_;
  std::vector<std::unique_ptr<Bumper>> bumpers_;
  std::vector<std::unique_ptr<Arm>> arms_;
  std::vector<std::unique_ptr<Spring>> springs_;
  std::vector<std::unique_ptr<Fastening>> fastenings_;
};

}  // namespace moonpool::crane
