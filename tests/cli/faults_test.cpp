// The moonpool program under faults: the disk filling up, an unwritable or reused output
// folder, the run folder deleted while running, ffmpeg dying mid-video, Ctrl-C and SIGKILL.
// Each gives a clear message and keeps every result that could be kept. The disk-full and
// read-only cases mount a small tmpfs, and skip when mounting is not permitted.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/error.hpp"
#include "engine/timeseries_h5.hpp"
#include "render/video_writer.hpp"

extern char** environ;

namespace moonpool {
namespace {

namespace fs = std::filesystem;
using render::runProgram;

fs::path freshDir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("moonpool_faults_" + name);
  std::error_code ec;
  runProgram({"umount", "-q", (d / "mnt").string()});
  fs::remove_all(d, ec);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json summaryOf(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "summary.json")); }

// the rows of a time series, after checking that every line is whole: it ends with a newline
// and has as many fields as the header
long wholeRows(const fs::path& csv) {
  const std::string text = slurp(csv);
  EXPECT_FALSE(text.empty());
  if (text.empty()) return 0;
  EXPECT_EQ(text.back(), '\n') << "the file ends in the middle of a row";
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto fields = std::count(line.begin(), line.end(), ',');
  long rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields) << "row " << rows + 1 << " is not whole";
    ++rows;
  }
  return rows;
}

// a tmpfs of the given size at dir/mnt, or "" with the reason when mounting is not permitted
std::string mountTmpfs(const fs::path& dir, const std::string& options) {
  fs::create_directories(dir / "mnt");
  const auto r = runProgram({"mount", "-t", "tmpfs", "-o", options, "tmpfs", (dir / "mnt").string()});
  return r.exit_code == 0 ? "" : "cannot mount a tmpfs here (" + r.stderr_text + ")";
}

struct Unmount {
  fs::path dir;
  ~Unmount() { runProgram({"umount", "-q", (dir / "mnt").string()}); }
};

// the moonpool program started in the background, its output into files
struct Background {
  pid_t pid = -1;
  fs::path out, err;
  Background(const std::vector<std::string>& args, const fs::path& logs) : out(logs / "stdout"), err(logs / "stderr") {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
  }
  // exit code, or 128 + signal
  int wait() {
    int status = 0;
    waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  ~Background() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      wait();
    }
  }
};

// waits until the run has written at least `rows` rows (or 60 s passed)
void waitForRows(const fs::path& csv, long rows) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    const std::string text = slurp(csv);
    if (std::count(text.begin(), text.end(), '\n') > rows) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ADD_FAILURE() << "the run wrote no rows";
}

// a long run of the splash drop, without video: 60 s simulated, a row every step
std::vector<std::string> longRun(const fs::path& out) {
  return {MOONPOOL_BINARY, "run", "splash_drop", "--out", out.string(), "--set", "simulation.duration=60",
          "--set", "output.interval=0.01", "--set", "video.enabled=false"};
}

TEST(Faults, DiskFullStopsWithAClearErrorAndKeepsWholeRows) {
  const auto dir = freshDir("disk_full");
  if (const auto why = mountTmpfs(dir, "size=256k"); !why.empty()) GTEST_SKIP() << why;
  Unmount unmount{dir};
  const auto run = dir / "mnt" / "run";
  const auto r = runProgram(longRun(run));
  EXPECT_EQ(r.exit_code, 1) << r.stdout_text << r.stderr_text;
  // the time series or the periodic summary is the first write to fail
  EXPECT_NE(r.stderr_text.find("error: cannot write " + run.string()), std::string::npos) << r.stderr_text;
  EXPECT_TRUE(r.stderr_text.find("No space left on device") != std::string::npos ||
              r.stderr_text.find("(disk full or the folder not writable)") != std::string::npos)
      << r.stderr_text;
  // the rows before the full disk are whole and readable; the file is not cut mid-row
  const long rows = wholeRows(run / "timeseries.csv");
  EXPECT_GT(rows, 10);
  EXPECT_LT(rows, 6001);  // not all of them: the disk did fill
  // the summary does not claim the run completed (the one written at the start, or a stopped one)
  const auto s = summaryOf(run);
  EXPECT_NE(s["status"], "completed");
  if (s["status"] == "stopped") EXPECT_NE(s["reason"].get<std::string>().find("cannot write"), std::string::npos);
}

