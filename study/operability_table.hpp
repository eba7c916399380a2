#pragma once
// The operability table: for each (Tp, heading) cell the largest Hs that passes the operation's
// criteria, as operability.csv holds it (columns tp_s, heading_deg, hs_max_m, governing_criterion,
// margin, cases, seeds, note). The search writes it; the weather-window analysis reads it and
// interpolates the allowed Hs at a record's Tp and heading.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace moonpool::study {

struct OperabilityCell {
  double tp_s = 0.0;
  double heading_deg = 0.0;          // wave heading in the scene (direction of travel, ccw from +x)
  std::optional<double> hs_max_m;    // empty: even the lowest Hs tried fails
  std::string governing_criterion;   // the criterion that limits (failed just above hs_max_m)
  double margin = 0.0;               // (limit - value) / |limit| of that criterion at hs_max_m [-]
  int cases = 0;                     // cases run for the cell
  int seeds = 0;                     // seeds per sea state
  std::string note;                  // top of range, non-monotonic, why the cell is empty
  int line = 0;                      // line in the file read (0 when not read from a file)
};

// The columns, in order, of operability.csv.
const std::vector<std::string>& operabilityColumns();

// Write cells as CSV (through a temporary file renamed into place: never half-written).
void writeOperabilityCsv(const std::filesystem::path& file, const std::vector<OperabilityCell>& cells);

class OperabilityTable {
 public:
  // Read operability.csv; every (Tp, heading) pair of the file's Tp and heading values must have
  // one row. Throws Error naming the file and line.
  static OperabilityTable read(const std::filesystem::path& file);
  explicit OperabilityTable(std::vector<OperabilityCell> cells, std::filesystem::path file = {});

  const std::filesystem::path& file() const { return file_; }
  const std::vector<double>& tps() const { return tps_; }            // ascending [s]
  const std::vector<double>& headings() const { return headings_; }  // ascending [deg]
  const OperabilityCell& cell(std::size_t tp_index, std::size_t heading_index) const;

  // The allowed Hs [m] at period tp [s]: linear in Tp between the two neighbouring rows and, when
  // heading_deg is given, linear in heading around the circle between the two neighbouring
  // headings; without a heading, the smallest over all headings. A neighbour with a nonzero weight
  // whose cell is empty makes the limit 0 (nothing is workable there). nullopt when tp lies
  // outside the table's periods.
  std::optional<double> hsLimit(double tp, std::optional<double> heading_deg) const;

 private:
  double atHeading(std::size_t tp_index, std::optional<double> heading_deg) const;
  std::filesystem::path file_;
  std::vector<double> tps_, headings_;
  std::vector<OperabilityCell> grid_;  // tp-major: grid_[i * headings_.size() + j]
};

}  // namespace moonpool::study
