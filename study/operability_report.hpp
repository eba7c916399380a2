#pragma once
// What the operability command shows: the operability plot (Hs_max against Tp, a line per
// heading, each point labelled with its governing criterion or "top of range", empty cells drawn
// at 0 with a cross)
// through gnuplot (render::runProgram, no shell), and the operability section of the study's
// report.html (the search's counts, the table as operability.csv holds it, the plot).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "study/operability_table.hpp"

namespace moonpool::study {

struct OperabilitySummary {
  std::vector<OperabilityCell> cells;
  std::size_t cases = 0;            // the search's cases
  std::size_t full_grid_cases = 0;  // a full grid at the same tolerance
  std::size_t rounds = 0;
  double tolerance_m = 0.0;
  std::string combine;              // how the seeds combine, as the search describes it
};

// Write out_dir/plots/operability.png; throws Error when gnuplot is missing or fails (its
// temporary script and data are removed either way).
std::filesystem::path writeOperabilityPlot(const std::filesystem::path& out_dir, const OperabilitySummary& s);

// The report's section: a heading, the counts (id "operability-counts"), the table (id
// "operability", the columns of operability.csv, numbers as the file writes them) and the plot
// when plot is not empty, else why there is none (plot_error).
std::string operabilitySection(const OperabilitySummary& s, const std::filesystem::path& plot,
                               const std::string& plot_error);

}  // namespace moonpool::study
