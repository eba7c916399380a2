#include "study/operability_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "engine/error.hpp"

namespace moonpool::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

double percentileOf(std::vector<double> v, double percent) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double x = percent / 100.0 * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

}  // namespace

SeedStatistic meanStatistic() {
  return [](std::span<const double> v) {
    if (v.empty()) return kNaN;
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  };
}

SeedStatistic percentileStatistic(double percent) {
  return [percent](std::span<const double> v) { return percentileOf(std::vector<double>(v.begin(), v.end()), percent); };
}

std::string SeedCombination::describe() const {
  switch (kind) {
    case Kind::All: return "all seeds";
    case Kind::Fraction: return fmt(100.0 * fraction) + " % of the seeds";
    case Kind::Statistic: return "the seeds' " + statistic_name;
  }
  return {};
}

std::vector<std::string> SearchDef::validate() const {
  std::vector<std::string> p;
  if (tp_s.empty()) p.push_back("tp_s: must list at least one period");
  for (const double t : tp_s) {
    if (!(t > 0.0)) p.push_back("tp_s: every period must be > 0 s");
  }
  if (heading_deg.empty()) p.push_back("heading_deg: must list at least one heading");
  if (!(hs_min_m > 0.0)) p.push_back("hs_range_m: the lowest Hs must be > 0 m");
  if (!(hs_max_m > hs_min_m)) p.push_back("hs_range_m: the highest Hs must be above the lowest");
  if (!(tolerance_m > 0.0)) p.push_back("hs_tolerance_m: must be > 0 m");
  else if (hs_max_m > hs_min_m && (hs_max_m - hs_min_m) / tolerance_m > 1e5)
    p.push_back("hs_tolerance_m: more than 100000 Hs levels in the range");
  if (seeds.empty()) p.push_back("seeds: at least one seed per sea state");
  if (criteria.empty()) p.push_back("criteria: at least one criterion must hold");
  if (initial_levels < 2) p.push_back("initial_levels: must be >= 2 (both ends of the Hs range)");
  if (combine.kind == SeedCombination::Kind::Fraction && !(combine.fraction > 0.0 && combine.fraction <= 1.0))
    p.push_back("combine.fraction: must be in (0, 1]");
  if (combine.kind == SeedCombination::Kind::Statistic && !combine.statistic)
    p.push_back("combine.statistic: '" + combine.statistic_name + "' has no function to compute it");
  return p;
}

OperabilitySearch::OperabilitySearch(SearchDef def) : def_(std::move(def)) {
  const std::vector<std::string> problems = def_.validate();
  if (!problems.empty()) throw Error("operability search: " + problems.front());
  levels_ = static_cast<std::size_t>(std::ceil((def_.hs_max_m - def_.hs_min_m) / def_.tolerance_m - 1e-9)) + 1;
  for (const double tp : def_.tp_s) {
    for (const double h : def_.heading_deg) {
      Cell c;
      c.tp_s = tp;
      c.heading_deg = h;
      c.tested.assign(levels_, 0);
      c.verdicts.resize(levels_);
      cells_.push_back(std::move(c));
    }
  }
}

double OperabilitySearch::hsLevel(std::size_t k) const {
  if (k + 1 >= levels_) return def_.hs_max_m;
  // rounded to a micrometre so that levels print as the user wrote the range (0.5 + 3 x 0.05 = 0.65)
  return std::round((def_.hs_min_m + static_cast<double>(k) * def_.tolerance_m) * 1e6) / 1e6;
}

std::size_t OperabilitySearch::fullGridCases() const { return cells_.size() * levels_ * def_.seeds.size(); }

