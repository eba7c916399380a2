#include "study/operability_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "engine/error.hpp"
#include "render/report.hpp"
#include "render/gnuplot.hpp"

namespace moonpool::study {
namespace {

namespace fs = std::filesystem;
using render::escapeHtml;

// numbers as operability.csv writes them
std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// a gnuplot data-file string field
std::string field(const std::string& text) {
  std::string q = "\"";
  for (const char c : text) q += c == '"' || c == '\n' ? '\'' : c;
  return q + "\"";
}

}  // namespace

fs::path writeOperabilityPlot(const fs::path& out_dir_in, const OperabilitySummary& s) {
  const fs::path dir = fs::absolute(out_dir_in) / "plots";
  fs::create_directories(dir);
  const std::string tag = ".moonpool_operability_" + std::to_string(getpid());
  const fs::path lines = dir / (tag + "_lines.dat"), empty = dir / (tag + "_empty.dat"), script = dir / (tag + ".gp");
  render::ScratchFiles temp;
  temp.paths = {lines, empty, script};
  std::vector<double> headings;
  for (const OperabilityCell& c : s.cells)
    if (std::find(headings.begin(), headings.end(), c.heading_deg) == headings.end()) headings.push_back(c.heading_deg);
  std::sort(headings.begin(), headings.end());
  bool any_empty = false;
  {
    // one block per heading: Tp, Hs_max (NaN for an empty cell), governing criterion
    std::ofstream out(lines, std::ios::binary), out_empty(empty, std::ios::binary);
    for (const double h : headings) {
      std::vector<const OperabilityCell*> row;
      for (const OperabilityCell& c : s.cells)
        if (c.heading_deg == h) row.push_back(&c);
      std::sort(row.begin(), row.end(), [](const auto* a, const auto* b) { return a->tp_s < b->tp_s; });
      for (const OperabilityCell* c : row) {
        // a cell that passes at the top of the range has no limiting criterion to name
        const bool top = c->note.rfind("top of range", 0) == 0;
        out << num(c->tp_s) << " " << (c->hs_max_m ? num(*c->hs_max_m) : "NaN") << " "
            << field(top ? "top of range" : c->governing_criterion) << "\n";
        if (!c->hs_max_m) {
          out_empty << num(c->tp_s) << " 0 " << field(c->governing_criterion + " (heading " + num(h) + ")") << "\n";
          any_empty = true;
        }
      }
      out << "\n\n";
    }
    if (!out || !out_empty) throw Error("cannot write the operability plot's data in " + dir.string());
  }
  const fs::path png = dir / "operability.png";
  std::ofstream gp(script, std::ios::binary);
  gp << "set terminal pngcairo size 900,520 noenhanced background '#ffffff' font 'sans,10'\n"
     << "set grid lc rgb '#dddddd'\nset key outside right top\n"
     << "set output " << render::gnuplotQuoted(png.string()) << "\n"
     << "set title " << render::gnuplotQuoted("Operability: the largest Hs allowed (grid step " + num(s.tolerance_m) + " m, " +
                               s.combine + "); labels: the governing criterion") << "\n"
     << "set xlabel 'Tp [s]'\nset ylabel 'Hs_max [m]'\nset yrange [0:*]\n"
     << "set offsets graph 0.05, graph 0.05, graph 0.12, 0\nplot ";
  for (std::size_t i = 0; i < headings.size(); ++i)
    gp << (i ? ", \\\n     " : "") << render::gnuplotQuoted(lines.string()) << " index " << i
       << " using 1:2 with linespoints lw 1.5 pt 7 title " << render::gnuplotQuoted("heading " + num(headings[i]) + " deg") << ", '' index "
       << i << " using 1:2:3 with labels offset 0,0.9 font ',8' notitle";
  if (any_empty)
    gp << ", \\\n     " << render::gnuplotQuoted(empty.string())
       << " using 1:2 with points pt 2 ps 1.6 lc rgb '#b00000' title 'empty: the lowest Hs fails', '' using 1:2:3 "
          "with labels offset 0,0.9 font ',8' tc rgb '#b00000' notitle";
  gp << "\nset output\n";
  gp.close();
  if (!gp) throw Error("cannot write " + script.string());
  std::error_code ec;
  fs::remove(png, ec);
  if (const std::string failed = render::runGnuplot(script); !failed.empty())
    throw Error("cannot make the operability plot: " + failed);
  return png;
}

std::string operabilitySection(const OperabilitySummary& s, const fs::path& plot, const std::string& plot_error) {
  std::ostringstream h;
  h << "<h2>Operability</h2>\n<p id=\"operability-counts\">" << s.cells.size() << " cells (Tp x heading), "
    << s.cases << " cases in " << s.rounds << " rounds; a full grid at the same " << num(s.tolerance_m)
    << " m step would run " << s.full_grid_cases << " cases. Seeds combine: " << escapeHtml(s.combine)
    << ". <a href=\"operability.csv\">operability.csv</a></p>\n<table id=\"operability\"><tr>";
  for (const std::string& c : operabilityColumns()) h << "<th>" << escapeHtml(c) << "</th>";
  h << "</tr>\n";
  for (const OperabilityCell& c : s.cells) {
    h << "<tr><td>" << num(c.tp_s) << "</td><td>" << num(c.heading_deg) << "</td><td>"
      << (c.hs_max_m ? num(*c.hs_max_m) : "") << "</td><td>" << escapeHtml(c.governing_criterion) << "</td><td>"
      << num(c.margin) << "</td><td>" << c.cases << "</td><td>" << c.seeds << "</td><td style=\"text-align:left\">"
      << escapeHtml(c.note) << "</td></tr>\n";
  }
  h << "</table>\n";
  if (!plot.empty())
    h << "<p><img src=\"plots/" << escapeHtml(plot.filename().string()) << "\" alt=\"operability\"></p>\n";
  else
    h << "<p class=\"failed\">No operability plot: " << escapeHtml(plot_error) << "</p>\n";
  return h.str();
}

}  // namespace moonpool::study
