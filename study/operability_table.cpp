#include "study/operability_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "engine/error.hpp"

namespace moonpool::study {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> f;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    f.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return f;
    start = comma + 1;
  }
}

// a note or criterion name in a CSV field: commas and quotes would break the columns
std::string csvText(const std::string& s) {
  std::string out = s;
  std::replace(out.begin(), out.end(), ',', ';');
  std::replace(out.begin(), out.end(), '"', '\'');
  std::replace(out.begin(), out.end(), '\n', ' ');
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::size_t indexOf(const std::vector<double>& values, double v) {
  return static_cast<std::size_t>(std::find(values.begin(), values.end(), v) - values.begin());
}

}  // namespace

const std::vector<std::string>& operabilityColumns() {
  static const std::vector<std::string> columns = {"tp_s",   "heading_deg", "hs_max_m", "governing_criterion",
                                                   "margin", "cases",       "seeds",    "note"};
  return columns;
}

void writeOperabilityCsv(const std::filesystem::path& file, const std::vector<OperabilityCell>& cells) {
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    const auto& cols = operabilityColumns();
    for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
    out << "\n";
    for (const OperabilityCell& c : cells) {
      out << number(c.tp_s) << "," << number(c.heading_deg) << "," << (c.hs_max_m ? number(*c.hs_max_m) : "") << ","
          << csvText(c.governing_criterion) << "," << (std::isfinite(c.margin) ? number(c.margin) : "") << ","
          << c.cases << "," << c.seeds << "," << csvText(c.note) << "\n";
    }
    if (!out) throw Error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

OperabilityTable OperabilityTable::read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  const auto fail = [&](int line, const std::string& msg) {
    throw Error(file.string() + ":" + std::to_string(line) + ": " + msg);
  };
  std::vector<OperabilityCell> cells;
  std::vector<long> col;  // position in the file of each of operabilityColumns(), -1 if absent
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const std::vector<std::string> f = splitCsv(line);
    if (col.empty()) {
      for (const std::string& name : operabilityColumns()) {
        const auto it = std::find(f.begin(), f.end(), name);
        col.push_back(it == f.end() ? -1 : static_cast<long>(it - f.begin()));
        if (it == f.end() && name != "note")
          fail(line_no, "no column '" + name + "' (operability.csv has tp_s, heading_deg, hs_max_m, "
                        "governing_criterion, margin, cases, seeds[, note])");
      }
      continue;
    }
    const auto field = [&](std::size_t k) -> std::string {
      const long c = col[k];
      if (c < 0) return {};
      if (static_cast<std::size_t>(c) >= f.size())
        fail(line_no, "expected a value in column '" + operabilityColumns()[k] + "' (row too short)");
      return f[static_cast<std::size_t>(c)];
    };
    const auto num = [&](std::size_t k, bool optional) -> std::optional<double> {
      const std::string s = field(k);
      if (s.empty() && optional) return std::nullopt;
      double v = 0.0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
        fail(line_no, operabilityColumns()[k] + ": expected a number, got '" + s + "'");
      return v;
    };
    OperabilityCell c;
    c.tp_s = *num(0, false);
    c.heading_deg = *num(1, false);
    c.hs_max_m = num(2, true);
    c.governing_criterion = field(3);
    c.margin = num(4, true).value_or(std::nan(""));
    c.cases = static_cast<int>(num(5, true).value_or(0));
    c.seeds = static_cast<int>(num(6, true).value_or(0));
    c.note = field(7);
    c.line = line_no;
    if (!(c.tp_s > 0.0)) fail(line_no, "tp_s must be > 0");
    if (c.hs_max_m && *c.hs_max_m < 0.0) fail(line_no, "hs_max_m must be >= 0 or empty");
    cells.push_back(c);
  }
  if (col.empty()) throw Error(file.string() + ": empty file (no header line)");
  if (cells.empty()) throw Error(file.string() + ": no rows");
  return OperabilityTable(std::move(cells), file);
}

