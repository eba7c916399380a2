#pragma once
// The alpha factor of a weather-restricted operation (DNV-ST-N001): the operational limit OPWF
// = alpha x OPLIM allows for the uncertainty of the forecast over the planned operation period
// Tpop. The user supplies the table for the forecast and monitoring level (the standard gives
// several); it is read from a CSV:
//
//   tpop_h, 1, 2, 4, 6        # header: then the design Hs [m] of each column
//   12, 0.70, 0.75, 0.80, 0.85  # a row per Tpop [h], each up to that Tpop (illustrative values:
//   24, 0.65, 0.70, 0.75, 0.80  # take the standard's table for your forecast level)
//
// alpha is linear in Hs between columns (the first / last column beyond them) and taken from the
// first row whose Tpop is at or above the operation's (alpha falls with Tpop: this is the
// conservative reading of the standard's "Tpop <= 12 h, <= 24 h, ..." rows).

#include <filesystem>
#include <vector>

namespace moonpool::study {

// The longest planned operation period of a weather-restricted operation [h].
inline constexpr double kMaxWeatherRestrictedTpopH = 72.0;

class AlphaTable {
 public:
  // Throws Error naming the file and line on a malformed table (non-numbers, ragged rows, Hs or
  // Tpop not increasing, alpha outside (0, 1]).
  static AlphaTable read(const std::filesystem::path& file);
  AlphaTable(std::vector<double> tpop_h, std::vector<double> hs_m, std::vector<std::vector<double>> alpha,
             std::filesystem::path file = {});

  // alpha at planned operation period tpop_h [h] and design Hs hs_m [m]; throws Error when tpop_h
  // is beyond the table's longest row
  double alpha(double tpop_h, double hs_m) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::vector<double> tpop_h_, hs_m_;
  std::vector<std::vector<double>> alpha_;  // [tpop row][hs column]
  std::filesystem::path file_;
};

}  // namespace moonpool::study
