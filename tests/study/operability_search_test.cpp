// The operability search against evaluators with known limits: a criterion that scales exactly
// with Hs (closed-form Hs_max), one that never fails, one that always fails, a non-monotonic one,
// a minimum criterion, the seed combinations, a case that does not run; and the case count
// against a full grid at the same tolerance.
#include "study/operability_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "engine/error.hpp"
#include "study/operability_table.hpp"

using namespace moonpool;
using namespace moonpool::study;

namespace {

// a wave probe's largest elevation in fixed seeds is Hs times a factor of the seed (and of Tp)
double seedFactor(std::uint64_t seed) { return seed == 1 ? 0.9 : seed == 2 ? 1.0 : 1.1; }
double tpFactor(double tp) { return 1.0 + 0.05 * (tp - 8.0); }

SearchDef baseDef() {
  SearchDef d;
  d.tp_s = {6.0, 8.0, 10.0};
  d.heading_deg = {90.0, 180.0};
  d.hs_min_m = 0.5;
  d.hs_max_m = 4.0;
  d.tolerance_m = 0.05;
  d.seeds = {1, 2, 3};
  d.criteria = {{"max_elevation", true, 2.0}};
  return d;
}

// run the search with value(case) as the one criterion's worst value
template <class F>
std::vector<OperabilityCell> search(OperabilitySearch& s, F value) {
  return runOperabilitySearch(s, [&](const std::vector<SearchCase>& round) {
    std::vector<SearchResult> out;
    for (const SearchCase& c : round) out.push_back({true, "", value(c)});
    return out;
  });
}

// the closed-form limit: hs* with worst(hs*) = limit; the search must give the largest grid level
// at or below it: hs* - tolerance < hs_max <= hs* (the grid step is the tolerance)
void expectWithinTolerance(const OperabilityCell& c, double exact, double tol) {
  ASSERT_TRUE(c.hs_max_m) << c.note;
  EXPECT_LE(*c.hs_max_m, exact + 1e-9) << "Tp " << c.tp_s;
  EXPECT_GT(*c.hs_max_m, exact - tol) << "Tp " << c.tp_s;
}

}  // namespace

TEST(OperabilitySearch, CriterionScalingWithHsGivesTheClosedFormLimit) {
  OperabilitySearch s(baseDef());
  // the first round: every cell's ladder at once (6 cells x 5 levels x 3 seeds)
  EXPECT_EQ(s.nextRound().size(), 6u * 5u * 3u);
  const auto cells = search(s, [](const SearchCase& c) {
    return std::vector<double>{c.hs_m * seedFactor(c.seed) * tpFactor(c.tp_s)};
  });
  ASSERT_EQ(cells.size(), 6u);
  for (const OperabilityCell& c : cells) {
    // every seed must pass: the largest factor (1.1) binds
    expectWithinTolerance(c, 2.0 / (1.1 * tpFactor(c.tp_s)), 0.05);
    EXPECT_EQ(c.governing_criterion, "max_elevation");
    EXPECT_GE(c.margin, 0.0);
    EXPECT_EQ(c.seeds, 3);
    EXPECT_NE(c.note.find("fails at"), std::string::npos);
  }
  // Tp 8 s: hs* = 1.818 m, so 1.8 m is the answer on the 0.05 m grid
  EXPECT_DOUBLE_EQ(*cells[2].hs_max_m, 1.8);
  // 71 Hs levels in 0.5-4.0 m at 0.05 m: the full grid needs 6 x 71 x 3 cases
  EXPECT_EQ(s.hsLevels(), 71u);
  EXPECT_EQ(s.fullGridCases(), 1278u);
  // a 5-level ladder leaves brackets of at most 18 levels: at most 5 bisections more
  EXPECT_LE(s.casesRun(), 6u * (5u + 5u) * 3u);
  EXPECT_LE(s.rounds(), 6u);
  std::printf("search: %zu cases in %zu rounds; full grid at the same tolerance: %zu cases\n", s.casesRun(), s.rounds(),
              s.fullGridCases());
}

