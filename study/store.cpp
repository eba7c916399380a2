#include "study/store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "engine/error.hpp"
#include "engine/results.hpp"

namespace moonpool::study {
namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += csvField(fields[i]);
  }
  return line + "\n";
}

void writeFile(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw Error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, file);
}

std::string number(double v) { return std::isnan(v) ? "" : formatNumber(v); }

const std::string* param(const std::vector<std::pair<std::string, std::string>>& params, const std::string& name) {
  for (const auto& [k, v] : params)
    if (k == name) return &v;
  return nullptr;
}

// one SQLite database, closed on scope exit; every call checked
class Db {
 public:
  explicit Db(const std::filesystem::path& file) : file_(file) {
    if (sqlite3_open(file.c_str(), &db_) != SQLITE_OK) fail("cannot open");
  }
  ~Db() {
    for (sqlite3_stmt* s : statements_) sqlite3_finalize(s);
    sqlite3_close(db_);
  }
  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string msg = err ? err : "?";
      sqlite3_free(err);
      throw Error(file_.string() + ": " + msg + " in: " + sql);
    }
  }
  sqlite3_stmt* prepare(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) fail("cannot prepare " + sql);
    statements_.push_back(s);
    return s;
  }
  // bind values (text, or NULL for nullopt; numbers as REAL/INTEGER) and run one row
  void row(sqlite3_stmt* s, const std::vector<std::optional<std::string>>& text_or_null,
           const std::vector<int>& real_columns = {}, const std::vector<int>& integer_columns = {}) {
    sqlite3_reset(s);
    for (std::size_t i = 0; i < text_or_null.size(); ++i) {
      const int col = static_cast<int>(i) + 1;
      const auto& v = text_or_null[i];
      if (!v || (v->empty() && (std::count(real_columns.begin(), real_columns.end(), col) ||
                                std::count(integer_columns.begin(), integer_columns.end(), col))))
        sqlite3_bind_null(s, col);
      else if (std::count(real_columns.begin(), real_columns.end(), col))
        sqlite3_bind_double(s, col, std::strtod(v->c_str(), nullptr));
      else if (std::count(integer_columns.begin(), integer_columns.end(), col))
        sqlite3_bind_int64(s, col, std::strtoll(v->c_str(), nullptr, 10));
      else sqlite3_bind_text(s, col, v->c_str(), -1, SQLITE_TRANSIENT);
    }
    if (sqlite3_step(s) != SQLITE_DONE) fail("cannot write a row");
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw Error(file_.string() + ": " + what + ": " + sqlite3_errmsg(db_));
  }
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
  std::vector<sqlite3_stmt*> statements_;
};

