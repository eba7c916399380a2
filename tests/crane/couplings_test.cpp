#include "crane/couplings.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "engine/simulation.hpp"

namespace moonpool::crane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

std::unique_ptr<Simulation> makeSim(double dt, double gravity) {
  SimulationSettings s;
  s.dt = dt;
  s.duration = 1e6 * dt;
  s.output_interval = dt;
  s.gravity = gravity;
  return std::make_unique<Simulation>(s, WorldSettings{});
}

BodyDef massDef(const std::string& name, double m, const Vec3& p, const Vec3& v, bool lock_rotation) {
  BodyDef def;
  def.name = name;
  def.mass = m;
  def.inertia = Vec3(m, m, m);  // radii of gyration of 1 m
  def.X_WB = makePose(p, Mat3::Identity());
  def.v_WBo = v;
  if (lock_rotation) def.locked = {false, false, false, true, true, true};
  return def;
}

// a shapeless lumped mass with its rotations locked
BodyId addMass(World& world, const std::string& name, double m, const Vec3& p, const Vec3& v = Vec3::Zero()) {
  return world.addBody(massDef(name, m, p, v, true));
}

const Channel& channel(const Simulation& sim, const std::string& name) {
  for (const Channel& c : sim.channels().all())
    if (c.name == name) return c;
  throw Error("no channel " + name);
}

// one compute() on the world as it stands (velocities zero before the first step)
struct OneCompute {
  std::vector<ForceAccumulator> acc;
  std::vector<Event> events;
  OneCompute(Couplings& c, const World& world, double dt = 0.01) {
    for (const std::string& s : c.sources()) acc.emplace_back(s, world.bodyCount());
    std::vector<Mat6> added(world.bodyCount(), Mat6::Zero());
    std::vector<AddedMassCoupling> pairs;
    StepContext ctx{world, 0.0, dt, added, pairs, events};
    c.compute(ctx, acc);
  }
};

// times of upward zero crossings of x(t), linearly interpolated
struct Crossings {
  std::vector<double> t;
  double prev = 0.0, prev_t = 0.0;
  bool has_prev = false;
  void add(double time, double x) {
    if (has_prev && prev < 0.0 && x >= 0.0) t.push_back(prev_t + (time - prev_t) * (-prev) / (x - prev));
    prev = x;
    prev_t = time;
    has_prev = true;
  }
  double period() const { return (t.back() - t.front()) / static_cast<double>(t.size() - 1); }
};

CurveDef testCurve() { return CurveDef{{{0.0, 0.0}, {0.1, 1e4}, {0.3, 5e4}}}; }

TEST(Curve, LinearBetweenPointsAndAlongTheEndSegments) {
  const CurveDef c = testCurve();
  EXPECT_DOUBLE_EQ(c(0.1), 1e4);
  EXPECT_DOUBLE_EQ(c(0.05), 5e3);
  EXPECT_DOUBLE_EQ(c(0.2), 3e4);
  EXPECT_DOUBLE_EQ(c(0.4), 7e4);    // last segment's slope 2e5 N/m beyond the table
  EXPECT_DOUBLE_EQ(c(-0.1), -1e4);  // first segment's slope before it
  EXPECT_DOUBLE_EQ(c.steepestSlope(), 2e5);
  EXPECT_TRUE(c.validate("curve").empty());
  const CurveDef bad{{{0.0, 0.0}, {0.2, 1.0}, {0.1, 2.0}}};
  ASSERT_EQ(bad.validate("curve").size(), 1u);
  EXPECT_NE(bad.validate("curve")[0].find("x must increase"), std::string::npos);
  const CurveDef one{{{0.0, 1.0}}};
  EXPECT_FALSE(one.validate("curve").empty());  // a single point has no slope
}

DockingConeDef cone() {
  DockingConeDef d;
  d.name = "cone";
  d.pin_body = "pin";
  d.capture_length = 2.0;  // cone fixed in W, bottom at the origin, axis up
  d.curve = testCurve();
  return d;
}

