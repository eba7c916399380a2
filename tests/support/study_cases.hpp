#pragma once
// A study's case folders as tests watch them from outside: how many cases have their record
// (result.json), waiting for a count while a study process runs, that process's exit, and the
// records' write times (a finished case keeps its record when the study runs again).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>

namespace moonpool::test {

inline int finishedCases(const std::filesystem::path& dir) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir / "cases", ec))
    n += std::filesystem::exists(e.path() / "result.json");
  return n;
}

// waits until n cases have their record, at most timeout
inline void waitForCases(const std::filesystem::path& dir, int n, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (finishedCases(dir) < n && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(finishedCases(dir), n);
}

// the exit code of a child, or 128 + the signal that ended it, as a shell gives it
inline int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// each case's record is written once per run of it: the finished ones keep theirs
inline std::map<std::string, std::filesystem::file_time_type> recordTimes(const std::filesystem::path& dir) {
  std::map<std::string, std::filesystem::file_time_type> t;
  for (const auto& e : std::filesystem::directory_iterator(dir / "cases"))
    if (std::filesystem::exists(e.path() / "result.json"))
      t[e.path().filename()] = std::filesystem::last_write_time(e.path() / "result.json");
  return t;
}

}  // namespace moonpool::test
