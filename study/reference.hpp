#pragma once
// The study's generated reference pages, beside the scenes' (scenes/reference.hpp):
// - docs/study-keys.md, from docs/src/study-keys.md and the keys the study reader asks for
//   (its KeyLog) over the built-in studies and the coverage studies of docs/src/studies/; the
//   `operability:` block's keys are recorded from the coverage studies that hold one;
// - the study's output files in docs/outputs.md: the tables and columns of study.sqlite and the
//   columns of results.csv and tables/*.csv, as the results writer lays them out for each
//   coverage study (its cases given made-up results: the layout does not depend on the values).
// A study's own names (axes, metrics, tables) are written `<param>`, `<metric>`, `<table>`.

#include <filesystem>
#include <string>
#include <vector>

#include "scenes/reference.hpp"

namespace moonpool::study {

// the study files the references are made over: study/builtin/*.yaml and docs_src/studies/*.yaml
std::vector<std::filesystem::path> referenceStudies(const std::filesystem::path& docs_src);

// a file with an `operability:` block (read by that block's reader, not as a study)
bool holdsOperability(const std::filesystem::path& file);

// every key the study reader (and the `operability:` block's reader) asks for over the files
scene::Recorded recordStudyKeys(const std::vector<std::filesystem::path>& studies);

// every table and column of the results files the study writer writes for each study (no
// `operability:` block), into folders under work: `study.sqlite/<table>.<column>`,
// `results.csv/<column>`, `tables/<table>.csv/<column>`, `tables/cells.csv/<column>`, ...
scene::Recorded recordStudyOutputs(const std::vector<std::filesystem::path>& studies, const std::filesystem::path& work);

// Every generated page of docs/ (scene keys, study keys, outputs): written, or with check
// compared with what is on disk. Returns the problems, each saying where to fix it.
std::vector<std::string> writeReferences(const std::filesystem::path& docs_dir, bool check);

}  // namespace moonpool::study
