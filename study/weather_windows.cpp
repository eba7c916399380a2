#include "study/weather_windows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <unistd.h>

#include "engine/error.hpp"

namespace moonpool::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, const char* spec = "%.4g") {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

// linear-interpolation percentile (p in [0, 1]) of sorted values
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double x = p * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (x - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

}  // namespace

std::vector<std::string> WeatherDef::validate() const {
  std::vector<std::string> p;
  if (!(duration_h > 0.0)) p.push_back("duration: must be > 0 h");
  if (!(contingency_h >= 0.0)) p.push_back("contingency: must be >= 0 h");
  if (duration_h > 0.0 && contingency_h >= 0.0 && tpopH() > kMaxWeatherRestrictedTpopH)
    p.push_back("duration + contingency: Tpop = " + fmt(tpopH()) +
                " h; a weather-restricted operation (DNV-ST-N001) plans at most 72 h");
  if (vessel_heading_deg && !std::isfinite(*vessel_heading_deg)) p.push_back("heading: must be a number of degrees");
  return p;
}

double sceneWaveHeadingDeg(double wave_dir_from_deg, double vessel_heading_deg) {
  // waves travel towards compass (from + 180); the scene counts counter-clockwise from the bow
  const double h = vessel_heading_deg - wave_dir_from_deg - 180.0;
  return std::fmod(std::fmod(h, 360.0) + 360.0, 360.0);
}

WeatherAnalysis analyzeWeather(const MetoceanRecord& input, const OperabilityTable& table,
                               const std::optional<AlphaTable>& alpha_table, const WeatherDef& def) {
  const std::vector<std::string> problems = def.validate();
  if (!problems.empty()) throw Error("weather window: " + problems.front());
  WeatherAnalysis a;
  a.record = resampleToWaveCadence(input);
  const std::vector<MetoceanSample>& s = a.record.samples;
  const std::size_t n = s.size();
  const UnixTime dt = s.size() > 1 ? s[1].t - s[0].t : waveCadence(input);
  a.cadence_h = static_cast<double>(dt) / 3600.0;
  const double tpop = def.tpopH();
  a.records_per_tpop = static_cast<std::size_t>(std::ceil(tpop / a.cadence_h - 1e-9));

  // the limit at every present record
  const bool by_heading = def.vessel_heading_deg && a.record.has_direction && table.headings().size() > 1;
  std::size_t missing = 0, no_direction = 0;
  double alpha_lo = INFINITY, alpha_hi = -INFINITY;
  a.hs_limit.assign(n, kNaN);
  a.alpha.assign(n, kNaN);
  std::vector<bool> within(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!s[i].hasWaves()) {
      ++missing;
      continue;
    }
    std::optional<double> heading;
    if (by_heading) {
      if (std::isfinite(s[i].wave_dir_from)) heading = sceneWaveHeadingDeg(s[i].wave_dir_from, *def.vessel_heading_deg);
      else ++no_direction;
    }
    const std::optional<double> lim = table.hsLimit(s[i].tp, heading);
    if (!lim) {
      char tp[64];
      std::snprintf(tp, sizeof tp, "%g s", s[i].tp);
      throw Error(a.record.file.string() + ":" + std::to_string(s[i].line) + ": Tp " + tp + " (" +
                  formatTime(s[i].t) + ") has no cell in the operability table " + table.file().string() +
                  ", whose periods run from " + fmt(table.tps().front()) + " to " + fmt(table.tps().back()) +
                  " s: extend its Tp axis");
    }
    const double alpha = alpha_table ? alpha_table->alpha(tpop, *lim) : 1.0;
    alpha_lo = std::min(alpha_lo, alpha);
    alpha_hi = std::max(alpha_hi, alpha);
    a.alpha[i] = alpha;
    a.hs_limit[i] = alpha * *lim;
    // records give Hs to 0.01 m: one equal to the limit in decimals is within it, whatever the
    // last bit of the interpolated limit (1e-9 m)
    within[i] = a.hs_limit[i] > 0.0 && s[i].hs <= a.hs_limit[i] + 1e-9;
  }

  // workable starts: the next records_per_tpop records all within (a sliding count)
  const std::size_t m = a.records_per_tpop;
  a.workable_start.assign(n, false);
  std::size_t run = 0;  // consecutive records within, from k on
  std::vector<std::size_t> run_from(n + 1, 0);
  for (std::size_t k = n; k-- > 0;) {
    run = within[k] ? run + 1 : 0;
    run_from[k] = run;
  }
  const auto evaluable = [&](std::size_t i) { return i + m <= n; };
  for (std::size_t i = 0; i < n; ++i) a.workable_start[i] = evaluable(i) && run_from[i] >= m;