TEST(Faults, UnwritableOutputFolderIsRefusedBeforeTheRun) {
  const auto dir = freshDir("unwritable");
  std::ofstream(dir / "a_file") << "not a folder\n";
  const auto r = runProgram({MOONPOOL_BINARY, "run", "splash_drop", "--out", (dir / "a_file" / "run").string(),
                             "--set", "video.enabled=false"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.stderr_text.find("error: cannot create the results folder " + (dir / "a_file" / "run").string()),
            std::string::npos)
      << r.stderr_text;
  if (const auto why = mountTmpfs(dir, "size=64k,ro"); !why.empty()) GTEST_SKIP() << why;
  Unmount unmount{dir};
  const auto ro = runProgram({MOONPOOL_BINARY, "run", "splash_drop", "--out", (dir / "mnt" / "run").string(),
                              "--set", "video.enabled=false"});
  EXPECT_EQ(ro.exit_code, 1);
  EXPECT_NE(ro.stderr_text.find("Read-only file system"), std::string::npos) << ro.stderr_text;
  EXPECT_EQ(ro.stderr_text.find("running splash_drop"), std::string::npos) << "refused before it ran";
}

TEST(Faults, AFolderHoldingARunIsMovedAsideNotMixed) {
  const auto dir = freshDir("reuse");
  const auto run = dir / "run";
  const std::vector<std::string> args = {MOONPOOL_BINARY, "run",  "splash_drop", "--out", run.string(),
                                         "--set", "simulation.duration=0.5", "--set", "video.enabled=false"};
  ASSERT_EQ(runProgram(args).exit_code, 0);
  std::ofstream(run / "plot_from_the_old_run.png") << "old";
  const std::string old_summary = slurp(run / "summary.json");
  const auto again = runProgram(args);
  ASSERT_EQ(again.exit_code, 0) << again.stderr_text;
  EXPECT_NE(again.stderr_text.find("note: " + run.string() + " held an earlier run: moved it to " + run.string() +
                                   ".previous"),
            std::string::npos)
      << again.stderr_text;
  EXPECT_FALSE(fs::exists(run / "plot_from_the_old_run.png"));  // nothing old beside the new run
  EXPECT_TRUE(fs::exists(fs::path(run.string() + ".previous") / "plot_from_the_old_run.png"));
  EXPECT_EQ(slurp(fs::path(run.string() + ".previous") / "summary.json"), old_summary);
  ASSERT_EQ(runProgram(args).exit_code, 0);  // a third run: the second goes to .previous-2
  EXPECT_TRUE(fs::exists(fs::path(run.string() + ".previous-2") / "summary.json"));
  // a folder of other files is not a run: refused, untouched
  const auto mine = dir / "my_notes";
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "mine\n";
  const auto refused = runProgram({MOONPOOL_BINARY, "run", "splash_drop", "--out", mine.string()});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.stderr_text.find("holds files that are not a Moonpool run"), std::string::npos) << refused.stderr_text;
  EXPECT_TRUE(fs::exists(mine / "notes.txt"));
  EXPECT_FALSE(fs::exists(mine / "timeseries.csv"));
}

TEST(Faults, RunFolderDeletedWhileRunningIsMadeAgainWithEveryRow) {
  const auto dir = freshDir("deleted");
  const auto run = dir / "run";
  auto args = longRun(run);
  args[6] = "simulation.duration=8";
  Background p(args, dir);
  waitForRows(run / "timeseries.csv", 5);
  fs::remove_all(run);
  ASSERT_EQ(p.wait(), 0) << slurp(p.err);
  EXPECT_NE(slurp(p.err).find("warning: the results folder " + run.string() + " was deleted during the run: made it again"),
            std::string::npos)
      << slurp(p.err);
  EXPECT_EQ(wholeRows(run / "timeseries.csv"), 801);  // t = 0 to 8 s every 0.01 s: none lost
  EXPECT_EQ(summaryOf(run)["status"], "completed");
}

