// The mooring force model on bodies in a World: catenary lines with their restoring stiffness,
// pretension from a target horizontal tension, anchors on bodies, and the linear option.

#include "station/mooring.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "engine/simulation.hpp"

namespace moonpool::station {
namespace {

constexpr double kPi = std::numbers::pi;

// the OC3 spar's lines (Jonkman 2010): 320 m of water, fairleads 5.2 m off the axis at 70 m
// below the surface, anchors 853.87 m off the axis, 902.2 m of line at 698.094 N/m, EA 384.243 MN
constexpr double kDepth = 320.0, kFairleadRadius = 5.2, kFairleadZ = -70.0, kAnchorRadius = 853.87;
constexpr double kLength = 902.2, kW = 698.094, kEA = 384.243e6;

MooringLineDef oc3Line(int i, const std::string& body) {
  const double a = 2.0 * kPi * i / 3.0;  // one line along +x, 120 deg apart
  MooringLineDef l;
  l.name = "line" + std::to_string(i + 1);
  l.body = body;
  l.p_BF = Vec3(kFairleadRadius * std::cos(a), kFairleadRadius * std::sin(a), kFairleadZ);
  l.p_A = Vec3(kAnchorRadius * std::cos(a), kAnchorRadius * std::sin(a), -kDepth);
  l.length = kLength;
  l.w = kW;
  l.EA = kEA;
  return l;
}

MooringDef oc3Mooring(const std::string& body) {
  MooringDef d;
  for (int i = 0; i < 3; ++i) d.lines.push_back(oc3Line(i, body));
  return d;
}

// a floating box standing in for the spar, its heave and rotations locked (no hydrostatics)
BodyDef spar(const Vec3& p_WB, double yaw = 0.0) {
  BodyDef b;
  b.name = "spar";
  ShapeDef s;
  s.size = Vec3(10, 10, 120);
  b.shapes = {s};
  b.mass = 7.466e6;
  b.X_WB = makePose(p_WB, rotationFromRpy(Vec3(0, 0, yaw)));
  b.locked = {false, false, true, true, true, true};
  return b;
}

// the mooring wrench on body 0 of world, for a model built on (possibly another) world
Wrench mooringWrench(Mooring& m, const World& world) {
  std::vector<Mat6> added(world.bodyCount(), Mat6::Zero());
  std::vector<AddedMassCoupling> couplings;
  std::vector<Event> events;
  const StepContext ctx{world, 0.0, 0.05, added, couplings, events};
  ForceAccumulator acc("mooring", world.bodyCount());
  m.compute(ctx, std::span<ForceAccumulator>(&acc, 1));
  return acc[0];
}

Wrench wrenchAt(const MooringDef& def, const Vec3& p_WB, double yaw = 0.0) {
  World world;
  world.addBody(spar(p_WB, yaw));
  Mooring m(def, world, 0.05);
  return mooringWrench(m, world);
}

TEST(Mooring, ThreeSymmetricLinesGiveNoNetHorizontalForce) {
  const MooringDef def = oc3Mooring("spar");
  World world;
  world.addBody(spar(Vec3::Zero()));
  Mooring m(def, world, 0.05);
  const Wrench w = mooringWrench(m, world);
  const CatenarySolution& s = m.solution("line1");
  EXPECT_EQ(s.regime, CatenaryRegime::Touchdown);
  // cancellation of three H of ~1e6 N along 120 deg directions: rounding only
  EXPECT_LT(w.F_W.head<2>().norm(), 1e-8 * s.H);
  // the three lines pull down by 3 V and, fairleads symmetric about the axis, give no moment
  EXPECT_NEAR(w.F_W.z(), -3.0 * s.V, 1e-9 * s.V);
  EXPECT_LT(w.M_W.norm(), 1e-8 * s.H * kFairleadRadius);
  for (const std::string n : {"line2", "line3"}) EXPECT_NEAR(m.solution(n).H, s.H, 1e-9 * s.H);  // solver tolerance
  std::printf("[ spar ] H = %.6e N, V = %.6e N, fairlead tension %.6e N, touchdown %.3f m from the anchor\n", s.H,
              s.V, s.fairlead_tension, s.touchdown);
}

// horizontal stiffness of the lines, from the catenary's analytical derivative: a line pulls its
// fairlead with -H u (u horizontal, anchor to fairlead), so d(-H u)/dp = -dH/dh u u^T - H/h (I - u u^T)
Eigen::Matrix2d analyticalStiffness(const MooringDef& def, const Vec3& p_WB) {
  Eigen::Matrix2d K = Eigen::Matrix2d::Zero();
  for (const MooringLineDef& l : def.lines) {
    const Vec3 d = p_WB + l.p_BF - l.p_A;
    const double h = d.head<2>().norm();
    const Eigen::Vector2d u = d.head<2>() / h;
    CatenaryLine c;
    c.length = *l.length;
    c.w = l.w;
    c.EA = l.EA;
    const CatenarySolution s = solveCatenary(c, h, d.z());
    K += s.dH_dh * u * u.transpose() + s.H / h * (Eigen::Matrix2d::Identity() - u * u.transpose());
  }
  return K;
}

TEST(Mooring, RestoringForceFollowsTheLinearisedStiffness) {
  const MooringDef def = oc3Mooring("spar");
  const Eigen::Matrix2d K = analyticalStiffness(def, Vec3::Zero());
  // symmetric spread: isotropic in the horizontal plane
  EXPECT_NEAR(K(0, 0), K(1, 1), 1e-6 * K(0, 0));  // solver tolerance through the derivatives
  EXPECT_NEAR(K(0, 1), 0.0, 1e-6 * K(0, 0));
  // the model's restoring force at small offsets, along x, along y and obliquely
  const double d = 0.05;  // [m]; central differences of the force err by O(d^2)
  for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0.6, 0.8)}) {
    const Vec3 off(d * dir.x(), d * dir.y(), 0.0);
    const Wrench fp = wrenchAt(def, off), fm = wrenchAt(def, -off);
    const Eigen::Vector2d k_fd = -(fp.F_W - fm.F_W).head<2>() / (2.0 * d);
    const Eigen::Vector2d k_an = K * dir;
    // 1e-5 of K: solver tolerance 1e-10 H over 0.1 m, and the O(d^2) remainder
    EXPECT_NEAR(k_fd.x(), k_an.x(), 1e-5 * K(0, 0));
    EXPECT_NEAR(k_fd.y(), k_an.y(), 1e-5 * K(0, 0));
    std::printf("[ stiffness ] direction (%.1f, %.1f): finite differences %.6e N/m, analytical %.6e N/m\n", dir.x(),
                dir.y(), k_fd.dot(dir), k_an.dot(dir));
  }
  // a 1 m surge gives the restoring force of the linear stiffness to within the nonlinearity
  const Wrench f1 = wrenchAt(def, Vec3(1, 0, 0));
  EXPECT_NEAR(-f1.F_W.x(), K(0, 0) * 1.0, 0.02 * K(0, 0));  // stiffness changes ~1 %/m here
}

