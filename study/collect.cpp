#include "study/collect.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/error.hpp"
#include "study/extremes.hpp"

namespace moonpool::study {
namespace {

nlohmann::json readJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": not found");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw Error(file.string() + ": unreadable: " + e.what());
  }
}

MetricValue valueOf(const nlohmann::json& j) {
  MetricValue m;
  if (j.is_number()) m.value = j.get<double>();
  else if (j.is_boolean()) m.value = j.get<bool>() ? 1.0 : 0.0;
  else if (j.is_string()) {
    m.text = j.get<std::string>();
    if (m.text == "yes") m.value = 1.0;
    if (m.text == "no") m.value = 0.0;
  } else if (j.is_null()) m.text = "not a number";
  else m.text = "not a single value";
  return m;
}

MetricValue find(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* j = &root;
  std::string rest = path;
  while (!rest.empty()) {
    if (!j->is_object()) return {std::nullopt, "no such path"};
    // the longest key that is the next whole segments of rest
    const nlohmann::json* next = nullptr;
    std::size_t used = 0;
    for (auto it = j->begin(); it != j->end(); ++it) {
      const std::string& k = it.key();
      if (k.size() > used && rest.compare(0, k.size(), k) == 0 && (rest.size() == k.size() || rest[k.size()] == '.')) {
        next = &it.value();
        used = k.size();
      }
    }
    if (!next) return {std::nullopt, "no such path"};
    j = next;
    rest = used == rest.size() ? "" : rest.substr(used + 1);
  }
  return valueOf(*j);
}

}  // namespace

MetricValue metricAt(const std::filesystem::path& summary_json, const std::string& path) {
  return find(readJson(summary_json), path);
}

std::map<std::string, MetricValue> collectMetrics(const std::filesystem::path& case_dir,
                                                  const std::vector<MetricDef>& metrics, bool criteria) {
  const nlohmann::json summary = readJson(case_dir / "summary.json");
  std::map<std::string, MetricValue> out;
  for (const MetricDef& m : metrics) {
    MetricValue v = find(summary, m.path);
    if (v.value) *v.value *= m.scale;
    out[m.name] = v;
  }
  if (criteria && summary.contains("criteria") && summary["criteria"].is_object())
    for (auto it = summary["criteria"].begin(); it != summary["criteria"].end(); ++it)
      if (it.value().is_object() && it.value().contains("met"))
        out["criteria." + it.key()] = valueOf(it.value()["met"]);
  return out;
}

double CellStats::get(const std::string& s) const {
  if (s == "mean") return mean;
  if (s == "max") return max;
  if (s == "min") return min;
  if (s == "std") return std;
  if (s == "mpm") return mpm;
  throw Error("no statistic '" + s + "'");
}

CellStats cellStats(const std::vector<double>& v) {
  CellStats s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) {
    s.mean = s.max = s.min = s.std = s.mpm = std::nan("");
    return s;
  }
  s.max = *std::max_element(v.begin(), v.end());
  s.min = *std::min_element(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) var += (x - s.mean) * (x - s.mean);
  // the sample standard deviation over the seeds (n - 1); 0 for one seed
  s.std = v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0.0;
  s.mpm = fitGumbel(v).location;
  return s;
}

std::vector<Aggregate> aggregate(const std::vector<CaseDef>& cases, const std::vector<CaseResult>& results) {
  std::vector<Aggregate> out;
  std::vector<std::map<std::string, std::vector<double>>> values;
  for (const CaseDef& c : cases) {
    auto it = std::find_if(out.begin(), out.end(), [&](const Aggregate& a) { return a.cell == c.cell; });
    if (it == out.end()) {
      out.push_back({c.cell, c.params, {}});
      values.emplace_back();
      it = out.end() - 1;
    }
    auto& cell_values = values[static_cast<std::size_t>(it - out.begin())];
    const auto r = std::find_if(results.begin(), results.end(), [&](const CaseResult& x) { return x.id == c.id; });
    if (r == results.end() || r->status != "completed") continue;
    for (const auto& [name, m] : r->metrics)
      if (m.value) cell_values[name].push_back(*m.value);
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    for (const auto& [name, v] : values[i]) out[i].metrics[name] = cellStats(v);
  return out;
}

}  // namespace moonpool::study