TEST(Faults, FfmpegDyingMidVideoKeepsTheResultsAndSaysSo) {
  const auto dir = freshDir("ffmpeg_dies");
  // an encoder that reads a few frames, then fails
  const auto fake = dir / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nhead -c 200000 >/dev/null\necho 'simulated encoder crash' >&2\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  const auto run = dir / "run";
  const auto r = runProgram({MOONPOOL_BINARY, "run", "splash_drop", "--out", run.string(), "--set",
                             "simulation.duration=2", "--set", "video.width=160", "--set", "video.height=90",
                             "--set", "video.ffmpeg=" + fake.string(), "--set", "video.stills=[1]"});
  ASSERT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;  // the run itself completed
  EXPECT_NE(r.stdout_text.find("video:       not rendered: "), std::string::npos) << r.stdout_text;
  const auto s = summaryOf(run);
  EXPECT_EQ(s["status"], "completed");
  const std::string video = s["video"]["video.mp4"]["status"];
  EXPECT_NE(video, "written");
  EXPECT_NE(video.find("simulated encoder crash"), std::string::npos) << video;
  EXPECT_EQ(wholeRows(run / "timeseries.csv"), 41);
  // what a replay needs stays: `moonpool render` can make the video later
  EXPECT_TRUE(fs::exists(run / "replay" / "run.json"));
  EXPECT_TRUE(fs::exists(run / "report.html"));
}

TEST(Faults, CtrlCStopsCleanlyKeepingWholeRows) {
  const auto dir = freshDir("sigint");
  const auto run = dir / "run";
  Background p(longRun(run), dir);
  waitForRows(run / "timeseries.csv", 20);
  kill(p.pid, SIGINT);
  EXPECT_EQ(p.wait(), 130);
  const auto s = summaryOf(run);
  EXPECT_EQ(s["status"], "stopped");
  EXPECT_NE(s["reason"].get<std::string>().find("interrupted at t = "), std::string::npos);
  const long rows = wholeRows(run / "timeseries.csv");
  EXPECT_GE(rows, 20);
  EXPECT_LT(rows, 6001);
}

// the whole rows of a timeseries.h5 now (-1 while it cannot be read)
long h5Rows(const fs::path& file) {
  try {
    return static_cast<long>(readHdf5Series(file).t.size());
  } catch (const Error&) {
    return -1;
  }
}

std::vector<std::string> longHdf5Run(const fs::path& out) {
  auto args = longRun(out);
  args.insert(args.end(), {"--timeseries", "hdf5"});
  return args;
}

TEST(Faults, DiskFullWithHdf5StopsWithAClearErrorAndKeepsAReadableFile) {
  const auto dir = freshDir("disk_full_h5");
  if (const auto why = mountTmpfs(dir, "size=256k"); !why.empty()) GTEST_SKIP() << why;
  Unmount unmount{dir};
  const auto run = dir / "mnt" / "run";
  const auto r = runProgram(longHdf5Run(run));
  EXPECT_EQ(r.exit_code, 1) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("error: cannot write " + run.string()), std::string::npos) << r.stderr_text;
  // what the file holds reads back (the chunks written before the disk filled, maybe none)
  const long rows = h5Rows(run / "timeseries.h5");
  EXPECT_GE(rows, 0);
  EXPECT_LT(rows, 6001);
  const auto s = summaryOf(run);
  EXPECT_NE(s["status"], "completed");
}

TEST(Faults, SigkillWithHdf5LeavesItsWholeChunks) {
  const auto dir = freshDir("sigkill_h5");
  const auto run = dir / "run";
  Background p(longHdf5Run(run), dir);
  // the series is written a chunk of 512 rows at a time
  const auto t0 = std::chrono::steady_clock::now();
  while (h5Rows(run / "timeseries.h5") < 512 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(p.pid, SIGKILL);
  EXPECT_EQ(p.wait(), 128 + SIGKILL);
  const auto s = summaryOf(run);
  EXPECT_EQ(s["status"], "running");
  const long rows = h5Rows(run / "timeseries.h5");
  EXPECT_GE(rows, 512);
  EXPECT_EQ(rows % 512, 0);  // whole chunks only
}

TEST(Faults, SigkillLeavesReadableRowsAndASummaryNotClaimingCompletion) {
  const auto dir = freshDir("sigkill");
  const auto run = dir / "run";
  Background p(longRun(run), dir);
  waitForRows(run / "timeseries.csv", 20);
  kill(p.pid, SIGKILL);
  EXPECT_EQ(p.wait(), 128 + SIGKILL);
  EXPECT_EQ(summaryOf(run)["status"], "running");
  EXPECT_GE(wholeRows(run / "timeseries.csv"), 20);
}

}  // namespace
}  // namespace moonpool
