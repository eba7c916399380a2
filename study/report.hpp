#pragma once
// A study's report.html: the counts, the published figures beside ours, every table, plots of
// a metric against an axis (a line per value of another axis, drawn by gnuplot started through
// render::runProgram) and every case with a link to its own report. Offline, one file plus the
// PNGs in DIR/plots/.

#include <filesystem>
#include <string>
#include <vector>

#include "study/collect.hpp"
#include "study/study_def.hpp"

namespace moonpool::study {

struct StudyReport {
  std::filesystem::path path;                // DIR/report.html
  std::vector<std::filesystem::path> plots;  // the PNGs it shows
  std::string plot_error;                    // why there are no plots; empty when fine
};

// The plots the report draws: the study's plots:, else each metric's mean against the first
// axis param with several numeric values, a line per value of the next axis param that varies.
std::vector<PlotDef> reportPlots(const StudyDef& def, const std::vector<CaseDef>& cases);

// Write report.html (atomically) after writeResults() wrote the tables; throws Error when it
// cannot be written. A missing gnuplot costs the plots only. sections: HTML placed after the
// counts and published figures (the operability section).
StudyReport writeReport(const StudyDef& def, const std::vector<CaseDef>& cases, const std::vector<CaseResult>& results,
                        const std::filesystem::path& dir, const std::string& sections = {});

}  // namespace moonpool::study
