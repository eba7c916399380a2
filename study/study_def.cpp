#include "study/study_def.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/error.hpp"
#include "engine/results.hpp"
#include "scenes/catalog.hpp"
#include "scenes/reader.hpp"
#include "study/store.hpp"

namespace moonpool::study {
namespace {

using scene::Node;
using scene::Reader;

std::optional<double> asNumber(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string scalarYaml(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_of(",[]{}:#'\"&*!|>%@`") == std::string::npos &&
                     s.front() != ' ' && s.back() != ' ' && s.front() != '-';
  if (plain || asNumber(s)) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

void addParam(AxisPoint& p, const std::string& name, const std::string& text) {
  p.params.emplace_back(name, text);
  if (const auto v = asNumber(text)) p.numbers[name] = *v;
}

// a list or range axis: the values of one key (or of a named value only)
AxisDef readValues(Reader& a) {
  AxisDef axis;
  axis.name = a.text("name", "");
  const std::string key = a.text("key", "");
  if (axis.name.empty()) {
    if (key.empty()) a.fail("", "an axis needs a name or a key");
    axis.name = key.substr(key.rfind('.') + 1);
  }
  const bool has_values = a.has("values"), has_range = a.has("range");
  if (has_values == has_range) a.fail("", "give the axis values: or range:, one of them");
  std::vector<std::string> texts;
  std::vector<bool> flow;  // the value is a list or mapping, set as it is
  if (has_values) {
    const Node* v = a.node("values");
    if (v->kind != Node::Kind::Sequence || v->items.empty()) a.fail("values", "expected a non-empty list of values");
    // a value may itself be a list or mapping (a position): it is set as flow YAML
    for (const Node& item : v->items) {
      texts.push_back(item.kind == Node::Kind::Scalar ? item.scalar : flowYaml(item));
      flow.push_back(item.kind != Node::Kind::Scalar);
    }
  } else {
    Reader r = a.map("range");
    const double from = r.number("from", 0.0), to = r.number("to", 0.0), step = r.number("step", 0.0);
    if (!r.has("from") || !r.has("to") || !r.has("step")) r.fail("", "a range needs from:, to: and step:");
    r.require("step", step > 0.0, "> 0");
    r.require("to", to >= from, ">= from");
    r.finish();
    // the end is included when it falls on a step (within round-off)
    const long n = static_cast<long>(std::floor((to - from) / step + 1e-9)) + 1;
    if (n > 100000) r.fail("step", "gives more than 100000 values");
    for (long i = 0; i < n; ++i) texts.push_back(formatNumber(from + static_cast<double>(i) * step));
  }
  flow.resize(texts.size(), false);
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const std::string& t = texts[i];
    AxisPoint p;
    p.label = t;
    if (!key.empty()) p.sets.emplace_back(key, flow[i] ? t : scalarYaml(t));
    addParam(p, axis.name, t);
    axis.points.push_back(std::move(p));
  }
  a.finish();
  return axis;
}

// a named table of rows: columns name -> key, rows name -> [values in column order]
AxisDef readTable(Reader& a) {
  AxisDef axis;
  axis.name = a.text("name", "");
  if (axis.name.empty()) a.fail("", "a table axis needs a name");
  const Node* cols = a.node("columns");
  if (!cols || cols->kind != Node::Kind::Map || cols->entries.empty())
    a.fail("columns", "expected a mapping of column names to scene key paths");
  std::vector<std::pair<std::string, std::string>> columns;
  for (const Node::Entry& e : cols->entries) {
    if (e.value.kind == Node::Kind::Sequence || e.value.kind == Node::Kind::Map)
      throw Error(e.value.origin.str() + ": " + a.keyPath("columns." + e.key) + ": expected a scene key path");
    columns.emplace_back(e.key, e.value.scalar);
  }
  const Node* rows = a.node("rows");
  if (!rows || rows->kind != Node::Kind::Map || rows->entries.empty())
    a.fail("rows", "expected a mapping of row names to lists of values");
  for (const Node::Entry& e : rows->entries) {
    const std::string where = a.keyPath("rows." + e.key);
    if (e.value.kind != Node::Kind::Sequence || e.value.items.size() != columns.size())
      throw Error(e.value.origin.str() + ": " + where + ": expected a list of " + std::to_string(columns.size()) +
                  " values (one per column)");
    AxisPoint p;
    p.label = e.key;
    addParam(p, axis.name, e.key);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const Node& v = e.value.items[c];
      const std::string text = v.kind == Node::Kind::Scalar ? v.scalar : flowYaml(v);
      if (!columns[c].second.empty()) p.sets.emplace_back(columns[c].second, v.kind == Node::Kind::Scalar ? scalarYaml(text) : text);
      addParam(p, columns[c].first, text);
    }
    axis.points.push_back(std::move(p));
  }
  a.finish();
  return axis;
}

AxisDef readAxis(Reader& a);

// axes advancing together: point i of each
AxisDef readZip(Reader& a) {
  std::vector<AxisDef> members;
  for (Reader& m : a.maps("zip")) members.push_back(readAxis(m));
  if (members.size() < 2) a.fail("zip", "expected a list of at least two axes");
  AxisDef axis;
  axis.name = a.text("name", "");
  for (const AxisDef& m : members) {
    if (m.points.size() != members.front().points.size())
      a.fail("zip", "zipped axes must have the same number of values ('" + members.front().name + "' has " +
                        std::to_string(members.front().points.size()) + ", '" + m.name + "' has " +
                        std::to_string(m.points.size()) + ")");
    if (a.text("name", "").empty()) axis.name += (axis.name.empty() ? "" : "+") + m.name;
  }
  for (std::size_t i = 0; i < members.front().points.size(); ++i) {
    AxisPoint p;
    for (const AxisDef& m : members) {
      const AxisPoint& q = m.points[i];
      p.label += (p.label.empty() ? "" : "/") + q.label;
      p.sets.insert(p.sets.end(), q.sets.begin(), q.sets.end());
      p.params.insert(p.params.end(), q.params.begin(), q.params.end());
      p.numbers.insert(q.numbers.begin(), q.numbers.end());
    }
    axis.points.push_back(std::move(p));
  }
  a.finish();
  return axis;
}

AxisDef readAxis(Reader& a) {
  if (a.has("zip")) return readZip(a);
  if (a.has("rows") || a.has("columns")) return readTable(a);
  return readValues(a);
}

std::vector<unsigned long long> readSeeds(Reader& r) {
  const Node* n = r.node("seeds");
  std::vector<unsigned long long> seeds;
  auto add = [&](double v, const std::string& key) {
    if (v < 0 || v != std::floor(v) || v > 9e15) r.fail(key, "seeds are whole numbers >= 0");
    seeds.push_back(static_cast<unsigned long long>(v));
  };
  if (n->kind == Node::Kind::Map) {
    Reader s = r.map("seeds");
    const long first = s.integer("first", 1), count = s.integer("count", 0);
    s.require("count", count >= 1 && count <= 100000, "a whole number from 1 to 100000");
    s.require("first", first >= 0, ">= 0");
    s.finish();
    for (long i = 0; i < count; ++i) add(static_cast<double>(first + i), "seeds");
  } else {
    for (double v : r.numbers("seeds")) add(v, "seeds");
    if (seeds.empty()) r.fail("seeds", "expected a list of seeds or {first: N, count: N}");
  }
  if (std::set<unsigned long long>(seeds.begin(), seeds.end()).size() != seeds.size())
    r.fail("seeds", "a seed appears twice");
  return seeds;
}

// a name used by tables and plots must be a param (or "statistic"/"metric" where allowed)
void requireName(Reader& r, const std::string& key, const std::string& name, const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  const std::string near = scene::closestMatch(name, known);
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  r.fail(key, "'" + name + "' is none of " + list + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

}  // namespace

std::string flowYaml(const Node& n) {
  switch (n.kind) {
    case Node::Kind::Null: return "null";
    case Node::Kind::Scalar: return scalarYaml(n.scalar);
    case Node::Kind::Sequence: {
      std::string s = "[";
      for (std::size_t i = 0; i < n.items.size(); ++i) s += (i ? ", " : "") + flowYaml(n.items[i]);
      return s + "]";
    }
    case Node::Kind::Map: {
      std::string s = "{";
      for (std::size_t i = 0; i < n.entries.size(); ++i)
        s += (i ? ", " : "") + scalarYaml(n.entries[i].key) + ": " + flowYaml(n.entries[i].value);
      return s + "}";
    }
  }
  return "";
}

bool isStudyFile(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) return false;
  const Node root = scene::loadTree(file);
  return root.kind == Node::Kind::Map && root.find("scene") != nullptr;
}

StudyDef loadStudy(const std::filesystem::path& file, const std::vector<std::string>& extra_overrides) {
  const Node root = scene::loadTree(file);
  Reader r(root, "");
  StudyDef def;
  def.file = file;
  def.name = r.text("name", file.stem().string());
  def.description = r.text("description", "");

  // the base scene: a file beside the study, or a built-in scene name
  if (!r.has("scene")) r.fail("", "a study needs scene: (a built-in scene name or a scene file)");
  const std::filesystem::path beside = r.path("scene");
  try {
    def.scene = std::filesystem::is_regular_file(beside) ? beside : scene::resolveScene(r.text("scene", ""));
  } catch (const Error& e) {
    r.fail("scene", e.what());
  }

  if (const Node* set = r.node("set")) {
    if (set->kind != Node::Kind::Map) r.fail("set", "expected a mapping of scene key paths to values");
    for (const Node::Entry& e : set->entries) def.overrides.push_back(e.key + "=" + flowYaml(e.value));
  }
  def.overrides.insert(def.overrides.end(), extra_overrides.begin(), extra_overrides.end());

  std::vector<std::string> params;
  auto addName = [&](Reader& at, const std::string& key, const std::string& name) {
    if (std::find(params.begin(), params.end(), name) != params.end())
      at.fail(key, "the name '" + name + "' is used twice in the study");
    if (std::find(kCaseColumns.begin(), kCaseColumns.end(), name) != kCaseColumns.end())
      at.fail(key, "'" + name + "' is a column of the results already: give the axis another name");
    params.push_back(name);
  };
  for (Reader& a : r.maps("axes")) {
    def.axes.push_back(readAxis(a));
    const AxisDef& axis = def.axes.back();
    for (const auto& [name, v] : axis.points.front().params) addName(a, "", name);
  }
  if (r.has("axes") && def.axes.empty()) r.fail("axes", "expected a list of axes");

  // derived values may use the axes' numeric params and earlier derived names
  std::set<std::string> numeric;
  for (const AxisDef& a : def.axes)
    for (const auto& [name, v] : a.points.front().numbers) numeric.insert(name);
  for (Reader& d : r.maps("derived")) {
    const std::string name = d.text("name", ""), key = d.text("key", "");
    if (name.empty() && key.empty()) d.fail("", "a derived value needs a key (scene key path) or a name");
    if (!d.has("value")) d.fail("", "a derived value needs value: (an expression of the axes)");
    Expression e(d.text("value", ""), d.keyPath("value"));
    for (const std::string& v : e.variables())
      if (!numeric.count(v)) {
        std::vector<std::string> known(numeric.begin(), numeric.end());
        const std::string near = scene::closestMatch(v, known);
        d.fail("value", "'" + v + "' is not a numeric axis or earlier derived name" +
                            (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
    if (!name.empty()) {
      addName(d, "name", name);
      numeric.insert(name);
    }
    d.finish();
    def.derived.push_back({name, key, std::move(e)});
  }

  if (r.has("seeds")) def.seeds = readSeeds(r);

  if (const Node* c = r.node("collect")) {
    if (c->kind != Node::Kind::Map) r.fail("collect", "expected a mapping of metric names to summary paths");
    for (const Node::Entry& e : c->entries) {
      if (e.value.kind == Node::Kind::Map) {
        // {path: ..., scale: ...}
        Reader m(e.value, "collect." + e.key, "collect.<metric>");
        MetricDef d{e.key, m.text("path", ""), m.number("scale", 1.0)};
        if (d.path.empty()) m.fail("", "expected path: (a summary.json path)");
        m.require("scale", std::isfinite(d.scale) && d.scale != 0.0, "a number other than 0");
        m.finish();
        def.metrics.push_back(d);
        continue;
      }
      if (e.value.kind != Node::Kind::Scalar || e.value.scalar.empty())
        throw Error(e.value.origin.str() + ": collect." + e.key + ": expected a summary.json path or {path, scale}");
      def.metrics.push_back({e.key, e.value.scalar, 1.0});
    }
  }
  def.criteria = r.flag("criteria", true);
  def.case_timeout = r.number("case_timeout_s", 0.0);
  r.require("case_timeout_s", def.case_timeout >= 0.0, ">= 0 (0: no limit)");
  def.keep_timeseries = r.flag("keep_timeseries", true);

  std::vector<std::string> metric_names;
  for (const MetricDef& m : def.metrics) metric_names.push_back(m.name);
  auto requireMetric = [&](Reader& at, const std::string& key, const std::string& m) {
    if (m.rfind("criteria.", 0) != 0) requireName(at, key, m, metric_names);
  };
  std::vector<std::string> dims = params;
  dims.push_back("statistic");
  dims.push_back("metric");
  for (Reader& t : r.maps("tables")) {
    TableDef td;
    td.name = t.text("name", "");
    if (td.name.empty()) t.fail("", "a table needs a name");
    if (td.name.find_first_of("/\\") != std::string::npos || td.name[0] == '.') t.fail("name", "must be a plain file name");
    td.metrics = t.texts("metrics");
    for (const std::string& m : td.metrics) requireMetric(t, "metrics", m);
    if (td.metrics.empty()) td.metrics = metric_names;
    td.rows = t.text("rows", "");
    if (td.rows.empty()) t.fail("", "a table needs rows: (an axis name)");
    requireName(t, "rows", td.rows, dims);
    td.columns = t.text("columns", td.columns);
    requireName(t, "columns", td.columns, dims);
    if (td.rows == td.columns) t.fail("columns", "must differ from rows");
    td.statistic = t.choice("statistic", kStatistics, td.statistic);
    t.finish();
    def.tables.push_back(std::move(td));
  }
  for (Reader& p : r.maps("plots")) {
    PlotDef pd;
    pd.metric = p.text("metric", "");
    requireMetric(p, "metric", pd.metric);
    pd.x = p.text("x", "");
    requireName(p, "x", pd.x, params);
    pd.lines = p.text("lines", "");
    if (!pd.lines.empty()) requireName(p, "lines", pd.lines, params);
    pd.statistic = p.choice("statistic", kStatistics, pd.statistic);
    p.finish();
    def.plots.push_back(std::move(pd));
  }
  for (Reader& p : r.maps("published")) {
    ReferenceDef rd;
    rd.metric = p.text("metric", "");
    requireMetric(p, "metric", rd.metric);
    if (const Node* cell = p.node("cell")) {
      if (cell->kind != Node::Kind::Map) p.fail("cell", "expected a mapping of axis names to values");
      for (const Node::Entry& e : cell->entries) {
        requireName(p, "cell", e.key, params);
        rd.cell.emplace_back(e.key, e.value.scalar);
      }
    }
    rd.statistic = p.choice("statistic", kStatistics, rd.statistic);
    if (!p.has("value")) p.fail("", "a published figure needs value:");
    rd.value = p.number("value", 0.0);
    rd.source = p.text("source", "");
    p.finish();
    def.references.push_back(std::move(rd));
  }
  def.operability = readOperability(r);
  r.finish();
  return def;
}

}  // namespace moonpool::study
