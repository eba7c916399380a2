// The results files: tables laid out by the study's rows and columns, the published figures
// beside ours with their ratio, and the SQLite database holding one row per case.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

#include "study/store.hpp"

namespace moonpool::study {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Fixture {
  StudyDef def;
  std::vector<CaseDef> cases;
  std::vector<CaseResult> results;
};

// 2 headings x 2 seeds; metric = heading / 10 + seed
Fixture fixture() {
  Fixture f;
  f.def.name = "t";
  f.def.metrics = {{"load", "channels.x.max", 1.0}};
  f.def.tables = {{"by_heading", {"load"}, "heading", "statistic", "mean"}};
  ReferenceDef ref;
  ref.metric = "load";
  ref.cell = {{"heading", "90.0"}};
  ref.statistic = "max";
  ref.value = 8.0;
  ref.source = "Table X";
  f.def.references = {ref};
  for (int h : {90, 180})
    for (unsigned long long seed : {1ull, 2ull}) {
      CaseDef c;
      c.id = std::to_string(h) + "_" + std::to_string(seed);
      c.seed = seed;
      c.params = {{"heading", std::to_string(h)}};
      c.cell = "heading=" + std::to_string(h);
      f.cases.push_back(c);
      f.results.push_back({c.id, "completed", "", 0, 1.0, 2.0, {{"load", {h / 10.0 + seed, ""}}}});
    }
  return f;
}

TEST(Store, TablesAndPublishedFigures) {
  const Fixture f = fixture();
  const auto dir = fs::temp_directory_path() / "moonpool_store";
  fs::remove_all(dir);
  writeResults(f.def, f.cases, f.results, dir);
  const std::string table = readText(dir / "tables" / "by_heading.csv");
  // the seeds 1 and 2 of heading 90: 10 and 11
  EXPECT_EQ(table.substr(0, table.find('\n')), "heading,mean,max,min,std,mpm");
  EXPECT_NE(table.find("\n90,10.5,11,10,0.7071067811865476,"), std::string::npos) << table;
  EXPECT_NE(table.find("\n180,19.5,20,19,"), std::string::npos) << table;
  // "90.0" matches the cell "90" as a number; ours is the max, 11, against 8 published
  EXPECT_EQ(readText(dir / "tables" / "published.csv"),
            "metric,statistic,cell,published,ours,ratio,source\nload,max,heading=90,8,11,1.375,Table X\n");
  const std::string csv = readText(dir / "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "id,heading,seed,status,reason,wall_time_s,load");
  EXPECT_NE(csv.find("\n180_2,180,2,completed,,1,20\n"), std::string::npos) << csv;
}

TEST(Store, TheDatabaseHoldsEachCaseOnceWhenWrittenAgain) {
  const Fixture f = fixture();
  const auto dir = fs::temp_directory_path() / "moonpool_store_db";
  fs::remove_all(dir);
  writeResults(f.def, f.cases, f.results, dir);
  writeResults(f.def, f.cases, f.results, dir);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(fs::path(dir / "study.sqlite").c_str(), &db), SQLITE_OK);
  auto one = [&](const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    EXPECT_EQ(sqlite3_step(s), SQLITE_ROW);
    const double v = sqlite3_column_double(s, 0);
    sqlite3_finalize(s);
    return v;
  };
  EXPECT_EQ(one("SELECT count(*) FROM cases"), 4.0);
  EXPECT_EQ(one("SELECT count(*) FROM metrics"), 4.0);
  // the axis is a REAL column, so it compares as a number
  EXPECT_EQ(one("SELECT sum(m.value) FROM cases c JOIN metrics m ON m.case_id = c.id WHERE c.heading > 100"), 39.0);
  EXPECT_EQ(one("SELECT value FROM aggregates WHERE cell = 'heading=180' AND metric = 'load' AND statistic = 'mean'"),
            19.5);
  EXPECT_EQ(one("SELECT count(*) FROM study WHERE key = 'name' AND value = 't'"), 1.0);
  sqlite3_close(db);
}

}  // namespace
}  // namespace moonpool::study