std::string sqlName(const std::string& name) {
  std::string q = "\"";
  for (char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// equal as text, or as numbers ("0.50" and "0.5")
bool sameValue(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char *ea = nullptr, *eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
  return !a.empty() && !b.empty() && ea == a.c_str() + a.size() && eb == b.c_str() + b.size() && x == y;
}

bool allNumeric(const std::vector<CaseDef>& cases, const std::string& name) {
  for (const CaseDef& c : cases) {
    const std::string* v = param(c.params, name);
    char* end = nullptr;
    if (!v || v->empty()) return false;
    std::strtod(v->c_str(), &end);
    if (end != v->c_str() + v->size()) return false;
  }
  return true;
}

void writeDatabase(const StudyDef& def, const std::vector<CaseDef>& cases, const std::vector<CaseResult>& results,
                   const std::vector<Aggregate>& cells, const std::filesystem::path& file) {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  std::filesystem::remove(tmp);
  {
    Db db(tmp);
    db.exec("PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; BEGIN");
    db.exec("CREATE TABLE study (key TEXT PRIMARY KEY, value TEXT)");
    sqlite3_stmt* st = db.prepare("INSERT INTO study VALUES (?, ?)");
    db.row(st, {"name", def.name});
    db.row(st, {"description", def.description});
    db.row(st, {"study_file", absoluteOrEmpty(def.file)});
    db.row(st, {"scene_file", absoluteOrEmpty(def.scene)});

    std::vector<std::string> names;
    if (!cases.empty())
      for (const auto& [k, v] : cases.front().params) names.push_back(k);
    std::string create = "CREATE TABLE cases (id TEXT PRIMARY KEY, cell TEXT, seed INTEGER, status TEXT, reason TEXT, "
                         "exit_code INTEGER, wall_time_s REAL, simulated_time_s REAL";
    std::string insert = "INSERT INTO cases VALUES (?, ?, ?, ?, ?, ?, ?, ?";
    std::vector<int> reals = {7, 8};
    for (std::size_t i = 0; i < names.size(); ++i) {
      const bool numeric = allNumeric(cases, names[i]);
      create += ", " + sqlName(names[i]) + (numeric ? " REAL" : " TEXT");
      insert += ", ?";
      if (numeric) reals.push_back(static_cast<int>(9 + i));
    }
    db.exec(create + ")");
    sqlite3_stmt* sc = db.prepare(insert + ")");
    db.exec("CREATE TABLE metrics (case_id TEXT, name TEXT, value REAL, text TEXT, PRIMARY KEY (case_id, name))");
    sqlite3_stmt* sm = db.prepare("INSERT INTO metrics VALUES (?, ?, ?, ?)");
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const CaseDef& c = cases[i];
      const CaseResult& r = results[i];
      std::vector<std::optional<std::string>> row = {
          c.id, c.cell, c.seed ? std::optional<std::string>(std::to_string(*c.seed)) : std::nullopt, r.status, r.reason,
          std::to_string(r.exit_code), formatNumber(r.wall_time_s), formatNumber(r.simulated_time_s)};
      for (const std::string& n : names) {
        const std::string* v = param(c.params, n);
        row.push_back(v ? std::optional<std::string>(*v) : std::nullopt);
      }
      db.row(sc, row, reals, {3, 6});
      for (const auto& [name, m] : r.metrics)
        db.row(sm, {c.id, name, m.value ? std::optional<std::string>(formatNumber(*m.value)) : std::nullopt,
                    m.value ? std::nullopt : std::optional<std::string>(m.text)},
               {3});
    }
    db.exec("CREATE TABLE aggregates (cell TEXT, metric TEXT, statistic TEXT, value REAL, seeds INTEGER, "
            "PRIMARY KEY (cell, metric, statistic))");
    sqlite3_stmt* sa = db.prepare("INSERT INTO aggregates VALUES (?, ?, ?, ?, ?)");
    for (const Aggregate& a : cells)
      for (const auto& [metric, s] : a.metrics)
        for (const std::string& stat : kStatistics)
          db.row(sa, {a.cell, metric, stat, number(s.get(stat)), std::to_string(s.count)}, {4}, {5});
    db.exec("COMMIT");
  }
  std::filesystem::rename(tmp, file);
}

std::string tableCsv(const TableDef& t, const std::vector<Aggregate>& cells) {
  const bool by_metric = t.rows == "metric" || t.columns == "metric";
  const bool by_stat = t.rows == "statistic" || t.columns == "statistic";
  std::vector<std::string> lead;  // the leading columns of the row key
  if (!by_metric && t.metrics.size() > 1) lead.push_back("metric");
  std::vector<std::string> others;
  if (!cells.empty())
    for (const auto& [k, v] : cells.front().params)
      if (k != t.rows && k != t.columns) others.push_back(k);
  // params that are constant over the table add nothing; the others lead the row key
  for (const std::string& o : others) {
    std::set<std::string> seen;
    for (const Aggregate& a : cells) seen.insert(*param(a.params, o));
    if (seen.size() > 1) lead.push_back(o);
  }
  auto dim = [&](const std::string& d, const Aggregate& a, const std::string& metric, const std::string& stat) {
    if (d == "statistic") return stat;
    if (d == "metric") return metric;
    return *param(a.params, d);
  };
  std::vector<std::vector<std::string>> row_keys;
  std::vector<std::string> col_keys;
  std::map<std::pair<std::vector<std::string>, std::string>, double> value;
  const std::vector<std::string> stats = by_stat ? kStatistics : std::vector<std::string>{t.statistic};
  for (const Aggregate& a : cells)
    for (const std::string& metric : t.metrics)
      for (const std::string& stat : stats) {
        const auto m = a.metrics.find(metric);
        std::vector<std::string> key;
        for (const std::string& l : lead) key.push_back(l == "metric" ? metric : *param(a.params, l));
        key.push_back(dim(t.rows, a, metric, stat));
        const std::string col = dim(t.columns, a, metric, stat);
        if (std::find(row_keys.begin(), row_keys.end(), key) == row_keys.end()) row_keys.push_back(key);
        if (std::find(col_keys.begin(), col_keys.end(), col) == col_keys.end()) col_keys.push_back(col);
        value[{key, col}] = m == a.metrics.end() ? std::nan("") : m->second.get(stat);
      }
  std::vector<std::string> header = lead;
  header.push_back(t.rows);
  header.insert(header.end(), col_keys.begin(), col_keys.end());
  std::string out = csvLine(header);
  for (const auto& key : row_keys) {
    std::vector<std::string> fields = key;
    for (const std::string& col : col_keys) {
      const auto it = value.find({key, col});
      fields.push_back(it == value.end() ? "" : number(it->second));
    }
    out += csvLine(fields);
  }
  return out;
}

}  // namespace