TEST(OperabilitySearch, SeedStatisticsSetTheLimit) {
  // mean of the factors 0.9, 1.0, 1.1 is 1.0
  SearchDef d = baseDef();
  d.combine.kind = SeedCombination::Kind::Statistic;
  d.combine.statistic_name = "mean";
  d.combine.statistic = meanStatistic();
  OperabilitySearch mean(d);
  const auto worst = [](const SearchCase& c) { return std::vector<double>{c.hs_m * seedFactor(c.seed) * tpFactor(c.tp_s)}; };
  for (const OperabilityCell& c : search(mean, worst)) expectWithinTolerance(c, 2.0 / tpFactor(c.tp_s), 0.05);
  // percentile 75 of 0.9, 1.0, 1.1 (linear interpolation) is 1.05
  d.combine.statistic = percentileStatistic(75.0);
  OperabilitySearch p75(d);
  for (const OperabilityCell& c : search(p75, worst)) expectWithinTolerance(c, 2.0 / (1.05 * tpFactor(c.tp_s)), 0.05);
  // two thirds of the seeds: the factors 0.9 and 1.0 must pass
  d.combine.kind = SeedCombination::Kind::Fraction;
  d.combine.fraction = 2.0 / 3.0;
  OperabilitySearch frac(d);
  for (const OperabilityCell& c : search(frac, worst)) expectWithinTolerance(c, 2.0 / tpFactor(c.tp_s), 0.05);
}

TEST(OperabilitySearch, NeverFailingGivesTheTopOfTheRange) {
  OperabilitySearch s(baseDef());
  const auto cells = search(s, [](const SearchCase&) { return std::vector<double>{0.0}; });
  for (const OperabilityCell& c : cells) {
    ASSERT_TRUE(c.hs_max_m);
    EXPECT_DOUBLE_EQ(*c.hs_max_m, 4.0);
    EXPECT_NE(c.note.find("top of range"), std::string::npos);
    EXPECT_DOUBLE_EQ(c.margin, 1.0);  // (2 - 0) / 2
    EXPECT_EQ(c.cases, 5 * 3);        // the ladder only
  }
  EXPECT_EQ(s.rounds(), 1u);
}

TEST(OperabilitySearch, AlwaysFailingGivesAnEmptyCellWithTheReason) {
  OperabilitySearch s(baseDef());
  const auto cells = search(s, [](const SearchCase&) { return std::vector<double>{5.0}; });
  for (const OperabilityCell& c : cells) {
    EXPECT_FALSE(c.hs_max_m);
    EXPECT_EQ(c.governing_criterion, "max_elevation");
    EXPECT_DOUBLE_EQ(c.margin, -1.5);  // (2 - 5) / 2
    EXPECT_NE(c.note.find("even the lowest Hs 0.5 m fails: max_elevation 5 > 2 (all seeds)"), std::string::npos) << c.note;
  }
}

TEST(OperabilitySearch, NonMonotonicCellIsReported) {
  SearchDef d = baseDef();
  d.tp_s = {8.0};
  d.heading_deg = {180.0};
  OperabilitySearch s(d);
  // passes below 1.5 m and again from 3.0 m (the ladder tries 0.5, 1.4, 2.25, 3.15, 4.0 m)
  const auto cells = search(s, [](const SearchCase& c) {
    const bool fail = c.hs_m >= 1.5 - 1e-9 && c.hs_m < 3.0;
    return std::vector<double>{fail ? 3.0 : 1.0};
  });
  ASSERT_EQ(cells.size(), 1u);
  ASSERT_TRUE(cells[0].hs_max_m);
  EXPECT_DOUBLE_EQ(*cells[0].hs_max_m, 1.45);
  EXPECT_NE(cells[0].note.find("non-monotonic: 4 m passed after 1.5 m failed"), std::string::npos) << cells[0].note;
  // the ladder's 5 levels and the bisection's 1.8, 1.6, 1.5, 1.45 m, each with 3 seeds
  EXPECT_EQ(cells[0].cases, 27);
}

