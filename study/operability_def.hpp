#pragma once
// The `operability:` block of a study file: what the operability search scans and how it judges
// a sea state. Validated once, like the scenes' keys (file:line:column, key path, did-you-mean).
//
//   operability:
//     tp_s: [6, 8, 10, 12]          # periods [s]
//     heading_deg: [90, 135, 180]   # the scene's wave headings [deg]
//     hs_range_m: [0.5, 4.0]        # lowest and highest Hs tried [m]
//     hs_tolerance_m: 0.05          # Hs grid step [m]
//     seeds: 5                      # a count (seeds 1..n) or a list of seeds
//     combine: all                  # or {fraction: 0.8} or {statistic: mean | percentile | gumbel_mpm, percent: 90}
//     initial_levels: 5             # Hs levels of the first round
//     criteria: [...]               # as a scene's criteria:; absent: the scene's own

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/criteria.hpp"
#include "scenes/reader.hpp"
#include "study/operability_search.hpp"

namespace moonpool::study {

struct OperabilityDef {
  std::vector<double> tp_s;
  std::vector<double> heading_deg;
  double hs_min_m = 0.0, hs_max_m = 0.0;
  double tolerance_m = 0.05;
  std::vector<std::uint64_t> seeds = {1};
  std::optional<std::vector<CriterionDef>> criteria;  // nullopt: the scene's own criteria
  SeedCombination::Kind combine = SeedCombination::Kind::All;
  double fraction = 1.0;          // combine: fraction
  std::string statistic;          // combine: statistic: "mean", "percentile", "gumbel_mpm"
  double percent = 90.0;          // statistic percentile
  int initial_levels = 5;

  // The search's definition: the criteria (this block's, else scene_criteria) as the search
  // judges them, and the seed combination; gumbel_mpm computes the Gumbel most probable maximum
  // of the seeds' maxima (the study engine's fit). Throws Error when the block asks for the Gumbel
  // statistic and none is given, or the search definition is invalid.
  SearchDef searchDef(const std::vector<CriterionDef>& scene_criteria, const SeedStatistic& gumbel_mpm = {}) const;
};

// The search's view of a scene criterion: maxima and event counts pass at or below the limit,
// minima (min_channel, min_clearance) at or above it.
SearchCriterion searchCriterion(const CriterionDef& def);

// Read block (the mapping at `operability`); rejects unknown keys.
OperabilityDef readOperabilityDef(scene::Reader& block);
// The `operability:` block of a study's root mapping, nullopt when absent.
std::optional<OperabilityDef> readOperability(scene::Reader& study);

}  // namespace moonpool::study
