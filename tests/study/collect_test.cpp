// Collection: summary values by path (channel names hold dots), criteria verdicts, and the
// statistics of a cell's seeds.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "study/collect.hpp"
#include "study/extremes.hpp"

namespace moonpool::study {
namespace {

namespace fs = std::filesystem;

fs::path summaryDir() {
  const auto dir = fs::temp_directory_path() / "moonpool_collect";
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << R"({
    "status": "completed",
    "channels": {"box.z": {"max": 2.0, "min": 0.5, "range": 1.5},
                 "box": {"z": {"max": -1.0}}},
    "mating": {"flange": {"first_impact_time_s": 560.5, "reimpact_end_time_s": null}},
    "criteria": {"stays_up": {"met": "yes"}, "tension": {"met": "no"}},
    "video": {"video.mp4": {"status": "written"}}
  })";
  return dir;
}

TEST(Collect, ValuesByPathWithDottedKeys) {
  const fs::path dir = summaryDir();
  // the longest key that matches wins: "box.z" the channel, not "box" then "z"
  EXPECT_EQ(*metricAt(dir / "summary.json", "channels.box.z.max").value, 2.0);
  EXPECT_EQ(*metricAt(dir / "summary.json", "mating.flange.first_impact_time_s").value, 560.5);
  EXPECT_EQ(metricAt(dir / "summary.json", "video.video.mp4.status").text, "written");
  EXPECT_FALSE(metricAt(dir / "summary.json", "mating.flange.reimpact_end_time_s").value);
  EXPECT_EQ(metricAt(dir / "summary.json", "mating.flange.reimpact_end_time_s").text, "not a number");
  EXPECT_EQ(metricAt(dir / "summary.json", "channels.box.zz.max").text, "no such path");
  EXPECT_EQ(metricAt(dir / "summary.json", "channels.box.z").text, "not a single value");
}

TEST(Collect, MetricsScaleAndCriteria) {
  const auto m = collectMetrics(summaryDir(), {{"range_cm", "channels.box.z.range", 100.0}}, true);
  EXPECT_EQ(*m.at("range_cm").value, 150.0);
  EXPECT_EQ(*m.at("criteria.stays_up").value, 1.0);
  EXPECT_EQ(*m.at("criteria.tension").value, 0.0);
  EXPECT_EQ(m.size(), 3u);
  EXPECT_EQ(collectMetrics(summaryDir(), {}, false).size(), 0u);
}

TEST(Collect, StatisticsOfTheSeeds) {
  const CellStats s = cellStats({1.0, 2.0, 6.0});
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.mean, 3.0);
  EXPECT_EQ(s.max, 6.0);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(7.0));  // sample standard deviation: (4 + 1 + 9) / 2
  EXPECT_EQ(s.mpm, fitGumbel({1.0, 2.0, 6.0}).location);
  EXPECT_TRUE(std::isnan(cellStats({}).mean));
}

TEST(Collect, AggregateByCellOverCompletedCasesOnly) {
  std::vector<CaseDef> cases(4);
  std::vector<CaseResult> results(4);
  for (int i = 0; i < 4; ++i) {
    cases[i].id = "c" + std::to_string(i);
    cases[i].cell = i < 2 ? "hs=1" : "hs=2";
    cases[i].params = {{"hs", i < 2 ? "1" : "2"}};
    results[i] = {cases[i].id, i == 3 ? "failed" : "completed", "", 0, 0.0, 0.0, {{"m", {10.0 * i, ""}}}};
  }
  const auto cells = aggregate(cases, results);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].metrics.at("m").count, 2);
  EXPECT_EQ(cells[0].metrics.at("m").mean, 5.0);
  EXPECT_EQ(cells[1].metrics.at("m").count, 1);  // the failed case does not count
  EXPECT_EQ(cells[1].metrics.at("m").max, 20.0);
}

}  // namespace
}  // namespace moonpool::study