TEST(OperabilitySearch, GoverningCriterionAndMinimumCriteria) {
  SearchDef d = baseDef();
  d.tp_s = {8.0};
  d.heading_deg = {90.0};
  d.seeds = {2};
  // elevation Hs <= 2.5 m, clearance 5 - Hs >= 2 m: the elevation governs (2.5 < 3.0)
  d.criteria = {{"max_elevation", true, 2.5}, {"min_clearance", false, 2.0}};
  OperabilitySearch s(d);
  const auto cells = runOperabilitySearch(s, [](const std::vector<SearchCase>& round) {
    std::vector<SearchResult> out;
    for (const SearchCase& c : round) out.push_back({true, "", {c.hs_m, 5.0 - c.hs_m}});
    return out;
  });
  ASSERT_TRUE(cells[0].hs_max_m);
  EXPECT_DOUBLE_EQ(*cells[0].hs_max_m, 2.5);
  EXPECT_EQ(cells[0].governing_criterion, "max_elevation");
  EXPECT_NEAR(cells[0].margin, 0.0, 1e-12);  // 2.5 m is exactly at the limit and passes
  // the clearance alone: 3.0 m
  d.criteria = {{"min_clearance", false, 2.0}};
  OperabilitySearch s2(d);
  const auto c2 = search(s2, [](const SearchCase& c) { return std::vector<double>{5.0 - c.hs_m}; });
  EXPECT_DOUBLE_EQ(*c2[0].hs_max_m, 3.0);
}

TEST(OperabilitySearch, CaseThatDoesNotRunFailsItsLevelWithTheReason) {
  SearchDef d = baseDef();
  d.tp_s = {8.0};
  d.heading_deg = {90.0};
  OperabilitySearch s(d);
  const auto cells = runOperabilitySearch(s, [](const std::vector<SearchCase>& round) {
    std::vector<SearchResult> out;
    for (const SearchCase& c : round) {
      if (c.hs_m > 3.0) out.push_back({false, "diverged at t = 12 s", {}});
      else out.push_back({true, "", {0.0}});
    }
    return out;
  });
  EXPECT_DOUBLE_EQ(*cells[0].hs_max_m, 3.0);
  EXPECT_EQ(cells[0].governing_criterion, "case_failed");
  EXPECT_NE(cells[0].note.find("a case did not run: diverged at t = 12 s"), std::string::npos) << cells[0].note;
}

TEST(OperabilitySearch, InvalidDefinitionAndWrongResults) {
  SearchDef d = baseDef();
  d.hs_max_m = 0.2;
  EXPECT_THROW(OperabilitySearch{d}, Error);
  d = baseDef();
  d.combine.kind = SeedCombination::Kind::Statistic;
  d.combine.statistic_name = "gumbel_mpm";
  EXPECT_THROW(OperabilitySearch{d}, Error);  // no function given
  OperabilitySearch s(baseDef());
  const auto round = s.nextRound();
  EXPECT_THROW(s.consume(round, {}), Error);
  std::vector<SearchResult> two(round.size(), SearchResult{true, "", {1.0, 2.0}});
  EXPECT_THROW(s.consume(round, two), Error);
}

TEST(OperabilitySearch, TableRoundTripsThroughOperabilityCsv) {
  OperabilitySearch s(baseDef());
  const auto cells = search(s, [](const SearchCase& c) {
    return std::vector<double>{c.heading_deg == 90.0 ? 5.0 : c.hs_m * tpFactor(c.tp_s)};
  });
  const auto file = std::filesystem::temp_directory_path() / ("moonpool_operability_" + std::to_string(getpid()) + ".csv");
  writeOperabilityCsv(file, cells);
  const OperabilityTable t = OperabilityTable::read(file);
  std::filesystem::remove(file);
  ASSERT_EQ(t.tps().size(), 3u);
  ASSERT_EQ(t.headings().size(), 2u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(t.cell(i, 0).hs_max_m);  // 90 deg always fails
    EXPECT_NE(t.cell(i, 0).note.find("even the lowest"), std::string::npos);
    ASSERT_TRUE(t.cell(i, 1).hs_max_m);
    EXPECT_DOUBLE_EQ(*t.cell(i, 1).hs_max_m, *cells[i * 2 + 1].hs_max_m);
    EXPECT_EQ(t.cell(i, 1).cases, cells[i * 2 + 1].cases);
    EXPECT_EQ(t.cell(i, 1).seeds, 3);
  }
}
