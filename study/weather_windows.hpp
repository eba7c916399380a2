#pragma once
// Weather windows at a site: which start times of an operation are workable in a metocean record
// and how long one waits for the next. The limit at each record is the operability table
// interpolated at the record's Tp (and heading, when the record gives the wave direction and the
// operation the vessel's heading), times the alpha factor at Tpop = duration + contingency. A
// start t is workable when every record in [t, t + Tpop) is present and within its limit; a
// missing record is never workable.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/alpha_table.hpp"
#include "study/metocean_record.hpp"
#include "study/operability_table.hpp"

namespace moonpool::study {

struct WeatherDef {
  double duration_h = 0.0;                  // planned operation duration [h]
  double contingency_h = 0.0;               // contingency time [h]
  std::optional<double> vessel_heading_deg;  // vessel heading, clockwise from true north [deg]
  double tpopH() const { return duration_h + contingency_h; }
  // problems, each naming the field; empty when valid (Tpop in (0, 72] h)
  std::vector<std::string> validate() const;
};

// The scene's wave heading (direction of travel, counter-clockwise from the vessel's bow, +x) of
// waves coming from wave_dir_from (clockwise from north) at a vessel heading (clockwise from north).
double sceneWaveHeadingDeg(double wave_dir_from_deg, double vessel_heading_deg);

struct WindowStats {
  std::string month;                    // "2012-01", or "all"
  std::size_t records = 0;              // records (slots) in the month
  std::size_t missing_records = 0;      // of which missing (no Hs or Tp)
  std::size_t starts = 0;               // starts whose [t, t + Tpop) lies within the record
  std::size_t workable_starts = 0;
  double workable_start_fraction = 0.0;  // workable_starts / starts
  std::size_t windows = 0;              // runs of consecutive workable starts beginning here
  double mean_wait_h = 0.0;             // from each start to the next workable start; NaN: none
  double p90_wait_h = 0.0;
  std::size_t unresolved_waits = 0;     // starts with no workable start after them in the record
};

struct WeatherAnalysis {
  MetoceanRecord record;                // resampled to the wave cadence
  double cadence_h = 0.0;
  std::size_t records_per_tpop = 0;     // ceil(Tpop / cadence)
  std::vector<double> hs_limit;         // [m] per record: alpha x table limit; NaN when missing
  std::vector<double> alpha;            // per record; NaN when missing
  std::vector<bool> workable_start;     // per record
  std::vector<WindowStats> months;      // in time order, then "all"
  std::vector<std::string> notes;       // what the analysis did, for the output
};

// record: as read (it is resampled here). Throws Error naming the record's file and line when a
// record's Tp lies outside the table's periods, and when def is invalid.
WeatherAnalysis analyzeWeather(const MetoceanRecord& record, const OperabilityTable& table,
                               const std::optional<AlphaTable>& alpha, const WeatherDef& def);

// The columns, in order, of weather_windows.csv.
const std::vector<std::string>& weatherWindowColumns();
// Write weather_windows.csv (through a temporary file renamed into place).
void writeWeatherWindowsCsv(const std::filesystem::path& file, const WeatherAnalysis& analysis);

}  // namespace moonpool::study