TEST(DockingCone, RadialForceFollowsItsCurve) {
  for (const double offset : {0.05, 0.2, 0.4}) {
    World world;
    const Vec3 dir = Vec3(1, 2, 0).normalized();
    addMass(world, "pin", 1000, Vec3(0, 0, 1) + offset * dir);
    CouplingsDef def;
    def.docking_cones = {cone()};
    Couplings c(def, world, 0.01);
    const OneCompute r(c, world);
    // towards the axis, horizontal (no axial force), the curve's value exactly
    const Vec3 F = r.acc[0][0].F_W;
    EXPECT_NEAR(F.dot(-dir), testCurve()(offset), 1e-9 * testCurve()(offset)) << offset;
    EXPECT_NEAR((F + F.norm() * dir).norm(), 0.0, 1e-9 * F.norm()) << offset;
    EXPECT_DOUBLE_EQ(c.force("cone"), F.norm());
    ASSERT_EQ(r.events.size(), 1u);  // starting inside counts as an entry
    EXPECT_EQ(r.events[0].type, "docking_entry");
  }
  // a cone wall widening from 0.1 m at the bottom to 0.3 m at the mouth: at mid-height the wall
  // is at 0.2 m, so an offset of 0.25 m is 0.05 m into it
  World world;
  addMass(world, "pin", 1000, Vec3(0.25, 0, 1));
  CouplingsDef def;
  def.docking_cones = {cone()};
  def.docking_cones[0].bottom_radius = 0.1;
  def.docking_cones[0].mouth_radius = 0.3;
  Couplings c(def, world, 0.01);
  const OneCompute r(c, world);
  EXPECT_NEAR(-r.acc[0][0].F_W.x(), 5e3, 1e-9 * 5e3);
}

TEST(DockingCone, EntryEventAtTheMouthWithTheOffset) {
  // a pin coming down at 0.5 m/s, 0.1 m off the axis, from 3 m: it reaches the mouth (2 m) at 2 s
  const double dt = 0.01, v = 0.5;
  auto sim = makeSim(dt, 0.0);
  const BodyId pin = addMass(sim->world(), "pin", 1000, Vec3(0.1, 0, 3), Vec3(0, 0, -v));
  CouplingsDef def;
  def.docking_cones = {cone()};
  def.docking_cones[0].curve = {};
  def.docking_cones[0].stiffness = 1e4;
  def.docking_cones[0].damping = 1e3;
  sim->addModel(std::make_unique<Couplings>(def, sim->world(), dt));
  sim->finalize();
  std::vector<Event> events;
  while (sim->time() < 4.0 - 1e-9) {
    sim->step();
    for (Event& e : sim->takeEvents()) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, "docking_entry");
  // the first computed state at or below the mouth: z = 3 - v t <= 2
  EXPECT_GE(events[0].t, 2.0 - 1e-9);
  EXPECT_LE(events[0].t, 2.0 + dt + 1e-9);
  EXPECT_NEAR(events[0].values[0].second, 0.1, 1e-12);  // nothing pushed the pin before
  EXPECT_NEAR(events[0].values[1].second, -v, 1e-12);
  // radial force only: the pin keeps sliding down at v, and it is pushed towards the axis
  EXPECT_NEAR(sim->world().velocityOut(pin).z(), -v, 1e-12);
  EXPECT_LT(std::abs(sim->world().p_WCg(pin).x()), 0.1);
  EXPECT_DOUBLE_EQ(channel(*sim, "cone.engaged").read(), 1.0);
}

