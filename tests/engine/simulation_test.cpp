// The Simulation loop: weight, force models through accumulators, outputs on disk, the health
// check, and determinism of whole runs.

#include "engine/simulation.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/error.hpp"
#include "scenes/scene.hpp"

namespace moonpool {
namespace {

std::filesystem::path tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("moonpool_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path writeScene(const std::filesystem::path& dir, const std::string& text) {
  const auto f = dir / "scene.yaml";
  std::ofstream(f) << text;
  return f;
}

const char* kDropScene = R"(
name: drop
simulation: {dt: 0.01, duration: 3, seed: 7}
output: {interval: 0.05}
bodies:
  - name: deck
    kind: static
    shapes: [{type: box, size: [20, 20, 2], position: [0, 0, -1]}]
  - name: crate
    mass: 800
    shapes: [{type: box, size: [1, 1, 1]}]
    position: [0, 0, 2]
    rpy: [0.3, 0.2, 0.1]
  - name: ball
    mass: 50
    shapes: [{type: sphere, radius: 0.4}]
    position: [2, 0, 3]
    velocity: [-1, 0, 0]
)";

// injects a NaN force on one body from time t_bad on
class NanInjector : public ForceModel {
 public:
  explicit NanInjector(double t_bad) : t_bad_(t_bad) {}
  std::vector<std::string> sources() const override { return {"injected"}; }
  void compute(const StepContext& ctx, std::span<ForceAccumulator> out) override {
    if (ctx.t >= t_bad_) out[0].add(1, Wrench{Vec3(0, 0, std::numeric_limits<double>::quiet_NaN()), Vec3::Zero()});
  }

 private:
  double t_bad_;
};

TEST(Simulation, HealthCheckStopsOnNanAndKeepsTheSeries) {
  const auto dir = tempDir("nan");
  const auto def = scene::loadScene(writeScene(dir, kDropScene));
  auto sim = scene::buildSimulation(def);
  sim->addModel(std::make_unique<NanInjector>(1.0));
  sim->finalize();
  RunOutput out(dir / "run", RunInfo{"drop", "", "", 7, 0.01, 3, 0.05}, sim->channels().all());
  const RunStatus s = sim->run(&out);
  EXPECT_EQ(s.state, "stopped");
  // the message names the body, the force source and the time
  EXPECT_NE(s.reason.find("crate"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("injected"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("t = 1 s"), std::string::npos) << s.reason;
  // rows up to 0.95 s are on disk (20 rows of 0.05 s before 1 s) and the summary says stopped
  std::istringstream csv(slurp(dir / "run" / "timeseries.csv"));
  std::string line, last;
  int rows = -1;
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 20);
  EXPECT_EQ(last.substr(0, last.find(',')), "0.95");
  const std::string summary = slurp(dir / "run" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"stopped\""), std::string::npos);
  EXPECT_NE(summary.find("injected"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Simulation, SummaryGivesEachChannelsRange) {
  const auto dir = tempDir("range");
  const auto def = scene::loadScene(writeScene(dir, kDropScene));
  auto sim = scene::buildSimulation(def);
  sim->finalize();
  RunOutput out(dir / "run", RunInfo{"drop", "", "", 7, 0.01, 3, 0.05}, sim->channels().all());
  ASSERT_EQ(sim->run(&out).state, "completed");
  const auto summary = nlohmann::json::parse(slurp(dir / "run" / "summary.json"));
  const auto& z = summary.at("channels").at("ball.z");
  EXPECT_EQ(z.at("range").get<double>(), z.at("max").get<double>() - z.at("min").get<double>());
  // the ball falls from 3 m onto the deck, its centre coming to rest a radius (0.4 m) up; the
  // contact margin (0.01 m) and the settling take a few millimetres either way
  EXPECT_NEAR(z.at("range").get<double>(), 3.0 - 0.4, 0.02);
  std::filesystem::remove_all(dir);
}

TEST(Simulation, HealthCheckNamesARunawayBody) {
  const auto dir = tempDir("runaway");
  const auto def = scene::loadScene(writeScene(dir, kDropScene), {"simulation.health.max_speed=5"});
  auto sim = scene::buildSimulation(def);
  sim->finalize();
  const RunStatus s = sim->run(nullptr);
  // the ball starts 3 m up: it passes 5 m/s falling before it lands
  EXPECT_EQ(s.state, "stopped");
  EXPECT_NE(s.reason.find("'ball'"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("weight"), std::string::npos) << s.reason;
  std::filesystem::remove_all(dir);
}

TEST(Simulation, WeightIsItsOwnChannel) {
  const auto dir = tempDir("weight");
  const auto def = scene::loadScene(writeScene(dir, kDropScene));
  auto sim = scene::buildSimulation(def);
  sim->finalize();
  sim->step();
  const BodyId crate = sim->world().find("crate");
  EXPECT_DOUBLE_EQ(sim->wrench("weight", crate).F_W.z(), -800 * 9.81);
  EXPECT_TRUE(sim->channels().contains("crate.weight.fz"));
  EXPECT_TRUE(sim->channels().contains("crate.contact.fz"));
  std::filesystem::remove_all(dir);
}

TEST(Simulation, SameSceneSameSeedSameFiles) {
  const auto dir = tempDir("determinism");
  const auto file = writeScene(dir, kDropScene);
  std::string csv[2], summary[2];
  for (int k = 0; k < 2; ++k) {
    const auto def = scene::loadScene(file);
    auto sim = scene::buildSimulation(def);
    sim->finalize();
    const auto run = dir / ("run" + std::to_string(k));
    {
      RunOutput out(run, RunInfo{def.name, "", def.sha256, def.seed, 0.01, 3, 0.05}, sim->channels().all());
      EXPECT_EQ(sim->run(&out).state, "completed");
    }
    csv[k] = slurp(run / "timeseries.csv");
    summary[k] = slurp(run / "summary.json");
    // only the wall-clock block may differ
    summary[k] = summary[k].substr(0, summary[k].find("\"performance\""));
  }
  EXPECT_GT(csv[0].size(), 1000u);
  EXPECT_EQ(csv[0], csv[1]);
  EXPECT_EQ(summary[0], summary[1]);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace moonpool
