#pragma once
// A study file: a base scene, fixed overrides, the axes of the case matrix, seeds, derived keys,
// what to collect from each case and how to tabulate it. loadStudy() reads and validates it the
// way scenes are read (file:line:column, key path, did-you-mean); docs/studies.md has every key.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenes/scene_tree.hpp"
#include "study/expression.hpp"
#include "study/operability_def.hpp"

namespace moonpool::study {

// One point of an axis: a label (the value, a table row's name, or zipped labels joined by '/'),
// the scene keys it sets and the named values it gives expressions and result columns.
struct AxisPoint {
  std::string label;
  std::vector<std::pair<std::string, std::string>> sets;     // scene key path -> YAML value
  std::vector<std::pair<std::string, std::string>> params;   // name -> value text, in order
  std::map<std::string, double> numbers;                     // the numeric params
};

// An axis of the product: a list or range of values of one key, a named table of rows (several
// keys each), or several of those zipped (advancing together).
struct AxisDef {
  std::string name;
  std::vector<AxisPoint> points;
};

// A scene key computed from the axes' values: key = expression (name, when given, makes the
// value available to later expressions and adds it to the result columns).
struct DerivedDef {
  std::string name;  // may be empty
  std::string key;   // scene key path; may be empty for a named helper value
  Expression expression;
};

// A value collected from each case's summary.json by its path (channel statistics are
// channels.<channel>.<max|min|mean|std|range>), times scale (a unit change: rad -> deg, N -> t).
struct MetricDef {
  std::string name;
  std::string path;
  double scale = 1.0;
};

// statistics over a cell's seeds: mean, max, min, std, and the Gumbel most probable maximum
inline const std::vector<std::string> kStatistics = {"mean", "max", "min", "std", "mpm"};

// An aggregated table: rows and columns are axis param names or "statistic" or "metric".
struct TableDef {
  std::string name;
  std::vector<std::string> metrics;  // default all
  std::string rows;
  std::string columns = "statistic";
  std::string statistic = "mean";    // when neither rows nor columns is "statistic"
};

// A plot of a metric against a numeric param, a line per value of another param (optional).
struct PlotDef {
  std::string metric;
  std::string x;
  std::string lines;  // may be empty
  std::string statistic = "max";
};

// A published figure to print beside ours: the cell (param = value), metric and statistic.
struct ReferenceDef {
  std::string metric;
  std::vector<std::pair<std::string, std::string>> cell;
  std::string statistic = "mean";
  double value = 0.0;
  std::string source;
};

struct StudyDef {
  std::string name;         // `name:`, else the file stem
  std::string description;
  std::filesystem::path file;
  std::filesystem::path scene;         // the resolved base scene file
  std::vector<std::string> overrides;  // `set:` as KEY=VALUE, then the command's --set
  std::vector<AxisDef> axes;           // their product is the matrix
  std::vector<DerivedDef> derived;
  std::optional<std::vector<unsigned long long>> seeds;  // absent: the scene's own seed
  std::vector<MetricDef> metrics;
  bool criteria = true;                // collect every criterion's verdict (1 met, 0 not)
  std::vector<TableDef> tables;
  std::vector<PlotDef> plots;
  std::vector<ReferenceDef> references;
  double case_timeout = 0.0;           // [s] wall time per case; 0: none
  bool keep_timeseries = true;         // false: delete each case's time series once collected
  std::optional<OperabilityDef> operability;  // `operability:` (docs/operability.md)
};

// Read and validate; throws Error on the first problem. extra_overrides (--set) are appended
// to the fixed overrides.
StudyDef loadStudy(const std::filesystem::path& file, const std::vector<std::string>& extra_overrides = {});

// true when the file is a study rather than a scene: a YAML mapping with a top-level `scene:`
bool isStudyFile(const std::filesystem::path& file);

// a tree value as one line of YAML (flow style), as --set takes it
std::string flowYaml(const scene::Node& n);

}  // namespace moonpool::study