TEST(Mooring, SurgePeriodOfTheMooredBodyMatchesItsStiffness) {
  // free surge of the locked-heave body on its lines: T = 2 pi sqrt(m / K) at small amplitude
  const MooringDef def = oc3Mooring("spar");
  const double K = analyticalStiffness(def, Vec3::Zero())(0, 0);
  SimulationSettings settings;
  settings.dt = 0.05;
  settings.duration = 1e4;
  settings.output_interval = 0.05;
  Simulation sim(settings, WorldSettings{});
  const BodyId body = sim.world().addBody(spar(Vec3(0.2, 0, 0)));
  sim.addModel(std::make_unique<Mooring>(def, sim.world(), settings.dt));
  sim.finalize();
  const double m = sim.world().info(body).mass.mass;
  const double T = 2.0 * kPi * std::sqrt(m / K);
  // upward zero crossings of x
  std::vector<double> up;
  double prev = sim.world().X_WB(body).translation().x();
  while (up.size() < 4 && sim.time() < 6.0 * T) {
    const double t0 = sim.time();
    sim.step();
    const double x = sim.world().X_WB(body).translation().x();
    if (prev < 0.0 && x >= 0.0) up.push_back(t0 + settings.dt * (-prev) / (x - prev));
    prev = x;
  }
  ASSERT_EQ(up.size(), 4u);
  const double period = (up.back() - up.front()) / 3.0;
  // leapfrog phase error (omega dt)^2 / 24 ~ 1e-5 and crossing interpolation: 0.1 %
  EXPECT_NEAR(period, T, 1e-3 * T);
  std::printf("[ surge ] period %.4f s, 2 pi sqrt(m/K) = %.4f s (K = %.6e N/m, m = %.4e kg)\n", period, T, K, m);
}

