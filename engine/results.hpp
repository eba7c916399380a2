#pragma once
// Run results on disk, written so that nothing is lost:
// - timeseries.csv: column t [s] then one column per channel; every row is flushed as written,
//   so a run that is killed leaves a readable series up to its last row;
// - summary.json: written atomically (temporary file, then rename) at the start (status
//   "running"), every few seconds of wall time, and at the end (status "completed" or "stopped"
//   with the reason). Everything in it but the "performance" block is a function of the scene,
//   the seed and the settings only, so two identical runs give identical files apart from it.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/channels.hpp"
#include "engine/forces.hpp"

namespace moonpool {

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
};

struct RunStatus {
  std::string state = "running";  // running | completed | stopped
  std::string reason;             // why it stopped
  double simulated_time = 0.0;    // [s]
  long steps = 0;
  double wall_time = 0.0;         // [s]
};

class RunOutput {
 public:
  // creates dir if needed; throws Error when it cannot write there
  RunOutput(std::filesystem::path dir, RunInfo info, const std::vector<Channel>& channels);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  void writeRow(double t);  // samples every channel
  void addEvent(Event e) { events_.push_back(std::move(e)); }
  const std::vector<Event>& events() const { return events_; }
  const std::vector<ChannelStats>& stats() const { return stats_; }
  // what the scene states, in every summary from now on: its one-line description (as
  // scene.description) and figures such as the sea state (section "sea_state")
  void describeScene(std::string description, std::vector<SummaryItem> items);
  // write summary.json atomically, with the models' figures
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
  std::string line_;
};

// peak resident memory of this process [MiB]
double peakMemoryMiB();

// the shortest text that reads back to the same double ("nan", "inf" for non-finite values)
std::string formatNumber(double v);

}  // namespace moonpool
