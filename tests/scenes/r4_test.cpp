// R4 (seed 002): the turbine assembly lowered from the catamaran on DP onto the moored spar, in
// calm water, as the scene has it (WS1: 0.01 m/s from 200 s to 1800 s, 2100 s in all; calm water
// runs at about 240 times real time, 9 s each), once with each DP gain set of Table 4.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "scenes/catalog.hpp"
#include "scenes/mating.hpp"
#include "scenes/scene.hpp"
#include "station/catenary.hpp"

namespace moonpool::scene {
namespace {

// the window at rest after the winch stopped (at 1800 s), over which means are taken [s]
constexpr double kRestFrom = 1900.0;

const std::vector<std::string> kSoftGains = {"dynamic_positioning.0.gains.surge.p=39478",
                                             "dynamic_positioning.0.gains.surge.d=8.8e5"};

struct LoweringRun {
  SceneDef def;
  std::map<std::string, std::vector<double>> series;  // sampled every 0.5 s
  std::vector<double> t;
  std::map<std::string, double> mating;  // summary section "mating"
  double wall = 0.0;                     // [s]

  double at(const std::string& channel, double time) const {
    const auto& s = series.at(channel);
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= time - 1e-9) return s[i];
    return s.back();
  }
  double mean(const std::string& channel, double from) const {
    const auto& s = series.at(channel);
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= from) {
        sum += s[i];
        ++n;
      }
    return sum / n;
  }
};

LoweringRun runScene(const std::vector<std::string>& extra) {
  LoweringRun run;
  run.def = loadScene(resolveScene("r4_turbine_mating"), extra);
  auto sim = buildSimulation(run.def);
  sim->finalize();
  const std::vector<std::string> names = {"spar.z",          "spar.x",         "spar.pitch",
                                          "spar.waterplane_area", "spar.mooring.fz", "catamaran.x",
                                          "main_wire.tension", "flange.contact_force"};
  std::vector<std::function<double()>> reads;
  for (const std::string& n : names) {
    std::function<double()> read;
    for (const Channel& c : sim->channels().all())
      if (c.name == n) read = c.read;
    if (!read) throw Error("no channel " + n);
    reads.push_back(read);
  }
  // the step the simulation runs at (a whole fraction of the scene's when the lines need it)
  const double dt = sim->settings().dt;
  const long steps = std::lround(run.def.simulation.duration / dt);
  const long every = std::lround(0.5 / dt);
  std::vector<Event> events;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i <= steps; ++i) {
    if (i % every == 0) {
      run.t.push_back(sim->time());
      for (std::size_t k = 0; k < names.size(); ++k) run.series[names[k]].push_back(reads[k]());
    }
    if (i == steps) break;
    sim->step();
    for (Event& e : sim->takeEvents()) events.push_back(std::move(e));
  }
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const SummaryItem& it : sim->summaryItems(events))
    if (it.section == "mating") run.mating[it.key] = it.value;
  return run;
}

const LoweringRun& stiff() {
  static const LoweringRun run = runScene({});
  return run;
}
const LoweringRun& soft() {
  static const LoweringRun run = runScene(kSoftGains);
  return run;
}

const BodyDef& body(const SceneDef& def, const std::string& name) {
  for (const BodyDef& b : def.bodies)
    if (b.name == name) return b;
  throw Error("no body " + name);
}

const crane::ActionDef& action(const SceneDef& def, const std::string& name) {
  for (const crane::ActionDef& a : def.operation)
    if (a.name == name) return a;
  throw Error("no action " + name);
}

TEST(R4, MatingKeyReadsFromTheScene) {
  const Node root = loadTree(resolveScene("r4_turbine_mating"));
  Reader r(root, "");
  Reader m = r.map("mating");
  const crane::MatingDef d = readMating(m);
  EXPECT_EQ(d.name, "flange");
  EXPECT_EQ(d.body_a, "turbine");
  EXPECT_EQ(d.body_b, "spar");
  EXPECT_EQ(d.contact_channels.size(), 2u);
  EXPECT_EQ(d.paid_out_channel, "main_wire.paid_out");
  EXPECT_DOUBLE_EQ(d.p_BM.z(), 21.15);
}

