#include "study/slurm_runner.hpp"

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "engine/error.hpp"
#include "render/video_writer.hpp"
#include "study/plan.hpp"

namespace moonpool::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// the batch script: constant text; the program and its arguments come from sbatch's argument
// vector, the case number from Slurm
constexpr const char* kTaskScript =
    "#!/bin/sh\n"
    "# a Moonpool study's Slurm array task: runs its arguments with the task's index appended\n"
    "exec \"$@\" \"$SLURM_ARRAY_TASK_ID\"\n";

void writeAtomically(const fs::path& file, const std::string& text) {
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw Error("cannot write " + tmp);
  }
  fs::rename(tmp, file);
}

render::ProgramResult run(const std::vector<std::string>& argv) {
  try {
    return render::runProgram(argv);
  } catch (const std::exception& e) {
    throw Error("cannot run " + argv.front() + " (is Slurm installed here?): " + e.what());
  }
}

bool recorded(const CaseResult& r) { return r.status == "completed" || r.status == "failed"; }

// the job ids of DIR/slurm/jobs.txt
std::vector<std::string> jobIds(const fs::path& study_dir) {
  std::vector<std::string> ids;
  std::ifstream in(study_dir / "slurm" / "jobs.txt");
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string id;
    if (words >> id) ids.push_back(id);
  }
  return ids;
}

// the states of the job's tasks still queued or running, one entry a task; nullopt when
// squeue cannot answer (the controller is unreachable)
std::optional<std::vector<std::string>> taskStates(const std::string& job, const SlurmOptions& slurm) {
  render::ProgramResult r;
  try {
    r = render::runProgram({slurm.squeue, "--noheader", "--array", "--jobs", job, "--format", "%T"});
  } catch (const std::exception&) {
    return std::nullopt;
  }
  // an id squeue no longer knows is an error for it: the job is gone
  if (r.exit_code != 0) {
    if (r.stderr_text.find("Invalid job id") != std::string::npos) return std::vector<std::string>{};
    return std::nullopt;
  }
  std::vector<std::string> states;
  std::istringstream lines(r.stdout_text);
  for (std::string s; std::getline(lines, s);)
    if (!s.empty()) states.push_back(s);
  return states;
}

}  // namespace

SlurmSubmission submitCases(const std::vector<CaseDef>& cases, const fs::path& study_dir_in, const RunnerOptions& opt,
                            const SlurmOptions& slurm) {
  if (opt.program.empty()) throw Error("submitCases: no program to run the cases with");
  if (slurm.throttle < 0) throw Error("--throttle: expected a number of tasks >= 1 (0: no limit)");
  // the tasks may start in another folder: every path they get is absolute
  const fs::path study_dir = fs::absolute(study_dir_in);
  SlurmSubmission sub;
  ordered_json list = ordered_json::array();
  for (const CaseDef& c : cases) {
    if (readResult(study_dir, c).status == "completed") continue;
    // an earlier attempt's record goes, so that waiting never mistakes it for this one's
    fs::remove(caseDir(study_dir, c.id) / "result.json");
    sub.case_ids.push_back(c.id);
    list.push_back(caseToJson(c));
  }
  if (sub.case_ids.empty()) return sub;

  const fs::path slurm_dir = study_dir / "slurm";
  fs::create_directories(slurm_dir);
  int n = 1;
  while (fs::exists(slurm_dir / ("submit-" + std::to_string(n) + ".json"))) ++n;
  sub.case_list = slurm_dir / ("submit-" + std::to_string(n) + ".json");
  ordered_json metrics = ordered_json::array();
  for (const MetricDef& m : opt.metrics) metrics.push_back({{"name", m.name}, {"path", m.path}, {"scale", m.scale}});
  const ordered_json j = {{"study_dir", study_dir.string()},
                          {"options",
                           {{"case_timeout_s", opt.case_timeout},
                            {"keep_timeseries", opt.keep_timeseries},
                            {"timeseries", opt.timeseries},
                            {"criteria", opt.criteria},
                            {"metrics", metrics}}},
                          {"cases", list}};
  writeAtomically(sub.case_list, j.dump(1) + "\n");
  const fs::path script = slurm_dir / "task.sh";
  writeAtomically(script, kTaskScript);
  fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);

  std::string array = "--array=0-" + std::to_string(sub.case_ids.size() - 1);
  if (slurm.throttle > 0) array += "%" + std::to_string(slurm.throttle);
  std::vector<std::string> argv = {slurm.sbatch, "--parsable", array, "--job-name=moonpool-study",
                                   "--output=" + (slurm_dir / "%A_%a.out").string(), "--chdir=" + study_dir.string()};
  if (!slurm.partition.empty()) argv.push_back("--partition=" + slurm.partition);
  if (!slurm.time.empty()) argv.push_back("--time=" + slurm.time);
  if (!slurm.mem.empty()) argv.push_back("--mem=" + slurm.mem);
  argv.insert(argv.end(), slurm.sbatch_args.begin(), slurm.sbatch_args.end());
  argv.insert(argv.end(), {script.string(), fs::absolute(opt.program).string(), "study", "task", sub.case_list.string()});
  const render::ProgramResult r = run(argv);
  std::string out = r.stdout_text;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  // --parsable prints "<job id>" or "<job id>;<cluster>"
  sub.job_id = out.substr(0, out.find(';'));
  if (r.exit_code != 0 || sub.job_id.empty() || sub.job_id.find_first_not_of("0123456789") != std::string::npos) {
    fs::remove(sub.case_list);
    throw Error("sbatch refused the study's job array (exit code " + std::to_string(r.exit_code) +
                "): " + (r.stderr_text.empty() ? out : r.stderr_text));
  }
  std::ofstream(slurm_dir / "jobs.txt", std::ios::app) << sub.job_id << " " << sub.case_list.filename().string() << "\n";
  return sub;
}

