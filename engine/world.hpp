#pragma once
// The World owns the Bullet dynamics world and everything Bullet needs; the rest of Moonpool
// holds BodyId handles. Bullet runs in double precision, without its own gravity or damping:
// every non-contact force is applied by the Simulation through applyWrench().
//
// Integration: Bullet's semi-implicit Euler, started with half a velocity kick so that it is
// the leapfrog (Stoermer-Verlet) scheme: positions are second-order accurate and exact under a
// constant force. Bullet's stored velocity is then the mid-step velocity v(t - dt/2); force
// models read it (velocity()), outputs read the synchronised velocity at t (velocityOut()).
//
// Added mass enters the effective inertia, never as a force: the body's Bullet mass and inertia
// are its dry values plus the heave added mass and the rotational added inertia, and every
// applied wrench is mapped as F_bullet = M_bullet (M + A)^-1 F, so each DOF sees its own
// M + A (couplings included) while contacts see the Bullet mass.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/body_def.hpp"
#include "engine/forces.hpp"
#include "engine/math.hpp"

class btRigidBody;
class btCollisionShape;
class btDiscreteDynamicsWorld;
class btDefaultCollisionConfiguration;
class btCollisionDispatcher;
class btBroadphaseInterface;
class btSequentialImpulseConstraintSolver;
class btTriangleMesh;

namespace moonpool {

struct BodyId {
  int index = -1;
  friend bool operator==(BodyId, BodyId) = default;
};

struct WorldSettings {
  int solver_iterations = 50;      // sequential-impulse iterations per step
  double contact_margin = 0.01;    // collision margin of hull and mesh shapes [m]
  std::vector<std::string> problems() const;
};

// Contact between two bodies during the last step: the force on a from b.
struct ContactReport {
  BodyId a, b;
  Vec3 F_a_W = Vec3::Zero();  // total contact force on a [N], normal plus friction
  double normal_force = 0.0;  // sum of normal impulses / dt [N]
  Vec3 p_W = Vec3::Zero();    // force-weighted mean contact point [m]
  int points = 0;
};

struct BodyInfo {
  std::string name;
  BodyKind kind = BodyKind::Dynamic;
  MassProperties mass;             // dry mass properties
  std::vector<ShapeDef> shapes;    // geometry in B
};

class World {
 public:
  explicit World(const WorldSettings& settings = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Create a body; throws Error naming the body when its definition has problems.
  BodyId addBody(const BodyDef& def);

  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  const BodyInfo& info(BodyId id) const { return bodies_[id.index].info; }
  // body by name, or an invalid id
  BodyId find(const std::string& name) const;

  Pose X_WB(BodyId id) const;      // pose of the body frame B
  // Place a dynamic body at X_WB before the first step (the statics solver); velocities are kept.
  void setPose(BodyId id, const Pose& X_WB);
  Vec3 p_WCg(BodyId id) const;     // centre of gravity [m]
  Vec3 velocity(BodyId id) const;  // centre-of-gravity velocity at t - dt/2 [m/s]
  Vec3 angularVelocity(BodyId id) const;  // w_WB at t - dt/2 [rad/s]
  // velocity of a point p_W fixed to the body [m/s], mid-step like velocity()
  Vec3 velocityAt(BodyId id, const Vec3& p_W) const;
  // synchronised velocities at t, valid after applyWrenches() (for outputs)
  Vec3 velocityOut(BodyId id) const;
  Vec3 angularVelocityOut(BodyId id) const;

  // Set the wrenches (about each centre of gravity, W) and added masses (about each centre of
  // gravity, axes of B) for the next step; one entry per body, static bodies ignored. Bodies
  // joined by couplings accelerate together through their joint (M + A)^-1.
  void applyWrenches(std::span<const Wrench> wrenches, std::span<const Mat6> added_mass_Cg_B,
                     std::span<const AddedMassCoupling> couplings = {});
  // Advance by dt [s]: exactly one Bullet internal step.
  void step(double dt);
  double time() const { return time_; }

  // Contacts of the last step, one entry per touching pair, in a deterministic order (read
  // from Bullet once per step).
  const std::vector<ContactReport>& contacts() const { return contacts_; }

  // Minimum distance between the collision geometry of two bodies [m], negative when they
  // penetrate (by the penetration depth), +infinity when neither has a shape the query can use
  // (two static triangle meshes). Optional outputs: the closest points on a and on b [m] and the
  // unit normal from a towards b. Convex parts go through GJK (EPA when penetrating); a static
  // triangle mesh is measured triangle by triangle near the other part. Hull shapes include
  // their contact margin, as Bullet collides them.
  double distance(BodyId a, BodyId b, Vec3* p_a_W = nullptr, Vec3* p_b_W = nullptr,
                  Vec3* n_W = nullptr) const;

 private:
  struct Body {
    BodyInfo info;
    Pose X_BP = Pose::Identity();  // Bullet's body frame P (centre of gravity, principal axes)
    Vec3 I_P = Vec3::Zero();       // dry principal inertia [kg m^2]
    Mat6 added = Mat6::Zero();     // added mass in the Bullet mass now
    Vec3 kick_v = Vec3::Zero();    // half-step velocity change of the applied forces
    Vec3 kick_w = Vec3::Zero();
    std::unique_ptr<btCollisionShape> shape;
    std::vector<std::unique_ptr<btCollisionShape>> children;
    std::vector<std::unique_ptr<btTriangleMesh>> meshes;
    std::unique_ptr<btRigidBody> rigid;
  };
  void setEffectiveMass(Body& body, const Mat6& A);
  std::vector<ContactReport> readContacts() const;

  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<Body> bodies_;
  std::vector<ContactReport> contacts_;
  WorldSettings settings_;
  double time_ = 0.0;
  double last_dt_ = 0.0;
  bool started_ = false;  // the first step takes half a kick
};

}  // namespace moonpool
