#pragma once
// A study's results on disk, all rebuilt from the case records (DIR/cases/*/result.json) by one
// process, each file written to a temporary name and renamed, so a reader never sees half a file
// and a case never appears twice:
// - DIR/study.sqlite: tables study (key, value), cases (one row a case: id, cell, seed, status,
//   reason, exit_code, wall_time_s, simulated_time_s, then one column per axis/derived value),
//   metrics (case_id, name, value, text), aggregates (cell, metric, statistic, value, seeds);
// - DIR/results.csv: one row a case, its params and metrics;
// - DIR/tables/<name>.csv for each table of the study, cells.csv (every cell, metric and
//   statistic) and, when the study quotes published figures, published.csv.

#include <filesystem>
#include <string>
#include <vector>

#include "study/collect.hpp"
#include "study/study_def.hpp"

namespace moonpool::study {

// the cases table's own columns (axis names may not take them)
inline const std::vector<std::string> kCaseColumns = {"id", "cell", "seed", "status", "reason",
                                                      "exit_code", "wall_time_s", "simulated_time_s"};

// a published figure beside ours
struct Comparison {
  const ReferenceDef* ref = nullptr;
  std::string cell;       // the matching cell(s), "" when none matched
  double ours = 0.0;      // NaN when no completed case gives it
  double ratio = 0.0;     // ours / published
};
std::vector<Comparison> compare(const StudyDef& def, const std::vector<Aggregate>& cells);

// Write every file listed above into dir.
void writeResults(const StudyDef& def, const std::vector<CaseDef>& cases, const std::vector<CaseResult>& results,
                  const std::filesystem::path& dir);

// the absolute form of a path, "" for an empty one (a study built in code has no file)
std::string absoluteOrEmpty(const std::filesystem::path& p);

// the metric names in results.csv order: the study's, then the criteria's sorted
std::vector<std::string> metricNames(const StudyDef& def, const std::vector<CaseResult>& results);

}  // namespace moonpool::study
