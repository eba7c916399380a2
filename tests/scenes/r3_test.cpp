// R3 (seed 001): two heavy-lift vessels on DP carrying a 30,000 t topside on eight lifting arms,
// the built-in scene r3_dual_vessel_lift run headless through the real scene loader and
// Simulation, shortened with --set overrides: the statics of the arms at rest, the Table 3 sea
// state, and the study's Tables 9-11 beside what this model gives.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <unistd.h>

#include "engine/results.hpp"
#include "scenes/catalog.hpp"
#include "scenes/scene.hpp"

namespace moonpool::scene {
namespace {

constexpr double kG = 9.81;
constexpr double kDeg = std::numbers::pi / 180.0;
const double kTopsideWeight = 30000e3 * kG;  // [N]
const std::string kScene = "r3_dual_vessel_lift";
// calm water: no waves, no wind, no current (the loads' keys need the wind and current to exist)
const std::string kCalm =
    "environment={water: {density: 1025, depth: 100}, wind: {speed: 0}, current: {speed: 0}}";

// one run: its status, summary items and channel traces at every step
struct SceneRun {
  RunStatus status;
  std::vector<SummaryItem> items;
  std::vector<double> t;
  std::map<std::string, std::vector<double>> trace;

  double value(const std::string& section, const std::string& subject, const std::string& key) const {
    for (const auto& i : items)
      if (i.section == section && i.subject == subject && i.key == key) return i.value;
    return std::nan("");
  }
  std::string text(const std::string& section, const std::string& subject, const std::string& key) const {
    for (const auto& i : items)
      if (i.section == section && i.subject == subject && i.key == key) return i.text;
    return "(missing)";
  }
  double mean(const std::string& channel, double from) const {
    double s = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= from) s += trace.at(channel)[k], ++n;
    return n ? s / n : std::nan("");
  }
  double max(const std::string& channel, double from) const {
    double m = -INFINITY;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= from) m = std::max(m, trace.at(channel)[k]);
    return m;
  }
  double min(const std::string& channel, double from) const {
    double m = INFINITY;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= from) m = std::min(m, trace.at(channel)[k]);
    return m;
  }
  double range(const std::string& channel, double from) const { return max(channel, from) - min(channel, from); }
};

SceneRun runScene(std::vector<std::string> overrides, const std::vector<std::string>& traced) {
  overrides.push_back("video.enabled=false");
  const SceneDef def = loadScene(resolveScene(kScene), overrides);
  auto sim = buildSimulation(def);
  sim->finalize();
  SceneRun r;
  std::vector<std::function<double()>> readers;
  for (const auto& c : traced)
    for (const Channel& ch : sim->channels().all())
      if (ch.name == c) readers.push_back(ch.read);
  EXPECT_EQ(readers.size(), traced.size()) << "a traced channel is missing";
  sim->addObserver([&](double t, std::vector<Event>&) {
    r.t.push_back(t);
    for (std::size_t i = 0; i < readers.size(); ++i) r.trace[traced[i]].push_back(readers[i]());
  });
  const auto dir = std::filesystem::temp_directory_path() / ("moonpool_r3_" + std::to_string(::getpid()));
  {
    RunOutput out(dir, RunInfo{def.name, def.file.string(), def.sha256, def.seed, def.simulation.dt,
                               def.simulation.duration, def.simulation.output_interval},
                  sim->channels().all());
    r.status = sim->run(&out);
    r.items = sim->summaryItems(out.events());
  }
  std::filesystem::remove_all(dir);
  return r;
}

std::vector<std::string> arms() {
  std::vector<std::string> out;
  for (int i = 1; i <= 8; ++i) out.push_back("LAS" + std::to_string(i) + ".vertical_force");
  return out;
}

// a static run: calm water, and heave, roll and pitch damped at 50 % of critical on both hulls
// so the start settles within the run (the static equilibrium does not depend on damping)
std::vector<std::string> staticRun(double duration) {
  return {kCalm, "simulation.duration=" + std::to_string(duration),
          "bodies.v1.hydro.damping.fraction_of_critical=[0, 0, 0.5, 0.5, 0.5, 0]",
          "bodies.v2.hydro.damping.fraction_of_critical=[0, 0, 0.5, 0.5, 0.5, 0]"};
}

