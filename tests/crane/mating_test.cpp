#include "crane/mating.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "engine/simulation.hpp"

namespace moonpool::crane {
namespace {

constexpr double kDt = 0.01;

// a lumped mass with its rotations locked
BodyDef massDef(const std::string& name, const Vec3& p, const Vec3& v) {
  BodyDef def;
  def.name = name;
  def.mass = 1000.0;
  def.inertia = Vec3(1000.0, 1000.0, 1000.0);
  def.X_WB = makePose(p, Mat3::Identity());
  def.v_WBo = v;
  def.locked = {false, false, false, true, true, true};
  return def;
}

MatingDef flangeDef() {
  MatingDef d;
  d.name = "flange";
  d.body_a = "top";
  d.p_AM = Vec3(1.0, 0.0, -1.0);
  d.body_b = "base";
  d.p_BM = Vec3(0.0, 0.0, 2.0);
  d.contact_channels = {"pad.force"};
  d.contact_force = 50.0;
  d.paid_out_channel = "wire.paid_out";
  d.from_time = 1.0;
  return d;
}

// The top body flies freely under a gravity of 0.5 m/s^2 above a fixed base (positions exact
// under a constant force: the leapfrog), so the relative position of the mating points is
// (1 + 0.1 t, -0.05 t, 7 + t - 0.25 t^2). A scripted contact force stands for the bumpers: 100 N
// from 0.5 s, a separation at 1.5 s, 300 N from 2.0 s to 2.2 s, a 30 N touch below the threshold
// at 2.5 s, and 200 N from 3.0 s on; the wire pays out at 0.5 m/s.
struct Flight {
  std::unique_ptr<Simulation> sim;
  MatingMonitor* monitor = nullptr;
  std::vector<Event> events;

  static double scriptedForce(double t) {
    if (t >= 0.5 - 1e-9 && t < 1.5 - 1e-9) return 100.0;
    if (t >= 2.0 - 1e-9 && t < 2.2 - 1e-9) return 300.0;
    if (t >= 2.5 - 1e-9 && t < 2.6 - 1e-9) return 30.0;
    if (t >= 3.0 - 1e-9) return 200.0;
    return 0.0;
  }

