// The study's generated references: the study reader's keys as the KeyLog records them, the
// layout of the results files as the writer writes them, and every committed page of docs/
// against the code.

#include "study/reference.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>

#include "../support/temp_files.hpp"

namespace moonpool::study {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(MOONPOOL_TEST_DATA) / "study";

TEST(StudyReference, TheStudyKeysAreRecordedByPatternWithoutTheStudysOwnNames) {
  test::TempFiles files("study_reference_keys");
  const fs::path scene = kData / "tiny_drop.yaml";
  const fs::path f = files.write("s.yaml", "scene: " + scene.string() + R"(
axes:
  - {name: hs, values: [1, 2]}
  - zip:
      - {name: speed, range: {from: 0.1, to: 0.2, step: 0.1}}
      - {name: ws, columns: {start: ""}, rows: {A: [1], B: [2]}}
seeds: {first: 3, count: 2}
collect:
  top_z: channels.box.z.max
  pendulum_deg: {path: channels.box.roll.max, scale: 57.3}
tables:
  - {name: top, rows: hs, columns: statistic}
published:
  - {metric: top_z, cell: {hs: 1}, value: 1.5}
)");
  const scene::Recorded keys = recordStudyKeys({f});
  for (const char* k : {"scene", "axes", "axes.<name>.values", "axes.<name>.zip.<name>.range.step",
                        "axes.<name>.zip.<name>.rows", "seeds.count", "collect", "collect.<metric>.path",
                        "collect.<metric>.scale", "tables.<name>.rows", "published.<i>.value", "keep_timeseries"})
    EXPECT_TRUE(keys.count(k)) << k;
  EXPECT_EQ(keys.at("tables.<name>.statistic").defaults, std::set<std::string>{"mean"});
  EXPECT_EQ(keys.at("seeds.first").types, std::set<std::string>{"integer"});
  for (const auto& [k, v] : keys) {
    EXPECT_EQ(k.find("pendulum"), std::string::npos) << k;
    EXPECT_EQ(k.find(".0."), std::string::npos) << k;
  }
}

TEST(StudyReference, TheOperabilityBlockIsRecordedByItsOwnReader) {
  test::TempFiles files("study_reference_operability");
  const fs::path f = files.write("o.yaml", R"(operability:
  tp_s: [8, 10]
  heading_deg: [0]
  hs_range_m: [0.5, 2]
  combine: {statistic: percentile, percent: 90}
  criteria: [{name: wire, kind: max_channel, channel: main_wire.tension, limit: 1e6}]
)");
  const scene::Recorded keys = recordStudyKeys({f});
  for (const char* k : {"operability", "operability.tp_s", "operability.combine.percent", "operability.hs_tolerance_m",
                        "operability.criteria.<name>.channel"})
    EXPECT_TRUE(keys.count(k)) << k;
  // not a study: the study reader's own keys are not asked
  EXPECT_FALSE(keys.count("scene"));
}

TEST(StudyReference, TheResultsFilesAreRecordedTableByTableAndColumnByColumn) {
  const fs::path work = fs::temp_directory_path() / ("moonpool_study_reference_outputs_" + std::to_string(::getpid()));
  // tiny: axes height and mass, derived weight, metrics top_z and bottom_z, table bottom by mass
  const scene::Recorded fields = recordStudyOutputs({kData / "tiny.study.yaml"}, work);
  fs::remove_all(work);
  for (const char* k : {"study.sqlite/study.key", "study.sqlite/cases.id", "study.sqlite/cases.<param>",
                        "study.sqlite/metrics.case_id", "study.sqlite/aggregates.statistic", "results.csv/id",
                        "results.csv/<param>", "results.csv/<metric>", "results.csv/criteria.<name>",
                        "tables/<table>.csv/<rows>", "tables/<table>.csv/<column>", "tables/cells.csv/mpm"})
    EXPECT_TRUE(fields.count(k)) << k;
  EXPECT_EQ(fields.at("study.sqlite/cases.seed").types, std::set<std::string>{"whole number"});
  EXPECT_EQ(fields.at("study.sqlite/metrics.value").types, std::set<std::string>{"number"});
  // the study's own names never leak into the fields
  for (const auto& [k, v] : fields)
    for (const char* name : {"height", "mass", "weight", "top_z", "bottom"}) EXPECT_EQ(k.find(name), std::string::npos) << k;
}

// The committed pages: every key the scene and study readers accept (over the built-in scenes and
// studies and the coverage files of docs/src/) documented, every documented key accepted, the
// same for the fields of summary.json and the study's results files, and the pages exactly what
// `./moonpool docs` writes now.
TEST(StudyReference, TheDocsPagesMatchTheCode) {
  const fs::path cache = fs::temp_directory_path() / ("moonpool_study_reference_cache_" + std::to_string(::getpid()));
  setenv("MOONPOOL_CACHE", cache.c_str(), 1);  // the coverage scenes' panel solves
  const auto problems = writeReferences(fs::path(MOONPOOL_SOURCE_DIR) / "docs", true);
  unsetenv("MOONPOOL_CACHE");
  fs::remove_all(cache);
  for (const std::string& p : problems) ADD_FAILURE() << p;
}

}  // namespace
}  // namespace moonpool::study
