// The operability search as study cases, without running them: the cases' ids are the study
// engine's (a plain study of the same scene and keys has the same ids, whatever the order of its
// axes), the block's own criteria replace the scene's in every case, the Gumbel most probable
// maximum is the study engine's fit, and a study without a block or without criteria is refused.
// The search run through the command end to end is tests/cli/operability_test.cpp.
#include "study/operability_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "../support/temp_files.hpp"
#include "engine/error.hpp"
#include "scenes/scene.hpp"
#include "study/extremes.hpp"

using namespace moonpool;
using namespace moonpool::study;

namespace {

namespace fs = std::filesystem;
const fs::path kProbe = fs::path(MOONPOOL_TEST_DATA) / "study" / "wave_probe.yaml";
const test::TempFiles kFiles("operability_run");

StudyDef study(const std::string& name, const std::string& body) {
  return loadStudy(kFiles.write(name, "scene: " + kProbe.string() + "\n" + body));
}

const std::string kBlock =
    "operability:\n  tp_s: [6, 8]\n  heading_deg: [90]\n  hs_range_m: [0.5, 4.0]\n  seeds: 2\n";

TEST(OperabilityRun, CasesShareTheStudyEnginesIds) {
  const OperabilityStudy s = prepareOperability(study("op.yaml", kBlock));
  OperabilitySearch search(s.search);
  const std::vector<SearchCase> round = search.nextRound();
  const std::vector<CaseDef> cases = roundCases(s, round);
  ASSERT_EQ(cases.size(), round.size());
  // a plain study of the same scene over the same keys, its axes in another order
  const StudyDef plain = study("plain.yaml",
                               "axes:\n"
                               "  - {name: heading, key: environment.waves.heading_deg, values: [90]}\n"
                               "  - {name: hs, key: environment.waves.hs, values: [0.5, 1.4, 4]}\n"
                               "  - {name: tp, key: environment.waves.tp, values: [6, 8]}\n"
                               "seeds: [1, 2]\n");
  const std::vector<CaseDef> expanded = expandCases(plain);
  ASSERT_EQ(expanded.size(), 12u);
  int shared = 0;
  for (const CaseDef& e : expanded)
    shared += std::count_if(cases.begin(), cases.end(), [&](const CaseDef& c) { return c.id == e.id; });
  // the ladder's levels 0.5, 1.4 and 4 m of both periods, two seeds each
  EXPECT_EQ(shared, 12);
  // every case of the round is a distinct scene and seed
  std::vector<std::string> ids;
  for (const CaseDef& c : cases) ids.push_back(c.id);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::unique(ids.begin(), ids.end()), ids.end());
  EXPECT_EQ(cases.front().cell, "tp_s=6 heading_deg=90 hs_m=0.5 sea=Tp 6 s, heading 90 deg");
}

TEST(OperabilityRun, BlockCriteriaReplaceTheScenes) {
  const OperabilityStudy s = prepareOperability(study(
      "crit.yaml", kBlock + "  criteria:\n    - {name: calm, kind: max_channel, channel: probe.elevation, limit: 0.25}\n"));
  ASSERT_EQ(s.search.criteria.size(), 1u);
  EXPECT_EQ(s.search.criteria[0].name, "calm");
  EXPECT_DOUBLE_EQ(s.search.criteria[0].limit, 0.25);
  OperabilitySearch search(s.search);
  const CaseDef c = roundCases(s, search.nextRound()).front();
  // the case's own scene evaluates the block's criterion, not the scene's
  const scene::SceneDef scene = scene::loadScene(c.scene, c.overrides, c.seed);
  ASSERT_EQ(scene.criteria.size(), 1u);
  EXPECT_EQ(scene.criteria[0].name, "calm");
  EXPECT_DOUBLE_EQ(scene.criteria[0].limit, 0.25);
  // the worst value of each criterion is collected with the case
  EXPECT_EQ(s.def.metrics.back().path, "criteria.calm.worst_value");
}

TEST(OperabilityRun, GumbelStatisticIsTheStudyEnginesFit) {
  const std::vector<double> maxima = {1.0, 1.3, 0.9, 1.6, 1.1};
  EXPECT_DOUBLE_EQ(gumbelMpmStatistic()(maxima), fitGumbel(maxima).location);
  const OperabilityStudy s =
      prepareOperability(study("gumbel.yaml", kBlock + "  combine: {statistic: gumbel_mpm}\n"));
  EXPECT_EQ(s.search.combine.kind, SeedCombination::Kind::Statistic);
  EXPECT_EQ(s.search.combine.statistic_name, "Gumbel most probable maximum");
  EXPECT_DOUBLE_EQ(s.search.combine.statistic(maxima), fitGumbel(maxima).location);
}

TEST(OperabilityRun, RefusesAStudyWithoutBlockOrCriteria) {
  try {
    prepareOperability(study("none.yaml", "seeds: [1]\n"));
    FAIL() << "a study without an operability block was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no operability: block"), std::string::npos) << e.what();
  }
  try {
    prepareOperability(study("nocrit.yaml", "set: {criteria: []}\n" + kBlock));
    FAIL() << "a scene without criteria was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no criteria"), std::string::npos) << e.what();
  }
}

}  // namespace
