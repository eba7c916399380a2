// The weather-window plots: gnuplot writes both PNGs and leaves no temporary file behind.
#include "study/weather_plots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "render/video_writer.hpp"

namespace fs = std::filesystem;
using namespace moonpool::study;

TEST(WeatherPlots, WritesBothPngsAndCleansUp) {
  try {
    moonpool::render::runProgram({"gnuplot", "--version"});
  } catch (const moonpool::render::VideoError&) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  MetoceanRecord r;
  r.file = "site.csv";
  for (int i = 0; i < 72; ++i)
    r.samples.push_back({unixTime(2020, 1, 31, 0, 0, 0) + i * 3600, 1.0 + std::sin(i / 6.0), 8.0, NAN, NAN, NAN, i + 2});
  OperabilityCell c;
  c.tp_s = 8.0;
  c.hs_max_m = 1.5;
  const WeatherAnalysis a = analyzeWeather(r, OperabilityTable({c}), std::nullopt, WeatherDef{3.0, 1.0, std::nullopt});
  const fs::path dir = fs::temp_directory_path() / ("moonpool_weather_plots_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto files = writeWeatherPlots(dir, a);
  ASSERT_EQ(files.size(), 2u);
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    char sig[8] = {};
    in.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG") << f;
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2u);  // no script or data file left
  fs::remove_all(dir);
}
