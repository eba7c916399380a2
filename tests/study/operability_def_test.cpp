// The operability: block of a study file: defaults, every key, the seed combinations (the Gumbel
// statistic is a function given at wiring), and the errors with file:line:column, key path and
// did-you-mean.
#include "study/operability_def.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <span>

#include "engine/error.hpp"
#include "scenes/scene_tree.hpp"

using namespace moonpool;
using namespace moonpool::study;

namespace {

namespace fs = std::filesystem;

fs::path tempDir() { return fs::temp_directory_path() / ("moonpool_operability_def_" + std::to_string(getpid())); }

// the test's files go when the test program ends
const struct RemoveAtExit {
  ~RemoveAtExit() {
    std::error_code ec;
    fs::remove_all(tempDir(), ec);
  }
} kRemoveAtExit;

// the block read from a file, so that every node has its line and column
OperabilityDef read(const std::string& yaml) {
  const std::filesystem::path file = tempDir() / "study.yaml";
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << yaml;
  const scene::Node root = scene::loadTree(file);
  scene::Reader r(root, "");
  const std::optional<OperabilityDef> d = readOperability(r);
  r.finish();
  if (!d) throw Error("no operability block");
  return *d;
}

std::string errorOf(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kBase = "operability:\n  tp_s: [6, 8, 10]\n  heading_deg: [90, 180]\n  hs_range_m: [0.5, 4.0]\n";

}  // namespace

TEST(OperabilityDef, DefaultsAndTheSearchDefinition) {
  const OperabilityDef d = read(kBase);
  EXPECT_EQ(d.tp_s, (std::vector<double>{6, 8, 10}));
  EXPECT_EQ(d.heading_deg, (std::vector<double>{90, 180}));
  EXPECT_DOUBLE_EQ(d.hs_min_m, 0.5);
  EXPECT_DOUBLE_EQ(d.hs_max_m, 4.0);
  EXPECT_DOUBLE_EQ(d.tolerance_m, 0.05);
  EXPECT_EQ(d.seeds, (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(d.combine, SeedCombination::Kind::All);
  EXPECT_EQ(d.initial_levels, 5);
  EXPECT_FALSE(d.criteria);  // the scene's own
  CriterionDef slack;
  slack.name = "no_slack";
  slack.kind = CriterionKind::NoEvent;
  slack.event_type = "slack";
  CriterionDef clearance;
  clearance.name = "hull_clearance";
  clearance.kind = CriterionKind::MinClearance;
  clearance.a = "manifold";
  clearance.b = "vessel";
  clearance.limit = 1.0;
  const SearchDef s = d.searchDef({slack, clearance});
  ASSERT_EQ(s.criteria.size(), 2u);
  EXPECT_TRUE(s.criteria[0].upper);    // at most 0 slack events
  EXPECT_FALSE(s.criteria[1].upper);   // clearance at least 1 m
  EXPECT_DOUBLE_EQ(s.criteria[1].limit, 1.0);
}

TEST(OperabilityDef, EveryKey) {
  const OperabilityDef d = read(kBase +
                                "  hs_tolerance_m: 0.1\n  seeds: 4\n  initial_levels: 3\n"
                                "  combine: {statistic: percentile, percent: 90}\n"
                                "  criteria:\n    - {name: max_tension, kind: max_channel, channel: main_wire.tension, limit: 2.0e6}\n");
  EXPECT_DOUBLE_EQ(d.tolerance_m, 0.1);
  EXPECT_EQ(d.seeds, (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(d.initial_levels, 3);
  EXPECT_EQ(d.combine, SeedCombination::Kind::Statistic);
  EXPECT_EQ(d.statistic, "percentile");
  EXPECT_DOUBLE_EQ(d.percent, 90.0);
  ASSERT_TRUE(d.criteria);
  ASSERT_EQ(d.criteria->size(), 1u);
  EXPECT_EQ((*d.criteria)[0].channel, "main_wire.tension");
  const SearchDef s = d.searchDef({});
  EXPECT_EQ(s.combine.statistic_name, "percentile 90");
  const std::vector<double> v = {1.0, 2.0, 3.0};
  EXPECT_DOUBLE_EQ(s.combine.statistic(v), 2.8);  // 90th percentile, linear between 2 and 3

  EXPECT_EQ(read(kBase + "  seeds: [7, 11]\n").seeds, (std::vector<std::uint64_t>{7, 11}));
  const OperabilityDef f = read(kBase + "  combine: {fraction: 0.8}\n");
  EXPECT_EQ(f.combine, SeedCombination::Kind::Fraction);
  EXPECT_DOUBLE_EQ(f.fraction, 0.8);
  EXPECT_EQ(read(kBase + "  combine: all\n").combine, SeedCombination::Kind::All);
  const scene::Node plain = scene::parseText("base: r2b\n", {"s.yaml", 1, 1});
  scene::Reader plain_reader(plain, "");
  EXPECT_FALSE(readOperability(plain_reader));  // a study without the block
}

TEST(OperabilityDef, GumbelStatisticIsAFunctionGivenAtWiring) {
  const OperabilityDef d = read(kBase + "  combine: {statistic: gumbel_mpm}\n");
  const CriterionDef c{"max_elevation", CriterionKind::MaxChannel, "probe.elevation", "", "", "", "", 2.0, 0.0};
  EXPECT_THROW(d.searchDef({c}), Error);  // the study engine's fit is not given
  const SeedStatistic largest = [](std::span<const double> v) { return *std::max_element(v.begin(), v.end()); };
  const SearchDef s = d.searchDef({c}, largest);
  EXPECT_EQ(s.combine.statistic_name, "Gumbel most probable maximum");
  const std::vector<double> v = {1.0, 5.0, 3.0};
  EXPECT_DOUBLE_EQ(s.combine.statistic(v), 5.0);
}

TEST(OperabilityDef, ErrorsNameTheLineTheKeyAndTheNearestKey) {
  EXPECT_NE(errorOf(kBase + "  hs_tolerence_m: 0.1\n").find("study.yaml:5:3: operability.hs_tolerence_m: unknown key (did you mean 'hs_tolerance_m'?)"),
            std::string::npos)
      << errorOf(kBase + "  hs_tolerence_m: 0.1\n");
  EXPECT_NE(errorOf("operability:\n  tp_s: [8]\n  hs_range_m: [0.5, 4]\n").find("operability: needs heading_deg"),
            std::string::npos);
  EXPECT_NE(errorOf("operability:\n  tp_s: [8]\n  heading_deg: [0]\n  hs_range_m: [4, 0.5]\n").find("study.yaml:4:15: operability.hs_range_m: must be [lowest, highest]"),
            std::string::npos)
      << errorOf("operability:\n  tp_s: [8]\n  heading_deg: [0]\n  hs_range_m: [4, 0.5]\n");
  EXPECT_NE(errorOf("operability:\n  tp_s: [10, 8]\n  heading_deg: [0]\n  hs_range_m: [0.5, 4]\n").find("operability.tp_s: must be increasing"),
            std::string::npos);
  EXPECT_NE(errorOf(kBase + "  combine: most\n").find("operability.combine: expected one of all, got 'most'"), std::string::npos);
  EXPECT_NE(errorOf(kBase + "  combine: {statistic: median}\n").find("operability.combine.statistic: expected one of mean, percentile, gumbel_mpm"),
            std::string::npos);
  EXPECT_NE(errorOf(kBase + "  combine: {statistic: percentile}\n").find("needs percent"), std::string::npos);
  EXPECT_NE(errorOf(kBase + "  combine: {fraction: 1.5}\n").find("operability.combine.fraction: must be a share of the seeds in (0, 1]"),
            std::string::npos);
  EXPECT_NE(errorOf(kBase + "  combine: {fraction: 0.5, statistic: mean}\n").find("give one of"), std::string::npos);
  EXPECT_NE(errorOf(kBase + "  seeds: [1, 1]\n").find("operability.seeds: must be distinct seeds"), std::string::npos);
  EXPECT_NE(errorOf(kBase + "  seeds: 0\n").find("operability.seeds: must be a count"), std::string::npos);
  EXPECT_NE(errorOf(kBase + "  hs_tolerance_m: 5\n").find("operability.hs_tolerance_m: must be > 0 m and smaller"), std::string::npos);
  EXPECT_NE(errorOf(kBase + "  criteria: []\n").find("operability.criteria: an empty list"), std::string::npos);
  EXPECT_NE(errorOf(kBase + "  criteria:\n    - {name: t, kind: max_chanel, channel: w.tension, limit: 1}\n").find("did you mean 'max_channel'"),
            std::string::npos);
}
