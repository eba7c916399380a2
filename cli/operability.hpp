#pragma once
// `moonpool operability STUDY [--out DIR] [--jobs N] [--set KEY=VALUE ...] [--slurm ...]`: the
// operability search of a study's operability: block, every round's cases run through the study
// engine (here, or as one Slurm job array a round) into
// DIR (default studies/<study>/), then DIR/operability.csv, DIR/plots/operability.png and the
// study's report.html with its operability section (docs/operability.md).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "study/slurm_runner.hpp"

namespace moonpool::cli {

struct OperabilityRequest {
  std::string study;                   // path or built-in name
  std::string out;                     // empty: studies/<name>/
  int jobs = 0;                        // 0: the number of cores
  std::vector<std::string> overrides;  // --set, on every case's scene
  bool slurm = false;                  // every round as one job array (waits for it)
  study::SlurmOptions slurm_options;
};

// adds `operability` to app, its options bound to req; returns the subcommand
CLI::App* addOperabilityCommand(CLI::App& app, OperabilityRequest& req);

// Returns 0 when the table is complete, 2 when it is complete but some cases failed (their
// levels count as failing), 130 when interrupted (run it again to resume).
int runOperability(const OperabilityRequest& req);

}  // namespace moonpool::cli
