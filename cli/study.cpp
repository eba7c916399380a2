#include "cli/study.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "cli/progress.hpp"
#include "engine/error.hpp"
#include "render/video_writer.hpp"
#include "scenes/catalog.hpp"
#include "scenes/scene.hpp"
#include "study/catalog.hpp"
#include "study/plan.hpp"
#include "study/report.hpp"
#include "study/runner.hpp"
#include "study/slurm_runner.hpp"
#include "study/store.hpp"

namespace moonpool::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void onStudySignal(int) { g_stop.store(true); }

std::vector<study::CaseResult> recorded(const std::filesystem::path& dir, const std::vector<study::CaseDef>& cases) {
  std::vector<study::CaseResult> out;
  for (const study::CaseDef& c : cases) out.push_back(study::readResult(dir, c));
  return out;
}

// the results files and report, and the published figures beside ours on stdout
void collect(const study::StudyDef& def, const std::vector<study::CaseDef>& cases,
             const std::vector<study::CaseResult>& results, const std::filesystem::path& dir) {
  study::writeResults(def, cases, results, dir);
  const auto report = study::writeReport(def, cases, results, dir);
  const auto cells = study::aggregate(cases, results);
  const auto comparisons = study::compare(def, cells);
  if (!comparisons.empty()) {
    std::printf("%-22s %-5s %-28s %12s %12s %7s  %s\n", "metric", "stat", "cell", "published", "ours", "ratio",
                "source");
    for (const study::Comparison& c : comparisons)
      std::printf("%-22s %-5s %-28s %12.4g %12.4g %7.3f  %s\n", c.ref->metric.c_str(), c.ref->statistic.c_str(),
                  c.cell.empty() ? "(no such cell)" : c.cell.c_str(), c.ref->value, c.ours, c.ratio,
                  c.ref->source.c_str());
  }
  std::printf("results: %s\n  database: %s\n  table:    %s\n  tables:   %s\n  report:   %s\n", dir.c_str(),
              (dir / "study.sqlite").c_str(), (dir / "results.csv").c_str(), (dir / "tables").c_str(),
              report.path.c_str());
  if (!report.plot_error.empty()) std::printf("  plots:    none: %s\n", report.plot_error.c_str());
}

int exitCode(const std::vector<study::CaseResult>& results, bool interrupted) {
  int failed = 0, completed = 0;
  for (const auto& r : results) {
    failed += r.status == "failed";
    completed += r.status == "completed";
  }
  std::printf("%d of %zu cases completed, %d failed\n", completed, results.size(), failed);
  for (const auto& r : results)
    if (r.status == "failed") std::printf("  failed %s: %s\n", r.id.c_str(), r.reason.c_str());
  if (interrupted) return 130;
  return failed ? 2 : 0;
}

}  // namespace

void addSlurmOptions(CLI::App& cmd, bool& slurm, study::SlurmOptions& opt) {
  cmd.add_flag("--slurm", slurm, "run the cases not yet completed on Slurm, as one job array");
  cmd.add_option("--partition", opt.partition, "with --slurm: sbatch --partition");
  cmd.add_option("--time", opt.time, "with --slurm: time limit per case (sbatch --time)");
  cmd.add_option("--mem", opt.mem, "with --slurm: memory per case (sbatch --mem)");
  cmd.add_option("--throttle", opt.throttle, "with --slurm: at most N cases at once (--array=...%N)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--sbatch", opt.sbatch_args, "with --slurm: a further sbatch option, passed as it is: --sbatch=--account=ocean");
}

void requireSlurm(const std::string& command, bool slurm, const study::SlurmOptions& opt) {
  if (!slurm && (!opt.partition.empty() || !opt.time.empty() || !opt.mem.empty() || opt.throttle > 0 ||
                 !opt.sbatch_args.empty()))
    throw Error(command + ": --partition, --time, --mem, --throttle and --sbatch go with --slurm");
}

