// The study keys' reference: the files it is made over and the keys their readers ask for (apart
// from reference.cpp: the headers of the results writer and of the operability search each
// define a CaseResult of their own).
#include <algorithm>

#include "engine/error.hpp"
#include "scenes/reader.hpp"
#include "study/catalog.hpp"
#include "study/operability_def.hpp"
#include "study/reference.hpp"
#include "study/study_def.hpp"

namespace moonpool::study {
namespace fs = std::filesystem;

bool holdsOperability(const fs::path& file) {
  const scene::Node root = scene::loadTree(file);
  return root.kind == scene::Node::Kind::Map && root.find("operability");
}

std::vector<fs::path> referenceStudies(const fs::path& docs_src) {
  std::vector<fs::path> out;
  for (const scene::CatalogEntry& c : builtinStudies()) out.push_back(c.file);
  std::vector<fs::path> extra;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(docs_src / "studies", ec))
    if (e.is_regular_file() && e.path().extension() == ".yaml") extra.push_back(e.path());
  std::sort(extra.begin(), extra.end());
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

scene::Recorded recordStudyKeys(const std::vector<fs::path>& studies) {
  scene::KeyLog log;
  for (const fs::path& f : studies) {
    try {
      if (holdsOperability(f)) {
        const scene::Node root = scene::loadTree(f);
        // the operability search's block: its reader alone (the study reader takes no such key)
        scene::Reader r(root, "");
        readOperability(r);
      } else {
        loadStudy(f);
      }
    } catch (const Error& e) {
      throw Error(std::string("reference study: ") + e.what());
    }
  }
  return log.keys();
}

}  // namespace moonpool::study
