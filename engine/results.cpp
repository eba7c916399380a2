#include "engine/results.hpp"

#include <sys/resource.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/error.hpp"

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

RunOutput::RunOutput(std::filesystem::path dir, RunInfo info, const std::vector<Channel>& channels)
    : dir_(std::move(dir)), info_(std::move(info)), channels_(channels), stats_(channels.size()) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  const auto csv_path = dir_ / "timeseries.csv";
  csv_ = std::fopen(csv_path.c_str(), "w");
  if (!csv_) throw Error("cannot write " + csv_path.string() + ": " + std::strerror(errno));
  line_ = "t";
  for (const Channel& c : channels_) line_ += "," + c.name;
  line_ += "\n";
  std::fputs(line_.c_str(), csv_);
  std::fflush(csv_);
}

RunOutput::~RunOutput() {
  if (csv_) std::fclose(csv_);
}

void RunOutput::writeRow(double t) {
  // t = steps * dt carries round-off in its last digits (0.9500000000000001): 12 digits suffice
  char buf[32];
  line_.assign(buf, std::to_chars(buf, buf + sizeof buf, t, std::chars_format::general, 12).ptr);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const double v = channels_[i].read();
    stats_[i].add(t, v);
    line_ += ',';
    line_ += formatNumber(v);
  }
  line_ += '\n';
  std::fputs(line_.c_str(), csv_);
  std::fflush(csv_);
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

void RunOutput::writeSummary(const RunStatus& status, const std::vector<SummaryItem>& items) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["scene"] = {{"name", info_.scene_name}, {"file", info_.scene_file}, {"sha256", info_.scene_sha256}};
  if (!description_.empty()) j["scene"]["description"] = description_;
  j["seed"] = info_.seed;
  j["dt"] = info_.dt;
  j["duration"] = info_.duration;
  j["output_interval"] = info_.output_interval;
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

  const auto path = dir_ / "summary.json";
  const auto tmp = dir_ / "summary.json.tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out) throw Error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

double peakMemoryMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace moonpool