TEST(R3, AtRestTheArmsCarryTheTopsidesWeightInEqualShares) {
  const SceneRun r = runScene(staticRun(40.0), arms());
  ASSERT_EQ(r.status.state, "completed") << r.status.reason;
  double sum = 0.0;
  for (const auto& a : arms()) sum += r.mean(a, 20.0);
  // 0.1 %: the scene starts at its static equilibrium (arm tops 1.0 m above the contacts, the
  // curve's 3,750 t there, hulls at the draft of 169,500 t); what is left is the settling of
  // the hulls' hydrostatics on the mesh panels, averaged out over 20 s
  EXPECT_NEAR(sum / kTopsideWeight, 1.0, 1e-3) << "sum " << sum << " N";
  // COG over the middle of the 45 m support distance and of each row: every arm an eighth
  for (const auto& a : arms()) {
    // 0.5 %: the rows of four are statically indeterminate; symmetry alone makes them equal,
    // broken only by round-off and the panel mesh of the hulls' waterplanes
    EXPECT_NEAR(r.mean(a, 20.0) / (kTopsideWeight / 8.0), 1.0, 5e-3) << a;
  }
  RecordProperty("arm_sum", std::to_string(sum) + " N against " + std::to_string(kTopsideWeight) + " N");
}

TEST(R3, AtRestTheLoadSplitsBetweenTheVesselsByTheLeverArms) {
  // the COG moved 5 m towards v2: with no moment at the contacts the two rows share the weight
  // by the horizontal lever arms, F1 (y_c - y_1) = F2 (y_2 - y_c), in the tilted pose the
  // hulls' unequal sinkage and heel give the topside
  std::vector<std::string> o = staticRun(60.0);
  o.push_back("bodies.topside.cog=[0, 60, 18.3]");
  std::vector<std::string> traced = arms();
  traced.push_back("topside.roll");
  const SceneRun r = runScene(o, traced);
  ASSERT_EQ(r.status.state, "completed") << r.status.reason;
  double f1 = 0.0, f2 = 0.0;
  for (int i = 0; i < 8; ++i) (i < 4 ? f1 : f2) += r.mean(arms()[i], 40.0);
  // rows at y = 32.5 and 77.5 m and the COG at (60, 18.3) in the topside's y-z plane, turned by
  // its roll phi: horizontal positions y cos(phi) - z sin(phi)
  const double phi = r.mean("topside.roll", 40.0);
  const double y1 = 32.5 * std::cos(phi), y2 = 77.5 * std::cos(phi);
  const double yc = 60.0 * std::cos(phi) - 18.3 * std::sin(phi);
  const double share2 = (yc - y1) / (y2 - y1);
  // 0.5 %: the horizontal reactions of the DP-held hulls on the cones act at contact heights
  // that differ by 45 sin(phi) and make a small couple; plus the settling left after 40 s
  EXPECT_NEAR((f1 + f2) / kTopsideWeight, 1.0, 2e-3) << "sum " << f1 + f2 << " N";
  EXPECT_NEAR(f2 / (f1 + f2), share2, 5e-3) << "roll " << phi << " rad";
  // the untilted lever arms alone would give 27.5 / 45 = 0.611: the tilt must show
  RecordProperty("lever_split", "v2 row " + std::to_string(f2 / (f1 + f2)) + " of the weight, levers in the tilted pose " +
                                    std::to_string(share2) + " (untilted 0.6111), topside roll " + std::to_string(phi) +
                                    " rad");
}


// the six motions of a body, as the study's tables list them
const std::vector<std::string> kMotions = {"x", "y", "z", "roll", "pitch", "yaw"};

std::vector<std::string> motionChannels() {
  std::vector<std::string> out = arms();
  for (const std::string b : {"v1", "v2", "topside"})
    for (const auto& m : kMotions) out.push_back(b + "." + m);
  return out;
}

// one Table 3 sea state (Hs 1 m, Tp 8 s, wind 10 m/s, current 1 m/s from one direction), 150 s
// after the 20 s ramp, with 40 wave components (the scene has 80) to keep the test short
SceneRun table3(int heading_deg) {
  const std::string h = std::to_string(heading_deg);
  return runScene({"simulation.duration=170", "environment.waves.components=40", "environment.waves.heading_deg=" + h,
                   "environment.wind.heading_deg=" + h, "environment.current.heading_deg=" + h},
                  motionChannels());
}

std::string figures(const SceneRun& r, double from) {
  std::string out;
  for (const std::string b : {"v1", "v2", "topside"})
    for (const auto& m : kMotions) {
      const bool angle = m == "roll" || m == "pitch" || m == "yaw";
      const double scale = angle ? 1.0 / kDeg : 1.0;
      out += b + "." + m + " [" + (angle ? "deg" : "m") + "] " + std::to_string(r.min(b + "." + m, from) * scale) +
             ".." + std::to_string(r.max(b + "." + m, from) * scale) + "; ";
    }
  return out;
}

