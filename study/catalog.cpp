#include "study/catalog.hpp"

#include <algorithm>
#include <cstdlib>

#include "engine/error.hpp"
#include "scenes/scene_tree.hpp"

namespace moonpool::study {

std::filesystem::path builtinStudyDir() {
  // MOONPOOL_STUDIES_DIR in the environment wins over the source tree's folder
  if (const char* env = std::getenv("MOONPOOL_STUDIES_DIR")) return env;
  return MOONPOOL_STUDIES_DIR;
}

std::vector<scene::CatalogEntry> builtinStudies() {
  std::vector<scene::CatalogEntry> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(builtinStudyDir(), ec)) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    scene::CatalogEntry c{e.path().stem().string(), "", e.path()};
    try {
      const scene::Node root = scene::loadTree(e.path());
      if (const scene::Node* d = root.find("description"); d && d->kind == scene::Node::Kind::Scalar)
        c.description = d->scalar;
    } catch (const Error& err) {
      c.description = std::string("(cannot be read: ") + err.what() + ")";
    }
    out.push_back(std::move(c));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

std::filesystem::path resolveStudy(const std::string& arg) {
  if (std::filesystem::is_regular_file(arg)) return arg;
  std::vector<std::string> names;
  for (const scene::CatalogEntry& c : builtinStudies()) {
    if (c.name == arg) return c.file;
    names.push_back(c.name);
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  const std::string near = scene::closestMatch(arg, names);
  throw Error("no study file or built-in study '" + arg + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
              "; built-in studies: " + (list.empty() ? "none" : list));
}

}  // namespace moonpool::study
