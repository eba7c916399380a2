#include "cli/weather.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <unistd.h>

#include "engine/error.hpp"
#include "study/weather_plots.hpp"
#include "study/weather_windows.hpp"

namespace moonpool::cli {
namespace {

namespace fs = std::filesystem;

fs::path defaultOutDir(const fs::path& record) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  const std::string base = "weather-" + record.stem().string() + "-" + stamp;
  fs::path dir = fs::path("runs") / base;
  for (int i = 2; fs::exists(dir); ++i) dir = fs::path("runs") / (base + "-" + std::to_string(i));
  return dir;
}

std::string num(double v, const char* spec = "%.4g") {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

// write text to file through a temporary file renamed into place
void writeFile(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw Error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

}  // namespace

int weatherCommand(const WeatherRequest& req) {
  study::WeatherDef def;
  def.duration_h = req.duration_h;
  def.contingency_h = req.contingency_h;
  def.vessel_heading_deg = req.heading_deg;
  const std::vector<std::string> problems = def.validate();
  if (!problems.empty()) throw Error("moonpool weather: --" + problems.front());
  // everything is read and checked before anything is written
  const study::MetoceanRecord record = study::readMetoceanRecord(req.record);
  const study::OperabilityTable table = study::OperabilityTable::read(req.operability);
  std::optional<study::AlphaTable> alpha;
  if (req.alpha) alpha = study::AlphaTable::read(*req.alpha);
  const study::WeatherAnalysis a = study::analyzeWeather(record, table, alpha, def);

  const fs::path out = req.out ? *req.out : defaultOutDir(req.record);
  fs::create_directories(out);
  study::writeWeatherWindowsCsv(out / "weather_windows.csv", a);
  std::string rows = "time,hs_m,tp_s,wave_dir_from_deg,hs_limit_m,alpha,workable_start\n";
  for (std::size_t i = 0; i < a.record.samples.size(); ++i) {
    const study::MetoceanSample& s = a.record.samples[i];
    rows += study::formatTime(s.t) + "," + num(s.hs) + "," + num(s.tp) + "," + num(s.wave_dir_from) + "," +
            num(a.hs_limit[i]) + "," + num(a.alpha[i]) + "," + (a.workable_start[i] ? "1" : "0") + "\n";
  }
  writeFile(out / "weather_records.csv", rows);
  std::string notes;
  for (const std::string& n : a.notes) notes += n + "\n";
  writeFile(out / "weather_notes.txt", notes);

  std::printf("%s", notes.c_str());
  const study::WindowStats& all = a.months.back();
  std::printf("whole record: %zu records, workable start fraction %s, %zu windows, mean wait %s h, p90 wait %s h\n",
              all.records, num(all.workable_start_fraction, "%.3f").c_str(), all.windows, num(all.mean_wait_h).c_str(),
              num(all.p90_wait_h).c_str());
  std::printf("wrote %s (per month), weather_records.csv, weather_notes.txt\n", (out / "weather_windows.csv").string().c_str());
  for (const fs::path& p : study::writeWeatherPlots(out, a)) std::printf("plot %s\n", p.string().c_str());
  return 0;
}

}  // namespace moonpool::cli