TEST(Mooring, PretensionFindsTheLineLength) {
  // the horizontal tension of the 902.2 m line at the spar's rest position, set as a target
  CatenaryLine c;
  c.length = kLength;
  c.w = kW;
  c.EA = kEA;
  const double h = kAnchorRadius - kFairleadRadius, v = kDepth + kFairleadZ;
  const double H = solveCatenary(c, h, v).H;
  MooringDef def = oc3Mooring("spar");
  for (MooringLineDef& l : def.lines) {
    l.length.reset();
    l.pretension_horizontal = H;
  }
  World world;
  world.addBody(spar(Vec3::Zero()));
  Mooring m(def, world, 0.05);
  for (const std::string n : {"line1", "line2", "line3"}) {
    // the length is back to within the solver tolerance times the line's compliance dL ~ dH / (dH/dh)
    EXPECT_NEAR(m.length(n), kLength, 1e-6) << n;
    EXPECT_NEAR(m.solution(n).H, H, 1e-9 * H) << n;  // solver tolerance
  }
  // an impossible target is refused, naming the line
  def.lines[0].pretension_horizontal = 1e30;
  try {
    Mooring bad(def, world, 0.05);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line1"), std::string::npos) << e.what();
  }
}

TEST(Mooring, AnchorOnABodyFeelsTheOppositeHorizontalPull) {
  // a hawser between two bodies: no seabed, both ends held, the line's weight shared
  World world;
  world.addBody(spar(Vec3::Zero()));
  BodyDef buoy = spar(Vec3(300, 40, 0));
  buoy.name = "buoy";
  world.addBody(buoy);
  MooringDef def;
  MooringLineDef l;
  l.name = "hawser";
  l.body = "spar";
  l.p_BF = Vec3(0, 0, -10);
  l.anchor_body = "buoy";
  l.p_A = Vec3(0, 0, -20);
  l.length = 310.0;
  l.w = 500.0;
  l.EA = 1e9;
  def.lines = {l};
  Mooring m(def, world, 0.05);
  std::vector<Mat6> added(2, Mat6::Zero());
  std::vector<AddedMassCoupling> couplings;
  std::vector<Event> events;
  const StepContext ctx{world, 0.0, 0.05, added, couplings, events};
  ForceAccumulator acc("mooring", 2);
  m.compute(ctx, std::span<ForceAccumulator>(&acc, 1));
  const CatenarySolution& s = m.solution("hawser");
  EXPECT_EQ(s.regime, CatenaryRegime::Suspended);
  // the two end forces and the line's weight balance
  const Vec3 sum = acc[0].F_W + acc[1].F_W;
  EXPECT_NEAR(sum.head<2>().norm(), 0.0, 1e-9 * s.H);  // rounding
  EXPECT_NEAR(sum.z(), -l.w * *l.length, 1e-9 * s.fairlead_tension);
  // the spar is pulled towards the buoy
  EXPECT_GT(acc[0].F_W.head<2>().dot(Eigen::Vector2d(300, 40)), 0.0);
}

TEST(Mooring, FairleadAboveItsAnchorPullsStraightDown) {
  World world;
  world.addBody(spar(Vec3::Zero()));
  MooringDef def;
  MooringLineDef l = oc3Line(0, "spar");
  l.p_A = Vec3(kFairleadRadius, 0, -kDepth);  // right below the fairlead
  def.lines = {l};
  Mooring m(def, world, 0.05);
  const Wrench w = mooringWrench(m, world);
  ASSERT_TRUE(w.F_W.allFinite() && w.M_W.allFinite());
  EXPECT_EQ(w.F_W.x(), 0.0);
  EXPECT_EQ(w.F_W.y(), 0.0);
  // 250 m hanging of 902 m: the weight in water of the hanging part (stretch aside)
  EXPECT_NEAR(-w.F_W.z(), kW * 250.0, 1e-3 * kW * 250.0);  // stretch w s / (2 EA) ~ 2e-4
  std::vector<std::vector<Vec3>> lines;
  m.lines(world, lines);
  for (const Vec3& p : lines.at(0)) EXPECT_TRUE(p.allFinite());
}

