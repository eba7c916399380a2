#include "cli/operability.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cmath>
#include <memory>
#include <set>
#include <thread>

#include "cli/progress.hpp"
#include "cli/study.hpp"
#include "engine/error.hpp"
#include "study/catalog.hpp"
#include "study/operability_report.hpp"
#include "study/operability_run.hpp"
#include "study/plan.hpp"
#include "study/report.hpp"
#include "study/runner.hpp"
#include "study/store.hpp"

namespace moonpool::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
extern "C" void onOperabilitySignal(int) { g_stop.store(true); }

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

CLI::App* addOperabilityCommand(CLI::App& app, OperabilityRequest& req) {
  auto* cmd = app.add_subcommand(
      "operability", "the largest Hs allowed per Tp and heading, searched from a study's operability: block (docs/operability.md)");
  cmd->add_option("study", req.study, "study file with an operability: block, or the name of a built-in study")->required();
  cmd->add_option("--out", req.out, "study folder (default studies/<study>/); a second run resumes there");
  cmd->add_option("--jobs", req.jobs, "cases at once (default: the number of cores)");
  cmd->add_option("--set", req.overrides, "override a key of every case's scene");
  addSlurmOptions(*cmd, req.slurm, req.slurm_options);  // every round one job array, waited for
  return cmd;
}

int runOperability(const OperabilityRequest& req) {
  const fs::path file = study::resolveStudy(req.study);
  const study::StudyDef def = study::loadStudy(file, req.overrides);
  const study::OperabilityStudy s = study::prepareOperability(def);
  const fs::path dir = req.out.empty() ? fs::path("studies") / def.name : fs::path(req.out);
  study::StudyLock lock(dir);

  study::RunnerOptions opt;
  opt.program = selfExe();
  opt.jobs = req.jobs > 0 ? req.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.case_timeout = s.def.case_timeout;
  opt.keep_timeseries = s.def.keep_timeseries;
  opt.metrics = s.def.metrics;
  opt.criteria = s.def.criteria;
  opt.stop = &g_stop;
  const study::SearchDef& sd = s.search;
  std::fprintf(stderr,
               "operability %s (%s): %zu Tp x %zu headings, Hs %s-%s m in steps of %s m, %zu seeds (%s), on %d jobs "
               "into %s\n",
               def.name.c_str(), file.c_str(), sd.tp_s.size(), sd.heading_deg.size(), fmt(sd.hs_min_m).c_str(),
               fmt(sd.hs_max_m).c_str(), fmt(sd.tolerance_m).c_str(), sd.seeds.size(), sd.combine.describe().c_str(),
               opt.jobs, dir.c_str());

  // the plan grows round by round, so that `study status` and `study collect` see every case
  std::vector<study::CaseDef> planned;
  std::set<std::string> planned_ids;
  std::unique_ptr<CaseProgress> progress;
  std::size_t read_back = 0, ran_now = 0;
  const auto on_round = [&](std::size_t round, const std::vector<study::CaseDef>& cases) {
    for (const study::CaseDef& c : cases)
      if (planned_ids.insert(c.id).second) planned.push_back(c);
    study::writePlan(dir, {file, req.overrides, planned});
    int already = 0;
    for (const study::CaseDef& c : cases) already += study::readResult(dir, c).status == "completed";
    std::fprintf(stderr, "operability %s round %zu: %zu cases (%d done already)\n", def.name.c_str(), round,
                 cases.size(), already);
    progress = std::make_unique<CaseProgress>("operability " + def.name + " round " + std::to_string(round), already);
  };
  requireSlurm("operability", req.slurm, req.slurm_options);
  // every round goes to this one function: the local runner, or one Slurm job array a round
  const study::CaseBatchRunner run_batch = [&](const std::vector<study::CaseDef>& cases) {
    std::vector<bool> before;
    for (const study::CaseDef& c : cases) before.push_back(study::readResult(dir, c).status == "completed");
    opt.on_tick = [&](int done, int failed, int running, int left) { progress->update(done, failed, running, left); };
    std::vector<study::CaseResult> results =
        req.slurm ? study::runCasesOnSlurm(cases, dir, opt, req.slurm_options) : study::runCases(cases, dir, opt);
    progress->finish();
    for (std::size_t i = 0; i < results.size(); ++i) {
      if (before[i]) ++read_back;
      else if (results[i].status == "completed" || results[i].status == "failed") ++ran_now;
    }
    return results;
  };

  std::signal(SIGINT, onOperabilitySignal);
  std::signal(SIGTERM, onOperabilitySignal);
  const study::OperabilityRun run = study::runOperability(s, dir, run_batch, on_round);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  // the folder's results from what is on disk: interrupted cases count as not run
  std::vector<study::CaseResult> recorded;
  int failed = 0;
  for (const study::CaseDef& c : run.cases) {
    recorded.push_back(study::readResult(dir, c));
    failed += recorded.back().status == "failed";
  }
  study::writeResults(s.def, run.cases, recorded, dir);
  if (!run.complete) {
    study::writeReport(s.def, run.cases, recorded, dir);
    std::printf("interrupted: %zu cases recorded in %s; run the same command again to resume (completed cases are "
                "read back)\n",
                run.cases.size(), dir.c_str());
    return 130;
  }
  study::OperabilitySummary summary{run.cells, run.cases_run, run.full_grid_cases, run.rounds, sd.tolerance_m,
                                    sd.combine.describe()};
  study::writeOperabilityCsv(dir / "operability.csv", run.cells);
  fs::path plot;
  std::string plot_error;
  try {
    plot = study::writeOperabilityPlot(dir, summary);
  } catch (const Error& e) {
    plot_error = e.what();
  }
  const auto report = study::writeReport(s.def, run.cases, recorded, dir, study::operabilitySection(summary, plot, plot_error));

  std::printf("%8s %12s %9s  %-22s %8s  %s\n", "tp_s", "heading_deg", "hs_max_m", "governing_criterion", "margin", "note");
  for (const study::OperabilityCell& c : run.cells)
    std::printf("%8s %12s %9s  %-22s %8s  %s\n", fmt(c.tp_s).c_str(), fmt(c.heading_deg).c_str(),
                c.hs_max_m ? fmt(*c.hs_max_m).c_str() : "", c.governing_criterion.c_str(),
                std::isfinite(c.margin) ? fmt(c.margin).c_str() : "", c.note.c_str());
  std::printf("cases: %zu in %zu rounds (%zu run now, %zu read back); a full grid at the same %s m step: %zu\n",
              run.cases_run, run.rounds, ran_now, read_back, fmt(sd.tolerance_m).c_str(), run.full_grid_cases);
  std::printf("results: %s\n  table:    %s\n  database: %s\n  report:   %s\n", dir.c_str(),
              (dir / "operability.csv").c_str(), (dir / "study.sqlite").c_str(), report.path.c_str());
  if (!plot.empty()) std::printf("  plot:     %s\n", plot.c_str());
  else std::printf("  plot:     none: %s\n", plot_error.c_str());
  if (failed) {
    std::printf("%d cases failed (their levels count as failing):\n", failed);
    for (const auto& r : recorded)
      if (r.status == "failed") std::printf("  failed %s: %s\n", r.id.c_str(), r.reason.c_str());
    return 2;
  }
  return 0;
}

}  // namespace moonpool::cli
