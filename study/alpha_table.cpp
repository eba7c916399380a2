#include "study/alpha_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "engine/error.hpp"

namespace moonpool::study {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

AlphaTable AlphaTable::read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  const auto fail = [&](int line, const std::string& msg) {
    throw Error(file.string() + ":" + std::to_string(line) + ": " + msg);
  };
  std::vector<double> tpop, hs;
  std::vector<std::vector<double>> alpha;
  bool header = false;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (trim(line).empty()) continue;
    std::vector<std::string> f;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      f.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    const auto num = [&](const std::string& s, const std::string& what) {
      double v = 0.0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
        fail(line_no, what + ": expected a number, got '" + s + "'");
      return v;
    };
    if (!header) {
      header = true;
      if (f[0] != "tpop_h")
        fail(line_no, "expected the header 'tpop_h, HS1, HS2, ...' (the design Hs [m] of each column), got '" + f[0] + "'");
      if (f.size() < 2) fail(line_no, "the header names no Hs column");
      for (std::size_t c = 1; c < f.size(); ++c) {
        hs.push_back(num(f[c], "Hs of column " + std::to_string(c + 1)));
        if (hs.back() <= 0.0 || (hs.size() > 1 && hs.back() <= hs[hs.size() - 2]))
          fail(line_no, "the Hs of the columns must be > 0 and increasing");
      }
      continue;
    }
    if (f.size() != hs.size() + 1)
      fail(line_no, "expected " + std::to_string(hs.size() + 1) + " values (Tpop, then an alpha per Hs column), got " +
                        std::to_string(f.size()));
    tpop.push_back(num(f[0], "tpop_h"));
    if (tpop.back() <= 0.0 || (tpop.size() > 1 && tpop.back() <= tpop[tpop.size() - 2]))
      fail(line_no, "tpop_h must be > 0 and increase from row to row");
    std::vector<double> row;
    for (std::size_t c = 1; c < f.size(); ++c) {
      row.push_back(num(f[c], "alpha"));
      if (!(row.back() > 0.0 && row.back() <= 1.0)) fail(line_no, "alpha must be in (0, 1], got " + f[c]);
    }
    alpha.push_back(row);
  }
  if (!header) throw Error(file.string() + ": empty alpha table (expected a header 'tpop_h, HS1, HS2, ...')");
  if (tpop.empty()) throw Error(file.string() + ": the alpha table has no Tpop rows");
  return AlphaTable(tpop, hs, alpha, file);
}

AlphaTable::AlphaTable(std::vector<double> tpop_h, std::vector<double> hs_m, std::vector<std::vector<double>> alpha,
                       std::filesystem::path file)
    : tpop_h_(std::move(tpop_h)), hs_m_(std::move(hs_m)), alpha_(std::move(alpha)), file_(std::move(file)) {}

double AlphaTable::alpha(double tpop_h, double hs_m) const {
  const auto row = std::lower_bound(tpop_h_.begin(), tpop_h_.end(), tpop_h);
  if (row == tpop_h_.end())
    throw Error(file_.string() + ": no alpha row for Tpop " + std::to_string(tpop_h) + " h (the longest row is " +
                std::to_string(tpop_h_.back()) + " h)");
  const std::vector<double>& a = alpha_[static_cast<std::size_t>(row - tpop_h_.begin())];
  if (hs_m <= hs_m_.front()) return a.front();
  if (hs_m >= hs_m_.back()) return a.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(hs_m_.begin(), hs_m_.end(), hs_m) - hs_m_.begin());
  const double w = (hs_m - hs_m_[hi - 1]) / (hs_m_[hi] - hs_m_[hi - 1]);
  return (1.0 - w) * a[hi - 1] + w * a[hi];
}

}  // namespace moonpool::study
