#include "crane/operation.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "engine/simulation.hpp"

namespace moonpool::crane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

std::unique_ptr<Simulation> makeSim(double dt) {
  SimulationSettings s;
  s.dt = dt;
  s.duration = 1e6 * dt;
  s.output_interval = dt;
  return std::make_unique<Simulation>(s, WorldSettings{});
}

BodyId addMass(World& world, const std::string& name, double m, const Vec3& p) {
  BodyDef def;
  def.name = name;
  def.mass = m;
  def.inertia = Vec3(m, m, m);
  def.X_WB = makePose(p, Mat3::Identity());
  def.locked = {false, false, false, true, true, true};
  return world.addBody(def);
}

const Channel& channel(const Simulation& sim, const std::string& name) {
  for (const Channel& c : sim.channels().all())
    if (c.name == name) return c;
  throw Error("no channel " + name);
}

ActionDef at(double t, ActionKind kind, const std::string& target) {
  ActionDef a;
  a.at = t;
  a.kind = kind;
  a.target = target;
  return a;
}

TEST(OperationScript, ReleasesAndEngagesAtTimes) {
  const double dt = 0.002;
  auto sim = makeSim(dt);
  // a box held in W by a sea fastening, and a body beside a disengaged gripper
  const BodyId box = addMass(sim->world(), "box", 1e4, Vec3(0, 0, 10));
  const BodyId body = addMass(sim->world(), "body", 1e3, Vec3(0.2, 0, 0));
  CouplingsDef def;
  SeaFasteningDef sf;
  sf.name = "hold";
  sf.body_b = "box";
  def.sea_fastenings = {sf};
  GripperDef g;
  g.name = "grip";
  g.body_b = "body";
  g.stiffness = 1e5;
  g.engaged = false;
  def.grippers = {g};
  auto couplings = std::make_unique<Couplings>(def, sim->world(), dt);
  std::vector<ActionDef> actions = {at(1.0, ActionKind::Release, "hold"), at(0.5, ActionKind::Engage, "grip"),
                                    at(1.5, ActionKind::Release, "grip")};
  sim->addInspector(std::make_unique<OperationScript>(actions, ScriptTargets{nullptr, couplings.get()}));
  sim->addModel(std::move(couplings));
  sim->finalize();
  std::vector<Event> events;
  std::vector<double> z;
  double max_dev = 0.0, fx_before = 0.0, fx_engaged = 0.0, fx_after = 0.0;
  while (sim->time() < 2.0 - 1e-9) {
    const double t = sim->time();  // the time the forces of this step are computed for
    sim->step();
    for (Event& e : sim->takeEvents()) events.push_back(e);
    const double fx = std::abs(sim->wrench("gripper", body).F_W.x());
    if (t < 0.5) fx_before = std::max(fx_before, fx);
    else if (t > 0.51 && t < 1.5) fx_engaged = std::max(fx_engaged, fx);
    else if (t > 1.51) fx_after = std::max(fx_after, fx);
    if (t < 1.0) max_dev = std::max(max_dev, std::abs(sim->world().p_WCg(box).z() - 10.0));
    else if (t > 1.01) z.push_back(sim->world().p_WCg(box).z());
  }
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].subject, "grip");
  EXPECT_EQ(events[0].detail, "engage grip");
  EXPECT_EQ(events[1].detail, "release hold");
  EXPECT_EQ(events[2].detail, "release grip");
  for (const Event& e : events) EXPECT_EQ(e.type, "action");
  EXPECT_NEAR(events[1].t, 1.0, 1e-9);  // at the step that reaches 1 s
  // held within 1 mm (the weight sags it g / (0.5 / dt)^2 = 0.16 mm), then falling freely: the
  // second difference of its height is -g dt^2, to round-off of a 10 m height
  EXPECT_LT(max_dev, 1e-3);
  for (std::size_t i = 2; i < z.size(); ++i) EXPECT_NEAR(z[i] - 2 * z[i - 1] + z[i - 2], -kG * dt * dt, 1e-11);
  EXPECT_LT(z.back(), 10.0 - 0.5 * kG * 0.9 * 0.9);
  EXPECT_EQ(fx_before, 0.0);
  EXPECT_GT(fx_engaged, 0.5 * 1e5 * 0.2);  // pulled by k x, x up to 0.2 m
  EXPECT_EQ(fx_after, 0.0);
}