TEST(Gripper, HorizontalPeriodAndFreeVertically) {
  const double m = 1000, k = 1e5, dt = 0.001;
  auto sim = makeSim(dt, kG);
  const BodyId body = addMass(sim->world(), "body", m, Vec3(0.1, 0, 0));
  CouplingsDef def;
  GripperDef g;
  g.name = "grip";
  g.p_AG = Vec3(0, 0, 5);  // fixed in W, 5 m above: the offset is horizontal only
  g.body_b = "body";
  g.stiffness = k;
  def.grippers = {g};
  sim->addModel(std::make_unique<Couplings>(def, sim->world(), dt));
  sim->finalize();
  Crossings c;
  double max_fz = 0.0;
  while (c.t.size() < 11) {
    sim->step();
    c.add(sim->time(), sim->world().p_WCg(body).x());
    max_fz = std::max(max_fz, std::abs(sim->wrench("gripper", body).F_W.z()));
  }
  const double expected = 2 * kPi * std::sqrt(m / k);
  const double err = c.period() / expected - 1;
  RecordProperty("gripper_period_rel_error", std::to_string(err));
  std::printf("gripper period error %.3g\n", err);
  EXPECT_LT(std::abs(err), 0.005);  // the bound
  EXPECT_LT(std::abs(err), 1e-4);   // leapfrog's phase error (w dt)^2 / 24 is 4e-6
  EXPECT_EQ(max_fz, 0.0);
  // free vertically: the body falls as under gravity alone (leapfrog is exact for it)
  const double t = sim->time();
  EXPECT_NEAR(sim->world().p_WCg(body).z(), -0.5 * kG * t * t, 1e-9);
}

TEST(Gripper, ReleasedAppliesNothingEngagedPullsAgain) {
  World world;
  const BodyId body = addMass(world, "body", 1000, Vec3(0.2, 0.1, 3));
  CouplingsDef def;
  GripperDef g;
  g.name = "grip";
  g.body_b = "body";
  g.stiffness = 1e5;
  g.engaged = false;
  def.grippers = {g};
  Couplings c(def, world, 0.01);
  EXPECT_EQ(OneCompute(c, world).acc[0][body.index].F_W.norm(), 0.0);
  c.engage("grip");
  EXPECT_TRUE(OneCompute(c, world).acc[0][body.index].F_W.isApprox(Vec3(-2e4, -1e4, 0), 1e-12));
  c.release("grip");
  EXPECT_EQ(OneCompute(c, world).acc[0][body.index].F_W.norm(), 0.0);
  EXPECT_THROW(c.release("nothing"), Error);
}

TEST(Bumper, NormalForceFollowsItsCurvePerPoint) {
  World world;
  // two points on a body, 0.05 m and 0.2 m below a plane fixed in W at z = 0 (normal up), one
  // beyond the plane's extent
  const BodyId body = addMass(world, "payload", 1000, Vec3(0, 0, 0));
  CouplingsDef def;
  BumperDef b;
  b.name = "fender";
  b.body_a = "payload";
  b.points_A = {Vec3(0, 0, -0.05), Vec3(1, 0, -0.2), Vec3(5, 0, -0.2)};
  b.half_length_u = 2.0;
  b.half_length_v = 2.0;
  b.curve = testCurve();
  def.bumpers = {b};
  Couplings c(def, world, 0.01);
  const OneCompute r(c, world);
  const Wrench& w = r.acc[0][body.index];
  const double expected = testCurve()(0.05) + testCurve()(0.2);
  EXPECT_NEAR(w.F_W.z(), expected, 1e-9 * expected);
  EXPECT_NEAR(w.F_W.head<2>().norm(), 0.0, 1e-9);
  // the moment of the second point's force about the centre of gravity
  EXPECT_NEAR(w.M_W.y(), -1.0 * testCurve()(0.2), 1e-6);
  EXPECT_DOUBLE_EQ(c.force("fender"), w.F_W.z());
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].type, "bumper_contact_start");

  // two points with a contact radius: 0.5 m apart with a radius of 0.6 m is 0.1 m compressed
  World w2;
  const BodyId a = addMass(w2, "a", 1000, Vec3(0, 0, 0));
  const BodyId bb = addMass(w2, "b", 1000, Vec3(0.3, 0.4, 0));
  BumperDef p;
  p.name = "ball";
  p.body_a = "a";
  p.body_b = "b";
  p.surface = BumperSurface::Point;
  p.radius = 0.6;
  p.curve = testCurve();
  CouplingsDef def2;
  def2.bumpers = {p};
  Couplings c2(def2, w2, 0.01);
  const OneCompute r2(c2, w2);
  EXPECT_TRUE(r2.acc[0][a.index].F_W.isApprox(-1e4 * Vec3(0.6, 0.8, 0), 1e-9));
  EXPECT_TRUE(r2.acc[0][bb.index].F_W.isApprox(1e4 * Vec3(0.6, 0.8, 0), 1e-9));
}

