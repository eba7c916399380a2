#include "render/report_overview.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <vector>

#include "render/report.hpp"

namespace moonpool::render {

namespace {

using Json = nlohmann::ordered_json;

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string text(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

double number(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

int verdictOfValue(const Json& v) {
  if (v.is_boolean()) return v.get<bool>() ? 1 : 0;
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "yes" || s == "true" || s == "met") return 1;
    if (s == "no" || s == "false" || s == "not met") return 0;
  }
  return -1;
}

// "t = 12.35 s"
std::string timeText(double t) { return std::isfinite(t) ? "t = " + fmt("%.2f", t) + " s" : std::string(); }

std::string channelUnit(const Json& summary, const std::string& channel) {
  if (!summary.contains("channels") || !summary["channels"].is_object()) return {};
  const Json& channels = summary["channels"];
  return channels.contains(channel) ? text(channels[channel], "unit") : std::string();
}

// what decides a criterion: the worst value against the limit, and when
std::string governingText(const Json& summary, const Json& c) {
  const std::string kind = text(c, "kind");
  const std::string target = text(c, "target");
  const double worst = number(c, "worst_value");
  const double limit = number(c, "limit");
  const double t = number(c, "t_worst");
  if (kind == "no_event") {
    const long n = std::isfinite(worst) ? std::lround(worst) : 0;
    std::string s = std::to_string(n) + " " + target + " event" + (n == 1 ? "" : "s") + " (allowed " +
                    (std::isfinite(limit) ? std::to_string(std::lround(limit)) : std::string("?")) + ")";
    if (n > 0 && std::isfinite(t)) s += ", the first at " + timeText(t);
    return s;
  }
  if (kind == "max_channel" || kind == "min_channel" || kind == "min_clearance") {
    const bool is_max = kind == "max_channel";
    const std::string unit = channelUnit(summary, target);
    if (c.contains("worst_value") && c["worst_value"].is_null()) return target + ": no finite value";
    if (!std::isfinite(worst)) return target + ": not sampled";
    std::string s = std::string(is_max ? "max " : "min ") + target + " " + quantityText(worst, unit);
    if (std::isfinite(t)) s += " at " + timeText(t);
    if (std::isfinite(limit)) s += std::string(is_max ? "; limit <= " : "; limit >= ") + quantityText(limit, unit);
    return s;
  }
  return {};
}

// "waves: JONSWAP Hs 1.5 m, Tp 8 s, towards 90 deg", "current: 1 m/s, towards 90 deg"
std::string seaSystemText(const std::string& subject, const Json& s) {
  const std::string type = text(s, "type");
  std::string out = subject + ": ";
  if (type == "jonswap") out += "JONSWAP";
  else if (type == "pierson_moskowitz") out += "Pierson-Moskowitz";
  else out += type;
  std::vector<std::string> parts;
  const auto add = [&](const char* key, const char* label, const char* unit) {
    const double v = number(s, key);
    if (std::isfinite(v)) parts.push_back(std::string(label) + fmt("%.3g", v) + " " + unit);
  };
  add("hs_m", "Hs ", "m");
  add("tp_s", "Tp ", "s");
  add("height_m", "H ", "m");
  add("period_s", "T ", "s");
  add("speed_m_s", "", "m/s");
  add("depth_m", "depth ", "m");
  add("heading_deg", "towards ", "deg");
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : (type.empty() ? "" : " ")) + parts[i];
  return out;
}

void writeSeaState(std::ostringstream& h, const Json& summary) {
  h << "<p id=\"sea-state\"><b>Sea state</b> ";
  if (!summary.contains("sea_state") || !summary["sea_state"].is_object() || summary["sea_state"].empty()) {
    h << "not stated (no water in this scene)</p>\n";
    return;
  }
  bool first = true;
  for (const auto& [subject, s] : summary["sea_state"].items()) {
    if (!s.is_object()) continue;
    h << (first ? "" : " &middot; ") << "<span class=\"sea\" data-subject=\"" << escapeHtml(subject) << "\">";
    h << escapeHtml(seaSystemText(subject, s)) << "</span>";
    first = false;
  }
  h << "</p>\n";
}

void writeCriteriaOverview(std::ostringstream& h, const Json& summary) {
  const Json criteria = summary.contains("criteria") && summary["criteria"].is_object() ? summary["criteria"]
                                                                                          : Json::object();
  if (criteria.empty()) {
    h << "<p id=\"verdict\" class=\"verdict\" data-met=\"0\" data-total=\"0\">No criteria in this scene.</p>\n";
    return;
  }
  int met = 0, not_met = 0;
  for (const auto& [name, c] : criteria.items()) {
    const int v = criterionVerdict(c);
    met += v == 1;
    not_met += v == 0;
  }
  const int total = static_cast<int>(criteria.size());
  const char* cls = met == total ? "met" : "not-met";
  h << "<p id=\"verdict\" class=\"verdict " << cls << "\" data-met=\"" << met << "\" data-total=\"" << total
    << "\">";
  if (met == total) {
    h << "All " << total << " criteria met";
  } else {
    h << "Criteria met: " << met << " of " << total << " (" << not_met << " not met";
    if (total - met - not_met > 0) h << ", " << total - met - not_met << " without a verdict";
    h << ")";
  }
  h << "</p>\n<table id=\"criteria-overview\" class=\"criteria\"><thead><tr><th>criterion</th><th>verdict</th>"
       "<th>governing value</th></tr></thead><tbody>\n";
  for (const auto& [name, c] : criteria.items()) {
    const int v = criterionVerdict(c);
    const char* vc = v == 1 ? "met" : v == 0 ? "not-met" : "unknown";
    const char* word = v == 1 ? "met" : v == 0 ? "not met" : "no verdict";
    h << "<tr data-criterion=\"" << escapeHtml(name) << "\"><td>" << escapeHtml(name) << "</td><td class=\"" << vc
      << "\">" << word << "</td><td class=\"governing\">" << escapeHtml(governingText(summary, c)) << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
}

struct KeyEvent {
  const char* id;
  const char* label;
  const Json* event = nullptr;
  int count = 0;
};

void writeKeyEvents(std::ostringstream& h, const Json& summary) {
  const Json events = summary.contains("events") && summary["events"].is_array() ? summary["events"] : Json::array();
  // lift-off; first impact: a landing or bumper impact, or a contact starting after lift-off (or after t = 0
  // when nothing lifts off); slack: the first slack line
  KeyEvent lift{"lift_off", "lift-off"}, impact{"first_impact", "first impact"}, slack{"slack", "first slack"};
  std::map<std::string, int> counts;
  for (const Json& e : events)
    if (e.is_object() && text(e, "type") == "lift_off") {
      lift.event = &e;
      break;
    }
  for (const Json& e : events) {
    if (!e.is_object()) continue;
    const std::string type = text(e, "type");
    ++counts[type];
    const double t = number(e, "t");
    if (type == "slack") {
      if (!slack.event) slack.event = &e;
      ++slack.count;
    }
    const double after = lift.event ? number(*lift.event, "t") : 0.0;
    const bool is_impact = type == "mating_impact" || type == "bumper_impact" ||
                           (type == "contact_start" && std::isfinite(t) && t > after);
    if (is_impact) {
      if (!impact.event) impact.event = &e;
      ++impact.count;
    }
  }
  h << "<ul id=\"key-events\">\n";
  for (const KeyEvent* k : {&lift, &impact, &slack}) {
    h << "<li data-key-event=\"" << k->id << "\"><b>" << k->label << "</b> ";
    if (!k->event) {
      h << "none</li>\n";
      continue;
    }
    const Json& e = *k->event;
    h << "<span class=\"t\">" << escapeHtml(timeText(number(e, "t"))) << "</span> " << escapeHtml(text(e, "type"))
      << " " << escapeHtml(text(e, "subject"));
    if (k->count > 1) h << " (" << k->count << " in all)";
    h << "</li>\n";
  }
  h << "</ul>\n<p id=\"event-count\"><span class=\"count\">" << events.size() << "</span> event"
    << (events.size() == 1 ? "" : "s");
  if (!counts.empty()) {
    h << ":";
    bool first = true;
    for (const auto& [type, n] : counts) {
      h << (first ? " " : ", ") << n << " " << escapeHtml(type);
      first = false;
    }
  }
  h << " (<a href=\"#events\">all events</a>)</p>\n";
}

}  // namespace

int criterionVerdict(const Json& c) {
  if (!c.is_object()) return verdictOfValue(c);
  for (const char* key : {"met", "passed", "pass", "ok", "satisfied"}) {
    if (c.contains(key) && verdictOfValue(c[key]) >= 0) return verdictOfValue(c[key]);
  }
  return -1;
}

std::string quantityText(double v, const std::string& unit) {
  if (!std::isfinite(v)) return "n/a";
  if (unit == "N" && std::abs(v) >= 1e6) return fmt("%.4g", v / 1e6) + " MN";
  if (unit == "N" && std::abs(v) >= 1e3) return fmt("%.4g", v / 1e3) + " kN";
  if (unit == "rad") return fmt("%.4g", v * 180.0 / std::numbers::pi) + " deg";
  if (unit == "rad/s") return fmt("%.4g", v * 180.0 / std::numbers::pi) + " deg/s";
  return fmt("%.4g", v) + (unit.empty() ? "" : " " + unit);
}

void writeOverview(std::ostringstream& h, const Json& summary) {
  const Json scene = summary.contains("scene") && summary["scene"].is_object() ? summary["scene"] : Json::object();
  const std::string name = text(scene, "name").empty() ? std::string("(unnamed scene)") : text(scene, "name");
  const std::string operation = text(scene, "description").empty() ? name : text(scene, "description");
  const std::string status = text(summary, "status").empty() ? std::string("unknown") : text(summary, "status");
  h << "<header id=\"overview\">\n<h1 id=\"operation\">" << escapeHtml(operation) << "</h1>\n"
    << "<p class=\"run-line\">scene <b>" << escapeHtml(name) << "</b>";
  if (summary.contains("seed")) h << " &middot; seed " << escapeHtml(summary["seed"].dump());
  const double simulated = number(summary, "simulated_time");
  if (std::isfinite(simulated)) h << " &middot; " << fmt("%.4g", simulated) << " s simulated";
  h << " &middot; <span class=\"status " << escapeHtml(status) << "\">" << escapeHtml(status) << "</span>";
  if (!text(summary, "reason").empty())
    h << " &mdash; <span class=\"reason\">" << escapeHtml(text(summary, "reason")) << "</span>";
  h << "</p>\n";
  writeSeaState(h, summary);
  writeCriteriaOverview(h, summary);
  writeKeyEvents(h, summary);
  h << "</header>\n";
}

}  // namespace moonpool::render
