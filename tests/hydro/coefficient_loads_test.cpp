#include "hydro/coefficient_loads.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/error.hpp"

namespace moonpool::hydro {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

BodyId addBody(World& world, const std::string& name, const Vec3& p, double yaw, const Vec3& v = Vec3::Zero()) {
  BodyDef def;
  def.name = name;
  def.mass = 1e6;
  def.inertia = Vec3(1e8, 1e8, 1e8);
  def.X_WB = makePose(p, rotationFromRpy(Vec3(0, 0, yaw)));
  def.v_WBo = v;
  return world.addBody(def);
}

// a uniform wind (alpha 0) without gusts
std::shared_ptr<const WindField> uniformWind(double speed, double direction) {
  WindDef d;
  d.speed = speed;
  d.direction = direction;
  d.alpha = 0.0;
  return std::make_shared<const WindField>(d);
}

std::shared_ptr<const Current> uniformCurrent(double speed, double direction) {
  CurrentDef d;
  d.speed = speed;
  d.direction = direction;
  return std::make_shared<const Current>(d, kInf);
}

CoefficientTable constantTable(const std::array<double, 6>& c) {
  CoefficientTable t;
  t.angle = {0.0};
  t.c = {c};
  return t;
}

// one evaluation of the model; returns the accumulators
std::vector<ForceAccumulator> evaluate(CoefficientLoads& model, const World& world, double t = 0.0) {
  std::vector<ForceAccumulator> acc;
  for (const std::string& s : model.sources()) acc.emplace_back(s, world.bodyCount());
  std::vector<Mat6> added(world.bodyCount(), Mat6::Zero());
  std::vector<AddedMassCoupling> couplings;
  std::vector<Event> events;
  StepContext ctx{world, t, 0.01, added, couplings, events};
  model.compute(ctx, acc);
  return acc;
}

TEST(CoefficientLoads, BodyAtRestInUniformWindGetsHalfRhoCAV2) {
  World world;
  addBody(world, "hull", Vec3(5, -3, 0), 0.0);
  CoefficientLoadDef e;
  e.name = "topsides";
  e.body = "hull";
  e.p_BR = Vec3(0, 0, 20);
  e.area = 100.0;
  e.length = 50.0;
  e.table = constantTable({0.8, 0.3, 0.1, 0.02, -0.04, 0.05});
  CoefficientLoads model({e}, world, uniformWind(12.0, 0.0), nullptr);
  ASSERT_EQ(model.sources(), std::vector<std::string>{"wind"});
  const auto acc = evaluate(model, world);
  const double q = 0.5 * kAirDensity * 12.0 * 12.0 * 100.0;  // 0.5 rho A v^2 [N]
  const Wrench& w = acc[0][0];
  // the same products in another order: equal to a few ulps
  EXPECT_NEAR(w.F_W.x(), 0.8 * q, 1e-12 * q);
  EXPECT_NEAR(w.F_W.y(), 0.3 * q, 1e-12 * q);
  EXPECT_NEAR(w.F_W.z(), 0.1 * q, 1e-12 * q);
  // moments about the centre of gravity (the origin of B): the element's own q A L C plus the
  // lever of the force applied 20 m above it
  const Vec3 lever = Vec3(0, 0, 20).cross(w.F_W);
  EXPECT_NEAR(w.M_W.x(), 0.02 * q * 50.0 + lever.x(), 1e-12 * q * 50.0);
  EXPECT_NEAR(w.M_W.y(), -0.04 * q * 50.0 + lever.y(), 1e-12 * q * 50.0);
  EXPECT_NEAR(w.M_W.z(), 0.05 * q * 50.0 + lever.z(), 1e-12 * q * 50.0);
  EXPECT_DOUBLE_EQ(model.relativeSpeed("hull", "topsides"), 12.0);
}

TEST(CoefficientLoads, CoefficientsFollowTheBodyHeading) {
  // wind towards +y on a body yawed 90 deg: in the body's heading frame the flow runs along +x,
  // so the body-frame coefficients [Cx, Cy] = [1, 0.5] give F_W = q (-0.5, 1)
  World world;
  addBody(world, "hull", Vec3::Zero(), 90 * kDeg);
  CoefficientLoadDef e;
  e.body = "hull";
  e.area = 10.0;
  e.table.angle = {0.0, 90 * kDeg};
  e.table.c = {{1.0, 0.5, 0, 0, 0, 0}, {0.0, 2.0, 0, 0, 0, 0}};
  CoefficientLoads model({e}, world, uniformWind(10.0, 90 * kDeg), nullptr);
  const auto acc = evaluate(model, world);
  const Wrench& w = acc[0][0];
  const double q = 0.5 * kAirDensity * 100.0 * 10.0;
  // rotating by the yaw (cos 90 deg = 6e-17) leaves errors of 1e-16 relative
  EXPECT_NEAR(w.F_W.x(), -0.5 * q, 1e-12 * q);
  EXPECT_NEAR(w.F_W.y(), 1.0 * q, 1e-12 * q);
}

TEST(CoefficientLoads, TableIsLinearInAngleAndPeriodic) {
  CoefficientTable t;
  t.angle = {-170 * kDeg, 0.0, 90 * kDeg, 170 * kDeg};
  t.c = {{-1, 0, 0, 0, 0, 5}, {1, 0, 0, 0, 0, 1}, {0, 2, 0, 0, 0, 3}, {-3, 0, 0, 0, 0, 7}};
  ASSERT_TRUE(t.validate().empty());
  // rounding of degrees to radians: 1e-15
  EXPECT_NEAR(t.at(30 * kDeg)[0], 1.0 - 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(t.at(30 * kDeg)[1], 2.0 / 3.0, 1e-14);
  // across +-180: from 170 (Cx -3) to 190 = -170 (Cx -1), midpoint at 180 and at -180
  EXPECT_NEAR(t.at(180 * kDeg)[0], -2.0, 1e-13);
  EXPECT_NEAR(t.at(-180 * kDeg)[0], -2.0, 1e-13);
  EXPECT_NEAR(t.at(175 * kDeg)[5], 6.5, 1e-13);   // 7 + (5 - 7) / 4
  EXPECT_NEAR(t.at(-175 * kDeg)[5], 5.5, 1e-13);  // 7 + (5 - 7) * 3 / 4
  // any multiple of 360 deg gives the same row
  EXPECT_NEAR(t.at(30 * kDeg + 4 * std::numbers::pi)[1], 2.0 / 3.0, 1e-13);
  EXPECT_NEAR(t.at(30 * kDeg - 6 * std::numbers::pi)[1], 2.0 / 3.0, 1e-13);
  // rows exactly at their angles
  EXPECT_DOUBLE_EQ(t.at(90 * kDeg)[5], 3.0);

  CoefficientTable bad;
  bad.angle = {0.0, 0.0, 360 * kDeg};
  bad.c = {{}, {}, {}};
  EXPECT_EQ(bad.validate().size(), 2u);  // not increasing; spans 360 deg
}

TEST(CoefficientLoads, CurrentForceAndYawMomentFollowSeed001Eq12To14) {
  // a 238 m hull of 9 m draft in 1 m/s current, relative direction 30 deg, with a table at
  // 0 and 90 deg: interpolated coefficients one third of the way
  const double T = 9.0, Lpp = 238.0, rho = 1025.0, vc = 1.0;
  World world;
  addBody(world, "hlv", Vec3(0, 0, 0), 0.0);
  CoefficientLoadDef e;
  e.body = "hlv";
  e.flow = FlowKind::current;
  e.p_BR = Vec3(0, 0, -4.5);
  e.area = T * Lpp;
  e.length = Lpp;
  e.density = rho;
  e.table.angle = {0.0, 90 * kDeg};
  e.table.c = {{0.03, 0.0, 0, 0, 0, 0.0}, {0.0, 0.9, 0, 0, 0, 0.06}};
  CoefficientLoads model({e}, world, nullptr, uniformCurrent(vc, 30 * kDeg));
  ASSERT_EQ(model.sources(), std::vector<std::string>{"current"});
  const auto acc = evaluate(model, world);
  const Wrench& w = acc[0][0];
  const double cx = 0.03 * 2.0 / 3.0, cy = 0.9 / 3.0, cmz = 0.06 / 3.0;
  const double Fcx = 0.5 * cx * rho * vc * vc * T * Lpp;          // eq. 12
  const double Fcy = 0.5 * cy * rho * vc * vc * T * Lpp;          // eq. 13
  const double Mcxy = 0.5 * cmz * rho * vc * vc * T * Lpp * Lpp;  // eq. 14
  // the current's direction from cos/sin of 30 deg and the angle back by atan2: 1e-15 relative
  EXPECT_NEAR(w.F_W.x(), Fcx, 1e-12 * Fcy);
  EXPECT_NEAR(w.F_W.y(), Fcy, 1e-12 * Fcy);
  // the reference point is straight below the centre of gravity: no yaw lever
  EXPECT_NEAR(w.M_W.z(), Mcxy, 1e-12 * Mcxy);
  // 0.33 MN sideways and 5.2 MN m of yaw for these numbers (computed apart, in Python)
  EXPECT_NEAR(Fcy, 329332.5, 0.1);
  EXPECT_NEAR(Mcxy, 5225409.0, 1.0);
}

TEST(CoefficientLoads, RelativeVelocityABodyMovingWithTheWindFeelsNothing) {
  World world;
  addBody(world, "with", Vec3(0, 0, 0), 0.0, Vec3(8.0, 0, 0));
  addBody(world, "half", Vec3(100, 0, 0), 0.0, Vec3(4.0, 0, 0));
  addBody(world, "against", Vec3(200, 0, 0), 0.0, Vec3(-8.0, 0, 0));
  std::vector<CoefficientLoadDef> elements;
  for (const char* name : {"with", "half", "against"}) {
    CoefficientLoadDef e;
    e.body = name;
    e.area = 50.0;
    e.table = constantTable({1.0, 0, 0, 0, 0, 0});
    elements.push_back(e);
  }
  CoefficientLoads model(elements, world, uniformWind(8.0, 0.0), nullptr);
  const auto acc = evaluate(model, world);
  const double q = 0.5 * kAirDensity * 64.0 * 50.0;
  EXPECT_EQ(acc[0][0].F_W.norm(), 0.0);  // exactly no relative velocity
  EXPECT_EQ(model.relativeSpeed("with", "element"), 0.0);
  EXPECT_NEAR(acc[0][1].F_W.x(), q / 4.0, 1e-12 * q);  // half the speed: a quarter of the force
  // moving into the wind at its speed: twice the relative speed, and the table's row for
  // flow along +x still applies: four times the force
  EXPECT_NEAR(acc[0][2].F_W.x(), 4.0 * q, 1e-12 * q);
}

TEST(CoefficientLoads, TurbinePresetSumsItsPartsDragAreas) {
  World world;
  addBody(world, "owt", Vec3(0, 0, 25), 0.0);
  const auto elements = turbineWindLoads("owt", Vec3(0, 0, -25));
  ASSERT_EQ(elements.size(), 6u);  // rotor, nacelle, four tower segments
  for (const auto& e : elements) EXPECT_TRUE(e.validate().empty()) << e.name;
  CoefficientLoads model(elements, world, uniformWind(10.0, 0.0), nullptr);
  const auto acc = evaluate(model, world);
  const Wrench& w = acc[0][0];
  const double q = 0.5 * kAirDensity * 100.0;
  // axial: rotor 1.2 * 3 * 86.35 * 3.8 + hub 0.5 pi 2.8^2 = 1193.58, nacelle 64,
  // tower 0.65 * 6.9 * 115.63 = 518.60: 1776.18 m^2 (computed apart, in Python)
  EXPECT_NEAR(w.F_W.x() / q, 1776.18, 0.01);  // the 6 digits quoted
  EXPECT_NEAR(w.F_W.y(), 0.0, 1e-9 * q);
  // the resultant acts at the drag-area-weighted height of the parts: 100.0652 m above the
  // tower base, 75.0652 m above the centre of gravity (computed apart, in Python)
  EXPECT_NEAR(w.M_W.y() / w.F_W.x(), 75.0652, 1e-4);  // the 6 digits quoted
  // side wind: rotor edgewise 0.5 * 3 * 86.35 * 1.1 + hub, nacelle side 160, tower: 833.39 m^2
  CoefficientLoads side(elements, world, uniformWind(10.0, 90 * kDeg), nullptr);
  const auto acc_side = evaluate(side, world);
  EXPECT_NEAR(acc_side[0][0].F_W.y() / q, 833.39, 0.01);
}

TEST(CoefficientLoads, ChannelsAndErrors) {
  World world;
  addBody(world, "hull", Vec3::Zero(), 0.0, Vec3(2.0, 0, 0));
  CoefficientLoadDef e;
  e.body = "hull";
  e.table = constantTable({1, 0, 0, 0, 0, 0});
  CoefficientLoadDef c = e;
  c.flow = FlowKind::current;
  CoefficientLoads model({e, c}, world, uniformWind(9.0, 0.0), uniformCurrent(0.5, 0.0));
  EXPECT_EQ(model.sources(), (std::vector<std::string>{"wind", "current"}));
  ChannelSet channels;
  model.addChannels(channels);
  evaluate(model, world);
  double wind_speed = -1, current_speed = -1, speed10 = -1;
  for (const Channel& ch : channels.all()) {
    if (ch.name == "hull.wind_speed") wind_speed = ch.read();
    if (ch.name == "hull.current_speed") current_speed = ch.read();
    if (ch.name == "wind.speed_10m") speed10 = ch.read();
  }
  EXPECT_DOUBLE_EQ(wind_speed, 7.0);      // 9 - 2
  EXPECT_DOUBLE_EQ(current_speed, 1.5);   // |0.5 - 2|
  EXPECT_DOUBLE_EQ(speed10, 9.0);
  std::vector<SummaryItem> summary;
  model.summarize(summary);
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].key, "max_wind_force_N");

  CoefficientLoadDef unknown = e;
  unknown.body = "nobody";
  EXPECT_THROW(CoefficientLoads({unknown}, world, uniformWind(1, 0), nullptr), Error);
  EXPECT_THROW(CoefficientLoads({e}, world, nullptr, nullptr), Error);  // no wind
  CoefficientLoadDef bad = e;
  bad.area = 0.0;
  EXPECT_THROW(CoefficientLoads({bad}, world, uniformWind(1, 0), nullptr), Error);
}

}  // namespace
}  // namespace moonpool::hydro
