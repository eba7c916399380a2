#include "engine/results.hpp"

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/error.hpp"
#include "engine/timeseries_h5.hpp"

namespace moonpool {

void ChannelStats::add(double t, double v) {
  if (count == 0 || v < min) {
    min = v;
    t_min = t;
  }
  if (count == 0 || v > max) {
    max = v;
    t_max = t;
  }
  ++count;
  const double d = v - mean;
  mean += d / static_cast<double>(count);
  m2 += d * (v - mean);
}

double ChannelStats::stddev() const { return count > 1 ? std::sqrt(m2 / static_cast<double>(count)) : 0.0; }

std::string formatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

TimeSeriesFormat parseTimeSeriesFormat(const std::string& text) {
  if (text == "csv") return TimeSeriesFormat::csv;
  if (text == "hdf5") return TimeSeriesFormat::hdf5;
  throw Error("time-series format '" + text + "': expected csv or hdf5");
}

std::string timeSeriesFile(TimeSeriesFormat f) { return f == TimeSeriesFormat::hdf5 ? "timeseries.h5" : "timeseries.csv"; }

std::filesystem::path prepareRunFolder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::filesystem::path moved;
  // a study's case folder, laid out by the study runner for this run: its case.json and log.txt stay
  const auto studyCaseFile = [](const fs::directory_entry& e) {
    const std::string name = e.path().filename().string();
    return e.is_regular_file() && (name == "case.json" || name == "log.txt");
  };
  if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec)) {
    if (std::all_of(fs::directory_iterator(dir, ec), fs::directory_iterator(), studyCaseFile)) return moved;
    if (!fs::exists(dir / "summary.json") && !fs::exists(dir / "timeseries.csv") && !fs::exists(dir / "timeseries.h5"))
      throw Error(dir.string() + ": the folder holds files that are not a Moonpool run; give --out a new or empty folder");
    if (fs::equivalent(dir, fs::current_path(), ec))
      throw Error(dir.string() + ": is the current folder and holds a run; give --out a folder of its own");
    std::string stem = dir.string();
    while (stem.size() > 1 && stem.back() == '/') stem.pop_back();
    moved = stem + ".previous";
    for (int i = 2; fs::exists(moved); ++i) moved = stem + ".previous-" + std::to_string(i);
    fs::rename(stem, moved, ec);
    if (ec) throw Error(dir.string() + ": holds an earlier run, which cannot be moved aside to " + moved.string() + ": " + ec.message());
  } else if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw Error(dir.string() + ": exists and is not a folder");
  }
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create the results folder " + dir.string() + ": " + ec.message());
  return moved;
}

RunOutput::RunOutput(std::filesystem::path dir, RunInfo info, const std::vector<Channel>& channels)
    : dir_(std::move(dir)), info_(std::move(info)), channels_(channels), stats_(channels.size()) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (info_.timeseries == TimeSeriesFormat::hdf5) {
    std::vector<std::string> names, units;
    for (const Channel& c : channels_) {
      names.push_back(c.name);
      units.push_back(c.unit);
    }
    h5_ = std::make_unique<Hdf5SeriesWriter>(dir_ / "timeseries.h5", names, units);
    row_.resize(channels_.size());
    return;
  }
  const auto csv_path = dir_ / "timeseries.csv";
  // read and write: a folder deleted during the run is made again from what this file holds
  csv_ = std::fopen(csv_path.c_str(), "w+");
  if (!csv_) throw Error("cannot write " + csv_path.string() + ": " + std::strerror(errno));
  line_ = "t";
  for (const Channel& c : channels_) line_ += "," + c.name;
  line_ += "\n";
  if (std::fputs(line_.c_str(), csv_) < 0 || std::fflush(csv_) != 0)
    throw Error("cannot write " + csv_path.string() + ": " + std::strerror(errno));
  bytes_ = static_cast<long>(line_.size());
}

RunOutput::~RunOutput() {
  if (csv_) std::fclose(csv_);
}

void RunOutput::writeRow(double t) {
  if (h5_) {
    if (!write_error_.empty()) throw Error(write_error_);
    const bool in_stats = t >= info_.statistics_from - 1e-9 * std::max(1.0, t);
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      row_[i] = channels_[i].read();
      if (in_stats) stats_[i].add(t, row_[i]);
    }
    try {
      h5_->append(t, row_.data());
    } catch (const Error& e) {
      write_error_ = e.what();
      throw;
    }
    ++rows_;
    return;
  }
  // t = steps * dt carries round-off in its last digits (0.9500000000000001): 12 digits suffice
  char buf[32];
  line_.assign(buf, std::to_chars(buf, buf + sizeof buf, t, std::chars_format::general, 12).ptr);
  // t = steps * dt carries round-off: a row at statistics_from is in
  const bool in_stats = t >= info_.statistics_from - 1e-9 * std::max(1.0, t);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const double v = channels_[i].read();
    if (in_stats) stats_[i].add(t, v);
    line_ += ',';
    line_ += formatNumber(v);
  }
  line_ += '\n';
  if (write_error_.empty() && (std::fputs(line_.c_str(), csv_) < 0 || std::fflush(csv_) != 0)) {
    // cut a part-written row off, so that the file ends at a whole row
    const int err = errno;
    std::clearerr(csv_);
    if (ftruncate(fileno(csv_), bytes_) == 0) std::fseek(csv_, bytes_, SEEK_SET);
    char at[32];
    std::snprintf(at, sizeof at, "%.12g", t);
    write_error_ = "cannot write " + (dir_ / "timeseries.csv").string() + " at t = " + at + " s (" + std::strerror(err) +
                   "): it holds the " + std::to_string(rows_) + " rows before";
  }
  if (!write_error_.empty()) throw Error(write_error_);
  ++rows_;
  bytes_ += static_cast<long>(line_.size());
}