std::vector<std::size_t> OperabilitySearch::pendingLevels(const Cell& c) const {
  if (!c.started) {
    // the ladder: initial_levels levels spread evenly over the grid, both ends included
    std::vector<std::size_t> ladder;
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(def_.initial_levels), levels_);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = n == 1 ? 0 : static_cast<std::size_t>(std::llround(static_cast<double>(i * (levels_ - 1)) / static_cast<double>(n - 1)));
      if (ladder.empty() || ladder.back() != k) ladder.push_back(k);
    }
    return ladder;
  }
  if (c.tested[0] == -1) return {};  // empty cell
  const auto fail = std::find(c.tested.begin(), c.tested.end(), -1);
  if (fail == c.tested.end()) return {};  // the whole range passes (the top was tested)
  const std::size_t f = static_cast<std::size_t>(fail - c.tested.begin());
  std::size_t p = f;
  while (p-- > 0 && c.tested[p] != 1) {}
  if (f - p <= 1) return {};
  return {(p + f) / 2};
}

bool OperabilitySearch::done() const {
  return std::all_of(cells_.begin(), cells_.end(), [&](const Cell& c) { return c.started && pendingLevels(c).empty(); });
}

std::vector<SearchCase> OperabilitySearch::nextRound() {
  std::vector<SearchCase> round;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    for (const std::size_t k : pendingLevels(cells_[i])) {
      for (std::size_t s = 0; s < def_.seeds.size(); ++s)
        round.push_back({i, cells_[i].tp_s, cells_[i].heading_deg, hsLevel(k), k, s, def_.seeds[s]});
    }
  }
  return round;
}

OperabilitySearch::Verdict OperabilitySearch::judge(const std::vector<const SearchResult*>& seeds) const {
  Verdict v;
  for (const SearchResult* r : seeds) {
    if (!r->ran) {
      v.error = r->error.empty() ? "a case did not run" : r->error;
      return v;
    }
    if (r->worst.size() != def_.criteria.size())
      throw Error("operability search: a case result has " + std::to_string(r->worst.size()) + " criterion values, expected " +
                  std::to_string(def_.criteria.size()));
  }
  v.pass = true;
  for (std::size_t c = 0; c < def_.criteria.size(); ++c) {
    const SearchCriterion& crit = def_.criteria[c];
    const double sign = crit.upper ? 1.0 : -1.0;
    // oriented so that larger is worse; a value nothing sampled (NaN) fails
    std::vector<double> o;
    for (const SearchResult* r : seeds) o.push_back(std::isnan(r->worst[c]) ? INFINITY : sign * r->worst[c]);
    double stat = kNaN;
    switch (def_.combine.kind) {
      case SeedCombination::Kind::All: stat = *std::max_element(o.begin(), o.end()); break;
      case SeedCombination::Kind::Fraction: {
        // the worst of the best `fraction` of the seeds: it meets the limit exactly when that share does
        std::sort(o.begin(), o.end());
        const auto need = static_cast<std::size_t>(std::ceil(def_.combine.fraction * static_cast<double>(o.size()) - 1e-9));
        stat = o[std::max<std::size_t>(need, 1) - 1];
        break;
      }
      case SeedCombination::Kind::Statistic: stat = def_.combine.statistic(o); break;
    }
    const double limit = sign * crit.limit;
    const double scale = crit.limit != 0.0 ? std::abs(crit.limit) : 1.0;
    const double margin = std::isfinite(stat) ? (limit - stat) / scale : -INFINITY;
    v.margin.push_back(margin);
    v.value.push_back(sign * stat);
    if (!(margin >= 0.0)) v.pass = false;
  }
  return v;
}