int runStudy(const StudyRequest& req) {
  const auto file = study::resolveStudy(req.study);
  const study::StudyDef def = study::loadStudy(file, req.overrides);
  std::vector<study::CaseDef> cases = study::expandCases(def);
  if (!req.only.empty()) {
    std::vector<study::CaseDef> picked;
    for (const std::string& o : req.only) {
      const auto before = picked.size();
      for (const study::CaseDef& c : cases)
        if (c.id.rfind(o, 0) == 0) picked.push_back(c);
      if (picked.size() == before) throw Error("--only " + o + ": no case of " + def.name + " has that id");
    }
    cases = std::move(picked);
  }
  const std::filesystem::path dir = req.out.value_or(std::filesystem::path("studies") / def.name);
  study::StudyLock lock(dir);
  study::writePlan(dir, {file, req.overrides, cases});

  study::RunnerOptions opt;
  opt.program = selfExe();
  opt.jobs = req.jobs > 0 ? req.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.case_timeout = def.case_timeout;
  opt.keep_timeseries = def.keep_timeseries;
  opt.metrics = def.metrics;
  opt.criteria = def.criteria;
  opt.timeseries = req.timeseries;
  opt.stop = &g_stop;
  if (req.slurm && !req.wait) {
    const study::SlurmSubmission sub = study::submitCases(cases, dir, opt, req.slurm_options);
    if (sub.job_id.empty()) {
      std::printf("study %s: all %zu cases are completed in %s: nothing to submit\n", def.name.c_str(), cases.size(),
                  dir.c_str());
      return 0;
    }
    std::printf("study %s: submitted %zu of %zu cases as Slurm job array %s (case list %s)\n"
                "  progress: moonpool study status %s\n  when it is done: moonpool study collect %s\n",
                def.name.c_str(), sub.case_ids.size(), cases.size(), sub.job_id.c_str(), sub.case_list.c_str(),
                dir.c_str(), dir.c_str());
    return 0;
  }
  int already = 0;
  for (const auto& r : recorded(dir, cases)) already += r.status == "completed";
  if (req.slurm)
    std::fprintf(stderr, "study %s (%s): %zu cases (%d done already) on Slurm into %s\n", def.name.c_str(),
                 file.c_str(), cases.size(), already, dir.c_str());
  else
    std::fprintf(stderr, "study %s (%s): %zu cases (%d done already) on %d jobs into %s\n", def.name.c_str(),
                 file.c_str(), cases.size(), already, opt.jobs, dir.c_str());
  CaseProgress progress("study " + def.name, already);
  opt.on_tick = [&](int done, int failed, int running, int left) { progress.update(done, failed, running, left); };

  std::signal(SIGINT, onStudySignal);
  std::signal(SIGTERM, onStudySignal);
  const std::vector<study::CaseResult> results =
      req.slurm ? study::runCasesOnSlurm(cases, dir, opt, req.slurm_options) : study::runCases(cases, dir, opt);
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  // what is on disk: interrupted cases count as not run
  collect(def, cases, recorded(dir, cases), dir);
  return exitCode(results, g_stop.load());
}

int collectStudy(const std::filesystem::path& dir) {
  study::StudyLock lock(dir, true);
  const study::Plan plan = study::readPlan(dir);
  const study::StudyDef def = study::loadStudy(plan.study_file, plan.sets);
  const auto results = recorded(dir, plan.cases);
  collect(def, plan.cases, results, dir);
  return exitCode(results, false);
}

int studyTask(const std::filesystem::path& case_list, std::size_t index) {
  const study::CaseResult r = study::runSlurmTask(case_list, index, selfExe());
  std::printf("case %s: %s%s%s\n", r.id.c_str(), r.status.c_str(), r.reason.empty() ? "" : ": ", r.reason.c_str());
  return r.status == "completed" ? 0 : 2;
}

int studyStatus(const std::filesystem::path& dir) {
  const study::Plan plan = study::readPlan(dir);
  const auto slurm = study::slurmTaskStates(dir);
  const bool busy = study::StudyLock::busy(dir) || !slurm.empty();
  int completed = 0, failed = 0, running = 0, left = 0;
  double wall = 0.0;
  std::vector<std::string> failures, in_flight;
  for (const study::CaseDef& c : plan.cases) {
    const study::CaseResult r = study::readResult(dir, c);
    if (r.status == "completed") {
      ++completed;
      wall += r.wall_time_s;
    } else if (r.status == "failed") {
      ++failed;
      failures.push_back(c.id + " (" + c.cell + "): " + r.reason);
    } else if (busy && std::filesystem::exists(study::caseDir(dir, c.id) / "case.json")) {
      ++running;
      in_flight.push_back(c.id + " (" + c.cell + ")");
    } else {
      ++left;
    }
  }
  std::printf("%s: %zu cases: %d completed, %d failed, %d running, %d left%s\n", dir.c_str(), plan.cases.size(),
              completed, failed, running, left, busy ? "" : " (no study is running here)");
  if (completed) std::printf("  completed cases took %.1f s of wall time each on average\n", wall / completed);
  for (const auto& [state, n] : slurm) std::printf("  Slurm: %d task%s %s\n", n, n == 1 ? "" : "s", state.c_str());
  for (const auto& f : failures) std::printf("  failed %s\n", f.c_str());
  for (const auto& r : in_flight) std::printf("  running %s\n", r.c_str());
  return 0;
}

int listStudies() {
  for (const scene::CatalogEntry& c : study::builtinStudies())
    std::printf("%-16s %s\n", c.name.c_str(), c.description.c_str());
  return 0;
}

int checkStudy(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const study::StudyDef def = study::loadStudy(file, overrides);
  const std::vector<study::CaseDef> cases = study::expandCases(def);
  // every cell's scene loads (the seeds of a cell share it)
  std::string last_cell;
  int cells = 0;
  for (const study::CaseDef& c : cases) {
    if (cells > 0 && c.cell == last_cell) continue;
    last_cell = c.cell;
    ++cells;
    try {
      const scene::SceneDef s = scene::loadScene(c.scene, c.overrides, c.seed);
      scene::buildSimulation(s)->finalize();
    } catch (const Error& e) {
      throw Error(file.string() + ": case " + c.id + " (" + c.cell + "): " + e.what());
    }
  }
  std::printf("%s: valid study '%s'. %zu cases (%d cells x %zu seeds) of %s\n", file.c_str(), def.name.c_str(),
              cases.size(), cells, def.seeds ? def.seeds->size() : std::size_t{1}, def.scene.c_str());
  return 0;
}

}  // namespace moonpool::cli