  explicit Flight(double duration) {
    SimulationSettings s;
    s.dt = kDt;
    s.duration = duration;
    s.output_interval = kDt;
    s.gravity = 0.5;
    sim = std::make_unique<Simulation>(s, WorldSettings{});
    sim->world().addBody(massDef("top", Vec3(0, 0, 10), Vec3(0.1, -0.05, 1.0)));
    BodyDef base = massDef("base", Vec3::Zero(), Vec3::Zero());
    base.kind = BodyKind::Static;
    sim->world().addBody(base);
    // a coupling's force channel holds the value computed at the start of the last step
    Simulation* p = sim.get();
    sim->channels().add("pad.force", "N", "scripted contact", [p] { return scriptedForce(p->time() - kDt); });
    sim->channels().add("wire.paid_out", "m", "scripted pay-out", [p] { return 0.5 * (p->time() - kDt); });
    auto m = std::make_unique<MatingMonitor>(sim->world(), flangeDef());
    monitor = m.get();
    sim->addInspector(std::move(m));
    sim->finalize();
    const long n = std::lround(duration / kDt);
    for (long i = 0; i < n; ++i) {
      sim->step();
      for (Event& e : sim->takeEvents()) events.push_back(std::move(e));
    }
  }
};

double heave(double t) { return 7.0 + t - 0.25 * t * t; }

TEST(Mating, RelativeMotionOfTheMatingPointsInW) {
  Flight f(0.5);
  const double t = 0.5;
  const Vec3 rel = f.monitor->relativePosition();
  // exact kinematics under a constant force; 1e-9 m: rounding over 50 steps
  EXPECT_NEAR(rel.x(), 1.0 + 0.1 * t, 1e-9);
  EXPECT_NEAR(rel.y(), -0.05 * t, 1e-9);
  EXPECT_NEAR(rel.z(), heave(t), 1e-9);
  // the mid-step velocity lags by dt/2: 0.5 * 0.005 = 2.5e-3 m/s, plus rounding
  EXPECT_NEAR(f.monitor->relativeVelocity().z(), 1.0 - 0.5 * t, 2.6e-3);
}

TEST(Mating, FirstImpactReimpactsAndTheirEnd) {
  Flight f(3.6);
  const MatingMonitor::Result& r = f.monitor->result();
  // onsets at 0.5, 2.0 and 3.0 s; the 30 N touch is below the 50 N threshold
  EXPECT_EQ(r.impacts, 3);
  // stamped with the start of the step whose forces showed the contact; 1e-9 s: rounding of t
  EXPECT_NEAR(r.first_impact_time, 0.5, 1e-9);
  EXPECT_NEAR(r.reimpact_end_time, 3.0, 1e-9);
  EXPECT_NEAR(r.reimpact_duration, 2.5, 1e-9);
  EXPECT_NEAR(r.paid_out_at_first_impact, 0.25, 1e-9);
  // the rise above the relative heave at the first impact (sampled after that step, at 0.51 s)
  // peaks at t = 2 s: 8 - heave(0.51); 1e-9 m: rounding
  EXPECT_NEAR(r.max_heave_after_impact, 8.0 - heave(0.51), 1e-9);
  // maxima from from_time = 1 s on, at the end (3.6 s); before it |v_z| reached 1 m/s
  EXPECT_NEAR(r.max_surge, 1.0 + 0.1 * 3.6, 1e-9);
  EXPECT_NEAR(r.max_sway, 0.05 * 3.6, 1e-9);
  // mid-step velocity: 0.5 * dt / 2 = 2.5e-3 m/s behind the velocity at the step's end
  EXPECT_NEAR(r.max_heave_velocity, 0.5 * 3.6 - 1.0, 2.6e-3);
  EXPECT_DOUBLE_EQ(r.max_contact_force, 300.0);
  int first = 0, again = 0;
  for (const Event& e : f.events) {
    first += e.type == "mating_impact";
    again += e.type == "mating_reimpact";
  }
  EXPECT_EQ(first, 1);
  EXPECT_EQ(again, 2);
}

TEST(Mating, ChannelsAndSummary) {
  Flight f(1.0);
  const ChannelSet& c = f.sim->channels();
  for (const char* n : {"flange.surge", "flange.sway", "flange.heave", "flange.heave_velocity", "flange.contact_force",
                        "flange.in_contact"})
    EXPECT_TRUE(c.contains(n)) << n;
  const auto items = f.sim->summaryItems(f.events);
  bool found = false;
  for (const SummaryItem& i : items)
    if (i.section == "mating" && i.subject == "flange" && i.key == "first_impact_time_s") {
      found = true;
      EXPECT_NEAR(i.value, 0.5, 1e-9);  // rounding of t
    }
  EXPECT_TRUE(found);
}

TEST(Mating, NoImpactGivesNaN) {
  SimulationSettings s;
  s.dt = kDt;
  s.gravity = 0.0;
  Simulation sim(s, WorldSettings{});
  sim.world().addBody(massDef("top", Vec3(0, 0, 10), Vec3::Zero()));
  sim.world().addBody(massDef("base", Vec3::Zero(), Vec3::Zero()));
  sim.channels().add("pad.force", "N", "nothing", [] { return 0.0; });
  sim.channels().add("wire.paid_out", "m", "nothing", [] { return 0.0; });
  auto m = std::make_unique<MatingMonitor>(sim.world(), flangeDef());
  const MatingMonitor* monitor = m.get();
  sim.addInspector(std::move(m));
  sim.finalize();
  for (int i = 0; i < 10; ++i) sim.step();
  EXPECT_EQ(monitor->result().impacts, 0);
  EXPECT_TRUE(std::isnan(monitor->result().first_impact_time));
  EXPECT_TRUE(std::isnan(monitor->result().max_heave_after_impact));
}

TEST(Mating, ValidationNamesTheField) {
  MatingDef d = flangeDef();
  EXPECT_TRUE(d.validate().empty());
  d.contact_channels.clear();
  d.body_b = "top";
  d.contact_force = -1.0;
  d.name = "a.b";
  const auto p = d.validate();
  auto has = [&p](const std::string& field) {
    for (const auto& s : p)
      if (s.rfind(field + ":", 0) == 0) return true;
    return false;
  };
  EXPECT_TRUE(has("name"));
  EXPECT_TRUE(has("body_b"));
  EXPECT_TRUE(has("contact_channels"));
  EXPECT_TRUE(has("contact_force"));
}

TEST(Mating, UnknownBodyOrChannelIsReported) {
  World world;
  world.addBody(massDef("top", Vec3(0, 0, 10), Vec3::Zero()));
  world.addBody(massDef("base", Vec3::Zero(), Vec3::Zero()));
  MatingDef d = flangeDef();
  d.body_b = "spar";
  EXPECT_THROW(MatingMonitor(world, d), Error);
  MatingMonitor m(world, flangeDef());
  ChannelSet channels;
  channels.add("pad.force", "N", "", [] { return 0.0; });
  const auto missing = m.bind(channels);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].find("wire.paid_out"), std::string::npos);
}

}  // namespace
}  // namespace moonpool::crane
