// `moonpool operability` end to end, with the real program and a scene of a wave probe alone
// (20 s of sea, about a second a case): its only criterion, the probe's largest elevation, scales
// exactly with Hs in a fixed seed, so the limit is known in closed form from one run per seed at
// Hs = 1 m. The search finds it within the tolerance; it resumes after a kill and after Ctrl-C
// without running a completed case again; operability.csv, the report's section and
// study.sqlite agree; a criterion that never fails gives the top of the range, one that always
// fails an empty cell with its reason; cases a plain study ran in the folder are read back.

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "../support/study_cases.hpp"
#include "../support/slurm.hpp"
#include "../support/temp_files.hpp"
#include "render/video_writer.hpp"
#include "study/operability_table.hpp"

namespace {

namespace fs = std::filesystem;
using moonpool::render::runProgram;

const fs::path kProbe = fs::path(MOONPOOL_TEST_DATA) / "study" / "wave_probe.yaml";
const moonpool::test::TempFiles kFiles("cli_operability");

fs::path tempDir() { return kFiles.write(".keep", "").parent_path(); }

fs::path freshDir(const std::string& name) {
  const fs::path d = tempDir() / name;
  fs::remove_all(d);
  return d;
}

std::string readText(const fs::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// the probe's largest elevation [m] in one run of the scene at Hs = 1 m
double elevationAtUnitHs(double tp, double heading, unsigned seed) {
  const fs::path out = freshDir("unit_" + std::to_string(tp) + "_" + std::to_string(heading) + "_" + std::to_string(seed));
  const auto r = runProgram({MOONPOOL_BINARY, "run", kProbe.string(), "--out", out.string(), "--seed", std::to_string(seed),
                             "--set", "environment.waves.hs=1", "--set", "environment.waves.tp=" + std::to_string(tp),
                             "--set", "environment.waves.heading_deg=" + std::to_string(heading), "--set",
                             "video.enabled=false"});
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto summary = nlohmann::json::parse(readText(out / "summary.json"));
  return summary["criteria"]["max_elevation"]["worst_value"].get<double>();
}

std::vector<std::string> query(const fs::path& db_file, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  std::vector<std::string> rows;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK) {
    while (sqlite3_step(s) == SQLITE_ROW) {
      const unsigned char* t = sqlite3_column_text(s, 0);
      rows.push_back(t ? reinterpret_cast<const char*>(t) : "NULL");
    }
  } else {
    ADD_FAILURE() << sqlite3_errmsg(db);
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return rows;
}

pid_t startOperability(const fs::path& study, const fs::path& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    freopen((dir.string() + ".log").c_str(), "a", stdout);
    freopen((dir.string() + ".log").c_str(), "a", stderr);
    execl(MOONPOOL_BINARY, MOONPOOL_BINARY, "operability", study.c_str(), "--out", dir.c_str(), "--jobs", "2", nullptr);
    _exit(127);
  }
  return pid;
}

using moonpool::test::recordTimes;
using moonpool::test::waitExit;

// cases here run a fraction of a second each; the wait allows for a loaded machine
void waitForCases(const fs::path& dir, int n) { moonpool::test::waitForCases(dir, n, std::chrono::seconds(120)); }

void expectKept(const std::map<std::string, fs::file_time_type>& before, const fs::path& dir) {
  const auto now = recordTimes(dir);
  for (const auto& [id, t] : before) {
    ASSERT_TRUE(now.count(id)) << id << " lost";
    EXPECT_EQ(now.at(id), t) << "case " << id << " ran again";
  }
}

// HTML text as the reader sees it
std::string unescape(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}})
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  return s;
}

// the rows of the report's operability table, each cell's text
std::vector<std::vector<std::string>> reportRows(const fs::path& html_file) {
  const std::string html = readText(html_file);
  const auto start = html.find("<table id=\"operability\">");
  EXPECT_NE(start, std::string::npos) << "no operability section in " << html_file;
  if (start == std::string::npos) return {};
  const std::string table = html.substr(start, html.find("</table>", start) - start);
  std::vector<std::vector<std::string>> rows;
  const std::regex row("<tr>(.*?)</tr>"), cell("<td[^>]*>(.*?)</td>");
  for (auto r = std::sregex_iterator(table.begin(), table.end(), row); r != std::sregex_iterator(); ++r) {
    const std::string text = (*r)[1];
    std::vector<std::string> cells;
    for (auto c = std::sregex_iterator(text.begin(), text.end(), cell); c != std::sregex_iterator(); ++c)
      cells.push_back(unescape((*c)[1]));
    if (!cells.empty()) rows.push_back(cells);
  }
  return rows;
}

double number(const std::string& s) { return std::stod(s); }