// the rebound of a mass on a linear spring-damper contact that cannot pull: it leaves when
// k x + c x' = 0, at omega_d t = pi - atan(2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2)), where
// x' = v0 exp(-zeta omega t) (cos omega_d t - zeta / sqrt(1 - zeta^2) sin omega_d t)
double noPullRestitution(double zeta) {
  const double s = std::sqrt(1 - zeta * zeta);
  const double theta = kPi - std::atan(2 * zeta * s / (1 - 2 * zeta * zeta));
  return std::exp(-zeta / s * theta) * -(std::cos(theta) - zeta / s * std::sin(theta));
}

TEST(Bumper, ImpactLosesTheEnergyItsDampingImplies) {
  const double m = 1000, k = 1e6, zeta = 0.05, v0 = 2.0;
  const double omega = std::sqrt(k / m), c = 2 * zeta * std::sqrt(k * m);
  const double dt = 0.01 / omega;  // 314 steps per contact half-cycle
  auto sim = makeSim(dt, 0.0);
  const BodyId body = addMass(sim->world(), "payload", m, Vec3(0, 0, 0.5), Vec3(0, 0, -v0));
  CouplingsDef def;
  BumperDef b;
  b.name = "fender";
  b.body_a = "payload";
  b.body_b = "";  // a plane fixed in W at z = 0
  b.stiffness = k;
  b.damping = c;
  def.bumpers = {b};
  sim->addModel(std::make_unique<Couplings>(def, sim->world(), dt));
  sim->finalize();
  std::vector<Event> impacts;
  while (impacts.empty()) {
    sim->step();
    for (Event& e : sim->takeEvents())
      if (e.type == "bumper_impact") impacts.push_back(e);
    ASSERT_LT(sim->time(), 2.0);
  }
  sim->step();  // velocities synchronised after a free step
  const double e = sim->world().velocityOut(body).z() / v0;
  const double e_closed = std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta));
  std::printf("restitution %.6f, no-pull closed form %.6f, exp(-zeta pi / sqrt(1 - zeta^2)) %.6f\n", e,
              noPullRestitution(zeta), e_closed);
  RecordProperty("bumper_restitution", std::to_string(e));
  // the bound against the classic closed form, which lets the damper pull at the end
  // of the contact: that differs from a contact that never pulls by 0.5 % at zeta = 0.05
  EXPECT_NEAR(e, e_closed, 0.01 * e_closed);
  // against the no-pull closed form: the contact starts and ends within a step (0.3 % of the
  // half-cycle) and leapfrog adds (w dt)^2 errors
  EXPECT_NEAR(e, noPullRestitution(zeta), 0.002 * noPullRestitution(zeta));
  // the energy lost is 1 - e^2 of the kinetic energy
  EXPECT_NEAR(1 - e * e, 1 - noPullRestitution(zeta) * noPullRestitution(zeta), 0.005);
  ASSERT_EQ(impacts.size(), 1u);
  EXPECT_NEAR(impacts[0].values[1].second, v0, 1e-12);  // impact speed: nothing acted before
  EXPECT_NEAR(impacts[0].values[2].second, kPi / omega, 0.05 * kPi / omega);  // about a half-cycle
  // the peak force lies between the undamped peak's k x_max shrunk by the damping and c v0
  EXPECT_GT(impacts[0].values[0].second, 0.8 * v0 * std::sqrt(k * m));
  EXPECT_LT(impacts[0].values[0].second, v0 * std::sqrt(k * m));
}

