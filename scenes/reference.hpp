#pragma once
// The generated reference pages of docs/: the scene keys (docs/scene-keys.md) and the
// summary.json fields (docs/outputs.md); study/reference.hpp adds the study's pages. What the code accepts and writes is recorded over the
// built-in scenes and the coverage scenes of docs/src/scenes/ (which reach the keys the built-in
// scenes leave out): the keys the readers ask for (KeyLog), and the fields a run of each scene
// (at most 60 s of it) writes. The hand-written text lives in docs/src/<page>.md: tables headed
// `| key | unit | meaning |` (or `| field | unit | meaning |`) name every key; the page written
// is that source with the recorded type (and default) of each key put in. A key recorded but
// not in a table, or in a table but never recorded, is a problem named with where to fix it.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scenes/reader.hpp"

namespace moonpool::scene {

using Recorded = std::map<std::string, KeyLog::Key>;  // key path pattern -> types, defaults

// the scenes the references are made over: every built-in scene and docs_src/scenes/*.yaml
std::vector<std::filesystem::path> referenceScenes(const std::filesystem::path& docs_src);

// every key the readers ask for while loading each scene (as `moonpool check` does)
Recorded recordSceneKeys(const std::vector<std::filesystem::path>& scenes);

// every field of summary.json after a run of each scene (at most 60 s), in folders under work;
// a section's subjects (channels, bodies, elements) as `<name>`, items of events as `events[]`
Recorded recordSummaryFields(const std::vector<std::filesystem::path>& scenes, const std::filesystem::path& work);

struct ReferencePage {
  std::string text;                   // the page to write
  std::vector<std::string> problems;  // each a full sentence saying where to fix it
};

// What a page documents, for its columns and its messages.
struct ReferenceKind {
  bool with_default = false;  // a default column (keys) besides the type
  std::string accepted;       // "the scene readers accept the key": a recorded, undocumented one
  std::string unused;         // "no scene reader asks for it over ...": a documented, unrecorded one
  std::string cover;          // "add a scene to docs/src/scenes/ that uses it"
};
ReferenceKind sceneKeysKind();

// source: the hand-written page (its name `source_name` in messages). An undocumented key's
// message gives the row to add and where: after the documented row sharing the longest leading
// part of its path.
ReferencePage mergeReference(const std::string& source, const std::string& source_name, const Recorded& recorded,
                             const ReferenceKind& kind);

// A generated page: docs/<name> from docs/src/<name> and what was recorded (made by `from`).
struct ReferencePageDef {
  std::string name;
  Recorded recorded;
  ReferenceKind kind;
  std::string from;
};

// The scene pages: docs/scene-keys.md (the scene readers' keys) and docs/outputs.md (the fields
// of summary.json; other writers' fields may be added to its recorded set before writing).
std::vector<ReferencePageDef> scenePages(const std::filesystem::path& docs_dir);

// Writes each page from docs/src/ (check: writes nothing, and a page on disk that differs from
// what would be written is a problem). Returns the problems.
std::vector<std::string> writePages(const std::filesystem::path& docs_dir, const std::vector<ReferencePageDef>& pages,
                                    bool check);

}  // namespace moonpool::scene
