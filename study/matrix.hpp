#pragma once
// The case matrix of a study: the product of its axes, the derived keys evaluated per point,
// times the seeds. Every case has an id: the first 16 hex digits of the SHA-256 of its resolved
// scene tree (the base scene with includes and every override applied, written canonically:
// keys and values only, not where they came from) and its seed. Same scene and seed, same id.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/study_def.hpp"

namespace moonpool::study {

struct CaseDef {
  std::string id;
  std::filesystem::path scene;
  std::vector<std::string> overrides;                        // KEY=VALUE, in order
  std::optional<unsigned long long> seed;                    // absent: the scene's own
  std::vector<std::pair<std::string, std::string>> params;   // axis and derived values, in order
  std::string cell;  // the params as "name=value name=value" (the seeds of a cell share it)
};

// Expand the matrix in axis order (the last axis varies fastest, seeds innermost); throws Error
// naming the derived key when an expression cannot be evaluated.
std::vector<CaseDef> expandCases(const StudyDef& def);

// the case id of a scene with overrides and a seed (reads the scene file and its includes)
std::string caseId(const std::filesystem::path& scene, const std::vector<std::string>& overrides,
                   std::optional<unsigned long long> seed);

}  // namespace moonpool::study
