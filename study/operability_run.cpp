#include "study/operability_run.hpp"

#include <cmath>
#include <set>

#include "engine/error.hpp"
#include "engine/results.hpp"
#include "scenes/scene.hpp"
#include "scenes/scene_tree.hpp"
#include "study/extremes.hpp"
#include "study/runner.hpp"

namespace moonpool::study {
namespace {

std::string worstMetric(const std::string& criterion) { return "worst_" + criterion; }

std::string worstPath(const std::string& criterion) { return "criteria." + criterion + ".worst_value"; }

std::vector<std::string> seaOverrides(double hs, double tp, double heading) {
  return {kHsKey + "=" + formatNumber(hs), kTpKey + "=" + formatNumber(tp), kHeadingKey + "=" + formatNumber(heading)};
}

}  // namespace

SeedStatistic gumbelMpmStatistic() {
  return [](std::span<const double> v) { return fitGumbel(std::vector<double>(v.begin(), v.end())).location; };
}

OperabilityStudy prepareOperability(const StudyDef& def) {
  if (!def.operability)
    throw Error(def.file.string() + ": no operability: block (docs/operability.md): this study has nothing to search");
  const OperabilityDef& op = *def.operability;
  OperabilityStudy s;
  // the study's own axes, derived keys, tables, plots and published figures are left out: the
  // search's cases have none of those axes
  s.def.name = def.name;
  s.def.description = def.description;
  s.def.file = def.file;
  s.def.scene = def.scene;
  s.def.overrides = def.overrides;
  s.def.metrics = def.metrics;
  s.def.criteria = def.criteria;
  s.def.case_timeout = def.case_timeout;
  s.def.keep_timeseries = def.keep_timeseries;
  s.case_overrides = def.overrides;
  // the block's own criteria replace the scene's in every case, written as the study file has them
  if (op.criteria) {
    const scene::Node root = scene::loadTree(def.file);
    const scene::Node* block = root.find("operability");
    const scene::Node* criteria = block ? block->find("criteria") : nullptr;
    if (!criteria) throw Error(def.file.string() + ": operability.criteria: cannot be read back from the file");
    s.case_overrides.push_back("criteria=" + flowYaml(*criteria));
  }
  // the scene as the first case sees it: its criteria, and a scene the sea keys fit
  std::vector<std::string> first = s.case_overrides;
  for (const std::string& o : seaOverrides(op.hs_min_m, op.tp_s.front(), op.heading_deg.front())) first.push_back(o);
  std::vector<CriterionDef> scene_criteria;
  try {
    scene_criteria = scene::loadScene(def.scene, first).criteria;
  } catch (const Error& e) {
    throw Error(def.file.string() + ": the base scene with the first sea state: " + e.what());
  }
  if (!op.criteria && scene_criteria.empty())
    throw Error(def.file.string() + ": operability: the scene " + def.scene.string() +
                " has no criteria: and the block gives none (operability.criteria)");
  s.search = op.searchDef(scene_criteria, gumbelMpmStatistic());
  // the report plots each criterion's worst value against Hs, a line per cell
  for (const SearchCriterion& c : s.search.criteria) {
    s.def.metrics.push_back({worstMetric(c.name), worstPath(c.name), 1.0});
    s.def.plots.push_back({worstMetric(c.name), "hs_m", "sea", "max"});
  }
  return s;
}

std::vector<CaseDef> roundCases(const OperabilityStudy& s, const std::vector<SearchCase>& round) {
  std::vector<CaseDef> cases;
  for (const SearchCase& sc : round) {
    CaseDef c;
    c.scene = s.def.scene;
    c.overrides = s.case_overrides;
    for (const std::string& o : seaOverrides(sc.hs_m, sc.tp_s, sc.heading_deg)) c.overrides.push_back(o);
    c.seed = sc.seed;
    const std::string tp = formatNumber(sc.tp_s), heading = formatNumber(sc.heading_deg), hs = formatNumber(sc.hs_m);
    c.params = {{"tp_s", tp}, {"heading_deg", heading}, {"hs_m", hs}, {"sea", "Tp " + tp + " s, heading " + heading + " deg"}};
    for (const auto& [k, v] : c.params) c.cell += (c.cell.empty() ? "" : " ") + k + "=" + v;
    c.id = caseId(c.scene, c.overrides, c.seed);
    cases.push_back(std::move(c));
  }
  return cases;
}

SearchResult searchResult(const OperabilityStudy& s, const CaseResult& r, const std::filesystem::path& study_dir) {
  SearchResult out;
  if (r.status != "completed") {
    out.ran = false;
    out.error = r.status == "failed" ? r.reason : r.status + (r.reason.empty() ? "" : ": " + r.reason);
    return out;
  }
  // from the summary itself: a case a plain study ran has none of the worst_ metrics recorded
  const auto summary = caseDir(study_dir, r.id) / "summary.json";
  for (const SearchCriterion& c : s.search.criteria) {
    MetricValue v;
    try {
      v = metricAt(summary, worstPath(c.name));
    } catch (const Error& e) {
      return {false, e.what(), {}};
    }
    if (!v.value && v.text == "no such path")
      return {false, "the case's summary.json has no criterion '" + c.name + "' (" + summary.string() + ")", {}};
    // not a number (nothing sampled): NaN, which the search counts as failing
    out.worst.push_back(v.value ? *v.value : std::nan(""));
  }
  return out;
}

OperabilityRun runOperability(const OperabilityStudy& s, const std::filesystem::path& study_dir,
                              const CaseBatchRunner& run_batch,
                              const std::function<void(std::size_t, const std::vector<CaseDef>&)>& on_round) {
  OperabilitySearch search(s.search);
  OperabilityRun run;
  std::set<std::string> seen;
  while (!search.done()) {
    const std::vector<SearchCase> round = search.nextRound();
    const std::vector<CaseDef> cases = roundCases(s, round);
    if (on_round) on_round(search.rounds() + 1, cases);
    const std::vector<CaseResult> results = run_batch(cases);
    if (results.size() != cases.size()) throw Error("operability: the case runner returned a different number of results");
    bool interrupted = false;
    std::vector<SearchResult> found;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (seen.insert(cases[i].id).second) {
        run.cases.push_back(cases[i]);
        run.results.push_back(results[i]);
      }
      interrupted = interrupted || results[i].status == "interrupted" || results[i].status == "pending";
      found.push_back(searchResult(s, results[i], study_dir));
    }
    if (interrupted) return run;
    search.consume(round, found);
  }
  run.complete = true;
  run.cells = search.cells();
  run.cases_run = search.casesRun();
  run.full_grid_cases = search.fullGridCases();
  run.rounds = search.rounds();
  return run;
}

}  // namespace moonpool::study
