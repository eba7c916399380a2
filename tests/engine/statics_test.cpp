// The static equilibrium before the dynamics (engine/statics): floating, resting, moored bodies
// from wrong starts, the built-in scenes' residuals, the error when there is none, and
// simulation.statistics_from.

#include "engine/statics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <unistd.h>

#include "engine/error.hpp"
#include "engine/results.hpp"
#include "scenes/catalog.hpp"
#include "scenes/scene.hpp"

namespace moonpool::scene {
namespace {

constexpr double kG = 9.81;
constexpr double kRho = 1025.0;

std::filesystem::path writeScene(const std::string& name, const std::string& text) {
  const auto d = std::filesystem::temp_directory_path() / ("moonpool_statics_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  std::ofstream(d / "scene.yaml") << text;
  return d / "scene.yaml";
}

const StaticsBody& body(const StaticsResult& r, const std::string& name) {
  for (const StaticsBody& b : r.bodies)
    if (b.name == name) return b;
  throw Error("no body " + name);
}

// every dynamic body's residual below `ratio` of its weight (moments: of weight times its size)
void expectResidualsBelow(const StaticsResult& r, double ratio) {
  for (const StaticsBody& b : r.bodies) {
    if (!b.dynamic) continue;
    EXPECT_LT(b.residual_F_W.norm(), ratio * b.weight) << b.name;
    EXPECT_LT(b.residual_M_W.norm(), ratio * b.weight * b.size) << b.name;
  }
}

double channel(const Simulation& sim, const std::string& name) {
  for (const Channel& c : sim.channels().all())
    if (c.name == name) return c.read();
  throw Error("no channel " + name);
}

// steps the simulation n times, collecting its events
std::vector<Event> stepEvents(Simulation& sim, int n) {
  std::vector<Event> events;
  for (int i = 0; i < n; ++i) {
    sim.step();
    for (Event& e : sim.takeEvents()) events.push_back(std::move(e));
  }
  return events;
}

int countOf(const std::vector<Event>& events, const std::string& type) {
  return static_cast<int>(std::count_if(events.begin(), events.end(), [&](const Event& e) { return e.type == type; }));
}

TEST(Statics, BoxFloatsAtItsArchimedesDraftFromAWrongStart) {
  // 10 x 6 x 4 m box of 92.25 t: draft m / (rho L B) = 1.5 m, so its centre sits at z = 0.5;
  // started 0.8 m too high, heeled 4 deg and trimmed 2 deg (GM > 0 both ways: upright)
  const auto file = writeScene("box", R"(simulation: {dt: 0.01, duration: 1}
environment: {water: {density: 1025}}
bodies:
  - name: box
    mass: 92250
    shapes: [{type: box, size: [10, 6, 4]}]
    position: [0, 0, 1.3]
    rpy_deg: [4, 2, 0]
    hydro: {buoyancy: mesh}
)");
  const SceneDef def = loadScene(file);
  ASSERT_TRUE(def.statics) << "on by default for a floating body";
  auto sim = buildSimulation(def);
  const Pose X = sim->world().X_WB(sim->world().find("box"));
  // the residual is below 1e-9 of the weight; over the heave stiffness rho g A (2/3 of the
  // weight per metre) that is nanometres: 1e-6 m and 1e-6 rad leave room for the mesh's round-off
  EXPECT_NEAR(X.translation().z(), 0.5, 1e-6);
  EXPECT_NEAR(X.translation().x(), 0.0, 1e-6);
  EXPECT_NEAR(X.translation().y(), 0.0, 1e-6);
  // upright (its yaw is free: it keeps what the rotation back left of it)
  EXPECT_LT((X.linear() * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-6);
  // and it stays there: after 2 s of still water it has moved less than a micrometre
  stepEvents(*sim, 200);
  EXPECT_NEAR(sim->world().X_WB(sim->world().find("box")).translation().z(), 0.5, 1e-6);

  // statics: off keeps the given pose
  auto off = buildSimulation(loadScene(file, {"simulation.statics=off"}));
  EXPECT_NEAR(off->world().X_WB(off->world().find("box")).translation().z(), 1.3, 1e-12);
}

TEST(Statics, PayloadRestingOnAFloatingDeckStartsInContactCarryingItsWeight) {
  // a 20 x 10 x 4 m barge of 300 t with a 4 x 4 x 2 m, 50 t payload 5 mm above its deck: the
  // payload rests on the deck, the two float at (300 + 50) t / (rho 200 m^2) = 1.7073 m
  const auto file = writeScene("deck", R"(simulation: {dt: 0.01, duration: 2}
environment: {water: {density: 1025}}
bodies:
  - name: barge
    mass_t: 300
    shapes: [{type: box, size: [20, 10, 4]}]
    position: [0, 0, 0.5]
    hydro: {buoyancy: mesh}
  - name: payload
    mass_t: 50
    shapes: [{type: box, size: [4, 4, 2]}]
    position: [3, 0, 3.505]
contacts: {force_pairs: [[payload, barge]], clearance_pairs: [[payload, barge]]}
)");
  const SceneDef def = loadScene(file);
  const StaticsResult r = solveSceneStatics(def);
  const StaticsBody& p = body(r, "payload");
  EXPECT_EQ(p.rests_on, "barge");
  // the contact carries the payload's weight (the solve balances it to 1e-9)
  EXPECT_NEAR(p.contact_F_W.z(), 50e3 * kG, 1e-6 * 50e3 * kG);
  // the barge's mesh buoyancy (its clipped 20 m faces) is 5e-5 short of rho g V at this draft
  const double draft = 350e3 / (kRho * 200.0);
  EXPECT_NEAR(body(r, "barge").X_WB.translation().z(), 2.0 - draft, 1e-4 * draft);
  expectResidualsBelow(r, 1e-6);

  auto sim = buildSimulation(def);
  sim->finalize();
  const std::vector<Event> events = stepEvents(*sim, 100);
  EXPECT_EQ(countOf(events, "contact_start"), 0) << "it rests from the start: no touch-down";
  EXPECT_EQ(countOf(events, "contact_end"), 0);
  // Bullet's contact carries the weight from the second step on (the first, the leapfrog's half
  // kick, half of it); its sequential impulses converge to 0.1 % in the scene's 50 iterations
  EXPECT_NEAR(channel(*sim, "contact.payload.barge.force"), 50e3 * kG, 1e-3 * 50e3 * kG);
  // placed 0.1 mm into the deck so that Bullet holds it from the first step; it stays there
  const double clearance = channel(*sim, "clearance.payload.barge");
  EXPECT_GT(clearance, -1e-3);
  EXPECT_LT(clearance, 1e-3);
  // at rest: Bullet's velocity after the step, the contact's impulse in it (the split impulse
  // takes the overlap out without a velocity). Its contact force is 3e-4 short of the weight
  // (sequential impulses), which rocks the pair at millimetres per second; a touch-down from
  // the given 5 mm would come at 0.31 m/s
  EXPECT_LT(sim->world().velocity(sim->world().find("payload")).norm(), 1e-2);
}

TEST(Statics, MooredSparInACurrentStartsAtItsMooringEquilibrium) {
  // a 14 m spar of 70 m draft on three OC3 catenary lines (R4's), in a 1 m/s current on a
  // drag table (Cx 0.9 on 14 m x 70 m): the lines take the drag and their weight pulls it down
  const auto file = writeScene("spar", R"(simulation: {dt: 0.02, duration: 20}
environment:
  water: {density: 1025, depth: 320}
  current: {speed: 1.0, heading_deg: 0}
bodies:
  - name: spar
    mass_t: 10900
    cog: [0, 0, -52]
    radii_of_gyration: [22, 22, 5]
    shapes: [{type: cylinder, radius: 7, length: 82, position: [0, 0, -29]}]
    hydro: {buoyancy: mesh}
    current_loads:
      - {point: [0, 0, -35], draft: 70, length: 14, table_deg: [[0, 0.9, 0, 0], [180, -0.9, 0, 0]]}
mooring:
  lines:
    - {name: line_1, body: spar, fairlead: [7, 0, -70], anchor: [855.67, 0, -320], length: 902.2, weight_in_water: 698.094, EA: 384.243e6}
    - {name: line_2, body: spar, fairlead: [-3.5, 6.0622, -70], anchor: [-427.835, 741.032, -320], length: 902.2, weight_in_water: 698.094, EA: 384.243e6}
    - {name: line_3, body: spar, fairlead: [-3.5, -6.0622, -70], anchor: [-427.835, -741.032, -320], length: 902.2, weight_in_water: 698.094, EA: 384.243e6}
)");
  const SceneDef def = loadScene(file);
  const StaticsResult r = solveSceneStatics(def);
  expectResidualsBelow(r, 1e-6);
  const StaticsBody& s = body(r, "spar");
  // the drag (0.5 rho U^2 Cx A = 452 kN) offsets it downstream by metres
  EXPECT_GT(s.X_WB.translation().x(), 1.0);
  EXPECT_GT(s.moved, 1.0);

  auto sim = buildSimulation(def);
  sim->finalize();
  const BodyId id = sim->world().find("spar");
  sim->evaluateWrenches();
  // the current's force on it, as the step computes it, is the drag of the table
  EXPECT_NEAR(sim->wrench("current", id).F_W.x(), 0.5 * kRho * 0.9 * 14 * 70, 1.0);
  // the horizontal pull of the lines balances it
  EXPECT_NEAR(sim->wrench("mooring", id).F_W.x(), -sim->wrench("current", id).F_W.x(), 1e-6 * s.weight);
  // and the dynamics start at rest: 20 s later it has moved less than a millimetre
  const Vec3 p0 = sim->world().p_WCg(id);
  stepEvents(*sim, 1000);
  EXPECT_LT((sim->world().p_WCg(id) - p0).norm(), 1e-3);
}

TEST(Statics, SinkingBodyIsAnErrorNamingIt) {
  // a 2 m steel-dense block (8 t per m^3) displaces only 8.2 t of its 64 t: nothing holds it
  const auto file = writeScene("sink", R"(simulation: {dt: 0.01, duration: 1}
environment: {water: {density: 1025, depth: 50}}
bodies:
  - name: anvil
    mass_t: 64
    shapes: [{type: box, size: [2, 2, 2]}]
    position: [0, 0, -5]
    hydro: {buoyancy: mesh}
)");
  try {
    buildSimulation(loadScene(file));
    FAIL() << "a sinking body has no equilibrium";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scene.yaml: statics: no equilibrium for body 'anvil': it sinks"), std::string::npos) << m;
  }
  // the same block as a drop test keeps its start
  EXPECT_NO_THROW(buildSimulation(loadScene(file, {"simulation.statics=off"})));
}

TEST(Statics, StatisticsFromLeavesTheRampInOutOfStatisticsAndCriteria) {
  // a ball in free fall from rest: vz = -g t exactly (the leapfrog is exact under a constant
  // force). Sampled every 0.1 s from t = 1 to 2 s: min -2 g, max -g, mean -1.5 g.
  const auto file = writeScene("stats", R"(simulation: {dt: 0.01, duration: 2, statistics_from: 1}
output: {interval: 0.1}
bodies:
  - {name: ball, mass: 10, shapes: [{type: sphere, radius: 0.5}], position: [0, 0, 100]}
criteria:
  - {name: falling, kind: max_channel, channel: ball.vz, limit: -5}
)");
  const SceneDef def = loadScene(file);
  EXPECT_FALSE(def.statics) << "nothing floats and there are no lines";
  auto sim = buildSimulation(def);
  sim->finalize();
  const auto dir = file.parent_path() / "run";
  RunOutput out(dir, RunInfo{def.name, file.string(), def.sha256, def.seed, def.simulation.dt, def.simulation.duration,
                             def.simulation.output_interval, def.statistics_from},
                sim->channels().all());
  ASSERT_EQ(sim->run(&out).state, "completed");
  const auto& all = sim->channels().all();
  const std::size_t k = std::find_if(all.begin(), all.end(), [](const Channel& c) { return c.name == "ball.vz"; }) - all.begin();
  ASSERT_LT(k, all.size());
  const ChannelStats& s = out.stats()[k];
  EXPECT_EQ(s.count, 11);
  // round-off of t = steps * dt and of the summed velocity: 1e-9 m/s
  EXPECT_NEAR(s.max, -kG, 1e-9);
  EXPECT_NEAR(s.min, -2 * kG, 1e-9);
  EXPECT_NEAR(s.mean, -1.5 * kG, 1e-9);
  EXPECT_NEAR(s.t_max, 1.0, 1e-9);
  // the criterion is met from t = 1 s (vz <= -9.81), not over the whole run (vz = 0 at t = 0)
  for (const SummaryItem& i : sim->summaryItems(out.events()))
    if (i.section == "criteria" && i.subject == "falling" && i.key == "met") EXPECT_EQ(i.text, "yes");
  std::filesystem::remove_all(file.parent_path());
}

TEST(Statics, StatisticsFromMustLieInsideTheRun) {
  const auto file = writeScene("badstats", "simulation: {dt: 0.01, duration: 2, statistics_from: 3}\n");
  try {
    loadScene(file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scene.yaml:1:54: simulation.statistics_from"), std::string::npos) << e.what();
  }
}

// the built-in scenes start with residuals below 1e-6 of their weights
TEST(Statics, R1StartsAtRestWithTheJacketOnTheBarge) {
  const SceneDef def = loadScene(resolveScene("r1_lift_off"));
  ASSERT_TRUE(def.statics);
  const StaticsResult r = solveSceneStatics(def);
  expectResidualsBelow(r, 1e-6);
  EXPECT_EQ(body(r, "jacket").rests_on, "barge");
  EXPECT_NEAR(body(r, "jacket").contact_F_W.z(), 1000e3 * kG, 1e-6 * 1000e3 * kG) << "the slings are slack";
  std::printf("R1 statics: %d iterations, %d evaluations, %.3f s\n", r.iterations, r.evaluations, r.wall_time);

  // the run starts without a touch-down: no contact_start, no penetration beyond the placement
  auto sim = buildSimulation(def);
  sim->finalize();
  double min_clearance = INFINITY;
  std::vector<Event> events;
  for (int i = 0; i < 200; ++i) {
    for (Event& e : stepEvents(*sim, 1)) events.push_back(std::move(e));
    min_clearance = std::min(min_clearance, channel(*sim, "clearance.jacket.barge"));
  }
  EXPECT_EQ(countOf(events, "contact_start"), 0);
  EXPECT_GT(min_clearance, -1e-3);
  std::printf("R1 with statics: %d contact_start in 2 s, min clearance %.3g m\n", countOf(events, "contact_start"), min_clearance);

  // without it the jacket drops its 2 mm onto the deck: the start-up artefact statics removes
  auto off = buildSimulation(loadScene(resolveScene("r1_lift_off"), {"simulation.statics=off"}));
  off->finalize();
  double min_off = INFINITY;
  std::vector<Event> events_off;
  for (int i = 0; i < 200; ++i) {
    for (Event& e : stepEvents(*off, 1)) events_off.push_back(std::move(e));
    min_off = std::min(min_off, channel(*off, "clearance.jacket.barge"));
  }
  ASSERT_GE(countOf(events_off, "contact_start"), 1);
  const Event& touch = *std::find_if(events_off.begin(), events_off.end(), [](const Event& e) { return e.type == "contact_start"; });
  std::printf("R1 without statics: %d contact_start in 2 s, the first at %.3g s at %.3g m/s, min clearance %.3g m\n",
              countOf(events_off, "contact_start"), touch.t, touch.values.front().second, min_off);
}

TEST(Statics, R3StartsAtRest) {
  const StaticsResult r = solveSceneStatics(loadScene(resolveScene("r3_dual_vessel_lift")));
  expectResidualsBelow(r, 1e-6);
  // DP holds surge, sway and yaw: the mean wind and current are what it must take
  EXPECT_GT(body(r, "v1").held_F_W.norm(), 0.0);
  std::printf("R3 statics: %d iterations, %d evaluations, %.3f s\n", r.iterations, r.evaluations, r.wall_time);
}

TEST(Statics, R4StartsAtRest) {
  const StaticsResult r = solveSceneStatics(loadScene(resolveScene("r4_turbine_mating")));
  expectResidualsBelow(r, 1e-6);
  std::printf("R4 statics: %d iterations, %d evaluations, %.3f s\n", r.iterations, r.evaluations, r.wall_time);
}

}  // namespace
}  // namespace moonpool::scene
