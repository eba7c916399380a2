#include "scenes/reference.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unistd.h>

#include "engine/error.hpp"
#include "engine/results.hpp"
#include "scenes/catalog.hpp"
#include "scenes/scene.hpp"

namespace moonpool::scene {
namespace fs = std::filesystem;
namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// the cells of a table row, split at the pipes that are not escaped (`\|`)
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  const std::string r = trim(row);
  for (std::size_t i = 1; i < r.size(); ++i) {
    if (r[i] == '\\' && i + 1 < r.size() && r[i + 1] == '|') {
      cell += "\\|";
      ++i;
    } else if (r[i] == '|') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += r[i];
    }
  }
  return out;
}

std::string unquote(const std::string& cell) {
  if (cell.size() >= 2 && cell.front() == '`' && cell.back() == '`') return cell.substr(1, cell.size() - 2);
  return cell;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// "number or mapping": a key read raw (any) and typed elsewhere shows its typed reading only
std::string typeText(const std::set<std::string>& types) {
  std::string out;
  for (const std::string& t : types) {
    if (t == "any" && types.size() > 1) continue;
    out += (out.empty() ? "" : " or ") + t;
  }
  return out;
}

std::string defaultText(const std::set<std::string>& defaults) {
  std::vector<std::string> given;
  for (const std::string& d : defaults)
    if (!d.empty()) given.push_back(d);
  if (given.empty()) return "–";
  if (given.size() > 1) return "varies";
  return "`" + escape(given.front()) + "`";
}

// how many leading parts (split at '.') two key paths share
std::size_t sharedParts(const std::string& a, const std::string& b) {
  std::size_t parts = 0, i = 0;
  for (; i < a.size() && i < b.size() && a[i] == b[i]; ++i)
    if (a[i] == '.') ++parts;
  const bool whole = (i == a.size() || a[i] == '.') && (i == b.size() || b[i] == '.');
  return parts + (whole && i > 0 ? 1 : 0);
}

std::string jsonType(const nlohmann::json& v) {
  if (v.is_string()) return "text";
  if (v.is_boolean()) return "true/false";
  return "number";  // numbers, and null for a value that is not finite
}

// fields of one summary.json: sections of subjects as `<section>.<name>.<key>`
void walkSummary(const nlohmann::json& j, Recorded& out) {
  for (const auto& [key, value] : j.items()) {
    if (key == "events") {
      for (const auto& e : value)
        for (const auto& [field, v] : e.items()) {
          // the fixed fields of every event; the rest are the values of its type (docs/outputs.md)
          if (field == "t" || field == "type" || field == "subject" || field == "detail")
            out["events[]." + field].types.insert(jsonType(v));
        }
    } else if (!value.is_object()) {
      out[key].types.insert(jsonType(value));
    } else if (key == "scene" || key == "performance") {
      for (const auto& [field, v] : value.items()) out[key + "." + field].types.insert(jsonType(v));
    } else {
      for (const auto& [subject, fields] : value.items()) {
        (void)subject;
        for (const auto& [field, v] : fields.items()) out[key + ".<name>." + field].types.insert(jsonType(v));
      }
    }
  }
}

}  // namespace

std::vector<fs::path> referenceScenes(const fs::path& docs_src) {
  std::vector<fs::path> out;
  for (const CatalogEntry& c : builtinScenes()) out.push_back(c.file);
  std::vector<fs::path> extra;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(docs_src / "scenes", ec))
    if (e.is_regular_file() && e.path().extension() == ".yaml") extra.push_back(e.path());
  std::sort(extra.begin(), extra.end());
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

Recorded recordSceneKeys(const std::vector<fs::path>& scenes) {
  KeyLog log;
  for (const fs::path& f : scenes) {
    try {
      const SceneDef def = loadScene(f);
      // the builder's own checks read no keys, but a scene that cannot be built is no reference
      buildSimulation(def)->finalize();
    } catch (const Error& e) {
      throw Error(std::string("reference scene: ") + e.what());
    }
  }
  return log.keys();
}

Recorded recordSummaryFields(const std::vector<fs::path>& scenes, const fs::path& work) {
  Recorded out;
  for (const fs::path& f : scenes) {
    SceneDef def = loadScene(f);
    // long enough for the reference operations' lift-offs, re-contacts and slack lines, short
    // enough for a test (R3's hour would take 80 s)
    def.simulation.duration = std::min(def.simulation.duration, 60.0);
    auto sim = buildSimulation(def);
    sim->finalize();
    const fs::path dir = work / f.stem();
    {
      RunOutput run(dir, RunInfo{def.name, def.file.string(), def.sha256, def.seed, sim->settings().dt,
                                 def.simulation.duration, def.simulation.output_interval},
                    sim->channels().all());
      sim->run(&run);
    }
    walkSummary(nlohmann::json::parse(readText(dir / "summary.json")), out);
  }
  return out;
}

ReferenceKind sceneKeysKind() {
  return {true, "the scene readers accept the key",
          "no scene reader asks for it over the built-in scenes and docs/src/scenes/",
          "add a scene to docs/src/scenes/ that uses it"};
}

