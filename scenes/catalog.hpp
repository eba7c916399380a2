#pragma once
// The built-in scenes: every .yaml file directly in the scenes/ folder (files in its
// subfolders are parts for include:). A scene argument is a path, or the name of one of these.

#include <filesystem>
#include <string>
#include <vector>

namespace moonpool::scene {

struct CatalogEntry {
  std::string name;         // file stem
  std::string description;  // the scene's description: line
  std::filesystem::path file;
};

std::filesystem::path builtinDir();
std::vector<CatalogEntry> builtinScenes();
// an existing file path, or a built-in scene name; throws Error listing the names otherwise
std::filesystem::path resolveScene(const std::string& arg);

// the scene `moonpool demo` runs
inline constexpr const char* kDefaultScene = "r1_lift_off";

}  // namespace moonpool::scene