TEST(LiftingArm, NoMomentAtTheContact) {
  World world;
  BodyDef beam = massDef("beam", 1e4, Vec3(0, 0, 1), Vec3::Zero(), false);
  beam.X_WB = makePose(Vec3(0, 0, 1), rotationFromRpy(Vec3(0.05, -0.1, 0.2)));
  const BodyId id = world.addBody(beam);
  CouplingsDef def;
  LiftingArmDef a;
  a.name = "arm";
  a.module_body = "beam";
  a.p_BM = Vec3(2, 1, 0);
  a.p_AS = world.X_WB(id) * a.p_BM + Vec3(0.03, -0.02, 0.05);  // 5 cm compressed
  a.stiffness = 1e7;
  a.lateral_stiffness = 1e6;
  def.lifting_arms = {a};
  Couplings c(def, world, 0.005);
  const OneCompute r(c, world);
  const Vec3 p_M = world.X_WB(id) * a.p_BM;
  const Wrench& w = r.acc[0][id.index];
  // compression and lateral offset from the geometry
  EXPECT_NEAR(w.F_W.z(), 1e7 * 0.05, 1e-6);
  EXPECT_TRUE(w.F_W.head<2>().isApprox(-1e6 * (p_M - a.p_AS).head<2>(), 1e-9));
  // the whole moment is that of the force at the contact point
  EXPECT_TRUE(w.M_W.isApprox((p_M - world.p_WCg(id)).cross(w.F_W), 1e-12));
}

TEST(LiftingArm, TwoArmsSplitTheWeightByTheLeverRule) {
  const double m = 1e4, dt = 0.005, k = 1e7;
  auto sim = makeSim(dt, kG);
  BodyDef beam = massDef("beam", m, Vec3(0, 0, 0), Vec3::Zero(), false);
  beam.inertia = Vec3(m, m * 16, m * 16);
  sim->world().addBody(beam);
  CouplingsDef def;
  for (const auto& [name, x] : {std::pair{"arm1", -2.0}, std::pair{"arm2", 6.0}}) {
    LiftingArmDef a;
    a.name = name;
    a.p_AS = Vec3(x, 0, 0);  // supports fixed in W, the contact points at the beam's cog height
    a.module_body = "beam";
    a.p_BM = Vec3(x, 0, 0);
    a.stiffness = k;
    a.damping = std::sqrt(k * m);  // about half of critical: settled within 2 s
    a.lateral_stiffness = 1e6;
    a.lateral_damping = 1e5;
    def.lifting_arms.push_back(a);
  }
  sim->addModel(std::make_unique<Couplings>(def, sim->world(), dt));
  sim->finalize();
  while (sim->time() < 4.0 - 1e-9) sim->step();
  const double W = m * kG;
  const double F1 = channel(*sim, "arm1.vertical_force").read(), F2 = channel(*sim, "arm2.vertical_force").read();
  std::printf("lever rule: arm1 %.6f W (0.75), arm2 %.6f W (0.25)\n", F1 / W, F2 / W);
  // settled to e^-(zeta omega t) ~ 1e-20; the beam's tilt (6e-4 rad) changes the lever arms by
  // its square
  EXPECT_NEAR(F1 / W, 0.75, 1e-5);
  EXPECT_NEAR(F2 / W, 0.25, 1e-5);
  // the tilt draws the two contact points together by 4 theta^2 = 1.4e-6 m: ~1 N laterally
  EXPECT_LT(channel(*sim, "arm1.lateral_force").read(), 1e-4 * W);
}

