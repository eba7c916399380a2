#pragma once
// Run results on disk, written so that nothing is lost:
// - the time series, in one of two formats: timeseries.csv (column t [s] then one column per
//   channel; every row is flushed as written, so a run that is killed leaves a readable series up
//   to its last row) or timeseries.h5 (engine/timeseries_h5.hpp: written and flushed a chunk of
//   512 rows at a time, so a run that is killed leaves every whole chunk; finished before the
//   final summary);
// - summary.json: written atomically (temporary file, then rename) at the start (status
//   "running"), every few seconds of wall time, and at the end (status "completed" or "stopped"
//   with the reason). Everything in it but the "performance" block is a function of the scene,
//   the seed and the settings only, so two identical runs give identical files apart from it.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/channels.hpp"
#include "engine/forces.hpp"

namespace moonpool {

class Hdf5SeriesWriter;

enum class TimeSeriesFormat { csv, hdf5 };
// "csv" | "hdf5"; Error naming the accepted values otherwise
TimeSeriesFormat parseTimeSeriesFormat(const std::string& text);
// the file name in a run folder: timeseries.csv or timeseries.h5
std::string timeSeriesFile(TimeSeriesFormat f);

// Statistics of one channel over its samples.
struct ChannelStats {
  long count = 0;
  double min = 0.0, max = 0.0, t_min = 0.0, t_max = 0.0;
  double mean = 0.0, m2 = 0.0;  // Welford's running mean and sum of squared deviations
  void add(double t, double v);
  double stddev() const;
};

struct RunInfo {
  std::string scene_name;
  std::string scene_file;
  std::string scene_sha256;
  unsigned long long seed = 0;
  double dt = 0.0;
  double duration = 0.0;
  double output_interval = 0.0;
  double statistics_from = 0.0;  // [s] rows before this time stay out of the channel statistics
  TimeSeriesFormat timeseries = TimeSeriesFormat::csv;
};

struct RunStatus {
  std::string state = "running";  // running | completed | stopped
  std::string reason;             // why it stopped
  double simulated_time = 0.0;    // [s]
  long steps = 0;
  double wall_time = 0.0;         // [s]
};

// A results folder for a new run. A folder that holds an earlier run (summary.json or a
// time series) is renamed to DIR.previous (DIR.previous-2, ... when taken), so that the new
// run's files never sit beside the old ones and no finished result is lost; returns where it
// went (empty when nothing moved). A folder that holds other files is refused (Error): it is not
// a run, and nothing of the user's is moved; a study's case folder (only the runner's case.json and
// log.txt) is used as it is. The folder is created; Error when it cannot be.
std::filesystem::path prepareRunFolder(const std::filesystem::path& dir);

class RunOutput {
 public:
  // creates dir if needed; throws Error when it cannot write there
  RunOutput(std::filesystem::path dir, RunInfo info, const std::vector<Channel>& channels);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // samples every channel; Error when the row cannot be written (disk full): the file then ends
  // at the last whole row (HDF5: the last chunk written), and every later call fails the same way
  void writeRow(double t);
  long rows() const { return rows_; }
  const std::string& writeError() const { return write_error_; }  // "" while every write succeeded
  void addEvent(Event e) { events_.push_back(std::move(e)); }
  const std::vector<Event>& events() const { return events_; }
  const std::vector<ChannelStats>& stats() const { return stats_; }
  // what the scene states, in every summary from now on: its one-line description (as
  // scene.description) and figures such as the sea state (section "sea_state")
  void describeScene(std::string description, std::vector<SummaryItem> items);
  // write summary.json atomically, with the models' figures; Error when it cannot (the previous
  // summary stays). When the folder was deleted while the run wrote it, it is made again first,
  // with the time series so far (read back from the still open file).
  void writeSummary(const RunStatus& status, const std::vector<SummaryItem>& items = {});

 private:
  std::filesystem::path dir_;
  RunInfo info_;
  std::string description_;
  std::vector<SummaryItem> scene_items_;
  const std::vector<Channel>& channels_;
  std::vector<ChannelStats> stats_;
  std::vector<Event> events_;
  std::FILE* csv_ = nullptr;
  std::unique_ptr<Hdf5SeriesWriter> h5_;
  std::vector<double> row_;   // one HDF5 row
  std::string line_;
  long rows_ = 0;
  long bytes_ = 0;            // of the whole rows written
  std::string write_error_;   // set by the first failed write
  void recoverDeletedFolder();
};

// peak resident memory of this process [MiB]
double peakMemoryMiB();

// the shortest text that reads back to the same double ("nan", "inf" for non-finite values)
std::string formatNumber(double v);

}  // namespace moonpool
