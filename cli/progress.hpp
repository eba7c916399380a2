#pragma once
// Progress of a long run on stderr: a live line on a terminal, plain periodic lines otherwise.

#include <chrono>
#include <filesystem>
#include <string>

namespace moonpool::cli {

class Progress {
 public:
  explicit Progress(double duration);
  void update(double t, double wall);  // simulated time [s], wall time [s]
  void finish();

 private:
  std::string line(double t, double wall) const;
  double duration_;
  bool tty_;
  double last_ = 0.0;  // wall time of the last line [s]; the first comes after one period
  bool shown_ = false;
};

// Progress of a batch of cases (a study, a round of the operability search): done / failed /
// running / left with elapsed time and time to go, the same two ways.
class CaseProgress {
 public:
  // label: what leads the line ("study r4_table6"); already: cases completed before this run
  CaseProgress(std::string label, int already);
  void update(int done, int failed, int running, int left);
  void finish();

 private:
  std::string label_;
  int already_;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_ = 0.0;  // wall time of the last line [s]
  bool shown_ = false;
};

// a wall time as m:ss or h:mm:ss
std::string clockText(double seconds);

// this program's own executable (/proc/self/exe), which runs the cases
std::filesystem::path selfExe();

}  // namespace moonpool::cli