TEST(SpringDamper, StaticStretchAndPeriod) {
  const double m = 1000, k = 1e5, dt = 0.005, L = 3.0;
  const double stretch = m * kG / k;
  for (const bool damped : {true, false}) {
    auto sim = makeSim(dt, kG);
    // hanging from a point fixed in W at z = 10; undamped it starts 0.05 m below its rest
    const BodyId body = addMass(sim->world(), "mass", m, Vec3(0, 0, 10 - L - (damped ? 0.0 : stretch + 0.05)));
    CouplingsDef def;
    SpringDamperDef s;
    s.name = "spring";
    s.p_A = Vec3(0, 0, 10);
    s.body_b = "mass";
    s.rest_length = L;
    s.stiffness = k;
    s.damping = damped ? std::sqrt(k * m) : 0.0;
    s.mode = SpringMode::TensionOnly;
    def.springs = {s};
    sim->addModel(std::make_unique<Couplings>(def, sim->world(), dt));
    sim->finalize();
    const double z_eq = 10 - L - stretch;
    if (damped) {
      while (sim->time() < 6.0 - 1e-9) sim->step();
      // settled to e^-(zeta omega t) ~ 1e-13
      EXPECT_NEAR(channel(*sim, "spring.extension").read(), stretch, 1e-10);
      EXPECT_NEAR(channel(*sim, "spring.tension").read(), m * kG, 1e-5);
    } else {
      Crossings c;
      while (c.t.size() < 11) {
        sim->step();
        c.add(sim->time(), sim->world().p_WCg(body).z() - z_eq);
      }
      const double err = c.period() / (2 * kPi * std::sqrt(m / k)) - 1;
      // leapfrog's own period, sin(w_num dt / 2) = w dt / 2, is shorter by (w dt)^2 / 24 = 1e-4
      const double w = std::sqrt(k / m), leapfrog = 0.5 * w * dt / std::asin(0.5 * w * dt) - 1;
      std::printf("spring period error %.3g (leapfrog's %.3g)\n", err, leapfrog);
      EXPECT_LT(std::abs(err), 0.005);          // the bound
      EXPECT_NEAR(err, leapfrog, 1e-6);         // the rest is the crossings' interpolation
    }
  }
}

// stiffness 0: a pure dashpot (a wave-energy power take-off). A mass falling from rest on a
// vertical dashpot of damping c: v(t) = -(m g / c)(1 - exp(-c t / m)).
TEST(SpringDamper, PureDashpot) {
  const double m = 1000, c = 2000, dt = 0.005;
  auto sim = makeSim(dt, kG);
  addMass(sim->world(), "mass", m, Vec3(0, 0, 0));
  CouplingsDef def;
  SpringDamperDef s;
  s.name = "pto";
  s.p_A = Vec3(0, 0, 10);
  s.body_b = "mass";
  s.rest_length = 10.0;
  s.stiffness = 0.0;
  s.damping = c;
  def.springs = {s};
  EXPECT_TRUE(s.validate().empty());
  sim->addModel(std::make_unique<Couplings>(def, sim->world(), dt));
  sim->finalize();
  while (sim->time() < 1.5 - 1e-9) sim->step();
  const double v = channel(*sim, "mass.vz").read(), exact = -(m * kG / c) * (1 - std::exp(-c * 1.5 / m));
  // the explicit step's error on this first-order decay is of order c dt / m = 1 % of the
  // transient, which is e^-3 = 5 % of the speed here: below 1e-3 of it
  EXPECT_NEAR(v / exact, 1.0, 1e-3);
  // and no stiffness: the tension is the damper's alone, c times the stretching rate (the force
  // takes the half-step velocity: c a dt / 2 = 2.5 N off the output speed's)
  EXPECT_NEAR(channel(*sim, "pto.tension").read(), -c * v, 1e-3 * m * kG);
  SpringDamperDef idle = s;
  idle.damping = 0.0;
  EXPECT_FALSE(idle.validate().empty());  // neither stiffness nor damping: a mistake
}

