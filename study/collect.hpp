#pragma once
// What a study keeps of each case (values from its summary.json by path, criteria verdicts) and
// the aggregation of a cell's seeds: mean, max, min, std and the Gumbel most probable maximum.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "study/matrix.hpp"
#include "study/study_def.hpp"

namespace moonpool::study {

struct MetricValue {
  std::optional<double> value;  // a number (true/"yes" = 1, false/"no" = 0)
  std::string text;             // a text value, or why there is none ("no such path")
};

// how a case ended
struct CaseResult {
  std::string id;
  std::string status;            // completed | failed | interrupted | pending
  std::string reason;            // for failed and interrupted cases
  int exit_code = 0;
  double wall_time_s = 0.0;      // of the case's process
  double simulated_time_s = 0.0;
  std::map<std::string, MetricValue> metrics;
};

// The value at a dotted path of summary.json; keys may themselves hold dots (channel names), so
// at each level the longest key matching the path's next segments wins.
MetricValue metricAt(const std::filesystem::path& summary_json, const std::string& path);

// The metrics of a finished case folder: each MetricDef, and with criteria every
// criteria.<name> verdict (1 met, 0 not met).
std::map<std::string, MetricValue> collectMetrics(const std::filesystem::path& case_dir,
                                                  const std::vector<MetricDef>& metrics, bool criteria);

// statistics over the seeds of one cell (completed cases only)
struct CellStats {
  int count = 0;
  double mean = 0.0, max = 0.0, min = 0.0, std = 0.0, mpm = 0.0;
  double get(const std::string& statistic) const;
};
CellStats cellStats(const std::vector<double>& values);

// per cell (in case order) and metric name
struct Aggregate {
  std::string cell;
  std::vector<std::pair<std::string, std::string>> params;
  std::map<std::string, CellStats> metrics;
};
std::vector<Aggregate> aggregate(const std::vector<CaseDef>& cases, const std::vector<CaseResult>& results);

}  // namespace moonpool::study