TEST(OperationScript, HeaveCompensationOnAndOffWhenConditionsHold) {
  // a 1000 t vessel heaving 1 m on a vertical spring (6 s), a crane tip 20 m above it, a 1 t
  // hook on 10 m of wire; compensation on when the tip is above 20.5 m, off at 3 s (the top)
  const double dt = 0.002, M = 1e6, m = 1e3, omega = 2 * kPi / 6.0;
  auto sim = makeSim(dt);
  World& world = sim->world();
  addMass(world, "vessel", M, Vec3(0, 0, -1));
  const double EA = 1e8, L = 10.0;
  addMass(world, "hook", m, Vec3(10, 0, 19 - L - m * kG * L / EA));
  CouplingsDef cdef;
  SpringDamperDef s;
  s.name = "heave";
  s.p_A = Vec3(0, 0, 100);
  s.body_b = "vessel";
  s.stiffness = (M + m) * omega * omega;
  s.rest_length = 100 - (M + m) * kG / s.stiffness;
  cdef.springs = {s};
  LiftingGearDef gdef;
  CraneDef c;
  c.name = "crane";
  c.vessel = "vessel";
  c.tower_height = 20;
  c.boom_length = 10;
  c.luff = 0;
  gdef.cranes = {c};
  WireDef w;
  w.name = "main";
  w.crane = "crane";
  w.end_body = "hook";
  w.EA = EA;
  w.winch.length = L;
  w.winch.min_length = L;
  w.winch.compensation_residual = 0.1;
  gdef.wires = {w};
  auto gear = std::make_unique<LiftingGear>(gdef, world, dt);
  auto couplings = std::make_unique<Couplings>(cdef, world, dt);
  ActionDef on;
  on.channel = "crane.tip_z";
  on.above = true;
  on.value = 20.5;
  on.kind = ActionKind::HeaveCompensation;
  on.target = "main";
  on.on = true;
  ActionDef off = at(3.0, ActionKind::HeaveCompensation, "main");
  off.on = false;
  sim->addInspector(std::make_unique<OperationScript>(std::vector<ActionDef>{on, off}, ScriptTargets{gear.get(), couplings.get()}));
  sim->addModel(std::move(couplings));
  sim->addModel(std::move(gear));
  sim->finalize();
  const Channel& length = channel(*sim, "main.length");
  const Channel& tip = channel(*sim, "crane.tip_z");
  struct Sample {
    double t, L, tip;
  };
  std::vector<Sample> samples;
  std::vector<Event> actions;
  while (sim->time() < 6.0 - 1e-9) {
    const double t = sim->time();
    sim->step();
    samples.push_back({t, length.read(), tip.read()});
    for (Event& e : sim->takeEvents())
      if (e.type == "action") actions.push_back(e);
  }
  ASSERT_EQ(actions.size(), 2u);
  EXPECT_EQ(actions[0].values.at(0).first, "heave_compensation_on");
  EXPECT_EQ(actions[0].values.at(0).second, 1.0);
  EXPECT_EQ(actions[1].values.at(0).second, 0.0);
  const double t_on = actions[0].t, t_off = actions[1].t;
  // the tip rises through 20.5 m at about 2 s (the vessel at z = -cos(omega t) = 0.5)
  EXPECT_NEAR(t_on, 2.0, 0.05);
  EXPECT_NEAR(t_off, 3.0, 1e-9);
  const double gain = 1.0 - 0.1;
  double tip_on = 0.0, L_off = 0.0;
  int on_samples = 0, off_samples = 0;
  for (const Sample& x : samples) {
    if (x.t < t_on - 1e-9) {
      EXPECT_EQ(x.L, L);  // the drum is idle: nothing changes the length
    } else if (x.t < t_off - 1e-9) {
      // counted from the tip height at switch-on, without a jump
      if (on_samples++ == 0) tip_on = x.tip;
      EXPECT_NEAR(x.L - L, gain * (x.tip - tip_on), 1e-12);
      L_off = x.L;
    } else {
      ++off_samples;
      EXPECT_EQ(x.L, L_off);  // switched off: the offset holds
    }
  }
  EXPECT_GT(on_samples, 400);  // about 1 s of 2 ms steps
  EXPECT_GT(off_samples, 1000);  // 3 s
  // the tip rose about 0.5 m (20.5 m to its 21 m top), so it paid out 0.9 of that
  EXPECT_NEAR(L_off - L, gain * 0.5, 0.02);
}

