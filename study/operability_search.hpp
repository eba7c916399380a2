#pragma once
// The operability search: for every (Tp, heading) cell the largest Hs whose cases pass the
// operation's criteria. It does not run cases itself: it proposes rounds of cases (every open
// cell's next Hs levels, each with every seed, so a round runs in parallel) and consumes their
// results, so that any case runner (the study engine, a test's closed form) can drive it.
//
// Algorithm per cell, on the grid Hs_k = hs_min + k * tolerance (the top level clamped to
// hs_max): the first round tries a ladder of initial_levels levels spread over the range (both
// ends included); then each round bisects between the highest passing level below the lowest
// failing one and that failing level, until they are adjacent. The result is that passing level:
// with a monotonic response, exactly what a full grid at the same tolerance would give. A level
// that passes above a failing one marks the cell non-monotonic (reported in its note; the result
// stays below the lowest failing level). A cell whose lowest level fails is empty, with the reason.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "study/operability_table.hpp"

namespace moonpool::study {

// A criterion as the search judges it: the worst value of a case against a limit.
struct SearchCriterion {
  std::string name;
  bool upper = true;   // true: passes when value <= limit (maxima, event counts); false: value >= limit (minima)
  double limit = 0.0;  // [unit of the value]
};

// A statistic of the seeds' worst values, each oriented so that larger is worse (minima negated).
using SeedStatistic = std::function<double(std::span<const double>)>;
SeedStatistic meanStatistic();
// linear-interpolation percentile, percent in [0, 100]
SeedStatistic percentileStatistic(double percent);

// How the seeds of one sea state combine into a verdict, per criterion.
struct SeedCombination {
  enum class Kind { All, Fraction, Statistic };
  Kind kind = Kind::All;       // All: every seed meets the criterion
  double fraction = 1.0;       // Fraction: at least this share of the seeds meets it (0, 1]
  std::string statistic_name;  // Statistic: e.g. "mean", "percentile 90", "gumbel_mpm"
  SeedStatistic statistic;     // Statistic: its value must meet the limit
  std::string describe() const;
};

struct SearchDef {
  std::vector<double> tp_s;          // [s]
  std::vector<double> heading_deg;   // [deg], the scene's wave heading
  double hs_min_m = 0.5;             // [m] lowest Hs tried
  double hs_max_m = 4.0;             // [m] highest Hs tried
  double tolerance_m = 0.05;         // [m] the Hs grid step: hs_max_m is within this of the limit
  std::vector<std::uint64_t> seeds;  // seeds of every sea state
  std::vector<SearchCriterion> criteria;
  SeedCombination combine;
  int initial_levels = 5;            // Hs levels of the first round (>= 2: both ends of the range)
  // problems, each naming the field; empty when valid
  std::vector<std::string> validate() const;
};

struct SearchCase {
  std::size_t cell = 0;     // index into cells(): tp-major, heading fastest
  double tp_s = 0.0, heading_deg = 0.0, hs_m = 0.0;
  std::size_t hs_index = 0;  // level on the Hs grid
  std::size_t seed_index = 0;
  std::uint64_t seed = 0;
};

struct SearchResult {
  bool ran = true;            // false: the case crashed, diverged or timed out
  std::string error;          // why, when it did not run
  std::vector<double> worst;  // the case's worst value per criterion, in SearchDef::criteria order
};

class OperabilitySearch {
 public:
  explicit OperabilitySearch(SearchDef def);  // throws Error when def is invalid

  bool done() const;
  // the next round: every open cell's next levels, each with every seed; empty when done
  std::vector<SearchCase> nextRound();
  // results[i] belongs to round[i], the round nextRound() returned
  void consume(const std::vector<SearchCase>& round, const std::vector<SearchResult>& results);

  // the table (valid when done())
  std::vector<OperabilityCell> cells() const;
  std::size_t casesRun() const { return cases_run_; }
  std::size_t rounds() const { return rounds_; }
  // cases a full grid at the same tolerance needs: cells x Hs levels x seeds
  std::size_t fullGridCases() const;
  std::size_t hsLevels() const { return levels_; }
  double hsLevel(std::size_t k) const;

 private:
  struct Verdict {
    bool pass = false;
    std::vector<double> margin;  // per criterion: (limit - value) / |limit| (absolute when the limit is 0)
    std::vector<double> value;   // per criterion: the combined value (in the criterion's own sense)
    std::string error;           // a case of the level did not run
  };
  struct Cell {
    double tp_s = 0.0, heading_deg = 0.0;
    std::vector<int> tested;        // per Hs level: 0 untested, 1 pass, -1 fail
    std::vector<Verdict> verdicts;  // per Hs level
    std::size_t cases = 0;
    bool started = false;
  };
  Verdict judge(const std::vector<const SearchResult*>& seeds) const;
  std::vector<std::size_t> pendingLevels(const Cell& c) const;

  SearchDef def_;
  std::size_t levels_ = 0;
  std::vector<Cell> cells_;
  std::size_t cases_run_ = 0, rounds_ = 0;
};

// Drive a search to its end: run_round gets each round and returns its results in order.
using RoundRunner = std::function<std::vector<SearchResult>(const std::vector<SearchCase>&)>;
std::vector<OperabilityCell> runOperabilitySearch(OperabilitySearch& search, const RoundRunner& run_round);

}  // namespace moonpool::study
