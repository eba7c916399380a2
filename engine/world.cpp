#include "engine/world.hpp"

#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <limits>
#include <map>

#include "engine/error.hpp"

// Debian ships float and double builds of Bullet side by side; ours must be the double one.
static_assert(sizeof(btScalar) == 8, "Bullet must be the double-precision build (bullet-float64)");

namespace moonpool {
namespace {

btVector3 toBt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform toBt(const Pose& X) {
  const Quat q(X.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBt(X.translation()));
}

Pose toEigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  return makePose(toEigen(t.getOrigin()), Quat(q.w(), q.x(), q.y(), q.z()).toRotationMatrix());
}

// Principal frame of an inertia tensor: R with I = R diag(d) R^T and det R = +1. A diagonal
// tensor keeps the identity so that bodies built axis-aligned stay exactly so.
void principalAxes(const Mat3& I, Mat3& R, Vec3& d) {
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off <= 1e-12 * I.trace()) {
    R.setIdentity();
    d = I.diagonal();
    return;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
  R = eig.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  d = eig.eigenvalues();
}

}  // namespace

std::vector<std::string> WorldSettings::problems() const {
  std::vector<std::string> out;
  if (solver_iterations < 1) out.push_back("solver_iterations: must be >= 1");
  if (!(contact_margin > 0.0)) out.push_back("contact_margin: must be > 0");
  return out;
}

World::World(const WorldSettings& settings) : settings_(settings) {
  if (const auto p = settings.problems(); !p.empty()) throw Error("world: " + p.front());
  config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                     solver_.get(), config_.get());
  // Bullet's defaults are not our physics: no world gravity (weight is a force model), our
  // iteration count, split impulse so that penetration recovery stays out of contact loads
  world_->setGravity(btVector3(0, 0, 0));
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = settings_.solver_iterations;
  info.m_splitImpulse = 1;
  // every penetration is pushed out by the split impulse, never through the velocity: a
  // non-restitutive body that lands must not hop
  info.m_splitImpulsePenetrationThreshold = 0.0;
}

World::~World() {
  for (Body& b : bodies_) world_->removeRigidBody(b.rigid.get());
}

BodyId World::find(const std::string& name) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].info.name == name) return BodyId{static_cast<int>(i)};
  return BodyId{};
}