TEST(Mooring, LinesAreDrawnFromAnchorToFairlead) {
  const MooringDef def = oc3Mooring("spar");
  World world;
  world.addBody(spar(Vec3(3, -2, 0), 0.1));
  Mooring m(def, world, 0.05);
  std::vector<std::vector<Vec3>> lines;
  m.lines(world, lines);
  ASSERT_EQ(lines.size(), 3u);
  const Pose X_WB = world.X_WB(BodyId{0});
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LT((lines[i].front() - def.lines[i].p_A).norm(), 1e-12);
    // the shape's end through the closed form at the solver's tensions: solver tolerance
    EXPECT_LT((lines[i].back() - X_WB * def.lines[i].p_BF).norm(), 1e-6);
    for (const Vec3& p : lines[i]) EXPECT_GE(p.z(), -kDepth - 1e-9);  // never below the seabed
  }
}

TEST(Mooring, LinearStiffnessAboutAReferencePoint) {
  MooringDef def;
  LinearMooringDef lin;
  lin.body = "spar";
  lin.p_BR = Vec3(0, 0, -70);
  lin.K.diagonal() << 4e4, 5e4, 0, 0, 0, 1e7;
  lin.F0 << 1e5, 0, 0, 0, 0, 0;
  def.linear = {lin};
  World start;
  start.addBody(spar(Vec3::Zero()));
  Mooring m(def, start, 0.05);
  // displaced by (2, -1) m and yawed 0.05 rad: F = F0 - K q at the reference point
  World moved;
  moved.addBody(spar(Vec3(2, -1, 0), 0.05));
  const Wrench w = mooringWrench(m, moved);
  const Vec3 F(1e5 - 4e4 * 2.0, 5e4 * 1.0, 0.0);
  EXPECT_NEAR((w.F_W - F).norm(), 0.0, 1e-6 * F.norm());  // rounding
  // moment about the centre of gravity: the yaw moment plus the force's arm from cg to point
  const Vec3 p_WR = moved.X_WB(BodyId{0}) * lin.p_BR, p_WCg = moved.p_WCg(BodyId{0});
  const Vec3 M = Vec3(0, 0, -1e7 * 0.05) + (p_WR - p_WCg).cross(F);
  EXPECT_NEAR((w.M_W - M).norm(), 0.0, 1e-6 * M.norm());  // rounding
}

TEST(Mooring, RefusesBadDefinitionsAndTooLargeSteps) {
  MooringDef def = oc3Mooring("spar");
  def.lines[1].pretension_horizontal = 1e6;  // both length and pretension
  def.lines[2].EA = -1.0;
  const auto p = def.validate();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].rfind("length:", 0), 0u) << p[0];
  EXPECT_EQ(p[1].rfind("EA:", 0), 0u) << p[1];
  World world;
  BodyDef light = spar(Vec3::Zero());
  light.mass = 10.0;  // a 10 kg body on lines of ~1e5 N/m: omega ~ 100 rad/s
  world.addBody(light);
  try {
    Mooring m(oc3Mooring("spar"), world, 0.05);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs dt <"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Mooring(oc3Mooring("nobody"), world, 0.05), Error);
}

TEST(Mooring, ChannelsAndSummary) {
  SimulationSettings settings;
  settings.dt = 0.05;
  Simulation sim(settings, WorldSettings{});
  sim.world().addBody(spar(Vec3(1, 0, 0)));
  sim.addModel(std::make_unique<Mooring>(oc3Mooring("spar"), sim.world(), settings.dt));
  sim.finalize();
  sim.step();
  for (const std::string q : {"fairlead_tension", "anchor_tension", "horizontal_tension", "vertical_tension",
                              "suspended_length", "touchdown_distance"})
    EXPECT_TRUE(sim.channels().contains("line1." + q)) << q;
  double tension = 0.0;
  for (const Channel& c : sim.channels().all())
    if (c.name == "line1.fairlead_tension") tension = c.read();
  EXPECT_GT(tension, 0.0);
  int items = 0;
  for (const SummaryItem& s : sim.summaryItems({}))
    if (s.section == "mooring" && s.subject == "line1" && s.key == "max_fairlead_tension_N") {
      EXPECT_DOUBLE_EQ(s.value, tension);
      ++items;
    }
  EXPECT_EQ(items, 1);
}

}  // namespace
}  // namespace moonpool::station