ReferencePage mergeReference(const std::string& source, const std::string& source_name, const Recorded& recorded,
                             const ReferenceKind& kind) {
  ReferencePage page;
  std::vector<std::pair<std::string, int>> rows;  // documented keys and their lines, in page order
  std::set<std::string> documented;
  std::istringstream in(source);
  std::string line;
  int number = 0;
  bool in_table = false;
  std::string key_word;  // "key" or "field"
  const bool with_default = kind.with_default;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (!in_table && t.rfind("|", 0) == 0) {
      const auto c = cells(t);
      if (c.size() == 3 && (c[0] == "key" || c[0] == "field") && c[1] == "unit" && c[2] == "meaning") {
        in_table = true;
        key_word = c[0];
        page.text += "| " + key_word + " | type |" + (with_default ? " default |" : "") + " unit | meaning |\n";
        std::getline(in, line);  // the |---| line
        ++number;
        page.text += std::string("|---|---|") + (with_default ? "---|" : "") + "---|---|\n";
        continue;
      }
    }
    if (in_table && t.rfind("|", 0) == 0) {
      const auto c = cells(t);
      const std::string key = c.empty() ? "" : unquote(c[0]);
      if (c.size() < 3) {
        page.problems.push_back(source_name + ":" + std::to_string(number) + ": a row of `| " + key_word +
                                " | unit | meaning |` needs three cells");
        continue;
      }
      std::string meaning = c[2];
      for (std::size_t i = 3; i < c.size(); ++i) meaning += " | " + c[i];
      if (!documented.insert(key).second)
        page.problems.push_back(source_name + ":" + std::to_string(number) + ": `" + key + "` is documented twice");
      rows.emplace_back(key, number);
      const auto it = recorded.find(key);
      if (it == recorded.end()) {
        page.problems.push_back(source_name + ":" + std::to_string(number) + ": `" + key + "` is documented, but " +
                                kind.unused + ": remove its row, fix its path, or " + kind.cover);
        continue;
      }
      page.text += "| `" + key + "` | " + escape(typeText(it->second.types)) + " |" +
                   (with_default ? " " + defaultText(it->second.defaults) + " |" : "") + " " + c[1] + " | " +
                   meaning + " |\n";
      continue;
    }
    in_table = false;
    page.text += line + "\n";
  }
  for (const auto& [key, k] : recorded) {
    if (documented.count(key)) continue;
    // where: after the last row sharing the most leading parts of the path (a top-level key:
    // after the last top-level row)
    std::size_t best = 0;
    const std::pair<std::string, int>* after = nullptr;
    for (const auto& row : rows) {
      const std::size_t shared = sharedParts(key, row.first);
      if (shared > 0 && shared >= best) {
        best = shared;
        after = &row;
      }
    }
    if (!after && key.find('.') == std::string::npos)
      for (const auto& row : rows)
        if (row.first.find('.') == std::string::npos) after = &row;
    const std::string where = after ? " to " + source_name + " after line " + std::to_string(after->second) + " (`" +
                                          after->first + "`)"
                                    : " to a `| " + std::string(with_default ? "key" : "field") +
                                          " | unit | meaning |` table of " + source_name;
    page.problems.push_back(kind.accepted + " `" + key + "` (" + typeText(k.types) +
                            (with_default ? ", default " + defaultText(k.defaults) : "") + "), but " + source_name +
                            " does not document it: add the row `| `" + key + "` | <unit> | <meaning> |`" + where +
                            ", then run ./moonpool docs");
  }
  return page;
}

std::vector<ReferencePageDef> scenePages(const fs::path& docs_dir) {
  const std::vector<fs::path> scenes = referenceScenes(docs_dir / "src");
  const fs::path work = fs::temp_directory_path() / ("moonpool-docs-" + std::to_string(::getpid()));
  fs::remove_all(work);
  Recorded fields;
  try {
    fields = recordSummaryFields(scenes, work);
  } catch (...) {
    fs::remove_all(work);
    throw;
  }
  fs::remove_all(work);
  const ReferenceKind outputs{false, "the results have the field",
                              "nothing writes it over the reference scenes' runs (and the study writer over "
                              "docs/src/studies/)",
                              "add a scene to docs/src/scenes/ whose run writes it"};
  return {{"scene-keys.md", recordSceneKeys(scenes), sceneKeysKind(), "the scene readers"},
          {"outputs.md", fields, outputs, "the results writers"}};
}

std::vector<std::string> writePages(const fs::path& docs_dir, const std::vector<ReferencePageDef>& pages, bool check) {
  std::vector<std::string> problems;
  for (const ReferencePageDef& p : pages) {
    const std::string source_name = "docs/src/" + p.name;
    ReferencePage page = mergeReference(readText(docs_dir / "src" / p.name), source_name, p.recorded, p.kind);
    page.text = "<!-- Generated by ./moonpool docs from " + source_name + " and " + p.from +
                ": edit the source, then run ./moonpool docs. -->\n" + page.text;
    problems.insert(problems.end(), page.problems.begin(), page.problems.end());
    const fs::path target = docs_dir / p.name;
    if (check) {
      std::error_code ec;
      if (!fs::exists(target, ec) || readText(target) != page.text)
        problems.push_back("docs/" + p.name + " is not what ./moonpool docs writes from " + source_name +
                           " now: run ./moonpool docs and commit the page");
    } else {
      std::ofstream(target, std::ios::binary) << page.text;
    }
  }
  return problems;
}

}  // namespace moonpool::scene
