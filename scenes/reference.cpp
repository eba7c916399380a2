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

// the section a key belongs to, for messages: its first part
std::string sectionOf(const std::string& pattern) { return pattern.substr(0, pattern.find('.')); }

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

ReferencePage mergeReference(const std::string& source, const std::string& source_name, const Recorded& recorded,
                             bool with_default) {
  ReferencePage page;
  std::set<std::string> documented;
  std::istringstream in(source);
  std::string line;
  int number = 0;
  bool in_table = false;
  std::string key_word;  // "key" or "field"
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
      const auto it = recorded.find(key);
      if (it == recorded.end()) {
        page.problems.push_back(source_name + ":" + std::to_string(number) + ": `" + key + "` is documented, but " +
                                (with_default ? "no scene reader asks for it" : "no run writes it to summary.json") +
                                " over the built-in scenes and docs/src/scenes/: remove its row, fix its path, or "
                                "add a scene to docs/src/scenes/ that uses it");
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
    const std::string what = with_default ? "the scene readers accept the key" : "summary.json has the field";
    page.problems.push_back(what + " `" + key + "` (" + typeText(k.types) +
                            (with_default ? ", default " + defaultText(k.defaults) : "") + "), but " + source_name +
                            " does not document it: add the row `| `" + key + "` | <unit> | <meaning> |` to a `| " +
                            (with_default ? "key" : "field") + " | unit | meaning |` table of its section (`" +
                            sectionOf(key) + "`) there, then run ./moonpool docs");
  }
  return page;
}

std::vector<std::string> writeReferences(const fs::path& docs_dir, bool check) {
  const fs::path src = docs_dir / "src";
  const std::vector<fs::path> scenes = referenceScenes(src);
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

  struct Page {
    std::string name;
    Recorded recorded;
    bool with_default;
    std::string from;
  };
  const Page pages[] = {{"scene-keys.md", recordSceneKeys(scenes), true, "the scene readers"},
                        {"outputs.md", fields, false, "the results writer"}};
  std::vector<std::string> problems;
  for (const Page& p : pages) {
    const std::string source_name = "docs/src/" + p.name;
    ReferencePage page = mergeReference(readText(src / p.name), source_name, p.recorded, p.with_default);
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
