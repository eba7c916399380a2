#pragma once
// The built-in studies: every .yaml file in study/builtin/. A study argument is a path, or the
// name of one of these.

#include <filesystem>
#include <string>
#include <vector>

#include "scenes/catalog.hpp"

namespace moonpool::study {

std::filesystem::path builtinStudyDir();
std::vector<scene::CatalogEntry> builtinStudies();
// an existing file path, or a built-in study name; throws Error listing the names otherwise
std::filesystem::path resolveStudy(const std::string& arg);

}  // namespace moonpool::study
