#include "study/operability_def.hpp"

#include <cmath>
#include <cstdio>

#include "engine/error.hpp"
#include "scenes/criteria.hpp"

namespace moonpool::study {

SearchCriterion searchCriterion(const CriterionDef& def) {
  const bool lower = def.kind == CriterionKind::MinChannel || def.kind == CriterionKind::MinClearance;
  return {def.name, !lower, def.limit};
}

SearchDef OperabilityDef::searchDef(const std::vector<CriterionDef>& scene_criteria, const SeedStatistic& gumbel_mpm) const {
  SearchDef s;
  s.tp_s = tp_s;
  s.heading_deg = heading_deg;
  s.hs_min_m = hs_min_m;
  s.hs_max_m = hs_max_m;
  s.tolerance_m = tolerance_m;
  s.seeds = seeds;
  s.initial_levels = initial_levels;
  for (const CriterionDef& c : criteria ? *criteria : scene_criteria) s.criteria.push_back(searchCriterion(c));
  s.combine.kind = combine;
  s.combine.fraction = fraction;
  if (combine == SeedCombination::Kind::Statistic) {
    if (statistic == "mean") {
      s.combine.statistic_name = "mean";
      s.combine.statistic = meanStatistic();
    } else if (statistic == "percentile") {
      char name[48];
      std::snprintf(name, sizeof name, "percentile %g", percent);
      s.combine.statistic_name = name;
      s.combine.statistic = percentileStatistic(percent);
    } else {
      s.combine.statistic_name = "Gumbel most probable maximum";
      if (!gumbel_mpm) throw Error("operability.combine.statistic: gumbel_mpm needs the study engine's Gumbel fit");
      s.combine.statistic = gumbel_mpm;
    }
  }
  const std::vector<std::string> problems = s.validate();
  if (!problems.empty()) throw Error("operability: " + problems.front());
  return s;
}

OperabilityDef readOperabilityDef(scene::Reader& r) {
  OperabilityDef d;
  if (!r.has("tp_s")) r.fail("", "needs tp_s, the periods to scan [s]");
  if (!r.has("heading_deg")) r.fail("", "needs heading_deg, the wave headings to scan [deg]");
  if (!r.has("hs_range_m")) r.fail("", "needs hs_range_m: [lowest, highest] Hs to try [m]");
  d.tp_s = r.numbers("tp_s");
  r.require("tp_s", !d.tp_s.empty(), "a list of at least one period [s]");
  for (const double t : d.tp_s) r.require("tp_s", t > 0.0, "periods > 0 s");
  for (std::size_t i = 1; i < d.tp_s.size(); ++i)
    r.require("tp_s", d.tp_s[i] > d.tp_s[i - 1], "increasing periods (each once)");
  d.heading_deg = r.numbers("heading_deg");
  r.require("heading_deg", !d.heading_deg.empty(), "a list of at least one heading [deg]");
  for (std::size_t i = 1; i < d.heading_deg.size(); ++i)
    r.require("heading_deg", d.heading_deg[i] > d.heading_deg[i - 1], "increasing headings (each once)");
  const std::vector<double> range = r.numbers("hs_range_m");
  if (range.size() != 2) r.fail("hs_range_m", "expected [lowest, highest] Hs [m], got " + std::to_string(range.size()) + " numbers");
  d.hs_min_m = range[0];
  d.hs_max_m = range[1];
  r.require("hs_range_m", d.hs_min_m > 0.0 && d.hs_max_m > d.hs_min_m, "[lowest, highest] with 0 < lowest < highest");
  d.tolerance_m = r.number("hs_tolerance_m", d.tolerance_m);
  r.require("hs_tolerance_m", d.tolerance_m > 0.0 && d.tolerance_m < d.hs_max_m - d.hs_min_m,
            "> 0 m and smaller than the Hs range");
  if (const scene::Node* n = r.node("seeds")) {
    if (n->kind == scene::Node::Kind::Scalar) {
      const long count = r.integer("seeds", 1);
      r.require("seeds", count >= 1 && count <= 10000, "a count of seeds in 1..10000 or a list of seeds");
      d.seeds.clear();
      for (long s = 1; s <= count; ++s) d.seeds.push_back(static_cast<std::uint64_t>(s));
    } else {
      d.seeds.clear();
      for (const double s : r.numbers("seeds")) {
        r.require("seeds", s >= 0.0 && s == std::floor(s) && s < 9e15, "whole numbers >= 0");
        const auto seed = static_cast<std::uint64_t>(s);
        for (const std::uint64_t other : d.seeds) r.require("seeds", other != seed, "distinct seeds");
        d.seeds.push_back(seed);
      }
      r.require("seeds", !d.seeds.empty(), "a list of at least one seed");
    }
  }
  if (const scene::Node* n = r.node("combine")) {
    if (n->kind == scene::Node::Kind::Scalar) {
      r.choice("combine", {"all"}, "all");  // {fraction: f} and {statistic: ...} are mappings
    } else {
      scene::Reader c = r.map("combine");
      const bool fraction = c.has("fraction"), statistic = c.has("statistic");
      if (fraction == statistic) c.fail("", "give one of fraction: F (share of seeds) or statistic: mean | percentile | gumbel_mpm");
      if (fraction) {
        d.combine = SeedCombination::Kind::Fraction;
        d.fraction = c.number("fraction", 1.0);
        c.require("fraction", d.fraction > 0.0 && d.fraction <= 1.0, "a share of the seeds in (0, 1]");
      } else {
        d.combine = SeedCombination::Kind::Statistic;
        d.statistic = c.choice("statistic", {"mean", "percentile", "gumbel_mpm"}, "mean");
        if (d.statistic == "percentile") {
          if (!c.has("percent")) c.fail("", "statistic: percentile needs percent (0..100)");
          d.percent = c.number("percent", d.percent);
          c.require("percent", d.percent >= 0.0 && d.percent <= 100.0, "in 0..100");
        }
      }
      c.finish();
    }
  }
  d.initial_levels = static_cast<int>(r.integer("initial_levels", d.initial_levels));
  r.require("initial_levels", d.initial_levels >= 2 && d.initial_levels <= 1000, "a whole number in 2..1000");
  if (r.has("criteria")) {
    d.criteria = scene::readCriteria(r, "criteria");
    if (d.criteria->empty()) r.fail("criteria", "an empty list: leave the key out to use the scene's criteria");
  }
  r.finish();
  return d;
}

std::optional<OperabilityDef> readOperability(scene::Reader& study) {
  if (!study.has("operability")) {
    study.node("operability");
    return std::nullopt;
  }
  scene::Reader block = study.map("operability");
  return readOperabilityDef(block);
}

}  // namespace moonpool::study
