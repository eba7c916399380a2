#pragma once
// Cases on Slurm: the cases not yet completed in a study folder go out as ONE job array. The
// submit step writes DIR/slurm/submit-<n>.json (the cases and the runner options) and a batch
// script of constant text, DIR/slurm/task.sh, that runs its arguments with the task's index
// appended; sbatch gets an argument vector (never a shell line): its options, the script, then
// `moonpool study task DIR/slurm/submit-<n>.json`. Each array task runs its case through the
// same case runner as a local study (runOneCase), which writes the case's result.json; the
// results database is written afterwards by one process from the case folders. The job ids go
// to DIR/slurm/jobs.txt ("<job id> <case list>" a line) for `study status`.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "study/runner.hpp"

namespace moonpool::study {

struct SlurmOptions {
  std::string partition;                // sbatch --partition ("" = the cluster's default)
  std::string time;                     // sbatch --time, per task (e.g. 2:00:00)
  std::string mem;                      // sbatch --mem, per task (e.g. 4G)
  int throttle = 0;                     // at most this many tasks at once (--array=0-K%N); 0: no limit
  std::vector<std::string> sbatch_args; // further sbatch options, each passed as it is
  std::string sbatch = "sbatch";        // the programs (looked up on PATH)
  std::string squeue = "squeue";
  std::string scancel = "scancel";
  double poll_interval = 2.0;           // [s] between looks at the case folders (runCasesOnSlurm)
};

struct SlurmSubmission {
  std::string job_id;                   // "" when every case was completed already
  std::filesystem::path case_list;      // DIR/slurm/submit-<n>.json
  std::vector<std::string> case_ids;    // the submitted cases, task index order
};

// Submit the cases not completed in study_dir (failed and unfinished ones: their old records
// are removed first) as one job array. opt gives the runner options the tasks use (program,
// metrics, criteria, timeouts, time-series format; jobs is Slurm's business). Error with
// sbatch's message when it refuses.
SlurmSubmission submitCases(const std::vector<CaseDef>& cases, const std::filesystem::path& study_dir,
                            const RunnerOptions& opt, const SlurmOptions& slurm);

// As runCases, on Slurm: submit (submitCases), then wait, reading the case folders every
// poll_interval, and return every case's result in the order of cases. A task that ends
// without a record (killed by Slurm: time limit, memory, node failure) comes back failed with
// the reason; opt.stop cancels the job (scancel) and the unfinished cases come back
// "interrupted". on_case and on_tick are called as by runCases.
std::vector<CaseResult> runCasesOnSlurm(const std::vector<CaseDef>& cases, const std::filesystem::path& study_dir,
                                        const RunnerOptions& opt, const SlurmOptions& slurm);

// What an array task does: case number `index` of the case list, through runOneCase with the
// list's options and this program.
CaseResult runSlurmTask(const std::filesystem::path& case_list, std::size_t index, const std::filesystem::path& program);

// The state of every task of the study's jobs still known to squeue (PENDING, RUNNING, ...)
// and its count; empty when none is (or squeue cannot be run).
std::map<std::string, int> slurmTaskStates(const std::filesystem::path& study_dir, const SlurmOptions& slurm = {});

}  // namespace moonpool::study