TEST(SpringDamper, ModesAndCurve) {
  World world;
  const BodyId body = addMass(world, "mass", 1000, Vec3(0, 0, -2.9));  // 0.1 m shorter than rest
  auto force = [&](SpringMode mode, const CurveDef& curve) {
    CouplingsDef def;
    SpringDamperDef s;
    s.name = "s";
    s.body_b = "mass";
    s.rest_length = 3.0;
    s.stiffness = 1e5;
    s.curve = curve;
    s.mode = mode;
    def.springs = {s};
    Couplings c(def, world, 0.01);
    return OneCompute(c, world).acc[0][body.index].F_W.z();
  };
  EXPECT_NEAR(force(SpringMode::Both, {}), -1e4, 1e-6);  // pushes the mass away, down
  EXPECT_EQ(force(SpringMode::TensionOnly, {}), 0.0);
  EXPECT_NEAR(force(SpringMode::CompressionOnly, {}), -1e4, 1e-6);
  EXPECT_NEAR(force(SpringMode::Both, testCurve()), testCurve()(-0.1), 1e-6);
}

struct FastenedBox {
  std::unique_ptr<Simulation> sim;
  Couplings* couplings = nullptr;
  BodyId barge, box;
  Pose X_AB0;
  double max_deviation = 0.0;
};

// a 1000 t barge heaving 1 m on a vertical spring (6 s), a 10 t box fastened on it, off centre
FastenedBox fastenedBox(double dt) {
  FastenedBox f;
  f.sim = makeSim(dt, kG);
  World& world = f.sim->world();
  const double M = 1e6, m = 1e4, omega = 2 * kPi / 6.0;
  const double k = (M + m) * omega * omega;
  f.barge = addMass(world, "barge", M, Vec3(0, 0, -1));
  BodyDef box = massDef("box", m, Vec3(3, 1, 1), Vec3::Zero(), false);
  f.box = world.addBody(box);
  CouplingsDef def;
  SpringDamperDef s;
  s.name = "heave";
  s.p_A = Vec3(0, 0, 100);
  s.body_b = "barge";
  s.rest_length = 100 - (M + m) * kG / k;  // in equilibrium at z = 0
  s.stiffness = k;
  def.springs = {s};
  SeaFasteningDef sf;
  sf.name = "seafastening";
  sf.body_a = "barge";
  sf.body_b = "box";
  def.sea_fastenings = {sf};
  auto c = std::make_unique<Couplings>(def, world, dt);
  f.couplings = c.get();
  f.sim->addModel(std::move(c));
  f.sim->finalize();
  f.X_AB0 = world.X_WB(f.barge).inverse() * world.X_WB(f.box);
  return f;
}