namespace moonpool::cli {

void studyBenchmark() {
  // four seeds of the built-in splash drop, 4 s each (slamming, buoyancy, a floating barge):
  // each once as `moonpool run` alone, then all four as a study with one job
  const auto scene_file = scene::resolveScene("splash_drop");
  const std::vector<std::string> sets = {"simulation.duration=4"};
  const auto tmp = std::filesystem::temp_directory_path() / ("moonpool-bench-study-" + std::to_string(::getpid()));
  const auto program = selfExe();
  std::vector<study::CaseDef> cases;
  for (unsigned long long seed = 1; seed <= 4; ++seed) {
    study::CaseDef c;
    c.scene = scene_file;
    c.overrides = sets;
    c.seed = seed;
    c.params = {{"seed_axis", std::to_string(seed)}};
    c.cell = "seed_axis=" + std::to_string(seed);
    c.id = study::caseId(c.scene, c.overrides, c.seed);
    cases.push_back(c);
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (const study::CaseDef& c : cases) {
    // as the study runs it: no video, the time series in HDF5
    std::vector<std::string> argv = {program.string(), "run", c.scene.string(), "--out", (tmp / "alone" / c.id).string(),
                                     "--seed", std::to_string(*c.seed), "--set", "video.enabled=false", "--timeseries", "hdf5"};
    for (const std::string& o : c.overrides) argv.insert(argv.end(), {"--set", o});
    const render::ProgramResult r = render::runProgram(argv);
    if (r.exit_code != 0) throw Error("bench: splash_drop alone failed: " + r.stderr_text);
  }
  const double alone = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  study::StudyDef def;
  def.name = "bench";
  def.file = scene_file;
  def.scene = scene_file;
  study::RunnerOptions opt;
  opt.program = program;
  opt.jobs = 1;
  const auto t1 = std::chrono::steady_clock::now();
  const auto results = study::runCases(cases, tmp / "study", opt);
  study::writeResults(def, cases, results, tmp / "study");
  study::writeReport(def, cases, results, tmp / "study");
  const double in_study = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  for (const auto& r : results)
    if (r.status != "completed") throw Error("bench: a study case failed: " + r.reason);
  std::filesystem::remove_all(tmp);
  const double n = static_cast<double>(cases.size());
  const double per_case = (in_study - alone) / n;
  std::printf("study engine (4 seeds of splash_drop, 4 s each, one job; target under 2 %% or 0.2 s a case):\n");
  std::printf("  alone %.3f s a case, in a study %.3f s a case (results and report included): overhead %+.3f s "
              "(%+.1f %%) a case\n",
              alone / n, in_study / n, per_case, 100.0 * per_case / (alone / n));
  const bool met = per_case < 0.2 || per_case < 0.02 * alone / n;
  std::printf("  target (under 2 %% or 0.2 s a case): %s\n", met ? "met" : "NOT met");
  std::fflush(stdout);
}

void builtinStudyBenchmark(const std::string& name) {
  const auto file = study::resolveStudy(name);
  const study::StudyDef def = study::loadStudy(file);
  const std::vector<study::CaseDef> cases = study::expandCases(def);
  const auto tmp = std::filesystem::temp_directory_path() / ("moonpool-bench-" + name + "-" + std::to_string(::getpid()));
  study::RunnerOptions opt;
  opt.program = selfExe();
  opt.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.case_timeout = def.case_timeout;
  opt.keep_timeseries = def.keep_timeseries;
  opt.metrics = def.metrics;
  opt.criteria = def.criteria;
  std::printf("built-in study %s: %zu cases of %s on %d jobs (this machine's cores)\n", name.c_str(), cases.size(),
              def.scene.c_str(), opt.jobs);
  std::fflush(stdout);
  CaseProgress progress("study " + name, 0);
  opt.on_tick = [&](int done, int failed, int running, int left) { progress.update(done, failed, running, left); };
  const auto t0 = std::chrono::steady_clock::now();
  const auto results = study::runCases(cases, tmp, opt);
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int completed = 0;
  double case_wall = 0.0, simulated = 0.0;
  for (const auto& r : results) {
    if (r.status != "completed") continue;
    ++completed;
    case_wall += r.wall_time_s;
    simulated += r.simulated_time_s;
  }
  std::filesystem::remove_all(tmp);
  std::printf("  wall time %.0f s (%s) for %d of %zu cases completed; a case %.0f s of wall time on average for "
              "%.0f s simulated\n",
              wall, clockText(wall).c_str(), completed, cases.size(), completed ? case_wall / completed : 0.0,
              completed ? simulated / completed : 0.0);
  std::fflush(stdout);
  if (completed != static_cast<int>(cases.size())) throw Error("bench: " + name + ": not every case completed");
}

}  // namespace moonpool::cli