OperabilityTable::OperabilityTable(std::vector<OperabilityCell> cells, std::filesystem::path file)
    : file_(std::move(file)) {
  for (const OperabilityCell& c : cells) {
    tps_.push_back(c.tp_s);
    headings_.push_back(c.heading_deg);
  }
  for (auto* v : {&tps_, &headings_}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  const std::string where = file_.empty() ? std::string("operability table") : file_.string();
  grid_.assign(tps_.size() * headings_.size(), OperabilityCell{});
  std::vector<int> seen(grid_.size(), 0);
  for (const OperabilityCell& c : cells) {
    const std::size_t k = indexOf(tps_, c.tp_s) * headings_.size() + indexOf(headings_, c.heading_deg);
    if (seen[k])
      throw Error(where + ":" + std::to_string(c.line) + ": a second row for Tp " + number(c.tp_s) + " s, heading " +
                  number(c.heading_deg) + " deg (first at line " + std::to_string(seen[k]) + ")");
    seen[k] = c.line ? c.line : 1;
    grid_[k] = c;
  }
  for (std::size_t i = 0; i < tps_.size(); ++i) {
    for (std::size_t j = 0; j < headings_.size(); ++j) {
      if (!seen[i * headings_.size() + j])
        throw Error(where + ": no row for Tp " + number(tps_[i]) + " s at heading " + number(headings_[j]) +
                    " deg (every Tp needs a row at every heading of the table)");
    }
  }
}

const OperabilityCell& OperabilityTable::cell(std::size_t i, std::size_t j) const {
  return grid_.at(i * headings_.size() + j);
}

double OperabilityTable::atHeading(std::size_t i, std::optional<double> heading_deg) const {
  const auto hs = [&](std::size_t j) { return cell(i, j).hs_max_m; };
  const std::size_t n = headings_.size();
  if (!heading_deg || n == 1) {
    double lo = INFINITY;
    for (std::size_t j = 0; j < n; ++j) lo = std::min(lo, hs(j).value_or(0.0));
    return lo;
  }
  // headings on the circle: the neighbours below and above (wrapping through 360)
  const double h = std::fmod(std::fmod(*heading_deg, 360.0) + 360.0, 360.0);
  std::size_t lo_j = 0, hi_j = 0;
  double below = -INFINITY, above = INFINITY;
  for (std::size_t j = 0; j < n; ++j) {
    const double hj = std::fmod(std::fmod(headings_[j], 360.0) + 360.0, 360.0);
    for (const double cand : {hj - 360.0, hj, hj + 360.0}) {
      if (cand <= h && cand > below) below = cand, lo_j = j;
      if (cand >= h && cand < above) above = cand, hi_j = j;
    }
  }
  if (above == below) return hs(lo_j).value_or(0.0);
  const double w = (h - below) / (above - below);
  const auto a = hs(lo_j), b = hs(hi_j);
  if ((w < 1.0 && !a) || (w > 0.0 && !b)) return 0.0;
  return (1.0 - w) * a.value_or(0.0) + w * b.value_or(0.0);
}

std::optional<double> OperabilityTable::hsLimit(double tp, std::optional<double> heading_deg) const {
  if (!(tp >= tps_.front() && tp <= tps_.back())) return std::nullopt;
  const auto hi = static_cast<std::size_t>(std::lower_bound(tps_.begin(), tps_.end(), tp) - tps_.begin());
  if (tps_[hi] == tp) return atHeading(hi, heading_deg);
  const std::size_t lo = hi - 1;
  const double w = (tp - tps_[lo]) / (tps_[hi] - tps_[lo]);
  const double a = atHeading(lo, heading_deg), b = atHeading(hi, heading_deg);
  // an empty cell (limit 0) on either side: nothing is workable between
  if (a == 0.0 || b == 0.0) return 0.0;
  return (1.0 - w) * a + w * b;
}

}  // namespace moonpool::study
