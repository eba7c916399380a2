// The moonpool program end to end: a run writes its results, video and report; a run that
// cannot encode video still writes its results and says why; a replay renders the same frames;
// bad input is a clear error with exit code 1; the HDF5 time series gives the same summary, series
// and plots as the CSV one.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "render/image.hpp"
#include "render/plots.hpp"
#include "render/video_writer.hpp"

namespace moonpool {
namespace {

using render::runProgram;

std::filesystem::path freshDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("moonpool_cli_" + name);
  std::filesystem::remove_all(d);
  return d;
}

nlohmann::json summaryOf(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

TEST(Cli, DefaultSceneRunsWithVideoReportAndReplay) {
  const auto dir = freshDir("demo");
  const auto r = runProgram({MOONPOOL_BINARY, "run", "splash_drop", "--out", dir.string(), "--set",
                             "simulation.duration=2", "--set", "video.stills=[1]", "--set", "video.width=320",
                             "--set", "video.height=180"});
  ASSERT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("video:       " + (dir / "video.mp4").string()), std::string::npos) << r.stdout_text;
  const auto s = summaryOf(dir);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["video"]["video.mp4"]["status"], "written");
  EXPECT_TRUE(s.contains("splash_zone"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report.html"));
  // the still a replay renders equals the one rendered during the run
  const auto rr = runProgram({MOONPOOL_BINARY, "render", dir.string()});
  ASSERT_EQ(rr.exit_code, 0) << rr.stdout_text << rr.stderr_text;
  std::string still;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().rfind("still_", 0) == 0) still = e.path().filename().string();
  ASSERT_FALSE(still.empty());
  const render::Image live = render::readPng((dir / still).string());
  const render::Image again = render::readPng((dir / "replay_default" / still).string());
  EXPECT_TRUE(live.rgba == again.rgba);
  std::filesystem::remove_all(dir);
}

TEST(Cli, RunWithoutEncoderKeepsResultsAndSaysWhy) {
  const auto dir = freshDir("noffmpeg");
  const auto r = runProgram({MOONPOOL_BINARY, "run", "splash_drop", "--out", dir.string(), "--set",
                             "simulation.duration=1", "--set", "video.ffmpeg=/nonexistent/ffmpeg"});
  ASSERT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("video:       not rendered: no video written (stills only)"), std::string::npos)
      << r.stdout_text;
  const auto s = summaryOf(dir);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_NE(s["video"]["video.mp4"]["status"].get<std::string>().find("ffmpeg"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "timeseries.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "video.mp4"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, Hdf5TimeSeriesGivesTheSameSummarySeriesAndPlotsAsCsv) {
  const auto csv = freshDir("series_csv"), h5 = freshDir("series_h5");
  const std::vector<std::string> run = {MOONPOOL_BINARY, "run", "splash_drop", "--set", "simulation.duration=2",
                                        "--set", "video.enabled=false", "--out"};
  auto a = run, b = run;
  a.push_back(csv.string());
  b.insert(b.end(), {h5.string(), "--timeseries", "hdf5"});
  const auto ra = runProgram(a), rb = runProgram(b);
  ASSERT_EQ(ra.exit_code, 0) << ra.stderr_text;
  ASSERT_EQ(rb.exit_code, 0) << rb.stderr_text;
  EXPECT_NE(rb.stdout_text.find("time series: " + (h5 / "timeseries.h5").string()), std::string::npos) << rb.stdout_text;
  EXPECT_FALSE(std::filesystem::exists(h5 / "timeseries.csv"));
  nlohmann::json sa = summaryOf(csv), sb = summaryOf(h5);
  sa.erase("performance");
  sb.erase("performance");
  EXPECT_EQ(sa, sb);
  const render::TimeSeries ta = render::readRunTimeSeries(csv), tb = render::readRunTimeSeries(h5);
  ASSERT_EQ(ta.names, tb.names);
  ASSERT_EQ(ta.t.size(), tb.t.size());
  ASSERT_EQ(ta.t.size(), 41u);  // 2 s every 0.05 s
  for (std::size_t r = 0; r < ta.t.size(); ++r) {
    // the CSV writes t with 12 significant digits (t = steps * dt carries round-off), HDF5 all of them
    ASSERT_NEAR(ta.t[r], tb.t[r], 1e-12 * std::max(1.0, ta.t[r])) << r;
    for (std::size_t c = 0; c < ta.names.size(); ++c)  // values: shortest round trip in CSV, so equal
      ASSERT_TRUE(ta.values[c][r] == tb.values[c][r] || (std::isnan(ta.values[c][r]) && std::isnan(tb.values[c][r])))
          << ta.names[c] << " row " << r;
  }
  // the plots drawn from either are the same images
  int plots = 0;
  for (const auto& e : std::filesystem::directory_iterator(csv)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("plot_", 0) != 0) continue;
    ++plots;
    ASSERT_TRUE(std::filesystem::exists(h5 / name)) << name;
    EXPECT_TRUE(render::readPng(e.path().string()).rgba == render::readPng((h5 / name).string()).rgba) << name;
  }
  EXPECT_GT(plots, 0);
  std::filesystem::remove_all(csv);
  std::filesystem::remove_all(h5);
}

TEST(Cli, BadInputIsAClearErrorWithExitCodeOne) {
  const auto r = runProgram({MOONPOOL_BINARY, "check", "splash_drop", "--set", "environment.waves.hz=2"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.stderr_text.find("environment.waves.hz: unknown key (did you mean 'hs'?)"), std::string::npos)
      << r.stderr_text;
  const auto n = runProgram({MOONPOOL_BINARY, "run", "splash_dorp"});
  EXPECT_EQ(n.exit_code, 1);
  EXPECT_NE(n.stderr_text.find("did you mean 'splash_drop'?"), std::string::npos) << n.stderr_text;
}

TEST(Cli, EveryBuiltInSceneRunsHeadless) {
  const auto list = runProgram({MOONPOOL_BINARY, "scenes"});
  ASSERT_EQ(list.exit_code, 0);
  std::istringstream lines(list.stdout_text);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const std::string name = line.substr(0, line.find(' '));
    SCOPED_TRACE(name);
    const auto dir = freshDir("scene_" + name);
    const auto r = runProgram({MOONPOOL_BINARY, "run", name, "--out", dir.string(), "--set", "simulation.duration=1",
                               "--set", "video.enabled=false"});
    EXPECT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
    EXPECT_EQ(summaryOf(dir)["status"], "completed");
    std::filesystem::remove_all(dir);
    ++n;
  }
  EXPECT_GE(n, 2);
}

}  // namespace
}  // namespace moonpool