BodyId World::addBody(const BodyDef& def) {
  if (const auto p = def.problems(); !p.empty()) {
    std::string msg = "body '" + def.name + "': " + p.front();
    for (std::size_t i = 1; i < p.size(); ++i) msg += "; " + p[i];
    throw Error(msg);
  }
  if (find(def.name).index >= 0) throw Error("body '" + def.name + "': the name is used twice");

  Body body;
  body.info.name = def.name;
  body.info.kind = def.kind;
  body.info.shapes = def.shapes;
  const bool dynamic = def.kind == BodyKind::Dynamic;
  if (dynamic) {
    body.info.mass = massProperties(def);
    Mat3 R_BP;
    principalAxes(body.info.mass.I_Cg_B, R_BP, body.I_P);
    body.X_BP = makePose(body.info.mass.p_BCg, R_BP);
  }

  // collision shape: a compound of the parts, placed in the principal frame P
  auto compound = std::make_unique<btCompoundShape>();
  const Pose X_PB = body.X_BP.inverse();
  for (const ShapeDef& s : def.shapes) {
    std::unique_ptr<btCollisionShape> child;
    switch (s.kind) {
      case ShapeKind::Box: child = std::make_unique<btBoxShape>(toBt(0.5 * s.size)); break;
      case ShapeKind::Sphere: child = std::make_unique<btSphereShape>(s.radius); break;
      case ShapeKind::Cylinder:
        child = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
        break;
      case ShapeKind::Mesh:
        if (dynamic) {
          // moving meshes collide through their convex hull
          auto hull = std::make_unique<btConvexHullShape>();
          for (const Vec3& v : s.mesh->vertices) hull->addPoint(toBt(v), false);
          hull->recalcLocalAabb();
          child = std::move(hull);
        } else {
          auto tris = std::make_unique<btTriangleMesh>(true, false);
          for (const auto& t : s.mesh->triangles)
            tris->addTriangle(toBt(s.mesh->vertices[t[0]]), toBt(s.mesh->vertices[t[1]]),
                              toBt(s.mesh->vertices[t[2]]));
          child = std::make_unique<btBvhTriangleMeshShape>(tris.get(), true);
          body.meshes.push_back(std::move(tris));
        }
        break;
    }
    if (s.kind != ShapeKind::Sphere) child->setMargin(settings_.contact_margin);
    compound->addChildShape(toBt(X_PB * s.X_BS), child.get());
    body.children.push_back(std::move(child));
  }
  body.shape = std::move(compound);

  const double m = dynamic ? body.info.mass.mass : 0.0;
  btRigidBody::btRigidBodyConstructionInfo ci(m, nullptr, body.shape.get(), toBt(body.I_P));
  ci.m_startWorldTransform = toBt(def.X_WB * body.X_BP);
  ci.m_friction = def.friction;
  ci.m_restitution = def.restitution;
  ci.m_linearDamping = 0.0;
  ci.m_angularDamping = 0.0;
  body.rigid = std::make_unique<btRigidBody>(ci);
  btRigidBody& rb = *body.rigid;
  rb.setFlags(rb.getFlags() | BT_DISABLE_WORLD_GRAVITY);
  rb.setActivationState(DISABLE_DEACTIVATION);
  rb.setUserIndex(static_cast<int>(bodies_.size()));
  if (dynamic) {
    Vec3 lin, ang;
    for (int i = 0; i < 3; ++i) {
      lin[i] = def.locked[i] ? 0.0 : 1.0;
      ang[i] = def.locked[3 + i] ? 0.0 : 1.0;
    }
    rb.setLinearFactor(toBt(lin));
    rb.setAngularFactor(toBt(ang));
    // initial velocities of the centre of gravity, with the locked components removed
    const Vec3 r = def.X_WB.linear() * body.info.mass.p_BCg;
    rb.setLinearVelocity(toBt((def.v_WBo + def.w_WB.cross(r)).cwiseProduct(lin)));
    rb.setAngularVelocity(toBt(def.w_WB.cwiseProduct(ang)));
  }
  world_->addRigidBody(&rb);
  bodies_.push_back(std::move(body));
  return BodyId{static_cast<int>(bodies_.size()) - 1};
}

Pose World::X_WB(BodyId id) const {
  const Body& b = bodies_[id.index];
  return toEigen(b.rigid->getWorldTransform()) * b.X_BP.inverse();
}

void World::setPose(BodyId id, const Pose& X_WB) {
  Body& b = bodies_[id.index];
  const btTransform X = toBt(X_WB * b.X_BP);
  b.rigid->setWorldTransform(X);
  b.rigid->setInterpolationWorldTransform(X);
  b.rigid->updateInertiaTensor();
}

Vec3 World::p_WCg(BodyId id) const { return toEigen(bodies_[id.index].rigid->getWorldTransform().getOrigin()); }

Vec3 World::velocity(BodyId id) const { return toEigen(bodies_[id.index].rigid->getLinearVelocity()); }

Vec3 World::angularVelocity(BodyId id) const {
  return toEigen(bodies_[id.index].rigid->getAngularVelocity());
}

Vec3 World::velocityAt(BodyId id, const Vec3& p_W) const {
  return velocity(id) + angularVelocity(id).cross(p_W - p_WCg(id));
}

Vec3 World::velocityOut(BodyId id) const { return velocity(id) + bodies_[id.index].kick_v; }

Vec3 World::angularVelocityOut(BodyId id) const {
  return angularVelocity(id) + bodies_[id.index].kick_w;
}

void World::setEffectiveMass(Body& body, const Mat6& A) {
  if (A == body.added) return;
  body.added = A;
  // Bullet's inverse mass is a scalar: it carries the heave added mass; the rotational added
  // inertia goes onto the principal diagonal
  const Mat3& R_BP = body.X_BP.linear();
  const Mat3 A_rot_P = R_BP.transpose() * A.block<3, 3>(3, 3) * R_BP;
  const double m = body.info.mass.mass + A(2, 2);
  const Vec3 I = body.I_P + A_rot_P.diagonal();
  body.rigid->setMassProps(m, toBt(I));
  body.rigid->updateInertiaTensor();
}