  // wait from each evaluable start to the next workable start
  std::vector<double> wait(n, kNaN);
  std::optional<std::size_t> next;
  for (std::size_t k = n; k-- > 0;) {
    if (a.workable_start[k]) next = k;
    if (evaluable(k) && next) wait[k] = static_cast<double>(*next - k) * a.cadence_h;
  }

  // per month, then the whole record
  std::vector<std::string> keys;
  for (const MetoceanSample& x : s) {
    const std::string mo = formatMonth(x.t);
    if (keys.empty() || keys.back() != mo) keys.push_back(mo);
  }
  keys.push_back("all");
  for (const std::string& key : keys) {
    WindowStats w;
    w.month = key;
    std::vector<double> waits;
    for (std::size_t i = 0; i < n; ++i) {
      if (key != "all" && formatMonth(s[i].t) != key) continue;
      ++w.records;
      if (!s[i].hasWaves()) ++w.missing_records;
      if (!evaluable(i)) continue;
      ++w.starts;
      if (a.workable_start[i]) {
        ++w.workable_starts;
        if (i == 0 || !a.workable_start[i - 1]) ++w.windows;
      }
      if (std::isfinite(wait[i])) waits.push_back(wait[i]);
      else ++w.unresolved_waits;
    }
    std::sort(waits.begin(), waits.end());
    w.workable_start_fraction = w.starts ? static_cast<double>(w.workable_starts) / static_cast<double>(w.starts) : kNaN;
    double sum = 0.0;
    for (const double x : waits) sum += x;
    w.mean_wait_h = waits.empty() ? kNaN : sum / static_cast<double>(waits.size());
    w.p90_wait_h = percentile(waits, 0.9);
    a.months.push_back(w);
  }

  // what was done, for the output
  a.notes = a.record.notes;
  a.notes.push_back("Tpop = " + fmt(def.duration_h) + " h duration + " + fmt(def.contingency_h) +
                    " h contingency = " + fmt(tpop) + " h: a start needs " + std::to_string(m) +
                    " consecutive records within the limit");
  if (alpha_table)
    a.notes.push_back("alpha from " + alpha_table->file().string() + " at Tpop " + fmt(tpop) + " h: " +
                      fmt(alpha_lo, "%.3f") + " to " + fmt(alpha_hi, "%.3f"));
  else
    a.notes.push_back("no alpha table given: alpha = 1 (the limits are the operability table's, with no "
                      "allowance for forecast uncertainty)");
  if (table.headings().size() == 1)
    a.notes.push_back("the operability table has one heading (" + fmt(table.headings().front()) + " deg): used for every record");
  else if (by_heading)
    a.notes.push_back("limits interpolated at each record's wave heading relative to the vessel heading " +
                      fmt(*def.vessel_heading_deg) + " deg" +
                      (no_direction ? "; " + std::to_string(no_direction) +
                                          " records without a wave direction take the smallest limit over the headings"
                                    : ""));
  else
    a.notes.push_back(std::string(def.vessel_heading_deg ? "the record gives no wave direction"
                                                         : "no vessel heading given (--heading-deg)") +
                      ": every record takes the smallest limit over the table's headings");
  a.notes.push_back(std::to_string(missing) + " missing records count as not workable: no start whose [t, t + Tpop) holds one is workable");
  const WindowStats& all = a.months.back();
  if (all.unresolved_waits)
    a.notes.push_back(std::to_string(all.unresolved_waits) +
                      " starts have no workable start after them before the record ends: left out of the waiting times");
  return a;
}

const std::vector<std::string>& weatherWindowColumns() {
  static const std::vector<std::string> columns = {"month",       "records",     "workable_start_fraction",
                                                   "windows",     "mean_wait_h", "p90_wait_h",
                                                   "missing_records", "unresolved_waits"};
  return columns;
}

void writeWeatherWindowsCsv(const std::filesystem::path& file, const WeatherAnalysis& a) {
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    const auto& cols = weatherWindowColumns();
    for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
    out << "\n";
    for (const WindowStats& w : a.months) {
      out << w.month << "," << w.records << "," << fmt(w.workable_start_fraction) << "," << w.windows << ","
          << fmt(w.mean_wait_h) << "," << fmt(w.p90_wait_h) << "," << w.missing_records << "," << w.unresolved_waits
          << "\n";
    }
    if (!out) throw Error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace moonpool::study
