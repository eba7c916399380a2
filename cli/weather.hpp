#pragma once
// `moonpool weather RECORD --operability FILE --duration HOURS [--contingency HOURS] [--alpha TABLE]
// [--heading-deg H] [--out DIR]`: the workable starts of an operation in a metocean record.

#include <filesystem>
#include <optional>
#include <string>

namespace moonpool::cli {

struct WeatherRequest {
  std::filesystem::path record;       // NDBC file or CSV
  std::filesystem::path operability;  // operability.csv
  double duration_h = 0.0;
  double contingency_h = 0.0;
  std::optional<std::filesystem::path> alpha;  // alpha factor table (CSV)
  std::optional<double> heading_deg;           // vessel heading, clockwise from north
  std::optional<std::filesystem::path> out;    // default runs/weather-<record>-<timestamp>/
};

// Writes DIR/weather_windows.csv, DIR/weather_records.csv, DIR/weather_notes.txt and the plots;
// prints the notes and the whole record's figures. Throws Error on bad input; returns the exit code.
int weatherCommand(const WeatherRequest& request);

}  // namespace moonpool::cli