TEST(R3, Table3BeamSeaMotionsAreBoundedAndTheDpHoldsBothVessels) {
  const SceneRun r = table3(90);
  ASSERT_EQ(r.status.state, "completed") << r.status.reason;
  const double from = 20.0;
  for (const std::string v : {"v1", "v2"}) {
    // 3 m: the 1 m/s beam current pushes each hull with about 1e6 N, which the sway gain
    // (5.8e5 N/m) holds at 1.7 m until the integral takes it over
    EXPECT_LT(r.value("dynamic_positioning", v, "max_position_error_m"), 3.0) << v;
  }
  for (const std::string b : {"v1", "v2", "topside"}) {
    // 2 deg: in Hs 1 m the study's largest roll (module, 90 deg) is 0.56 deg; four times that
    // would mean the roll resonance (about 11 s) were hit by waves of 8 s
    EXPECT_LT(std::max(std::abs(r.min(b + ".roll", from)), r.max(b + ".roll", from)), 2.0 * kDeg) << b;
  }
  // the module follows the hulls: its heave stays within Hs = 1 m of its rest height
  EXPECT_LT(std::max(33.3105 - r.min("topside.z", from), r.max("topside.z", from) - 33.3105), 1.0);
  for (const auto& a : arms()) {
    // every arm keeps its load and stays inside its compensation stroke (6.4e7 N at 1 m)
    EXPECT_GT(r.min(a, from), 0.0) << a;
    EXPECT_LT(r.max(a, from), 6.4e7) << a;
  }
  EXPECT_EQ(r.text("criteria", "hulls_apart", "met"), "yes");
  RecordProperty("motions_90deg", figures(r, from));
}

TEST(R3, Table3At165DegBesideTheStudysTables9To11) {
  // seed 001 at 165 deg (averages of five one-hour seeds): vessel 1 (Table 9) heave range
  // 0.100 m, roll 0.090 deg, pitch 0.328 deg; module (Table 10) heave 0.112 m, roll 0.162 deg,
  // pitch 0.170 deg; LAS4 (Table 11) mean 3,522 t, range 829 t. Here: 150 s of one seed with
  // the panel method's coupled database and assumed damping, so only the order of magnitude can
  // agree
  const SceneRun r = table3(165);
  ASSERT_EQ(r.status.state, "completed") << r.status.reason;
  const double from = 20.0;
  struct Row {
    std::string channel;
    double study, scale;
  };
  const std::vector<Row> rows = {{"v1.z", 0.100, 1.0},         {"v1.roll", 0.090, kDeg},   {"v1.pitch", 0.328, kDeg},
                                 {"topside.z", 0.112, 1.0},    {"topside.roll", 0.162, kDeg},
                                 {"topside.pitch", 0.170, kDeg}};
  // a range grows with the record like the expected largest of N wave cycles, sqrt(2 ln N):
  // carry the 150 s measured (N ~ 24 zero crossings at Tz = Tp / 1.28) over to the study's hour
  const double tz = 8.0 / 1.28, to_hour = std::sqrt(std::log(3600.0 / tz) / std::log(150.0 / tz));
  std::string text;
  for (const Row& row : rows) {
    const double ours = r.range(row.channel, from) / row.scale * to_hour;
    // a factor of 3 either way: the study's motions come from a coupled panel model with gap
    // damping and second-order loads, these from Froude-Krylov on the meshes with assumed
    // damping; a larger difference would be a modelling error, not a missing refinement
    EXPECT_GT(ours, row.study / 3.0) << row.channel;
    EXPECT_LT(ours, row.study * 3.0) << row.channel;
    text += row.channel + " range " + std::to_string(ours) + " over an hour (study " + std::to_string(row.study) + "); ";
  }
  const double mean4 = r.mean("LAS4.vertical_force", from) / (1e3 * kG);
  const double range4 = r.range("LAS4.vertical_force", from) / (1e3 * kG);
  // 10 %: the mean arm load is the static share, 3,750 t here; the study's 3,522 t (6 % less)
  // leaves 1,800 t of its topside to something Table 11 does not show
  EXPECT_NEAR(mean4, 3522.3, 352.0);
  text += "LAS4 mean " + std::to_string(mean4) + " t (study 3522.3), range " + std::to_string(range4) +
          " t (study 828.8)";
  std::printf("%s\n", text.c_str());
  RecordProperty("study_165deg", text);
  RecordProperty("motions_165deg", figures(r, from));
}

}  // namespace
}  // namespace moonpool::scene
