#include "study/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "engine/error.hpp"
#include "engine/results.hpp"
#include "render/report.hpp"
#include "render/video_writer.hpp"
#include "study/store.hpp"

namespace moonpool::study {
namespace {

namespace fs = std::filesystem;
using render::escapeHtml;

std::string fmt(double v) {
  if (std::isnan(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += line[++i];
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

// a CSV file written by writeResults as an HTML table (numbers to 6 digits)
std::string csvTable(const fs::path& file) {
  std::ifstream in(file);
  std::string line, html = "<table>\n";
  for (bool head = true; std::getline(in, line); head = false) {
    html += "<tr>";
    for (const std::string& f : splitCsv(line)) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      const std::string text = !head && !f.empty() && end == f.c_str() + f.size() ? fmt(v) : f;
      html += (head ? "<th>" : "<td>") + escapeHtml(text) + (head ? "</th>" : "</td>");
    }
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

const std::string* param(const std::vector<std::pair<std::string, std::string>>& params, const std::string& name) {
  for (const auto& [k, v] : params)
    if (k == name) return &v;
  return nullptr;
}

// a gnuplot single-quoted string
std::string gq(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c == '\n' ? ' ' : c);
  return q + "'";
}

// one PNG per plot through one gnuplot script; data files beside it, removed afterwards
std::vector<fs::path> drawPlots(const std::vector<PlotDef>& plots, const std::vector<Aggregate>& cells,
                                const fs::path& dir) {
  std::vector<fs::path> pngs;
  if (plots.empty()) return pngs;
  const fs::path pdir = dir / "plots";
  fs::create_directories(pdir);
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,520 font ',10'\nset grid\nset key outside right\n";
  std::vector<fs::path> data_files;
  for (std::size_t k = 0; k < plots.size(); ++k) {
    const PlotDef& p = plots[k];
    // line value -> (x, y) sorted by x
    std::vector<std::string> lines;
    std::map<std::string, std::vector<std::pair<double, double>>> points;
    for (const Aggregate& a : cells) {
      const std::string* x = param(a.params, p.x);
      const auto m = a.metrics.find(p.metric);
      if (!x || m == a.metrics.end()) continue;
      const std::string line = p.lines.empty() ? p.metric : p.lines + " = " + *param(a.params, p.lines);
      if (std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
      points[line].emplace_back(std::strtod(x->c_str(), nullptr), m->second.get(p.statistic));
    }
    if (lines.empty()) continue;
    const fs::path png = pdir / ("plot_" + std::to_string(k + 1) + "_" + p.metric + "_" + p.x + ".png");
    const fs::path data = pdir / ("plot_" + std::to_string(k + 1) + ".dat");
    std::ofstream out(data);
    for (const std::string& l : lines) {
      auto& v = points[l];
      std::sort(v.begin(), v.end());
      for (const auto& [x, y] : v) out << formatNumber(x) << " " << (std::isnan(y) ? std::string("NaN") : formatNumber(y)) << "\n";
      out << "\n\n";
    }
    data_files.push_back(data);
    gp << "set output " << gq(png.string()) << "\nset title " << gq(p.statistic + " of " + p.metric + " against " + p.x)
       << " noenhanced\nset xlabel " << gq(p.x) << " noenhanced\nset ylabel " << gq(p.metric) << " noenhanced\nplot ";
    for (std::size_t i = 0; i < lines.size(); ++i)
      gp << (i ? ", " : "") << gq(data.string()) << " index " << i << " using 1:2 with linespoints lw 1.5 pt 7 title "
         << gq(lines[i]) << " noenhanced";
    gp << "\n";
    pngs.push_back(png);
  }
  gp << "set output\n";
  const fs::path script = pdir / "plots.gp";
  std::ofstream(script) << gp.str();
  render::ProgramResult r;
  try {
    r = render::runProgram({"gnuplot", script.string()});
  } catch (const std::exception& e) {
    for (const fs::path& f : data_files) fs::remove(f);
    throw Error(std::string("cannot make plots: ") + e.what() + " (Debian package gnuplot-nox)");
  }
  for (const fs::path& f : data_files) fs::remove(f);
  fs::remove(script);
  if (r.exit_code != 0) throw Error("gnuplot failed: " + r.stderr_text.substr(0, 2000));
  return pngs;
}

}  // namespace

std::vector<PlotDef> reportPlots(const StudyDef& def, const std::vector<CaseDef>& cases) {
  if (!def.plots.empty()) return def.plots;
  // the axes' params (not the derived ones) that take several values, and which are numbers
  std::set<std::string> derived;
  for (const DerivedDef& d : def.derived) derived.insert(d.name);
  std::vector<std::string> varying, numeric;
  if (!cases.empty())
    for (const auto& [name, v0] : cases.front().params) {
      if (derived.count(name)) continue;
      std::set<std::string> values;
      bool all = true;
      for (const CaseDef& c : cases) {
        const std::string* v = param(c.params, name);
        char* end = nullptr;
        if (v) std::strtod(v->c_str(), &end);
        all = all && v && !v->empty() && end == v->c_str() + v->size();
        if (v) values.insert(*v);
      }
      if (values.size() < 2) continue;
      varying.push_back(name);
      if (all) numeric.push_back(name);
    }
  std::vector<PlotDef> out;
  if (numeric.empty()) return out;
  // against the first numeric axis, a line per value of the first other varying one
  std::string lines;
  for (const std::string& v : varying)
    if (v != numeric[0] && lines.empty()) lines = v;
  for (const MetricDef& m : def.metrics) out.push_back({m.name, numeric[0], lines, "mean"});
  return out;
}

StudyReport writeReport(const StudyDef& def, const std::vector<CaseDef>& cases, const std::vector<CaseResult>& results,
                        const fs::path& dir, const std::string& sections) {
  StudyReport rep;
  rep.path = dir / "report.html";
  const std::vector<Aggregate> cells = aggregate(cases, results);
  try {
    rep.plots = drawPlots(reportPlots(def, cases), cells, dir);
  } catch (const Error& e) {
    rep.plot_error = e.what();
  }
  int completed = 0, failed = 0;
  for (const CaseResult& r : results) {
    completed += r.status == "completed";
    failed += r.status == "failed";
  }
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escapeHtml(def.name)
    << " - study</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:80em}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}"
       "th{background:#eee}.failed{color:#b00}img{max-width:100%}</style></head><body>\n";
  h << "<h1>Study " << escapeHtml(def.name) << "</h1>\n<p>" << escapeHtml(def.description) << "</p>\n";
  h << "<p>Study file " << escapeHtml(absoluteOrEmpty(def.file)) << ", base scene "
    << escapeHtml(absoluteOrEmpty(def.scene)) << ".</p>\n";
  h << "<p id=\"counts\">" << cases.size() << " cases: " << completed << " completed, " << failed << " failed, "
    << cases.size() - static_cast<std::size_t>(completed + failed) << " not run.</p>\n";
  if (!def.references.empty()) {
    h << "<h2>Published figures beside ours</h2>\n<table id=\"published\"><tr><th>metric</th><th>statistic</th>"
         "<th>cell</th><th>published</th><th>ours</th><th>ratio</th><th>source</th></tr>\n";
    for (const Comparison& c : compare(def, cells))
      h << "<tr><td>" << escapeHtml(c.ref->metric) << "</td><td>" << c.ref->statistic << "</td><td>"
        << escapeHtml(c.cell) << "</td><td>" << fmt(c.ref->value) << "</td><td>" << fmt(c.ours) << "</td><td>"
        << fmt(c.ratio) << "</td><td>" << escapeHtml(c.ref->source) << "</td></tr>\n";
    h << "</table>\n";
  }
  h << sections;
  for (const TableDef& t : def.tables) {
    h << "<h2>Table " << escapeHtml(t.name) << "</h2>\n<p><a href=\"tables/" << escapeHtml(t.name) << ".csv\">"
      << escapeHtml(t.name) << ".csv</a></p>\n"
      << csvTable(dir / "tables" / (t.name + ".csv"));
  }
  h << "<h2>Plots</h2>\n";
  if (!rep.plot_error.empty()) h << "<p class=\"failed\">No plots: " << escapeHtml(rep.plot_error) << "</p>\n";
  for (const fs::path& p : rep.plots)
    h << "<p><img src=\"plots/" << escapeHtml(p.filename().string()) << "\" alt=\"" << escapeHtml(p.stem().string())
      << "\"></p>\n";
  h << "<h2>Every cell</h2>\n<p><a href=\"tables/cells.csv\">cells.csv</a></p>\n" << csvTable(dir / "tables" / "cells.csv");
  h << "<h2>Cases</h2>\n<p><a href=\"results.csv\">results.csv</a>, <a href=\"study.sqlite\">study.sqlite</a></p>\n"
    << "<table id=\"cases\"><tr><th>case</th><th>cell</th><th>seed</th><th>status</th><th>wall time [s]</th>";
  const std::vector<std::string> metrics = metricNames(def, results);
  for (const std::string& m : metrics) h << "<th>" << escapeHtml(m) << "</th>";
  h << "</tr>\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseDef& c = cases[i];
    const CaseResult& r = results[i];
    const bool has_report = fs::exists(dir / "cases" / c.id / "report.html");
    h << "<tr><td>"
      << (has_report ? "<a href=\"cases/" + c.id + "/report.html\">" + c.id + "</a>" : c.id) << "</td><td>"
      << escapeHtml(c.cell) << "</td><td>" << (c.seed ? std::to_string(*c.seed) : "scene") << "</td><td"
      << (r.status == "failed" ? " class=\"failed\" title=\"" + escapeHtml(r.reason) + "\"" : "") << ">"
      << escapeHtml(r.status == "failed" ? "failed: " + r.reason : r.status) << "</td><td>" << fmt(r.wall_time_s)
      << "</td>";
    for (const std::string& m : metrics) {
      const auto it = r.metrics.find(m);
      h << "<td>" << (it == r.metrics.end() ? "" : it->second.value ? fmt(*it->second.value) : escapeHtml(it->second.text))
        << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n</body></html>\n";
  const fs::path tmp = dir / "report.html.tmp";
  {
    std::ofstream out(tmp);
    out << h.str();
    if (!out) throw Error("cannot write " + tmp.string());
  }
  fs::rename(tmp, rep.path);
  return rep;
}

}  // namespace moonpool::study