std::vector<CaseResult> runCasesOnSlurm(const std::vector<CaseDef>& cases, const fs::path& study_dir,
                                        const RunnerOptions& opt, const SlurmOptions& slurm) {
  const SlurmSubmission sub = submitCases(cases, study_dir, opt, slurm);
  std::vector<CaseResult> results;
  for (const CaseDef& c : cases) results.push_back(readResult(study_dir, c));
  std::set<std::size_t> waiting;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (results[i].status != "completed") waiting.insert(i);
  const int total = static_cast<int>(cases.size());
  int done = total - static_cast<int>(waiting.size()), failed = 0;
  // which task of the array a case is, for the reason of one that left no record
  std::map<std::string, std::size_t> task_of;
  for (std::size_t k = 0; k < sub.case_ids.size(); ++k) task_of[sub.case_ids[k]] = k;
  const auto settle = [&](std::size_t i) {
    CaseResult r = readResult(study_dir, cases[i]);
    if (!recorded(r)) return false;
    (r.status == "completed" ? done : failed) += 1;
    results[i] = r;
    if (opt.on_case) opt.on_case(r);
    return true;
  };
  while (!waiting.empty()) {
    for (auto it = waiting.begin(); it != waiting.end();) it = settle(*it) ? waiting.erase(it) : std::next(it);
    if (waiting.empty()) break;
    if (opt.stop && opt.stop->load()) {
      run({slurm.scancel, sub.job_id});
      for (const std::size_t i : waiting) {
        results[i].status = "interrupted";
        results[i].reason = "the study was stopped: Slurm job " + sub.job_id + " cancelled";
      }
      break;
    }
    const auto states = taskStates(sub.job_id, slurm);
    if (states && states->empty()) {
      // the job is over: a case without a record now never got one
      for (const std::size_t i : waiting) {
        if (settle(i)) continue;
        const std::string out = "slurm/" + sub.job_id + "_" + std::to_string(task_of.at(cases[i].id)) + ".out";
        results[i].status = "failed";
        results[i].reason = "the Slurm task ended without recording a result (time limit, memory or node failure?): see " + out;
        ++failed;
        if (opt.on_case) opt.on_case(results[i]);
      }
      break;
    }
    if (opt.on_tick) {
      int running = 0;
      if (states)
        for (const std::string& s : *states) running += s == "RUNNING" || s == "COMPLETING";
      opt.on_tick(done, failed, running, static_cast<int>(waiting.size()) - running);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(slurm.poll_interval));
  }
  if (opt.on_tick) opt.on_tick(done, failed, 0, 0);
  return results;
}

CaseResult runSlurmTask(const fs::path& case_list, std::size_t index, const fs::path& program) {
  std::ifstream in(case_list);
  if (!in) throw Error(case_list.string() + ": not found (the case list of a Slurm submission)");
  RunnerOptions opt;
  CaseDef c;
  fs::path study_dir;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& cases = j.at("cases");
    if (index >= cases.size())
      throw Error(case_list.string() + ": task " + std::to_string(index) + " but the list holds " +
                  std::to_string(cases.size()) + " cases");
    c = caseFromJson(cases.at(index));
    study_dir = j.at("study_dir").get<std::string>();
    const auto& o = j.at("options");
    opt.case_timeout = o.at("case_timeout_s").get<double>();
    opt.keep_timeseries = o.at("keep_timeseries").get<bool>();
    opt.timeseries = o.at("timeseries").get<std::string>();
    opt.criteria = o.at("criteria").get<bool>();
    for (const auto& m : o.at("metrics"))
      opt.metrics.push_back({m.at("name").get<std::string>(), m.at("path").get<std::string>(), m.at("scale").get<double>()});
  } catch (const nlohmann::json::exception& e) {
    throw Error(case_list.string() + ": unreadable: " + e.what());
  }
  opt.program = program;
  opt.jobs = 1;
  return runOneCase(c, study_dir, opt);
}

std::map<std::string, int> slurmTaskStates(const fs::path& study_dir, const SlurmOptions& slurm) {
  std::map<std::string, int> counts;
  for (const std::string& job : jobIds(study_dir))
    if (const auto states = taskStates(job, slurm))
      for (const std::string& s : *states) ++counts[s];
  return counts;
}

}  // namespace moonpool::study