TEST(SeaFastening, HoldsTheBoxUntilReleasedThenItFalls) {
  const double dt = 0.002;
  FastenedBox f = fastenedBox(dt);
  World& world = f.sim->world();
  double max_dev = 0.0, max_turn = 0.0, min_z = 0.0;
  while (f.sim->time() < 8.0 - 1e-9) {
    f.sim->step();
    const Pose X_AB = world.X_WB(f.barge).inverse() * world.X_WB(f.box);
    max_dev = std::max(max_dev, (X_AB.translation() - f.X_AB0.translation()).norm());
    max_turn = std::max(max_turn, Eigen::AngleAxisd(X_AB.linear() * f.X_AB0.linear().transpose()).angle());
    min_z = std::min(min_z, world.p_WCg(f.barge).z());
  }
  std::printf("sea fastening: max deviation %.3g m, max rotation %.3g rad\n", max_dev, max_turn);
  EXPECT_LT(min_z, -0.9);        // the barge did heave
  EXPECT_LT(max_dev, 1e-3);      // the brief's bound; the weight alone sags g / (0.5 / dt)^2 = 0.16 mm
  EXPECT_LT(max_turn, 1e-9);     // nothing turns the box
  EXPECT_GT(max_dev, 0.5 * kG * 4 * dt * dt);  // it is a spring: it does sag under the weight
  f.couplings->release("seafastening");
  EXPECT_THROW(f.couplings->engage("seafastening"), Error);
  std::vector<double> z;
  for (int i = 0; i < 200; ++i) {
    f.sim->step();
    z.push_back(world.p_WCg(f.box).z());
  }
  // free: the second difference of its height is -g dt^2 (leapfrog is exact under a constant
  // force), to the round-off of heights of a few metres (1e-15 m)
  for (std::size_t i = 2; i < z.size(); ++i) EXPECT_NEAR(z[i] - 2 * z[i - 1] + z[i - 2], -kG * dt * dt, 1e-12);
  EXPECT_DOUBLE_EQ(channel(*f.sim, "seafastening.engaged").read(), 0.0);
  EXPECT_DOUBLE_EQ(channel(*f.sim, "seafastening.force").read(), 0.0);
}

TEST(Couplings, ErrorsNameTheCouplingTheBodyAndTheDt) {
  World world;
  addMass(world, "box", 100, Vec3::Zero());
  CouplingsDef def;
  SpringDamperDef s;
  s.name = "tether";
  s.body_b = "crate";
  def.springs = {s};
  try {
    Couplings c(def, world, 0.01);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("spring 'tether' refers to body 'crate'"), std::string::npos) << e.what();
  }
  def.springs[0].body_b = "box";
  def.springs[0].stiffness = 1e7;  // omega = 316 rad/s: needs dt < 3.2 ms
  try {
    Couplings c(def, world, 0.01);
    FAIL();
  } catch (const Error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("spring 'tether' on body 'box'"), std::string::npos) << w;
    EXPECT_NE(w.find("dt < 0.003162"), std::string::npos) << w;
  }
  def.grippers = {GripperDef{}};
  def.grippers[0].name = "tether";
  def.grippers[0].body_b = "box";
  try {
    Couplings c(def, world, 0.001);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the name 'tether' is used twice"), std::string::npos) << e.what();
  }
  EXPECT_NE(SeaFasteningDef{}.validate().at(0).find("body_b"), std::string::npos);
}

TEST(Couplings, SummaryHasTheMaximumForceAndItsTime) {
  const double dt = 0.01;
  auto sim = makeSim(dt, kG);
  addMass(sim->world(), "mass", 1000, Vec3(0, 0, -3));
  CouplingsDef def;
  SpringDamperDef s;
  s.name = "spring";
  s.body_b = "mass";
  s.rest_length = 3.0;
  s.stiffness = 1e5;
  def.springs = {s};
  sim->addModel(std::make_unique<Couplings>(def, sim->world(), dt));
  sim->finalize();
  double max_f = 0.0, t_max = 0.0;
  while (sim->time() < 2.0 - 1e-9) {
    const double t = sim->time();
    sim->step();
    const double f = channel(*sim, "spring.force").read();
    if (f > max_f) {
      max_f = f;
      t_max = t;
    }
  }
  const auto items = sim->summaryItems({});
  int found = 0;
  for (const SummaryItem& i : items) {
    if (i.section != "couplings" || i.subject != "spring") continue;
    if (i.key == "max_force_N") {
      EXPECT_DOUBLE_EQ(i.value, max_f);
      ++found;
    }
    if (i.key == "max_force_time_s") {
      EXPECT_DOUBLE_EQ(i.value, t_max);
      ++found;
    }
  }
  EXPECT_EQ(found, 2);
  // undamped from rest at the unstretched length: the peak is twice the weight
  EXPECT_NEAR(max_f, 2 * 1000 * kG, 0.01 * 2 * 1000 * kG);
}

}  // namespace
}  // namespace moonpool::crane
