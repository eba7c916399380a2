#pragma once
// The operability search run through the study engine. Each search case becomes a study case:
// the study's base scene and overrides (its `set:` and the command's --set), the block's criteria
// when it gives its own (criteria=[...]), then environment.waves.hs, .tp and .heading_deg, and
// the seed; its id is the study engine's hash of that scene tree and seed, so a case that a
// plain study of the same scene and keys ran in the same folder is read back, not run again.
// Each round's cases go to one batch runner (runCases here; a Slurm runner the same way), and a
// case's worst value per criterion is read from its summary.json (criteria.<name>.worst_value).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "study/collect.hpp"
#include "study/matrix.hpp"
#include "study/operability_search.hpp"
#include "study/study_def.hpp"

namespace moonpool::study {

// the scene keys each case sets
inline const std::string kHsKey = "environment.waves.hs";
inline const std::string kTpKey = "environment.waves.tp";
inline const std::string kHeadingKey = "environment.waves.heading_deg";

// The statistic `combine: {statistic: gumbel_mpm}` uses: the location (mode) of the Gumbel
// maximum-likelihood fit of the seeds' values (study/extremes).
SeedStatistic gumbelMpmStatistic();

struct OperabilityStudy {
  // the study as the search runs it: its scene, overrides, metrics and case settings, its
  // metrics also collecting each criterion's worst value (worst_<name>), its plots those worst
  // values against Hs; the study's own axes, derived keys, tables and published figures left out
  StudyDef def;
  SearchDef search;    // what the search scans and how it judges
  std::vector<std::string> case_overrides;  // the study's overrides, then the block's criteria
};

// The study's operability block as a search on its scene. Throws Error when the study has no
// operability: block, or its criteria cannot be read.
OperabilityStudy prepareOperability(const StudyDef& def);

// The study cases of a round, in the round's order (params tp_s, heading_deg, hs_m and sea).
std::vector<CaseDef> roundCases(const OperabilityStudy& s, const std::vector<SearchCase>& round);

// A finished study case as the search sees it: its worst value per criterion from the case's
// summary.json, or ran = false with the reason when it did not complete.
SearchResult searchResult(const OperabilityStudy& s, const CaseResult& r, const std::filesystem::path& study_dir);

// Runs a round's cases and returns their results in the same order (cases completed already
// read back). Stopped cases come back "interrupted".
using CaseBatchRunner = std::function<std::vector<CaseResult>(const std::vector<CaseDef>&)>;

struct OperabilityRun {
  bool complete = false;             // false: a round was interrupted
  std::vector<OperabilityCell> cells;  // the table (when complete)
  std::vector<CaseDef> cases;        // every case of every round, each once
  std::vector<CaseResult> results;   // parallel to cases, as the batch runner returned them
  std::size_t cases_run = 0;         // the search's cases (read back or run)
  std::size_t full_grid_cases = 0;   // a full grid at the same tolerance
  std::size_t rounds = 0;
};

// Drive the search to its end (or to the first interrupted round). on_round, when given, is
// called before each round with its number (1, 2, ...) and cases.
OperabilityRun runOperability(const OperabilityStudy& s, const std::filesystem::path& study_dir,
                              const CaseBatchRunner& run_batch,
                              const std::function<void(std::size_t, const std::vector<CaseDef>&)>& on_round = {});

}  // namespace moonpool::study