TEST(OperationScript, ErrorsNameTheAction) {
  World world;
  addMass(world, "box", 1e4, Vec3::Zero());
  CouplingsDef def;
  SeaFasteningDef sf;
  sf.name = "hold";
  sf.body_b = "box";
  def.sea_fastenings = {sf};
  Couplings couplings(def, world, 0.01);
  auto error = [&](std::vector<ActionDef> actions, LiftingGear* gear, Couplings* c) {
    try {
      OperationScript script(std::move(actions), ScriptTargets{gear, c});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({at(1, ActionKind::Release, "hold")}, nullptr, nullptr).find("action 'release hold'"),
            std::string::npos);
  EXPECT_NE(error({at(1, ActionKind::Engage, "hold")}, nullptr, &couplings).find("'hold' is not a gripper"),
            std::string::npos);
  EXPECT_NE(error({at(1, ActionKind::Release, "nothing")}, nullptr, &couplings).find("no coupling named 'nothing'"),
            std::string::npos);
  EXPECT_NE(error({at(1, ActionKind::HeaveCompensation, "main")}, nullptr, &couplings).find("lifting gear"),
            std::string::npos);
  EXPECT_EQ(error({at(1, ActionKind::Release, "hold")}, nullptr, &couplings), "");
  // heave compensation works on a speed-mode winch only
  addMass(world, "hook", 1e3, Vec3(10, 0, 10));
  LiftingGearDef gdef;
  CraneDef c;
  c.tower_height = 20;
  c.boom_length = 10;
  c.luff = 0;
  gdef.cranes = {c};
  WireDef w;
  w.name = "main";
  w.crane = "crane";
  w.end_body = "hook";
  w.winch.mode = WinchMode::ConstantTension;
  w.winch.min_length = 10;
  w.EA = 1e6;  // soft enough for dt = 0.01 s on a 1 t hook
  gdef.wires = {w};
  LiftingGear gear(gdef, world, 0.01);
  EXPECT_NE(error({at(1, ActionKind::HeaveCompensation, "main")}, &gear, nullptr).find("constant-tension winch"),
            std::string::npos);
  EXPECT_NE(error({at(1, ActionKind::WinchSpeed, "spare")}, &gear, nullptr).find("action 'winch_speed spare'"),
            std::string::npos);
}

TEST(OperationScript, MovesADpSetpoint) {
  const double dt = 0.05;
  SimulationSettings settings;
  settings.dt = dt;
  settings.duration = 1e6;
  settings.output_interval = dt;
  settings.gravity = 0.0;  // a vessel in the horizontal plane
  auto sim = std::make_unique<Simulation>(settings, WorldSettings{});
  // a 1000 t vessel on two azimuth thrusters, critically damped surge of 50 s period
  const double m = 1e6, w = 2 * kPi / 50.0;
  const BodyId vessel = addMass(sim->world(), "vessel", m, Vec3::Zero());
  station::DynamicPositioningDef dp;
  dp.vessel = "vessel";
  dp.surge = {m * w * w, 0.0, 2 * m * w};
  dp.sway = dp.surge;
  dp.yaw = {m * w * w, 0.0, 2 * m * w};
  for (double x : {-10.0, 10.0}) {
    station::ThrusterDef t;
    t.name = x < 0 ? "aft" : "fore";
    t.p_VT = Vec3(x, 0, 0);
    t.max_thrust = 1e7;
    dp.thrusters.push_back(t);
  }
  auto positioning = std::make_unique<station::DynamicPositioning>(std::vector{dp}, sim->world(), dt);
  ActionDef move = at(10.0, ActionKind::Setpoint, "vessel");
  move.setpoint = Vec3(5.0, 0.0, 0.0);
  sim->addInspector(std::make_unique<OperationScript>(std::vector{move}, ScriptTargets{nullptr, nullptr, positioning.get()}));
  sim->addModel(std::move(positioning));
  sim->finalize();
  double x_before = 0.0;
  std::vector<Event> events;
  while (sim->time() < 400.0 - 1e-9) {
    sim->step();
    if (sim->time() < 10.0) x_before = std::max(x_before, std::abs(sim->world().X_WB(vessel).translation().x()));
    for (Event& e : sim->takeEvents()) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].values.at(0).first, "setpoint_x_m");
  EXPECT_EQ(x_before, 0.0);  // on station until the action: nothing pushes it
  // critically damped: after 390 s (7.8 periods) e^(-w t)(1 + w t) leaves 2e-20 of the 5 m step
  EXPECT_NEAR(sim->world().X_WB(vessel).translation().x(), 5.0, 1e-6);
}

}  // namespace
}  // namespace moonpool::crane
