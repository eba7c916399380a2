// Cases on Slurm, through a real controller (study/slurm/node.sh starts a one-node one; CI's
// .ci/run does): a study run as one sbatch job array gives the same results as the local run,
// bit for bit; resubmitting submits only what is missing; a task Slurm kills comes back failed
// with the reason. Skips, saying how to start a node, when no Slurm controller answers.

#include "study/slurm_runner.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/slurm.hpp"
#include "engine/error.hpp"
#include "render/video_writer.hpp"
#include "study/store.hpp"

namespace moonpool::study {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(MOONPOOL_TEST_DATA) / "study";

fs::path freshDir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("moonpool_slurm_" + name);
  fs::remove_all(d);
  return d;
}

RunnerOptions options(const StudyDef& def) {
  RunnerOptions o;
  o.program = MOONPOOL_BINARY;
  o.jobs = 2;
  o.metrics = def.metrics;
  o.criteria = def.criteria;
  return o;
}

SlurmOptions fast() {
  SlurmOptions s;
  s.poll_interval = 0.2;
  return s;
}

// summary.json without its performance block (wall time, memory)
nlohmann::json physics(const fs::path& case_dir) {
  std::ifstream in(case_dir / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j.erase("performance");
  return j;
}

TEST(SlurmRunner, JobArrayGivesTheLocalResultsBitForBitAndResubmitsOnlyWhatIsMissing) {
  SKIP_WITHOUT_SLURM();
  const StudyDef def = loadStudy(kData / "tiny.study.yaml");
  const auto cases = expandCases(def);
  const auto local = freshDir("local"), slurm = freshDir("array");
  const auto r_local = runCases(cases, local, options(def));
  std::vector<std::string> seen;
  RunnerOptions opt = options(def);
  opt.on_case = [&](const CaseResult& r) { seen.push_back(r.id); };
  const auto r_slurm = runCasesOnSlurm(cases, slurm, opt, fast());
  ASSERT_EQ(r_slurm.size(), cases.size());
  EXPECT_EQ(seen.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    ASSERT_EQ(r_slurm[i].status, "completed") << r_slurm[i].reason;
    ASSERT_EQ(r_local[i].status, "completed") << r_local[i].reason;
    ASSERT_EQ(r_slurm[i].metrics.size(), r_local[i].metrics.size());
    for (const auto& [name, m] : r_local[i].metrics) {
      ASSERT_TRUE(m.value) << name;
      EXPECT_EQ(*m.value, *r_slurm[i].metrics.at(name).value) << name;
    }
    EXPECT_EQ(physics(caseDir(local, cases[i].id)), physics(caseDir(slurm, cases[i].id))) << cases[i].id;
  }
  // one job array for the whole study
  std::ifstream jobs(slurm / "slurm" / "jobs.txt");
  std::string job, list, more;
  jobs >> job >> list;
  EXPECT_FALSE(job.empty());
  EXPECT_EQ(list, "submit-1.json");
  EXPECT_FALSE(jobs >> more) << "a second job: " << more;
  // the results written from the case folders equal the local ones
  writeResults(def, cases, r_local, local);
  writeResults(def, cases, r_slurm, slurm);
  std::ifstream a(local / "tables" / "cells.csv"), b(slurm / "tables" / "cells.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));

  // resubmitting: nothing when all is done; the one case whose record is gone otherwise
  EXPECT_TRUE(submitCases(cases, slurm, opt, fast()).job_id.empty());
  fs::remove(caseDir(slurm, cases[3].id) / "result.json");
  const auto again = runCasesOnSlurm(cases, slurm, opt, fast());
  std::ifstream second(slurm / "slurm" / "submit-2.json");
  const auto sub = nlohmann::json::parse(second);
  ASSERT_EQ(sub["cases"].size(), 1u);
  EXPECT_EQ(sub["cases"][0]["id"], cases[3].id);
  EXPECT_EQ(again[3].status, "completed") << again[3].reason;
  EXPECT_EQ(*again[3].metrics.at("bottom_z").value, *r_local[3].metrics.at("bottom_z").value);
  fs::remove_all(local);
  fs::remove_all(slurm);
}

TEST(SlurmRunner, TaskKilledBySlurmIsFailedWithTheReason) {
  SKIP_WITHOUT_SLURM();
  const StudyDef def = loadStudy(kData / "tiny.study.yaml");
  std::vector<CaseDef> cases = {expandCases(def).front()};
  // far longer than the one-minute limit Slurm gives the task (an sbatch option passed through)
  cases[0].overrides.push_back("simulation.duration=100000");
  cases[0].id = caseId(cases[0].scene, cases[0].overrides, cases[0].seed);
  const auto dir = freshDir("killed");
  SlurmOptions s = fast();
  s.sbatch_args = {"--time=1"};
  const auto r = runCasesOnSlurm(cases, dir, options(def), s).front();
  EXPECT_EQ(r.status, "failed");
  EXPECT_NE(r.reason.find("the Slurm task ended without recording a result"), std::string::npos) << r.reason;
  // the case had started (the runner laid out its folder) and Slurm says why it ended
  EXPECT_TRUE(fs::exists(caseDir(dir, cases[0].id) / "case.json"));
  const std::string out_file = r.reason.substr(r.reason.find("slurm/"));
  std::ifstream out(dir / out_file);
  const std::string text(std::istreambuf_iterator<char>(out), {});
  EXPECT_NE(text.find("DUE TO TIME LIMIT"), std::string::npos) << out_file << ": " << text;
  fs::remove_all(dir);
}

TEST(SlurmRunner, SbatchRefusalIsAnError) {
  SKIP_WITHOUT_SLURM();
  const StudyDef def = loadStudy(kData / "tiny.study.yaml");
  const auto dir = freshDir("refused");
  SlurmOptions s = fast();
  s.partition = "no_such_partition";
  try {
    submitCases(expandCases(def), dir, options(def), s);
    FAIL() << "sbatch must refuse an unknown partition";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sbatch refused the study's job array"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("partition"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace moonpool::study