void World::applyWrenches(std::span<const Wrench> wrenches, std::span<const Mat6> added_mass_Cg_B,
                          std::span<const AddedMassCoupling> couplings) {
  // the first step of a run takes half a kick (leapfrog start), so its output kick is zero
  const double kick_scale = started_ ? 1.0 : 0.5;
  const int n = bodyCount();
  // per body: generalized force in body axes, M + A and Bullet's own mass matrix
  std::vector<Vec6> f_B(n, Vec6::Zero()), fb_B(n, Vec6::Zero());
  std::vector<Mat6> M(n, Mat6::Zero()), M_b(n, Mat6::Zero());
  std::vector<Mat3> R_WB(n, Mat3::Identity());
  std::vector<bool> mapped(n, false);
  for (int i = 0; i < n; ++i) {
    Body& body = bodies_[i];
    if (body.info.kind != BodyKind::Dynamic) continue;
    setEffectiveMass(body, added_mass_Cg_B[i]);
    R_WB[i] = X_WB(BodyId{i}).linear();
    f_B[i] << R_WB[i].transpose() * wrenches[i].F_W, R_WB[i].transpose() * wrenches[i].M_W;
    fb_B[i] = f_B[i];
    mapped[i] = !body.added.isZero();
    const Mat3& R_BP = body.X_BP.linear();
    const double m = body.info.mass.mass;
    M[i].topLeftCorner<3, 3>() = m * Mat3::Identity();
    M[i].bottomRightCorner<3, 3>() = R_BP * body.I_P.asDiagonal() * R_BP.transpose();
    M[i] += body.added;
    M_b[i].topLeftCorner<3, 3>() = (m + body.added(2, 2)) * Mat3::Identity();
    const Mat3 A_rot_P = R_BP.transpose() * body.added.block<3, 3>(3, 3) * R_BP;
    M_b[i].bottomRightCorner<3, 3>() = R_BP * (body.I_P + A_rot_P.diagonal()).asDiagonal() * R_BP.transpose();
  }
  // groups of coupled bodies (connected components), each solved as one system
  std::vector<int> group(n);
  for (int i = 0; i < n; ++i) group[i] = i;
  auto root = [&](int i) {
    while (group[i] != i) i = group[i];
    return i;
  };
  for (const AddedMassCoupling& c : couplings) group[root(c.a)] = root(c.b);
  std::vector<std::vector<int>> members(n);
  for (int i = 0; i < n; ++i) members[root(i)].push_back(i);
  for (const std::vector<int>& g : members) {
    if (g.empty()) continue;
    if (g.size() == 1) {
      // map the generalized force so that each DOF accelerates with M + A: F_b = M_b (M + A)^-1 F
      const int i = g.front();
      if (mapped[i]) fb_B[i] = M_b[i] * M[i].ldlt().solve(f_B[i]);
      continue;
    }
    const int k = static_cast<int>(g.size());
    auto slot = [&](int body) { return static_cast<int>(std::find(g.begin(), g.end(), body) - g.begin()); };
    Eigen::MatrixXd M_g = Eigen::MatrixXd::Zero(6 * k, 6 * k);
    Eigen::VectorXd f_g(6 * k);
    for (int s = 0; s < k; ++s) {
      M_g.block<6, 6>(6 * s, 6 * s) = M[g[s]];
      f_g.segment<6>(6 * s) = f_B[g[s]];
    }
    for (const AddedMassCoupling& c : couplings) {
      if (root(c.a) != root(g.front())) continue;
      const int sa = slot(c.a), sb = slot(c.b);
      M_g.block<6, 6>(6 * sa, 6 * sb) += c.A_ab;
      M_g.block<6, 6>(6 * sb, 6 * sa) += c.A_ab.transpose();
    }
    const Eigen::VectorXd acc = M_g.ldlt().solve(f_g);
    for (int s = 0; s < k; ++s) fb_B[g[s]] = M_b[g[s]] * acc.segment<6>(6 * s);
  }
  for (int i = 0; i < n; ++i) {
    Body& body = bodies_[i];
    if (body.info.kind != BodyKind::Dynamic) continue;
    btRigidBody& rb = *body.rigid;
    const Vec3 F = kick_scale * (R_WB[i] * fb_B[i].head<3>());
    const Vec3 M_W = kick_scale * (R_WB[i] * fb_B[i].tail<3>());
    rb.applyCentralForce(toBt(F));
    rb.applyTorque(toBt(M_W));
    // half the velocity change these forces give over the step, for synchronised outputs
    const double h = 0.5 * (last_dt_ > 0.0 ? last_dt_ : 0.0);
    body.kick_v = Vec3::Zero();
    body.kick_w = Vec3::Zero();
    if (started_) {
      body.kick_v = toEigen(rb.getTotalForce()) * rb.getInvMass() * h;
      body.kick_w = toEigen(rb.getInvInertiaTensorWorld() * rb.getTotalTorque()) * h;
    }
  }
}