TEST(R4, MatingKeyErrorsNameTheKey) {
  const Node root = parseText("mating: {body_a: turbine, body_b: spar, contact_chanels: [b.force]}\n",
                              Origin{"r4.yaml", 1, 1});
  Reader r(root, "");
  Reader m = r.map("mating");
  try {
    readMating(m);
    FAIL() << "a misspelt key must be refused";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("mating.contact_chanels"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'contact_channels'"), std::string::npos) << msg;
  }
  const Node empty = parseText("mating: {body_a: turbine, body_b: spar}\n", Origin{"r4.yaml", 1, 1});
  Reader r2(empty, "");
  Reader m2 = r2.map("mating");
  EXPECT_THROW(readMating(m2), Error);
}

// The spar takes the whole weight: it sinks by the added downward load over rho g A_wp. The
// load is the turbine's weight (the slings go slack, the hook stays on the wire) plus the change
// of the lines' pull on the keel; A_wp is the mesh's own waterplane (the channel).
TEST(R4, CalmWaterSparDraftGrowsByThePayloadWeightOverRhoGAwp) {
  const LoweringRun& run = stiff();
  const SceneDef& def = run.def;
  const double rho = def.ocean->water.density, g = def.simulation.gravity;
  const double m = body(def, "turbine").mass;
  const double m_hook = body(def, "hook").mass;
  const double t0 = *action(def, "lower").at;
  const double dz = run.mean("spar.z", kRestFrom) - run.at("spar.z", t0);
  const double dF_mooring = run.mean("spar.mooring.fz", kRestFrom) - run.at("spar.mooring.fz", t0);
  const double A = run.mean("spar.waterplane_area", kRestFrom);
  const double expected = -(m * g - dF_mooring) / (rho * g * A);
  std::printf("spar sinkage %.4f m, expected %.4f m (m / (rho A) alone %.4f m; study 8.4 m), A_wp %.2f m^2, "
              "mooring change %.0f N, wall %.1f s\n",
              -dz, -expected, m / (rho * A), A, dF_mooring, run.wall);
  // 0.5 %: the slow heave-pitch oscillation the load transfer leaves, averaged over 200 s
  EXPECT_NEAR(dz, expected, 0.005 * std::abs(expected));
  // the whole weight on the bumpers, only the hook on the wire; 1 %: the same oscillation
  EXPECT_NEAR(run.mean("flange.contact_force", kRestFrom), m * g, 0.01 * m * g);
  EXPECT_NEAR(run.mean("main_wire.tension", kRestFrom), m_hook * g, 0.01 * m_hook * g);
}

// Before the contact the vessel is at rest, so the bumpers meet when the wire has paid out the
// gap between the flange and the spar top less the bumper radius; the winch reaches its speed
// after v / a, which delays the contact by v / (2 a).
TEST(R4, CalmWaterFirstImpactWhenTheGeometryPredicts) {
  const LoweringRun& run = stiff();
  const SceneDef& def = run.def;
  const double gap = (body(def, "turbine").X_WB * def.mating->p_AM).z() - (body(def, "spar").X_WB * def.mating->p_BM).z();
  const double radius = def.couplings->bumpers.front().radius;
  const double a = def.lifting->wires.front().winch.acceleration;
  const double t0 = *action(def, "lower").at, v = action(def, "lower").amount;
  const double t_pred = t0 + v / (2.0 * a) + (gap - radius) / v;
  std::printf("first impact %.2f s (predicted %.2f s), paid out %.4f m (gap less radius %.4f m), impacts %.0f, "
              "re-impacts end %.2f s\n",
              run.mating.at("first_impact_time_s"), t_pred, run.mating.at("paid_out_at_first_impact_m"), gap - radius,
              run.mating.at("impacts"), run.mating.at("reimpact_end_time_s"));
  // 1 s = 1 cm of wire at 0.01 m/s: the hook and turbine bounce on the wire as the winch starts
  EXPECT_NEAR(run.mating.at("first_impact_time_s"), t_pred, 1.0);
  EXPECT_NEAR(run.mating.at("paid_out_at_first_impact_m"), gap - radius, 0.01);
}

// Horizontal mooring stiffness of the three lines for a keel offset along x [N/m], from the
// elastic catenary at the spar's depth z (central difference of the lines' x force).
double mooringStiffnessX(const SceneDef& def, double z_spar) {
  auto fx = [&](double dx) {
    double sum = 0.0;
    for (const station::MooringLineDef& l : def.mooring->lines) {
      const Vec3 p_F = l.p_BF + Vec3(dx, 0.0, z_spar);
      const Vec3 r = p_F - l.p_A;
      const double h = std::hypot(r.x(), r.y());
      station::CatenaryLine line;
      line.length = *l.length;
      line.w = l.w;
      line.EA = l.EA;
      const station::CatenarySolution s = station::solveCatenary(line, h, r.z());
      sum += -s.H * r.x() / h;
    }
    return sum;
  };
  const double d = 0.01;
  return -(fx(d) - fx(-d)) / (2.0 * d);
}

// The load transfer tilts the vessel (its stern rises) and with it, through the docking cones and
// the gripper, the turbine and the spar. In calm water the only horizontal forces from outside are
// the DP's and the mooring's, so at rest P x_v = -K x_keel: the vessel settles off its setpoint
// by x_v = K d / (P + K), d the offset of the keel from the vessel's origin that the tilts give.
// The tilts are the same for both gain sets, so the softer gains move it further, by
// (P_stiff + K) / (P_soft + K).
TEST(R4, CalmWaterVesselMovesMoreWithTheSofterDpGains) {
  const LoweringRun& a = stiff();
  const LoweringRun& b = soft();
  const double x0 = body(a.def, "catamaran").X_WB.translation().x();
  const double move_stiff = a.mean("catamaran.x", kRestFrom) - x0;
  const double move_soft = b.mean("catamaran.x", kRestFrom) - x0;
  const double K = mooringStiffnessX(a.def, a.mean("spar.z", kRestFrom));
  const double p_stiff = a.def.positioning.front().surge.p, p_soft = b.def.positioning.front().surge.p;
  const double ratio = (p_stiff + K) / (p_soft + K);
  std::printf("vessel offset at rest: stiff %.3f m, soft %.3f m, ratio %.3f (predicted %.3f, K = %.0f N/m); "
              "walls %.1f s, %.1f s\n",
              move_stiff, move_soft, move_soft / move_stiff, ratio, K, a.wall, b.wall);
  // it does move: 5 cm is well above the +-1 mm it holds before the lowering
  EXPECT_GT(std::abs(move_stiff), 0.05);
  EXPECT_GT(std::abs(move_soft), std::abs(move_stiff));
  // 10 %: the slow DP-spar oscillation (140 s period with the soft gains, +-0.05 m) left in the
  // 200 s means
  EXPECT_NEAR(move_soft / move_stiff, ratio, 0.1 * ratio);
}

}  // namespace
}  // namespace moonpool::scene
