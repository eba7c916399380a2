#include "render/report.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "render/report_overview.hpp"

namespace moonpool::render {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// figures in tables: 6 significant digits; JSON null stands for a non-finite value
std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string valueText(const Json& v) {
  if (v.is_null()) return "n/a";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) return numberText(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string cell(const Json& v) { return "<td>" + escapeHtml(valueText(v)) + "</td>"; }

// a relative URL for a file: percent-encode everything but unreserved characters and '/'
std::string urlPath(const std::string& path) {
  static const char* kHex = "0123456789ABCDEF";
  std::string url;
  for (const char ch : path) {
    const unsigned char c = static_cast<unsigned char>(ch);
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '.' || c == '_' || c == '~' || c == '/';
    if (plain) {
      url += ch;
    } else {
      url += '%';
      url += kHex[c >> 4];
      url += kHex[c & 15];
    }
  }
  return url;
}

std::string relativeUrl(const fs::path& file, const fs::path& run_dir) {
  const fs::path base = fs::absolute(run_dir).lexically_normal();
  const fs::path rel = fs::absolute(file).lexically_normal().lexically_relative(base);
  return urlPath((rel.empty() ? file.filename() : rel).generic_string());
}

std::string criterionDetail(const Json& c) {
  if (!c.is_object()) return c.is_boolean() ? std::string() : valueText(c);
  std::string detail;
  for (const auto& [k, v] : c.items()) {
    if (k == "met" || k == "passed" || k == "pass" || k == "ok" || k == "satisfied" || k == "name") continue;
    detail += (detail.empty() ? "" : "; ") + k + ": " + valueText(v);
  }
  return detail;
}

void writeCriteria(std::ostringstream& h, const Json& criteria) {
  struct Row {
    std::string name;
    int met;
    std::string detail;
  };
  std::vector<Row> rows;
  if (criteria.is_object()) {
    for (const auto& [name, c] : criteria.items()) rows.push_back({name, criterionVerdict(c), criterionDetail(c)});
  } else if (criteria.is_array()) {
    for (std::size_t i = 0; i < criteria.size(); ++i) {
      const Json& c = criteria[i];
      std::string name = "criterion " + std::to_string(i + 1);
      if (c.is_object()) {
        for (const char* key : {"name", "id", "criterion"}) {
          if (c.contains(key) && c[key].is_string()) {
            name = c[key].get<std::string>();
            break;
          }
        }
      }
      rows.push_back({name, criterionVerdict(c), criterionDetail(c)});
    }
  }
  h << "<section id=\"criteria\"><h2>Criteria in detail</h2>\n";
  if (rows.empty()) {
    h << "<p>" << escapeHtml(valueText(criteria)) << "</p></section>\n";
    return;
  }
  h << "<table class=\"criteria detail\"><thead><tr><th>criterion</th><th>verdict</th><th>detail</th></tr></thead><tbody>\n";
  for (const Row& r : rows) {
    const char* cls = r.met == 1 ? "met" : r.met == 0 ? "not-met" : "unknown";
    const char* word = r.met == 1 ? "met" : r.met == 0 ? "not met" : "no verdict";
    h << "<tr><td>" << escapeHtml(r.name) << "</td><td class=\"" << cls << "\">" << word << "</td><td>"
      << escapeHtml(r.detail) << "</td></tr>\n";
  }
  h << "</tbody></table></section>\n";
}

// an extra section of the summary: subjects x keys as one table, plain pairs as another
void writeSection(std::ostringstream& h, const std::string& name, const Json& section) {
  h << "<section class=\"extra\" id=\"section-" << escapeHtml(name) << "\"><h2>" << escapeHtml(name) << "</h2>\n";
  const bool nested = section.is_object() && !section.empty() &&
                      std::all_of(section.begin(), section.end(), [](const Json& v) { return v.is_object(); });
  const bool flat = section.is_object() && std::none_of(section.begin(), section.end(), [](const Json& v) {
                      return v.is_object() || v.is_array();
                    });
  if (nested) {
    std::vector<std::string> keys;
    for (const auto& [subject, values] : section.items()) {
      for (const auto& [k, v] : values.items()) {
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
      }
    }
    h << "<table class=\"section\"><thead><tr><th></th>";
    for (const std::string& k : keys) h << "<th>" << escapeHtml(k) << "</th>";
    h << "</tr></thead><tbody>\n";
    for (const auto& [subject, values] : section.items()) {
      h << "<tr><th>" << escapeHtml(subject) << "</th>";
      for (const std::string& k : keys) h << (values.contains(k) ? cell(values[k]) : std::string("<td></td>"));
      h << "</tr>\n";
    }
    h << "</tbody></table>\n";
  } else if (flat) {
    h << "<table class=\"section\"><tbody>\n";
    for (const auto& [k, v] : section.items()) h << "<tr><th>" << escapeHtml(k) << "</th>" << cell(v) << "</tr>\n";
    h << "</tbody></table>\n";
  } else {
    h << "<pre>" << escapeHtml(section.dump(2)) << "</pre>\n";
  }
  h << "</section>\n";
}

void writeEvents(std::ostringstream& h, const Json& summary) {
  h << "<section id=\"events\"><h2>Events</h2>\n";
  const Json events = summary.contains("events") && summary["events"].is_array() ? summary["events"] : Json::array();
  if (events.empty()) {
    h << "<p>No events.</p></section>\n";
    return;
  }
  h << "<table class=\"events\"><thead><tr><th>t [s]</th><th>type</th><th>subject</th><th>detail</th>"
       "<th>values</th></tr></thead><tbody>\n";
  for (const Json& e : events) {
    if (!e.is_object()) continue;
    std::string values;
    for (const auto& [k, v] : e.items()) {
      if (k == "t" || k == "type" || k == "subject" || k == "detail") continue;
      values += (values.empty() ? "" : ", ") + k + " = " + valueText(v);
    }
    h << "<tr>" << cell(e.value("t", Json())) << cell(e.value("type", Json(""))) << cell(e.value("subject", Json("")))
      << cell(e.value("detail", Json(""))) << "<td>" << escapeHtml(values) << "</td></tr>\n";
  }
  h << "</tbody></table></section>\n";
}

void writeStatistics(std::ostringstream& h, const Json& summary) {
  h << "<section id=\"statistics\"><h2>Channel statistics</h2>\n";
  if (!summary.contains("channels") || !summary["channels"].is_object() || summary["channels"].empty()) {
    h << "<p>No channels.</p></section>\n";
    return;
  }
  h << "<table class=\"statistics\"><thead><tr><th>channel</th><th>unit</th><th>min</th><th>t_min [s]</th>"
       "<th>max</th><th>t_max [s]</th><th>mean</th><th>std</th><th>samples</th></tr></thead><tbody>\n";
  for (const auto& [name, c] : summary["channels"].items()) {
    h << "<tr><th>" << escapeHtml(name) << "</th>";
    for (const char* key : {"unit", "min", "t_min", "max", "t_max", "mean", "std", "samples"}) {
      h << (c.is_object() && c.contains(key) ? cell(c[key]) : std::string("<td></td>"));
    }
    h << "</tr>\n";
  }
  h << "</tbody></table></section>\n";
}

// the page's own checks: count script errors on <html>, mark <body> once every image decoded
constexpr const char* kCheckScript = R"(<script>
(function () {
  var root = document.documentElement, errors = [];
  root.setAttribute('data-js-errors', '0');
  function record(text) {
    errors.push(String(text));
    root.setAttribute('data-js-errors', String(errors.length));
    root.setAttribute('data-js-error-text', errors.join(' | '));
  }
  window.onerror = function (message, source, line) { record(message + ' (line ' + line + ')'); };
  window.addEventListener('unhandledrejection', function (e) { record('unhandled rejection: ' + e.reason); });
  window.addEventListener('load', function () {
    var images = document.images, ok = 0;
    for (var i = 0; i < images.length; ++i) {
      if (images[i].complete && images[i].naturalWidth > 0) ++ok;
    }
    document.body.setAttribute('data-images-ok', ok + '/' + images.length);
    document.body.setAttribute('data-images-loaded', ok === images.length ? 'true' : 'false');
  });
})();
</script>
)";

constexpr const char* kStyle = R"(<style>
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 1.5em auto; max-width: 1300px;
       padding: 0 1em; color: #222; }
h1 { margin-bottom: 0.2em; }
h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.92em; }
th, td { border: 1px solid #ddd; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
thead th { background: #f2f2f2; }
tbody th { font-weight: normal; background: #fafafa; }
td { font-variant-numeric: tabular-nums; }
.status { display: inline-block; padding: 0.15em 0.6em; border-radius: 0.3em; color: #fff; background: #777; }
.status.completed { background: #2e7d32; }
.status.stopped { background: #c62828; }
.met { color: #2e7d32; font-weight: bold; }
.not-met { color: #c62828; font-weight: bold; }
.unknown { color: #777; }
figure { margin: 1em 0; }
figure img, video { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { color: #555; font-size: 0.9em; }
.stills { display: flex; flex-wrap: wrap; gap: 1em; }
.stills figure { flex: 1 1 400px; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; }
.note { color: #a65e00; }
#overview { border: 1px solid #ccc; border-radius: 0.4em; padding: 0.6em 1.2em; background: #fbfbfb; }
#overview h1 { font-size: 1.5em; margin: 0.2em 0; }
.run-line, #sea-state { margin: 0.3em 0; }
#verdict { font-size: 1.25em; padding: 0.3em 0.6em; border-radius: 0.3em; display: inline-block; margin: 0.4em 0; }
#verdict.met { background: #e8f5e9; }
#verdict.not-met { background: #ffebee; }
#key-events { margin: 0.4em 0; padding-left: 1.2em; }
</style>
)";

}  // namespace

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

fs::path writeReportHtml(const fs::path& run_dir, const std::vector<PlotFile>& plots, const std::string& plot_error) {
  const fs::path summary_path = run_dir / "summary.json";
  Json summary;
  {
    std::ifstream in(summary_path);
    if (!in) throw ReportError("cannot read " + summary_path.string());
    try {
      summary = Json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw ReportError("cannot read " + summary_path.string() + ": " + e.what());
    }
  }
  if (!summary.is_object()) throw ReportError(summary_path.string() + ": expected a JSON object");
  const Json scene = summary.contains("scene") && summary["scene"].is_object() ? summary["scene"] : Json::object();
  const std::string scene_name = scene.contains("name") ? valueText(scene["name"]) : std::string("(unnamed scene)");

  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>Moonpool run: " << escapeHtml(scene_name) << "</title>\n"
    << kCheckScript << kStyle << "</head>\n<body>\n";
  // the first screen, then the detail: criteria, stills, plots, events, sections, run, statistics, video
  writeOverview(h, summary);
  h << "<main>\n";
  if (summary.contains("criteria")) writeCriteria(h, summary["criteria"]);

  std::vector<fs::path> stills;
  std::error_code ec;
  for (fs::directory_iterator it(run_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (it->is_regular_file() && name.rfind("still_", 0) == 0 && it->path().extension() == ".png")
      stills.push_back(it->path());
  }
  std::sort(stills.begin(), stills.end());
  if (!stills.empty()) {
    h << "<section id=\"stills\"><h2>Stills</h2>\n<div class=\"stills\">\n";
    for (const fs::path& s : stills) {
      const std::string name = s.filename().string();
      h << "<figure class=\"still\"><img src=\"" << escapeHtml(urlPath(name)) << "\" alt=\"" << escapeHtml(name)
        << "\"><figcaption>" << escapeHtml(name) << "</figcaption></figure>\n";
    }
    h << "</div></section>\n";
  }

  h << "<section id=\"plots\"><h2>Plots</h2>\n";
  if (!plot_error.empty()) h << "<p class=\"note\">No plots: " << escapeHtml(plot_error) << "</p>\n";
  if (plots.empty() && plot_error.empty()) h << "<p>Nothing to plot.</p>\n";
  for (const PlotFile& p : plots) {
    h << "<figure class=\"plot\"><img src=\"" << escapeHtml(relativeUrl(p.path, run_dir)) << "\" alt=\""
      << escapeHtml(p.title) << "\"><figcaption>" << escapeHtml(p.title) << "</figcaption></figure>\n";
  }
  h << "</section>\n";

  writeEvents(h, summary);
  const std::vector<std::pair<std::string, std::string>> known = {
      {"seed", "seed"},           {"dt", "time step dt [s]"},          {"duration", "duration [s]"},
      {"output_interval", "output interval [s]"}, {"simulated_time", "simulated time [s]"}, {"steps", "steps"},
      {"status", "status"},       {"reason", "reason"}};
  const auto isKnown = [&known](const std::string& key) {
    return key == "scene" || key == "channels" || key == "events" || key == "performance" || key == "criteria" ||
           std::any_of(known.begin(), known.end(), [&key](const auto& k) { return k.first == key; });
  };
  for (const auto& [key, v] : summary.items()) {
    if (!isKnown(key) && (v.is_object() || v.is_array())) writeSection(h, key, v);
  }

  // the run: the known scalar keys with units, then any other scalar key as it is
  h << "<section id=\"summary\"><h2>Run</h2>\n<table class=\"summary\"><tbody>\n";
  const auto row = [&h](const std::string& label, const std::string& key, const Json& v) {
    h << "<tr data-key=\"" << escapeHtml(key) << "\"><th>" << escapeHtml(label) << "</th>" << cell(v) << "</tr>\n";
  };
  for (const char* key : {"name", "description", "file", "sha256"}) {
    if (scene.contains(key)) row(std::string("scene ") + key, std::string("scene.") + key, scene[key]);
  }
  for (const auto& [key, label] : known) {
    if (summary.contains(key)) row(label, key, summary[key]);
  }
  for (const auto& [key, v] : summary.items()) {
    if (!isKnown(key) && !v.is_object() && !v.is_array()) row(key, key, v);
  }
  if (summary.contains("performance") && summary["performance"].is_object()) {
    for (const auto& [key, v] : summary["performance"].items()) row(key, "performance." + key, v);
  }
  h << "</tbody></table></section>\n";
  writeStatistics(h, summary);

  if (fs::is_regular_file(run_dir / "video.mp4")) {
    h << "<section id=\"video\"><h2>Video</h2>\n<video controls src=\"video.mp4\"></video></section>\n";
  }
  h << "</main>\n<footer><p>Written by Moonpool from " << escapeHtml(summary_path.filename().string())
    << " and " << (fs::exists(run_dir / "timeseries.h5") ? "timeseries.h5" : "timeseries.csv")
    << ".</p></footer>\n</body>\n</html>\n";

  const fs::path path = run_dir / "report.html";
  const fs::path tmp = run_dir / "report.html.tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << h.str();
    out.close();
    if (!out) throw ReportError("cannot write " + tmp.string());
  }
  fs::rename(tmp, path, ec);
  if (ec) throw ReportError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  return path;
}

ReportResult writeReport(const fs::path& run_dir, const PlotsDef& plots_def) {
  ReportResult result;
  try {
    result.plots = writePlots(run_dir, plots_def);
  } catch (const PlotError& e) {
    result.plot_error = e.what();
  }
  result.path = writeReportHtml(run_dir, result.plots, result.plot_error);
  return result;
}

}  // namespace moonpool::render
