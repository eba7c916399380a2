#pragma once
// The study commands: `moonpool study`, `study status`, `study collect`, `studies`, and `check`
// of a study file.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/slurm_runner.hpp"

namespace moonpool::cli {

struct StudyRequest {
  std::string study;                         // path or built-in name
  std::optional<std::filesystem::path> out;  // default studies/<name>/
  int jobs = 0;                              // 0: the number of cores
  std::vector<std::string> overrides;        // --set, on every case's scene
  std::vector<std::string> only;             // --only CASE_ID (or a prefix of one)
  std::string timeseries = "hdf5";           // --timeseries: each case's format, hdf5 | csv
  bool slurm = false;                        // --slurm: submit the cases left as one job array
  bool wait = false;                         // --wait: with --slurm, wait for the job and collect
  study::SlurmOptions slurm_options;         // --partition --time --mem --throttle --sbatch
};

// The --slurm options of a command that runs cases (`study`, `operability`), bound to slurm and opt.
void addSlurmOptions(CLI::App& cmd, bool& slurm, study::SlurmOptions& opt);
// Throws Error naming the command when an option that goes with --slurm is given without it.
void requireSlurm(const std::string& command, bool slurm, const study::SlurmOptions& opt);

// Returns 0 when every case completed, 2 when some failed, 130 when interrupted.
int runStudy(const StudyRequest& req);
// What is done, running, failed and left in a study folder (and its Slurm tasks in squeue).
int studyStatus(const std::filesystem::path& dir);
// One Slurm array task: case `index` of a submission's case list.
int studyTask(const std::filesystem::path& case_list, std::size_t index);
// Rebuild the results (SQLite, CSV, tables, report) from the case folders.
int collectStudy(const std::filesystem::path& dir);
int listStudies();
// Validate a study file: the study, and every case's scene. Returns 0 when valid.
int checkStudy(const std::filesystem::path& file, const std::vector<std::string>& overrides);

}  // namespace moonpool::cli

namespace moonpool::cli {

// `moonpool bench`'s study section: the wall time of cases run through the study engine
// against the same runs started alone, per case.
void studyBenchmark();
// `moonpool bench --only <study>`: the wall time of a whole built-in study on this machine, one
// case a core, into a temporary folder.
void builtinStudyBenchmark(const std::string& name);

}  // namespace moonpool::cli