TEST(Operability, FindsTheClosedFormLimitAndResumesAfterKillAndInterrupt) {
  // two periods, one heading, two seeds; Hs 0.5-4 m on a 0.1 m grid
  const double tol = 0.1;
  const fs::path study = kFiles.write("known.yaml", "name: known\nscene: " + kProbe.string() +
                                                        "\noperability:\n  tp_s: [6, 9]\n  heading_deg: [45]\n"
                                                        "  hs_range_m: [0.5, 4.0]\n  hs_tolerance_m: 0.1\n  seeds: 2\n");
  const fs::path dir = freshDir("known");

  // killed outright in the first round, then stopped by Ctrl-C (SIGINT) in a later one
  pid_t pid = startOperability(study, dir);
  waitForCases(dir, 4);
  kill(pid, SIGKILL);
  EXPECT_EQ(waitExit(pid), 128 + SIGKILL);
  const auto after_kill = recordTimes(dir);
  pid = startOperability(study, dir);
  waitForCases(dir, static_cast<int>(after_kill.size()) + 16);
  kill(pid, SIGINT);
  EXPECT_EQ(waitExit(pid), 130) << readText(dir.string() + ".log");
  EXPECT_FALSE(fs::exists(dir / "operability.csv")) << "an interrupted search wrote a table";
  expectKept(after_kill, dir);
  const auto after_interrupt = recordTimes(dir);
  EXPECT_GT(after_interrupt.size(), after_kill.size());

  const auto r = runProgram({MOONPOOL_BINARY, "operability", study.string(), "--out", dir.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  expectKept(after_interrupt, dir);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.stdout_text, m, std::regex(R"(cases: (\d+) in (\d+) rounds \((\d+) run now, (\d+) read back\); a full grid at the same 0\.1 m step: (\d+))")))
      << r.stdout_text;
  const int cases = std::stoi(m[1]), run_now = std::stoi(m[3]), read_back = std::stoi(m[4]);
  EXPECT_GE(read_back, static_cast<int>(after_interrupt.size()));
  EXPECT_EQ(run_now + read_back, cases);
  EXPECT_EQ(std::stoi(m[5]), 2 * 36 * 2);  // cells x levels (0.5..4 at 0.1) x seeds
  EXPECT_LT(cases, 2 * 36 * 2 / 3);

  // the closed form: with every seed required to pass, Hs* = limit / the largest elevation at Hs = 1
  const auto table = moonpool::study::OperabilityTable::read(dir / "operability.csv");
  ASSERT_EQ(table.tps(), (std::vector<double>{6, 9}));
  for (std::size_t i = 0; i < 2; ++i) {
    const double tp = table.tps()[i];
    const double worst = std::max(elevationAtUnitHs(tp, 45, 1), elevationAtUnitHs(tp, 45, 2));
    const double hs_star = 1.0 / worst;  // the scene's limit: 1 m
    ASSERT_GT(hs_star, 0.5 + tol);
    ASSERT_LT(hs_star, 4.0 - tol);
    const auto& c = table.cell(i, 0);
    ASSERT_TRUE(c.hs_max_m) << c.note;
    // the highest grid level at or below Hs* (a micrometre for the grid's rounding)
    EXPECT_LE(*c.hs_max_m, hs_star + 1e-6) << "Tp " << tp << ": Hs* " << hs_star;
    EXPECT_GT(*c.hs_max_m, hs_star - tol) << "Tp " << tp << ": Hs* " << hs_star;
    EXPECT_EQ(c.governing_criterion, "max_elevation");
    EXPECT_EQ(c.note.rfind("fails at ", 0), 0u) << c.note;
    EXPECT_EQ(c.seeds, 2);
  }

  // the report's section shows the file's numbers; study.sqlite holds every case once
  const auto rows = reportRows(dir / "report.html");
  ASSERT_EQ(rows.size(), 2u);
  int table_cases = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& c = table.cell(i, 0);
    ASSERT_EQ(rows[i].size(), 8u);
    EXPECT_DOUBLE_EQ(number(rows[i][0]), c.tp_s);
    EXPECT_DOUBLE_EQ(number(rows[i][1]), c.heading_deg);
    EXPECT_DOUBLE_EQ(number(rows[i][2]), *c.hs_max_m);
    EXPECT_EQ(rows[i][3], c.governing_criterion);
    EXPECT_DOUBLE_EQ(number(rows[i][4]), c.margin);
    EXPECT_EQ(std::stoi(rows[i][5]), c.cases);
    EXPECT_EQ(std::stoi(rows[i][6]), c.seeds);
    EXPECT_EQ(rows[i][7], c.note);
    table_cases += c.cases;
  }
  EXPECT_EQ(table_cases, cases);
  const std::string html = readText(dir / "report.html");
  EXPECT_NE(html.find(std::to_string(cases) + " cases in"), std::string::npos);
  EXPECT_NE(html.find("would run " + std::string(m[5]) + " cases"), std::string::npos);
  EXPECT_EQ(query(dir / "study.sqlite", "SELECT count(DISTINCT id) || '|' || count(*) FROM cases WHERE status = 'completed'"),
            (std::vector<std::string>{std::to_string(cases) + "|" + std::to_string(cases)}));
  EXPECT_GT(fs::file_size(dir / "plots" / "operability.png"), 1000u);
}

