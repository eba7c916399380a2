// The HDF5 time series: a round trip keeps every value bit for bit (NaN and infinities
// included) with its unit and the channel order; a writer killed outright leaves a file that
// reads back up to its last flush; the standard HDF5 tools (h5ls, h5dump) read the file.

#include "engine/timeseries_h5.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "engine/error.hpp"
#include "render/video_writer.hpp"

namespace moonpool {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("moonpool_h5_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// row r of channel c: distinct, not round in decimal, with NaN and infinities in channel 2
double value(long r, std::size_t c) {
  if (c == 2 && r % 97 == 5) return std::numeric_limits<double>::quiet_NaN();
  if (c == 2 && r % 101 == 7) return -std::numeric_limits<double>::infinity();
  // a smooth curve in plain arithmetic (a vectorised sin may differ in the last bit between loops)
  const double x = 0.001 * static_cast<double>(r) + static_cast<double>(c);
  return (x * x * x / 7.0 - x / 3.0) * 1e3;
}

const std::vector<std::string> kNames = {"barge.z", "crane.hook.tension", "bumper_1.force"};
const std::vector<std::string> kUnits = {"m", "N", "N"};

void writeRows(Hdf5SeriesWriter& w, long from, long to) {
  double row[3];
  for (long r = from; r < to; ++r) {
    for (std::size_t c = 0; c < 3; ++c) row[c] = value(r, c);
    w.append(0.05 * static_cast<double>(r), row);
  }
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool installed(const std::string& program) {
  try {
    return render::runProgram({program, "--version"}).exit_code == 0;
  } catch (const std::exception&) {
    return false;
  }
}

std::string output(const std::vector<std::string>& argv) { return render::runProgram(argv).stdout_text; }

TEST(TimeSeriesH5, RoundTripKeepsValuesUnitsAndOrder) {
  const auto dir = freshDir("roundtrip");
  const long rows = 10000;  // 19 whole chunks of 512 rows and a part chunk
  {
    Hdf5SeriesWriter w(dir / "timeseries.h5", kNames, kUnits);
    writeRows(w, 0, rows);
  }
  const Hdf5Series s = readHdf5Series(dir / "timeseries.h5");
  EXPECT_EQ(s.names, kNames);
  EXPECT_EQ(s.units, kUnits);
  ASSERT_EQ(s.t.size(), static_cast<std::size_t>(rows));
  ASSERT_EQ(s.values.size(), 3u);
  for (long r = 0; r < rows; ++r) {
    ASSERT_TRUE(sameBits(s.t[r], 0.05 * static_cast<double>(r))) << r;
    for (std::size_t c = 0; c < 3; ++c)
      ASSERT_TRUE(sameBits(s.values[c][r], value(r, c))) << r << " " << c << ": " << s.values[c][r] << " " << value(r, c);
  }
  // compressed: after the shuffle the slowly changing high bytes (sign, exponent, leading
  // mantissa) of smooth channels deflate to little, the low mantissa bytes hardly at all, so
  // the file is well under the 8 bytes a value of the raw data (measured: 58 %)
  EXPECT_LT(fs::file_size(dir / "timeseries.h5"), static_cast<std::uintmax_t>(rows * 4 * 8 * 3 / 4));
  fs::remove_all(dir);
}

TEST(TimeSeriesH5, KilledWriterLeavesTheRowsOfItsLastFlush) {
  const auto dir = freshDir("killed");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    auto* w = new Hdf5SeriesWriter(dir / "timeseries.h5", kNames, kUnits);
    writeRows(*w, 0, 1000);  // a chunk of 512 rows written on its own, the rest by finish()
    w->finish();
    writeRows(*w, 1000, 1300);  // 300 rows: buffered only
    raise(SIGKILL);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const Hdf5Series s = readHdf5Series(dir / "timeseries.h5");
  ASSERT_EQ(s.t.size(), 1000u);
  EXPECT_TRUE(sameBits(s.values[1][999], value(999, 1)));
  fs::remove_all(dir);
}

TEST(TimeSeriesH5, StandardToolsReadTheFile) {
  if (!installed("h5dump") || !installed("h5ls")) GTEST_SKIP() << "h5dump (Debian's hdf5-tools) is not installed";
  const auto dir = freshDir("tools");
  {
    Hdf5SeriesWriter w(dir / "timeseries.h5", kNames, kUnits);
    writeRows(w, 0, 10);
  }
  const std::string file = (dir / "timeseries.h5").string();
  const std::string listing = output({"h5ls", "-r", file});
  EXPECT_NE(listing.find("/channels/crane.hook.tension Dataset {10/Inf}"), std::string::npos) << listing;
  EXPECT_NE(listing.find("/t                       Dataset {10/Inf}"), std::string::npos) << listing;
  const std::string unit = output({"h5dump", "-a", "/channels/crane.hook.tension/unit", file});
  EXPECT_NE(unit.find("\"N\""), std::string::npos) << unit;
  const std::string t = output({"h5dump", "-d", "/t", "-w", "0", file});
  EXPECT_NE(t.find("0, 0.05, 0.1, 0.15"), std::string::npos) << t;
  fs::remove_all(dir);
}

TEST(TimeSeriesH5, ErrorsNameTheFile) {
  const auto dir = freshDir("errors");
  try {
    readHdf5Series(dir / "none.h5");
    FAIL() << "a missing file must throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none.h5: not found"), std::string::npos) << e.what();
  }
  { std::FILE* f = std::fopen((dir / "text.h5").c_str(), "w"); std::fputs("t,a\n0,1\n", f); std::fclose(f); }
  try {
    readHdf5Series(dir / "text.h5");
    FAIL() << "a file that is not HDF5 must throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("text.h5: not a readable HDF5 file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Hdf5SeriesWriter(dir / "no_such_folder" / "x.h5", kNames, kUnits), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace moonpool
