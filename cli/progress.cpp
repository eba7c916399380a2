#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include "engine/error.hpp"

namespace moonpool::cli {

Progress::Progress(double duration) : duration_(duration), tty_(isatty(STDERR_FILENO) != 0) {}

std::string Progress::line(double t, double wall) const {
  const double rtf = wall > 0.0 ? t / wall : 0.0;
  const double eta = rtf > 0.0 ? (duration_ - t) / rtf : 0.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "t = %.1f / %.1f s (%3.0f %%), %.1fx real time, %.0f s to go", t, duration_,
                100.0 * t / duration_, rtf, eta);
  return buf;
}

void Progress::update(double t, double wall) {
  // a terminal gets a live line four times a second; a log gets a line every 10 s
  const double every = tty_ ? 0.25 : 10.0;
  if (wall - last_ < every) return;
  last_ = wall;
  shown_ = true;
  if (tty_) std::fprintf(stderr, "\r%s\033[K", line(t, wall).c_str());
  else std::fprintf(stderr, "%s\n", line(t, wall).c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (tty_ && shown_) std::fprintf(stderr, "\r\033[K");
}

CaseProgress::CaseProgress(std::string label, int already)
    : label_(std::move(label)), already_(already), tty_(isatty(STDERR_FILENO) != 0) {}

void CaseProgress::update(int done, int failed, int running, int left) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!tty_ && wall - last_ < 10.0) return;
  last_ = wall;
  // the time to go from the cases this run has finished, not the ones read back
  const int ran = done - already_ + failed;
  const std::string eta = ran > 0 ? clockText(wall / ran * (left + running)) : "?";
  std::fprintf(stderr, "%s%s: %d done, %d failed, %d running, %d left, %s elapsed, %s to go%s", tty_ ? "\r" : "",
               label_.c_str(), done, failed, running, left, clockText(wall).c_str(), eta.c_str(),
               tty_ ? "\033[K" : "\n");
  shown_ = true;
}

void CaseProgress::finish() {
  if (tty_ && shown_) std::fprintf(stderr, "\n");
}

std::string clockText(double seconds) {
  const long t = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

std::filesystem::path selfExe() {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw Error("cannot find the moonpool program (/proc/self/exe)");
  self[n] = '\0';
  return self;
}

}  // namespace moonpool::cli
