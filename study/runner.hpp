#pragma once
// The case runner: every case is its own child process, `moonpool run` started from an argument
// vector (never a shell) into DIR/cases/<id>/ with the case's --set overrides and seed, stdout
// and stderr in its log.txt, videos off. A case that crashes, stops (diverges) or times out is
// recorded as failed with its reason; the others go on. When a case ends the runner writes its
// result.json there atomically: that file is the case's record, so a study killed outright loses
// only the cases in flight, and a second run skips the completed cases and reruns the others.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "study/collect.hpp"
#include "study/matrix.hpp"

namespace moonpool::study {

struct RunnerOptions {
  std::filesystem::path program;      // the moonpool executable
  int jobs = 1;                       // cases at once
  double case_timeout = 0.0;          // [s] wall time per case; 0: none
  bool keep_timeseries = true;        // false: delete the time series once the case is collected
  std::string timeseries = "hdf5";    // each case's time-series format (moonpool run --timeseries)
  std::vector<MetricDef> metrics;     // what to collect
  bool criteria = true;
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT): stop the children, return
  // called in the runner's thread as each case ends (completed or failed), and once a second
  // with the counts (for progress lines)
  std::function<void(const CaseResult&)> on_case;
  std::function<void(int done, int failed, int running, int left)> on_tick;
};

// The case's folder.
std::filesystem::path caseDir(const std::filesystem::path& study_dir, const std::string& id);

// The recorded result of a case folder: its result.json, or "pending" when there is none (never
// run, or in flight when the study stopped).
CaseResult readResult(const std::filesystem::path& study_dir, const CaseDef& c);

// Run the cases not yet completed in study_dir (completed ones are read back, not run again) and
// return every case's result in the order of cases. Cases stopped by opt.stop come back as
// "interrupted" and are not recorded (they run again next time).
std::vector<CaseResult> runCases(const std::vector<CaseDef>& cases, const std::filesystem::path& study_dir,
                                 const RunnerOptions& opt);

// Run one case in the foreground (what a Slurm array task does) and record it; returns its result.
CaseResult runOneCase(const CaseDef& c, const std::filesystem::path& study_dir, const RunnerOptions& opt);

}  // namespace moonpool::study