std::string absoluteOrEmpty(const std::filesystem::path& p) {
  return p.empty() ? std::string() : std::filesystem::absolute(p).string();
}

std::vector<std::string> metricNames(const StudyDef& def, const std::vector<CaseResult>& results) {
  std::vector<std::string> names;
  for (const MetricDef& m : def.metrics) names.push_back(m.name);
  std::set<std::string> criteria;
  for (const CaseResult& r : results)
    for (const auto& [name, m] : r.metrics)
      if (name.rfind("criteria.", 0) == 0) criteria.insert(name);
  names.insert(names.end(), criteria.begin(), criteria.end());
  return names;
}

std::vector<Comparison> compare(const StudyDef& def, const std::vector<Aggregate>& cells) {
  std::vector<Comparison> out;
  for (const ReferenceDef& ref : def.references) {
    Comparison c;
    c.ref = &ref;
    c.ours = std::nan("");
    // the cell whose params match every given one (the first, when several do)
    for (const Aggregate& a : cells) {
      bool match = true;
      for (const auto& [k, v] : ref.cell) {
        const std::string* p = param(a.params, k);
        match = match && p && sameValue(*p, v);
      }
      if (!match) continue;
      c.cell = a.cell;
      if (const auto m = a.metrics.find(ref.metric); m != a.metrics.end()) c.ours = m->second.get(ref.statistic);
      break;
    }
    c.ratio = c.ours / ref.value;
    out.push_back(c);
  }
  return out;
}

void writeResults(const StudyDef& def, const std::vector<CaseDef>& cases, const std::vector<CaseResult>& results,
                  const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::vector<Aggregate> cells = aggregate(cases, results);
  writeDatabase(def, cases, results, cells, dir / "study.sqlite");

  const std::vector<std::string> metrics = metricNames(def, results);
  std::vector<std::string> header = {"id"};
  if (!cases.empty())
    for (const auto& [k, v] : cases.front().params) header.push_back(k);
  for (const char* h : {"seed", "status", "reason", "wall_time_s"}) header.push_back(h);
  header.insert(header.end(), metrics.begin(), metrics.end());
  std::string csv = csvLine(header);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseDef& c = cases[i];
    const CaseResult& r = results[i];
    std::vector<std::string> f = {c.id};
    for (const auto& [k, v] : c.params) f.push_back(v);
    f.push_back(c.seed ? std::to_string(*c.seed) : "");
    f.push_back(r.status);
    f.push_back(r.reason);
    f.push_back(formatNumber(r.wall_time_s));
    for (const std::string& m : metrics) {
      const auto it = r.metrics.find(m);
      f.push_back(it == r.metrics.end() ? "" : it->second.value ? formatNumber(*it->second.value) : it->second.text);
    }
    csv += csvLine(f);
  }
  writeFile(dir / "results.csv", csv);

  std::string all = csvLine({"cell", "metric", "seeds", "mean", "max", "min", "std", "mpm"});
  for (const Aggregate& a : cells)
    for (const std::string& m : metrics)
      if (const auto it = a.metrics.find(m); it != a.metrics.end()) {
        const CellStats& s = it->second;
        all += csvLine({a.cell, m, std::to_string(s.count), number(s.mean), number(s.max), number(s.min),
                        number(s.std), number(s.mpm)});
      }
  writeFile(dir / "tables" / "cells.csv", all);
  for (const TableDef& t : def.tables) {
    TableDef full = t;
    if (full.metrics.empty()) full.metrics = metrics;
    writeFile(dir / "tables" / (t.name + ".csv"), tableCsv(full, cells));
  }
  if (!def.references.empty()) {
    std::string pub = csvLine({"metric", "statistic", "cell", "published", "ours", "ratio", "source"});
    for (const Comparison& c : compare(def, cells))
      pub += csvLine({c.ref->metric, c.ref->statistic, c.cell, formatNumber(c.ref->value), number(c.ours),
                      number(c.ratio), c.ref->source});
    writeFile(dir / "tables" / "published.csv", pub);
  }
}

}  // namespace moonpool::study
