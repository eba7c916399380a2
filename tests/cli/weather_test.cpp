// `moonpool weather` end to end: the realtime sample and the real NDBC year give their tables
// and plots; bad input (a record without Hs, a table without the record's periods, a malformed
// alpha table) is a clear error naming file and line, exit code 1, with nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "render/video_writer.hpp"

namespace fs = std::filesystem;
using moonpool::render::runProgram;

namespace {

fs::path tempDir() { return fs::temp_directory_path() / ("moonpool_cli_weather_" + std::to_string(getpid())); }

// the test's files go when the test program ends
const struct RemoveAtExit {
  ~RemoveAtExit() {
    std::error_code ec;
    fs::remove_all(tempDir(), ec);
  }
} kRemoveAtExit;

fs::path freshDir(const std::string& name) {
  const fs::path d = tempDir() / name;
  fs::remove_all(d);
  return d;
}

fs::path writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// illustrative: Hs_max 1.5-2.5 m over Tp 2-20 s at one heading
std::string table(double tp_lo = 2.0, double tp_hi = 20.0) {
  std::ostringstream t;
  t << "tp_s,heading_deg,hs_max_m,governing_criterion,margin,cases,seeds,note\n"
    << tp_lo << ",90,1.5,no_slack,0.02,27,3,\n"
    << tp_hi << ",90,2.5,wire_tension,0.03,27,3,\n";
  return t.str();
}

const fs::path kSample = fs::path(MOONPOOL_TEST_DATA) / "ndbc_realtime_sample.txt";
const fs::path kNdbc = fs::path(MOONPOOL_SHARED_DIR) / "data/metocean/ndbc_44005_2012.txt";

}  // namespace

TEST(CliWeather, RealtimeSampleGivesTablesAndPlots) {
  const fs::path dir = freshDir("sample");
  const fs::path op = writeFile(dir / "in/operability.csv", table());
  const fs::path out = dir / "out";
  const auto r = runProgram({MOONPOOL_BINARY, "weather", kSample.string(), "--operability", op.string(), "--duration",
                             "1", "--contingency", "0.5", "--heading-deg", "0", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("resampled to the wave cadence of 30 min"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("no alpha table given: alpha = 1"), std::string::npos);
  const auto rows = lines(out / "weather_windows.csv");
  ASSERT_EQ(rows.size(), 3u);  // header, 2024-05, all
  EXPECT_EQ(rows[0], "month,records,workable_start_fraction,windows,mean_wait_h,p90_wait_h,missing_records,unresolved_waits");
  // 16 records, 2 missing (07:40, 09:10); Tpop 1.5 h = 3 records, Hs 1.00-1.75 m below the
  // 1.5-2.5 m limits: 14 starts of which those not touching a missing record are workable
  EXPECT_EQ(rows[2].substr(0, 7), "all,16,");
  EXPECT_EQ(lines(out / "weather_records.csv").size(), 17u);
  EXPECT_GT(fs::file_size(out / "weather_hs.png"), 1000u);
  EXPECT_GT(fs::file_size(out / "weather_monthly.png"), 1000u);
}

TEST(CliWeather, RealNdbcYear) {
  if (!fs::exists(kNdbc)) GTEST_SKIP() << "no " << kNdbc << " (the shared metocean records are absent)";
  const fs::path dir = freshDir("ndbc");
  const fs::path op = writeFile(dir / "in/operability.csv", table());
  const auto r = runProgram({MOONPOOL_BINARY, "weather", kNdbc.string(), "--operability", op.string(), "--duration", "12",
                             "--contingency", "6", "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto rows = lines(dir / "out/weather_windows.csv");
  ASSERT_EQ(rows.size(), 1u + 13u + 1u);  // header, 2011-12 to 2012-12, all
  EXPECT_EQ(rows[1].substr(0, 10), "2011-12,1,");
  EXPECT_EQ(rows.back().substr(0, 9), "all,8359,");
  EXPECT_NE(r.stdout_text.find("41 records missing (12 with no row near, 29 whose rows lack Hs or Tp)"), std::string::npos)
      << r.stdout_text;
}

TEST(CliWeather, BadInputIsAClearErrorAndWritesNothing) {
  const fs::path dir = freshDir("bad");
  const fs::path op = writeFile(dir / "in/operability.csv", table());
  const fs::path out = dir / "out";
  const auto run = [&](const fs::path& record, const fs::path& table_file, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {MOONPOOL_BINARY, "weather", record.string(), "--operability", table_file.string(),
                                     "--duration", "2", "--out", out.string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return runProgram(argv);
  };
  const fs::path no_hs = writeFile(dir / "in/no_hs.csv", "time,tp\n2020-01-01T00:00,8\n");
  auto r = run(no_hs, op);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.stderr_text.find("no_hs.csv:1: no 'hs' column"), std::string::npos) << r.stderr_text;
  // the sample's periods are 8.0-9.5 s; a table of 10-20 s has no cell for them
  const fs::path narrow = writeFile(dir / "in/narrow.csv", table(10.0, 20.0));
  r = run(kSample, narrow);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.stderr_text.find("ndbc_realtime_sample.txt:48: Tp 8 s (2024-05-01 04:10) has no cell"), std::string::npos)
      << r.stderr_text;
  const fs::path alpha = writeFile(dir / "in/alpha.csv", "tpop_h, 1, 2\n12, 0.7\n");
  r = run(kSample, op, {"--alpha", alpha.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.stderr_text.find("alpha.csv:2: expected 3 values"), std::string::npos) << r.stderr_text;
  r = run(kSample, op, {"--contingency", "80"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.stderr_text.find("at most 72 h"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(fs::exists(out));
}