void RunOutput::recoverDeletedFolder() {
  struct stat st {};
  if (!csv_ || fstat(fileno(csv_), &st) != 0 || st.st_nlink > 0) return;
  // the file is open, its rows are still readable: write them into a new folder of the same name
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  const auto csv_path = dir_ / "timeseries.csv";
  std::FILE* fresh = std::fopen(csv_path.c_str(), "w+");
  if (!fresh) throw Error("the results folder " + dir_.string() + " was deleted during the run and cannot be made again: " + std::strerror(errno));
  std::fflush(csv_);
  std::rewind(csv_);
  char buf[1 << 16];
  long copied = 0;
  for (std::size_t n; copied < bytes_ && (n = std::fread(buf, 1, sizeof buf, csv_)) > 0; copied += static_cast<long>(n))
    std::fwrite(buf, 1, std::min<std::size_t>(n, static_cast<std::size_t>(bytes_ - copied)), fresh);
  const bool ok = std::fflush(fresh) == 0;
  std::fclose(csv_);
  csv_ = fresh;
  std::fseek(csv_, bytes_, SEEK_SET);
  if (!ok) throw Error("the results folder " + dir_.string() + " was deleted during the run; writing it again failed: " + std::strerror(errno));
  std::fprintf(stderr, "warning: the results folder %s was deleted during the run: made it again with the %ld rows so far\n",
               dir_.c_str(), rows_);
}

namespace {

// JSON has no NaN or infinity: write them as null
nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void RunOutput::describeScene(std::string description, std::vector<SummaryItem> items) {
  description_ = std::move(description);
  scene_items_ = std::move(items);
}

void RunOutput::writeSummary(const RunStatus& status_in, const std::vector<SummaryItem>& items) {
  using nlohmann::ordered_json;
  RunStatus status = status_in;
  // a final summary: the HDF5 file is finished first, so that "completed" never stands beside a
  // series that lacks its last rows
  if (h5_ && write_error_.empty() && status.state != "running") {
    try {
      h5_->finish();
    } catch (const Error& e) {
      write_error_ = e.what();
    }
  }
  if (h5_ && !write_error_.empty() && status.state != "stopped") {
    status.state = "stopped";
    status.reason = write_error_;
  }
  ordered_json j;
  j["scene"] = {{"name", info_.scene_name}, {"file", info_.scene_file}, {"sha256", info_.scene_sha256}};
  if (!description_.empty()) j["scene"]["description"] = description_;
  j["seed"] = info_.seed;
  j["dt"] = info_.dt;
  j["duration"] = info_.duration;
  j["output_interval"] = info_.output_interval;
  if (info_.statistics_from > 0.0) j["statistics_from"] = info_.statistics_from;
  j["status"] = status.state;
  if (!status.reason.empty()) j["reason"] = status.reason;
  j["simulated_time"] = status.simulated_time;
  j["steps"] = status.steps;
  ordered_json ch = ordered_json::object();
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const ChannelStats& s = stats_[i];
    ch[channels_[i].name] = {{"unit", channels_[i].unit},       {"min", number(s.min)},
                             {"t_min", s.t_min},                {"max", number(s.max)},
                             {"t_max", s.t_max},                {"mean", number(s.mean)},
                             {"std", number(s.stddev())},       {"range", number(s.max - s.min)},
                             {"samples", s.count}};
  }
  j["channels"] = std::move(ch);
  ordered_json ev = ordered_json::array();
  for (const Event& e : events_) {
    ordered_json o = {{"t", e.t}, {"type", e.type}, {"subject", e.subject}, {"detail", e.detail}};
    for (const auto& [k, v] : e.values) o[k] = number(v);
    ev.push_back(std::move(o));
  }
  j["events"] = std::move(ev);
  const std::vector<SummaryItem>* lists[] = {&scene_items_, &items};
  for (const std::vector<SummaryItem>* list : lists) {
    for (const SummaryItem& it : *list) {
      ordered_json& slot = j[it.section][it.subject][it.key];
      slot = it.text.empty() ? number(it.value) : ordered_json(it.text);
    }
  }
  const double rtf = status.wall_time > 0.0 ? status.simulated_time / status.wall_time : 0.0;
  j["performance"] = {{"wall_time_s", status.wall_time},
                      {"real_time_factor", rtf},
                      {"peak_memory_MiB", peakMemoryMiB()}};

  recoverDeletedFolder();
  const auto path = dir_ / "summary.json";
  const auto tmp = dir_ / "summary.json.tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      const std::string what = "cannot write " + path.string() +
                               " (disk full or the folder not writable): the previous summary stays, not marked completed";
      if (write_error_.empty()) write_error_ = what;
      else if (write_error_.find(what) == std::string::npos) write_error_ += "; " + what;
      throw Error(write_error_);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error("cannot write " + path.string() + ": " + ec.message());
}

double peakMemoryMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace moonpool
