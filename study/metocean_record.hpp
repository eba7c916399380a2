#pragma once
// Metocean records at a site: the sea state (Hs, Tp, wave direction) and wind over time, read from
// NDBC standard meteorological files (historical: oldest first, 9s for missing; realtime: newest
// first, MM for missing, a units header line) or a plain CSV, and resampled to the record's wave
// cadence so that every slot of a regular time grid is one record, present or missing.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace moonpool::study {

// Seconds since 1970-01-01 00:00 UTC.
using UnixTime = std::int64_t;

// One row of a record; a value not given or missing is NaN.
struct MetoceanSample {
  UnixTime t = 0;
  double hs = 0.0;             // significant wave height [m]
  double tp = 0.0;             // peak (dominant) wave period [s]
  double wave_dir_from = 0.0;  // direction the waves come from, clockwise from true north [deg]
  double wind_speed = 0.0;     // [m/s]
  double wind_dir_from = 0.0;  // direction the wind comes from, clockwise from true north [deg]
  int line = 0;                // line of the file it was read from (0: a slot no line filled)
  bool hasWaves() const;       // Hs and Tp both present
};

struct MetoceanRecord {
  std::filesystem::path file;
  std::string format;                  // "NDBC historical", "NDBC realtime", "CSV"
  std::vector<MetoceanSample> samples;  // oldest first, times strictly increasing
  bool has_direction = false;          // some sample gives wave_dir_from
  std::vector<std::string> notes;      // what reading and resampling did, for the output
};

// Read an NDBC standard meteorological file, historical or realtime (told apart by the order of
// its times). Throws Error naming the file and line when a column (WVHT, DPD) is missing, a row is
// malformed, or times go back and forth.
MetoceanRecord readNdbc(const std::filesystem::path& file);

// Read a CSV with a header naming its columns: time, hs, tp, and optionally wave_dir_from,
// wind_speed, wind_dir_from. time is ISO 8601 UTC (2012-01-01T00:50[:00][Z], or a space for T);
// an empty field or "nan" is missing. Errors name the file and line.
MetoceanRecord readMetoceanCsv(const std::filesystem::path& file);

// readMetoceanCsv for a .csv file, readNdbc otherwise.
MetoceanRecord readMetoceanRecord(const std::filesystem::path& file);

// The wave cadence [s]: the most common interval between successive samples with waves.
// Throws Error when fewer than two samples have waves.
UnixTime waveCadence(const MetoceanRecord& record);

// The record on a regular grid at its wave cadence, anchored at the first sample with waves: each
// slot takes the sample with waves nearest its time (within half a cadence), and the wind of the
// nearest sample with wind; slots without such a sample are missing (NaN). Adds a note saying
// what it did (rows in, slots out, slots without waves, samples dropped).
MetoceanRecord resampleToWaveCadence(const MetoceanRecord& record);

// "2012-01-01 00:50" (UTC) and "2012-01" of a time.
std::string formatTime(UnixTime t);
std::string formatMonth(UnixTime t);
// seconds since the epoch of a UTC calendar date and time
UnixTime unixTime(int year, int month, int day, int hour, int minute, int second);

}  // namespace moonpool::study