TEST(Operability, NeverFailingGivesTheTopAndAlwaysFailingAnEmptyCell) {
  const std::string block = "\noperability:\n  tp_s: [8]\n  heading_deg: [90]\n  hs_range_m: [0.5, 4.0]\n  seeds: [1]\n";
  const fs::path dir = freshDir("never");
  // a plain study over two of the ladder's levels first, into the same folder: its cases are read back
  const fs::path plain = kFiles.write("plain.yaml", "name: plain\nscene: " + kProbe.string() +
                                                        "\naxes:\n  - {name: hs, key: environment.waves.hs, values: [0.5, 4]}\n"
                                                        "  - {name: tp, key: environment.waves.tp, values: [8]}\n"
                                                        "  - {name: heading, key: environment.waves.heading_deg, values: [90]}\n"
                                                        "seeds: [1]\n");
  const auto p = runProgram({MOONPOOL_BINARY, "study", plain.string(), "--out", dir.string(), "--jobs", "2", "--set",
                             "criteria.0.limit=100"});
  ASSERT_EQ(p.exit_code, 0) << p.stdout_text << p.stderr_text;
  const fs::path never = kFiles.write("never.yaml", "name: never\nscene: " + kProbe.string() + block);
  const auto r = runProgram({MOONPOOL_BINARY, "operability", never.string(), "--out", dir.string(), "--jobs", "2", "--set",
                             "criteria.0.limit=100"});
  ASSERT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("cases: 5 in 1 rounds (3 run now, 2 read back)"), std::string::npos) << r.stdout_text;
  const auto top = moonpool::study::OperabilityTable::read(dir / "operability.csv").cell(0, 0);
  ASSERT_TRUE(top.hs_max_m);
  EXPECT_DOUBLE_EQ(*top.hs_max_m, 4.0);
  EXPECT_EQ(top.note.rfind("top of range", 0), 0u) << top.note;

  // the block's own criterion, which even the lowest sea breaks
  const fs::path always = kFiles.write(
      "always.yaml", "name: always\nscene: " + kProbe.string() + block +
                         "  criteria:\n    - {name: flat_calm, kind: max_channel, channel: probe.elevation, limit: 0.001}\n");
  const fs::path dir2 = freshDir("always");
  const auto a = runProgram({MOONPOOL_BINARY, "operability", always.string(), "--out", dir2.string(), "--jobs", "2"});
  ASSERT_EQ(a.exit_code, 0) << a.stdout_text << a.stderr_text;
  const auto empty = moonpool::study::OperabilityTable::read(dir2 / "operability.csv").cell(0, 0);
  EXPECT_FALSE(empty.hs_max_m);
  EXPECT_EQ(empty.governing_criterion, "flat_calm");
  EXPECT_EQ(empty.note.rfind("even the lowest Hs 0.5 m fails: flat_calm", 0), 0u) << empty.note;
  EXPECT_LT(empty.margin, 0.0);
  // the CSV's hs_max_m field is empty, not 0
  EXPECT_NE(readText(dir2 / "operability.csv").find("\n8,90,,flat_calm,"), std::string::npos)
      << readText(dir2 / "operability.csv");
}

// Every round as one Slurm job array gives the same table, case for case, as the local runner.
TEST(Operability, OnSlurmTheSameTableAsHere) {
  SKIP_WITHOUT_SLURM();
  const fs::path study = kFiles.write("slurm.yaml", "name: slurm\nscene: " + kProbe.string() +
                                                        "\noperability:\n  tp_s: [6]\n  heading_deg: [45]\n"
                                                        "  hs_range_m: [0.5, 4.0]\n  hs_tolerance_m: 0.1\n  seeds: 2\n");
  const fs::path here = freshDir("slurm_here"), there = freshDir("slurm_there");
  const auto a = runProgram({MOONPOOL_BINARY, "operability", study.string(), "--out", here.string(), "--jobs", "2"});
  ASSERT_EQ(a.exit_code, 0) << a.stdout_text << a.stderr_text;
  const auto b = runProgram({MOONPOOL_BINARY, "operability", study.string(), "--out", there.string(), "--slurm"});
  ASSERT_EQ(b.exit_code, 0) << b.stdout_text << b.stderr_text;
  EXPECT_EQ(readText(there / "operability.csv"), readText(here / "operability.csv"));
  EXPECT_TRUE(fs::exists(there / "slurm" / "jobs.txt")) << "the rounds did not go through sbatch";
  // the cases' own maxima, bit for bit
  EXPECT_EQ(query(there / "study.sqlite", "SELECT case_id || ' ' || name || ' ' || printf('%.17g', value) FROM metrics ORDER BY case_id, name"),
            query(here / "study.sqlite", "SELECT case_id || ' ' || name || ' ' || printf('%.17g', value) FROM metrics ORDER BY case_id, name"));
}

}  // namespace