void OperabilitySearch::consume(const std::vector<SearchCase>& round, const std::vector<SearchResult>& results) {
  if (results.size() != round.size())
    throw Error("operability search: " + std::to_string(results.size()) + " results for a round of " +
                std::to_string(round.size()) + " cases");
  ++rounds_;
  cases_run_ += round.size();
  // group each (cell, level)'s seeds
  std::vector<std::vector<std::vector<const SearchResult*>>> by_level(cells_.size());
  for (std::size_t i = 0; i < round.size(); ++i) {
    const SearchCase& sc = round[i];
    auto& levels = by_level.at(sc.cell);
    if (levels.empty()) levels.resize(levels_);
    levels.at(sc.hs_index).push_back(&results[i]);
  }
  for (std::size_t ci = 0; ci < cells_.size(); ++ci) {
    Cell& c = cells_[ci];
    if (by_level[ci].empty()) continue;
    for (std::size_t k = 0; k < levels_; ++k) {
      const auto& seeds = by_level[ci][k];
      if (seeds.empty()) continue;
      c.verdicts[k] = judge(seeds);
      c.tested[k] = c.verdicts[k].pass ? 1 : -1;
      c.cases += seeds.size();
    }
    c.started = true;
  }
}

std::vector<OperabilityCell> OperabilitySearch::cells() const {
  std::vector<OperabilityCell> out;
  const auto governing = [&](const Verdict& v) {
    return static_cast<std::size_t>(std::min_element(v.margin.begin(), v.margin.end()) - v.margin.begin());
  };
  const auto reason = [&](const Verdict& v) {
    if (!v.error.empty()) return "a case did not run: " + v.error;
    const std::size_t g = governing(v);
    const SearchCriterion& crit = def_.criteria[g];
    return crit.name + " " + fmt(v.value[g]) + (crit.upper ? " > " : " < ") + fmt(crit.limit) + " (" +
           def_.combine.describe() + ")";
  };
  for (const Cell& c : cells_) {
    OperabilityCell o;
    o.tp_s = c.tp_s;
    o.heading_deg = c.heading_deg;
    o.cases = static_cast<int>(c.cases);
    o.seeds = static_cast<int>(def_.seeds.size());
    o.margin = kNaN;
    const auto fail_it = std::find(c.tested.begin(), c.tested.end(), -1);
    const std::size_t f = static_cast<std::size_t>(fail_it - c.tested.begin());
    if (f == 0) {
      const Verdict& v = c.verdicts[0];
      o.governing_criterion = v.error.empty() ? def_.criteria[governing(v)].name : "case_failed";
      if (v.error.empty()) o.margin = v.margin[governing(v)];
      o.note = "even the lowest Hs " + fmt(hsLevel(0)) + " m fails: " + reason(v);
    } else {
      std::size_t p = f;
      while (p-- > 0 && c.tested[p] != 1) {}
      o.hs_max_m = hsLevel(p);
      const Verdict& at = c.verdicts[p];
      if (fail_it == c.tested.end()) {
        const std::size_t g = governing(at);
        o.governing_criterion = def_.criteria[g].name;
        o.margin = at.margin[g];
        o.note = "top of range: passes at the highest Hs " + fmt(hsLevel(p)) + " m";
      } else {
        const Verdict& v = c.verdicts[f];
        if (v.error.empty()) {
          const std::size_t g = governing(v);
          o.governing_criterion = def_.criteria[g].name;
          o.margin = at.margin[g];
        } else {
          o.governing_criterion = "case_failed";
        }
        o.note = "fails at " + fmt(hsLevel(f)) + " m: " + reason(v);
        // a level passing above the lowest failing one
        for (std::size_t k = levels_; k-- > f + 1;) {
          if (c.tested[k] == 1) {
            o.note += "; non-monotonic: " + fmt(hsLevel(k)) + " m passed after " + fmt(hsLevel(f)) +
                      " m failed (hs_max_m stays below the lowest failing Hs)";
            break;
          }
        }
      }
    }
    out.push_back(o);
  }
  return out;
}

std::vector<OperabilityCell> runOperabilitySearch(OperabilitySearch& search, const RoundRunner& run_round) {
  while (!search.done()) {
    const std::vector<SearchCase> round = search.nextRound();
    search.consume(round, run_round(round));
  }
  return search.cells();
}

}  // namespace moonpool::study
