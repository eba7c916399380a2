#include "study/reference.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <unistd.h>

#include "engine/error.hpp"
#include "study/matrix.hpp"
#include "study/store.hpp"

namespace moonpool::study {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> csvHeader(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

std::string sqlType(const std::string& declared) {
  if (declared == "TEXT") return "text";
  if (declared == "REAL") return "number";
  if (declared == "INTEGER") return "whole number";
  return declared;
}

// every table and column of a database: table -> (column, declared type)
std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> schema(const fs::path& file) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    throw Error(file.string() + ": cannot open");
  }
  auto query = [&](const std::string& sql, int columns) {
    std::vector<std::vector<std::string>> rows;
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      const std::string msg = sqlite3_errmsg(db);
      sqlite3_close(db);
      throw Error(file.string() + ": " + msg);
    }
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < columns; ++c) {
        const unsigned char* t = sqlite3_column_text(st, c);
        row.push_back(t ? reinterpret_cast<const char*>(t) : "");
      }
      rows.push_back(std::move(row));
    }
    sqlite3_finalize(st);
    return rows;
  };
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> out;
  for (const auto& t : query("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name", 1)) {
    std::vector<std::pair<std::string, std::string>> columns;
    // table_info: cid, name, type, ...
    for (const auto& c : query("PRAGMA table_info(\"" + t[0] + "\")", 3)) columns.emplace_back(c[1], c[2]);
    out.emplace_back(t[0], std::move(columns));
  }
  sqlite3_close(db);
  return out;
}

// made-up results for the cases: every case completed but the last (failed); the layout of the
// files does not depend on the values
std::vector<CaseResult> madeUpResults(const StudyDef& def, const std::vector<CaseDef>& cases) {
  std::vector<CaseResult> out;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CaseResult r;
    r.id = cases[i].id;
    const bool last = i + 1 == cases.size() && cases.size() > 1;
    r.status = last ? "failed" : "completed";
    r.reason = last ? "a made-up failure" : "";
    r.exit_code = last ? 1 : 0;
    r.wall_time_s = 1.0;
    r.simulated_time_s = 1.0;
    if (!last) {
      for (const MetricDef& m : def.metrics) r.metrics[m.name] = {1.0 + static_cast<double>(i), ""};
      if (def.criteria) r.metrics["criteria.example"] = {1.0, ""};
    }
    out.push_back(std::move(r));
  }
  return out;
}

void recordOutputs(const StudyDef& def, const std::vector<CaseDef>& cases, const fs::path& dir,
                   scene::Recorded& out) {
  std::set<std::string> params, metrics;
  for (const CaseDef& c : cases)
    for (const auto& [k, v] : c.params) params.insert(k);
  for (const MetricDef& m : def.metrics) metrics.insert(m.name);
  // the columns of results.csv and of the cases table: the fixed ones, then the study's own names
  auto name = [&](const std::string& column) {
    if (std::find(kCaseColumns.begin(), kCaseColumns.end(), column) != kCaseColumns.end()) return column;
    if (params.count(column)) return std::string("<param>");
    if (metrics.count(column)) return std::string("<metric>");
    if (column.rfind("criteria.", 0) == 0) return std::string("criteria.<name>");
    return column;
  };
  std::set<fs::path> tables;
  for (const TableDef& t : def.tables) {
    tables.insert(dir / "tables" / (t.name + ".csv"));
    // leading columns (metric, the params that vary), the rows, then a column per value of columns
    const std::vector<std::string> header = csvHeader(dir / "tables" / (t.name + ".csv"));
    const auto rows = std::find(header.begin(), header.end(), t.rows);
    for (auto it = header.begin(); it != header.end(); ++it) {
      const std::string column = it < rows ? (*it == "metric" ? "metric" : "<param>") : it == rows ? "<rows>" : "<column>";
      out["tables/<table>.csv/" + column].types.insert("column");
    }
  }
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (tables.count(e.path())) continue;
    if (e.path().extension() == ".csv") {
      for (const std::string& c : csvHeader(e.path()))
        out[rel + "/" + (rel == "results.csv" ? name(c) : c)].types.insert("column");
    } else if (e.path().extension() == ".sqlite") {
      for (const auto& [table, columns] : schema(e.path()))
        for (const auto& [column, type] : columns)
          out[rel + "/" + table + "." + (table == "cases" ? name(column) : column)].types.insert(sqlType(type));
    } else {
      out[rel].types.insert("file");
    }
  }
}

}  // namespace

scene::Recorded recordStudyOutputs(const std::vector<fs::path>& studies, const fs::path& work) {
  scene::Recorded out;
  for (const fs::path& f : studies) {
    if (holdsOperability(f)) continue;
    const StudyDef def = loadStudy(f);
    const std::vector<CaseDef> cases = expandCases(def);
    const fs::path dir = work / f.stem();
    writeResults(def, cases, madeUpResults(def, cases), dir);
    recordOutputs(def, cases, dir, out);
  }
  return out;
}

std::vector<std::string> writeReferences(const fs::path& docs_dir, bool check) {
  std::vector<scene::ReferencePageDef> pages = scene::scenePages(docs_dir);
  const std::vector<fs::path> studies = referenceStudies(docs_dir / "src");
  const fs::path work = fs::temp_directory_path() / ("moonpool-docs-studies-" + std::to_string(::getpid()));
  fs::remove_all(work);
  scene::Recorded outputs;
  try {
    outputs = recordStudyOutputs(studies, work);
  } catch (...) {
    fs::remove_all(work);
    throw;
  }
  fs::remove_all(work);
  for (scene::ReferencePageDef& p : pages)
    if (p.name == "outputs.md") p.recorded.insert(outputs.begin(), outputs.end());
  const scene::ReferenceKind keys{true, "the study reader accepts the key",
                                  "no study reader asks for it over study/builtin/ and docs/src/studies/",
                                  "add a study to docs/src/studies/ that uses it"};
  pages.push_back({"study-keys.md", recordStudyKeys(studies), keys, "the study reader"});
  return scene::writePages(docs_dir, pages, check);
}

}  // namespace moonpool::study