void World::step(double dt) {
  last_dt_ = dt;
  started_ = true;
  // maxSubSteps = 0: exactly one internal step of length dt; Bullet clears forces after it
  world_->stepSimulation(dt, 0);
  time_ += dt;
  contacts_ = readContacts();
}

std::vector<ContactReport> World::readContacts() const {
  std::map<std::pair<int, int>, ContactReport> pairs;
  if (last_dt_ <= 0.0) return {};
  const int n = dispatcher_->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher_->getManifoldByIndexInternal(i);
    if (m->getNumContacts() == 0) continue;
    int a = m->getBody0()->getUserIndex(), b = m->getBody1()->getUserIndex();
    // the force on body0 from body1 is +impulse along the normal (which points from 1 to 0)
    double sign = 1.0;
    if (a > b) {
      std::swap(a, b);
      sign = -1.0;
    }
    ContactReport& r = pairs[{a, b}];
    r.a = BodyId{a};
    r.b = BodyId{b};
    for (int j = 0; j < m->getNumContacts(); ++j) {
      const btManifoldPoint& pt = m->getContactPoint(j);
      const Vec3 F = (toEigen(pt.m_normalWorldOnB) * pt.getAppliedImpulse() +
                      toEigen(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                      toEigen(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2) /
                     last_dt_;
      const double fn = pt.getAppliedImpulse() / last_dt_;
      r.F_a_W += sign * F;
      r.normal_force += fn;
      r.p_W += fn * 0.5 * (toEigen(pt.getPositionWorldOnA()) + toEigen(pt.getPositionWorldOnB()));
      ++r.points;
    }
  }
  std::vector<ContactReport> out;
  for (auto& [key, r] : pairs) {
    if (r.normal_force > 0.0) r.p_W /= r.normal_force;
    out.push_back(r);
  }
  return out;
}

namespace {

// closest points found so far: on a, on b, and the unit normal from a towards b
struct Closest {
  double d = std::numeric_limits<double>::infinity();
  btVector3 p_a{0, 0, 0}, p_b{0, 0, 0}, n{0, 0, 1};
  void take(const Closest& o) {
    if (o.d < d) *this = o;
  }
};

// GJK distance of two convex shapes (EPA depth when they overlap), margins included
Closest convexDistance(const btConvexShape* a, const btTransform& X_a, const btConvexShape* b,
                       const btTransform& X_b) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(a, b, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput in;
  in.m_transformA = X_a;
  in.m_transformB = X_b;
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  Closest c;
  if (!out.m_hasResult) return c;
  // Bullet's normal points from b to a, its point lies on b
  c.d = out.m_distance;
  c.p_b = out.m_pointInWorld;
  c.p_a = out.m_pointInWorld + out.m_normalOnBInWorld * out.m_distance;
  c.n = -out.m_normalOnBInWorld;
  return c;
}

// the triangles of a mesh near a convex shape, each measured by GJK
class TriangleDistance : public btTriangleCallback {
 public:
  TriangleDistance(const btConvexShape* convex, const btTransform& X_c, const btTransform& X_m,
                   double margin)
      : convex_(convex), X_c_(X_c), X_m_(X_m), margin_(margin) {}
  void processTriangle(btVector3* v, int, int) override {
    ++count;
    // cheap lower bound first: the gap along the triangle's normal between its plane and the
    // convex shape's extent (any projection is no longer than the distance); skip the GJK when
    // the triangle cannot beat the best so far
    const btVector3 w0 = X_m_ * v[0];
    btVector3 n = (X_m_ * v[1] - w0).cross(X_m_ * v[2] - w0);
    if (n.length2() > 0.0) {
      n.normalize();
      const btMatrix3x3& R = X_c_.getBasis();
      const double hi = n.dot(X_c_ * convex_->localGetSupportingVertex(R.transpose() * n));
      const double lo = n.dot(X_c_ * convex_->localGetSupportingVertex(R.transpose() * -n));
      const double plane = n.dot(w0);
      if (std::max(plane - hi, lo - plane) - margin_ >= best.d) return;
    }
    btTriangleShape tri(v[0], v[1], v[2]);
    tri.setMargin(margin_);
    best.take(convexDistance(convex_, X_c_, &tri, X_m_));
  }
  Closest best;
  int count = 0;

 private:
  const btConvexShape* convex_;
  btTransform X_c_, X_m_;
  double margin_;
};

// convex shape c against a concave mesh m. A triangle closer than r touches the convex shape's
// box grown by r, so: grow the box until it holds a triangle, measure those, and measure once
// more with the box grown by the distance found, which then holds every closer triangle.
Closest meshDistance(const btConvexShape* c, const btTransform& X_c, const btConcaveShape* m,
                     const btTransform& X_m) {
  btVector3 lo, hi;
  c->getAabb(X_m.inverse() * X_c, lo, hi);  // in the mesh frame
  btVector3 m_lo, m_hi;
  m->getAabb(btTransform::getIdentity(), m_lo, m_hi);
  // beyond this growth the box holds the whole mesh
  const double r_max = (m_hi - m_lo).length() + (hi - lo).length() +
                       std::max((m_lo - hi).length(), (m_hi - lo).length());
  auto scan = [&](double r) {
    TriangleDistance cb(c, X_c, X_m, m->getMargin());
    const btVector3 g(r, r, r);
    m->processAllTriangles(&cb, lo - g, hi + g);
    return cb;
  };
  for (double r = 1.0; r <= 4.0 * r_max; r *= 4.0) {
    const TriangleDistance cb = scan(r);
    if (cb.count == 0) continue;
    if (cb.best.d <= r) return cb.best;
    return scan(cb.best.d).best;
  }
  return Closest{};
}

}  // namespace

double World::distance(BodyId a, BodyId b, Vec3* p_a_W, Vec3* p_b_W, Vec3* n_W) const {
  const auto& A = static_cast<const btCompoundShape&>(*bodies_[a.index].shape);
  const auto& B = static_cast<const btCompoundShape&>(*bodies_[b.index].shape);
  const btTransform& X_WA = bodies_[a.index].rigid->getWorldTransform();
  const btTransform& X_WB = bodies_[b.index].rigid->getWorldTransform();
  Closest best;
  // the minimum over every pair of parts
  for (int i = 0; i < A.getNumChildShapes(); ++i) {
    const btCollisionShape* sa = A.getChildShape(i);
    const btTransform X_a = X_WA * A.getChildTransform(i);
    for (int j = 0; j < B.getNumChildShapes(); ++j) {
      const btCollisionShape* sb = B.getChildShape(j);
      const btTransform X_b = X_WB * B.getChildTransform(j);
      if (sa->isConvex() && sb->isConvex()) {
        best.take(convexDistance(static_cast<const btConvexShape*>(sa), X_a,
                                 static_cast<const btConvexShape*>(sb), X_b));
      } else if (sa->isConvex() && sb->isConcave()) {
        best.take(meshDistance(static_cast<const btConvexShape*>(sa), X_a,
                               static_cast<const btConcaveShape*>(sb), X_b));
      } else if (sa->isConcave() && sb->isConvex()) {
        // measured from b, then turned round
        Closest c = meshDistance(static_cast<const btConvexShape*>(sb), X_b,
                                 static_cast<const btConcaveShape*>(sa), X_a);
        std::swap(c.p_a, c.p_b);
        c.n = -c.n;
        best.take(c);
      }
    }
  }
  if (std::isfinite(best.d)) {
    if (p_a_W) *p_a_W = toEigen(best.p_a);
    if (p_b_W) *p_b_W = toEigen(best.p_b);
    if (n_W) *n_W = toEigen(best.n);
  }
  return best.d;
}

}  // namespace moonpool
