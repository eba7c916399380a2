#include "render/plots.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "engine/error.hpp"
#include "engine/timeseries_h5.hpp"
#include "render/gnuplot.hpp"

namespace moonpool::render {

namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

// a csv field: a number, "nan"/"inf" as from_chars reads them, empty for no value
bool parseField(const std::string& field, double& value) {
  if (field.empty()) {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* end = field.data() + field.size();
  const auto r = std::from_chars(field.data(), end, value);
  return r.ec == std::errc() && r.ptr == end;
}

std::string formatDouble(double v) {
  if (std::isnan(v)) return "NaN";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string fileSafe(const std::string& text) {
  std::string s;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    s += ok ? c : '_';
  }
  return s;
}

// the body of a motion channel "<body>.<component>", or empty
std::string motionBody(const std::string& name, const std::vector<std::string>& components) {
  for (const std::string& c : components) {
    if (endsWith(name, "." + c) && name.size() > c.size() + 1) return name.substr(0, name.size() - c.size() - 1);
  }
  return {};
}

struct PlotEvent {
  double t = 0.0;  // [s]
  std::string type, subject;
};

// events of summary.json with a finite time, in file order
std::vector<PlotEvent> readEvents(const nlohmann::json& summary) {
  std::vector<PlotEvent> events;
  if (!summary.contains("events") || !summary["events"].is_array()) return events;
  for (const nlohmann::json& e : summary["events"]) {
    if (!e.is_object() || !e.contains("t") || !e["t"].is_number()) continue;
    const double t = e["t"].get<double>();
    if (!std::isfinite(t)) continue;
    const auto text = [&e](const char* key) {
      return e.contains(key) && e[key].is_string() ? e[key].get<std::string>() : std::string();
    };
    events.push_back({t, text("type"), text("subject")});
  }
  return events;
}

// plotted unit and factor for a channel unit: angles are shown in degrees
std::pair<std::string, double> shownUnit(const std::string& unit) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  if (unit == "rad") return {"deg", kDeg};
  if (unit == "rad/s") return {"deg/s", kDeg};
  if (unit == "rad/s^2") return {"deg/s^2", kDeg};
  return {unit, 1.0};
}

// curve colours, one per body, line or element; red is kept for the events
constexpr const char* kPalette[] = {"#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf",
                                    "#7f7f7f", "#bcbd22", "#e377c2", "#393b79", "#637939", "#8c6d31"};
constexpr const char* kEventColour = "#d62728";

}  // namespace

TimeSeries readTimeSeries(const fs::path& csv_path) {
  std::ifstream in(csv_path, std::ios::binary);
  if (!in) throw PlotError("cannot read " + csv_path.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TimeSeries series;
  std::size_t pos = 0;
  int line_number = 0;
  std::size_t width = 0;
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    const bool complete = eol != std::string::npos;
    std::string line = text.substr(pos, complete ? eol - pos : std::string::npos);
    pos = complete ? eol + 1 : text.size();
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> fields = splitCommas(line);
    if (line_number == 1) {
      if (fields.empty() || fields[0] != "t")
        throw PlotError(csv_path.string() + ":1: the header must start with column t");
      series.names.assign(fields.begin() + 1, fields.end());
      series.values.assign(series.names.size(), {});
      width = fields.size();
      continue;
    }
    if (line.empty() && !complete) break;
    std::vector<double> row(fields.size());
    bool ok = fields.size() == width;
    for (std::size_t i = 0; ok && i < fields.size(); ++i) ok = parseField(fields[i], row[i]);
    if (!ok) {
      // a run killed while writing can leave a cut last line: drop it
      if (!complete) break;
      throw PlotError(csv_path.string() + ":" + std::to_string(line_number) + ": expected " +
                      std::to_string(width) + " comma-separated numbers");
    }
    series.t.push_back(row[0]);
    for (std::size_t c = 1; c < width; ++c) series.values[c - 1].push_back(row[c]);
  }
  if (line_number == 0) throw PlotError(csv_path.string() + ": empty file (no header)");
  return series;
}

TimeSeries readRunTimeSeries(const fs::path& run_dir) {
  const fs::path h5 = run_dir / "timeseries.h5";
  if (!fs::exists(h5)) return readTimeSeries(run_dir / "timeseries.csv");
  try {
    Hdf5Series s = readHdf5Series(h5);
    return TimeSeries{std::move(s.names), std::move(s.t), std::move(s.values)};
  } catch (const Error& e) {
    throw PlotError(e.what());
  }
}

std::vector<PlotSpec> planPlots(const TimeSeries& series, const std::map<std::string, std::string>& units) {
  const std::vector<std::string>& names = series.names;
  const auto find = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? std::nullopt : std::optional<std::size_t>(it - names.begin());
  };
  const auto varies = [&](std::size_t c) {
    double first = std::numeric_limits<double>::quiet_NaN();
    for (const double v : series.values[c]) {
      if (!std::isfinite(v)) continue;
      if (std::isnan(first)) first = v;
      else if (v != first) return true;
    }
    return false;
  };
  const auto unitOf = [&](std::size_t c) {
    const auto it = units.find(names[c]);
    return it == units.end() ? std::string() : it->second;
  };
  // the names "<prefix>.<suffix>" for a suffix, in file order, as prefixes
  const auto prefixesOf = [&](const std::string& suffix) {
    std::vector<std::string> out;
    for (const std::string& n : names)
      if (endsWith(n, "." + suffix) && n.size() > suffix.size() + 1) out.push_back(n.substr(0, n.size() - suffix.size() - 1));
    return out;
  };
  const auto has = [&](const std::string& name) { return find(name).has_value(); };

  // colours: bodies first (in order of their first motion channel), then every other subject as it comes
  std::map<std::string, std::size_t> colour_of;
  const auto colour = [&](const std::string& subject) {
    const auto it = colour_of.emplace(subject, colour_of.size()).first;
    return std::string(kPalette[it->second % std::size(kPalette)]);
  };
  std::vector<std::string> bodies;
  for (const std::string& n : names)
    for (const char* c : {"x", "y", "z", "roll", "pitch", "yaw"})
      if (const std::string b = motionBody(n, {c}); !b.empty() && b.find('.') == std::string::npos &&
                                                    std::find(bodies.begin(), bodies.end(), b) == bodies.end())
        bodies.push_back(b);
  for (const std::string& b : bodies) colour(b);

  std::vector<PlotSpec> plots;
  // a panel of the channels "<subject>.<suffix>" of the given subjects that vary
  const auto panel = [&](const std::string& stem, const std::string& title, const std::string& quantity,
                         const std::vector<std::string>& subjects, const std::string& suffix,
                         const std::vector<std::string>& event_subjects = {}) {
    PlotSpec spec;
    for (const std::string& subject : subjects) {
      const auto c = find(subject + (suffix.empty() ? "" : "." + suffix));
      if (!c || !varies(*c)) continue;
      spec.columns.push_back(*c);
      // a contact pair has one colour and one name for its force and its clearance
      std::string key = subject;
      for (const char* prefix : {"contact.", "clearance."})
        if (key.rfind(prefix, 0) == 0) key = key.substr(std::string(prefix).size());
      spec.colours.push_back(colour(key));
      spec.keys.push_back(key);
    }
    if (spec.columns.empty()) return;
    const auto [shown, scale] = shownUnit(unitOf(spec.columns.front()));
    spec.stem = fileSafe(stem);
    spec.title = title;
    spec.y_label = quantity + (shown.empty() ? std::string() : " [" + shown + "]");
    spec.scale = scale;
    spec.event_subjects = event_subjects;
    plots.push_back(std::move(spec));
  };

  for (const std::string& b : bodies) {
    for (const auto& [c, q] : std::vector<std::pair<std::string, std::string>>{
             {"x", "surge x"}, {"y", "sway y"}, {"z", "heave z"}, {"roll", "roll"}, {"pitch", "pitch"}, {"yaw", "yaw"}})
      panel(b + "_motion", b + ": motion", q, {b}, c);
  }
  const std::vector<std::string> cranes = prefixesOf("tip_z");
  for (const std::string& c : cranes) {
    panel(c + "_crane", c + ": crane", "boom tip height", {c}, "tip_z");
    panel(c + "_crane", c + ": crane", "slew", {c}, "slew");
    panel(c + "_crane", c + ": crane", "luff", {c}, "luff");
  }

  // the couplings' elements by the channels they have
  std::vector<std::string> arms, cones, grippers, bumpers, springs, fastenings;
  for (const std::string& e : prefixesOf("force")) {
    if (e.rfind("contact.", 0) == 0) continue;
    if (has(e + ".vertical_force")) arms.push_back(e);
    else if (has(e + ".radial_offset")) cones.push_back(e);
    else if (has(e + ".moment")) fastenings.push_back(e);
    else if (has(e + ".offset")) grippers.push_back(e);
    else if (has(e + ".extension")) springs.push_back(e);
    else if (has(e + ".compression")) bumpers.push_back(e);
  }
  std::vector<std::string> lines;
  for (const std::string& l : prefixesOf("tension"))
    if (std::find(springs.begin(), springs.end(), l) == springs.end()) lines.push_back(l);
  panel("tensions", "Wire and sling tensions", "tension", lines, "tension");

  std::vector<std::string> pairs;
  for (const std::string& n : names)
    if (n.rfind("clearance.", 0) == 0) pairs.push_back(n.substr(10));
  for (const std::string& p : prefixesOf("force"))
    if (p.rfind("contact.", 0) == 0 && std::find(pairs.begin(), pairs.end(), p.substr(8)) == pairs.end())
      pairs.push_back(p.substr(8));
  {
    std::vector<std::string> contact, clearance;
    for (const std::string& p : pairs) {
      contact.push_back("contact." + p);
      clearance.push_back("clearance." + p);
    }
    panel("contact", "Contact and clearance", "normal contact force", contact, "force");
    panel("contact", "Contact and clearance", "clearance", clearance, "");  // "clearance.<pair>" itself
  }
  panel("slamming_buoyancy", "Slamming and buoyancy", "slamming force z", bodies, "slamming.fz");
  panel("slamming_buoyancy", "Slamming and buoyancy", "hydrostatic force z", bodies, "hydrostatic.fz");
  panel("slamming_buoyancy", "Slamming and buoyancy", "buoyancy rate", bodies, "buoyancy_rate");
  const std::vector<std::string> moorings = prefixesOf("fairlead_tension");
  panel("mooring", "Mooring lines", "fairlead tension", moorings, "fairlead_tension");
  panel("mooring", "Mooring lines", "anchor tension", moorings, "anchor_tension");

  for (const std::string& m : prefixesOf("heave_velocity")) {
    const std::string stem = "mating_" + m, title = "Mating " + m;
    panel(stem, title, "relative surge", {m}, "surge", {m});
    panel(stem, title, "relative sway", {m}, "sway", {m});
    panel(stem, title, "relative heave", {m}, "heave", {m});
    panel(stem, title, "relative heave velocity", {m}, "heave_velocity", {m});
    panel(stem, title, "contact force", {m}, "contact_force", {m});
  }
  panel("lifting_arms", "Lifting arms", "vertical force", arms, "vertical_force", arms);
  panel("lifting_arms", "Lifting arms", "lateral force", arms, "lateral_force", arms);
  panel("lifting_arms", "Lifting arms", "compression", arms, "compression", arms);
  panel("docking_cones", "Docking cones", "force", cones, "force", cones);
  panel("docking_cones", "Docking cones", "pin offset from the axis", cones, "radial_offset", cones);
  panel("docking_cones", "Docking cones", "pin height above the cone bottom", cones, "axial_position", cones);
  panel("grippers", "Grippers", "force", grippers, "force", grippers);
  panel("grippers", "Grippers", "offset", grippers, "offset", grippers);
  for (const std::string& b : bumpers) {
    panel("bumper_" + b, "Bumper " + b, "force", {b}, "force", {b});
    panel("bumper_" + b, "Bumper " + b, "compression", {b}, "compression", {b});
  }
  panel("springs", "Springs", "tension", springs, "tension", springs);
  panel("springs", "Springs", "extension", springs, "extension", springs);
  panel("sea_fastenings", "Sea fastenings", "force", fastenings, "force", fastenings);
  panel("sea_fastenings", "Sea fastenings", "moment", fastenings, "moment", fastenings);
  panel("wave_probes", "Wave probes", "surface elevation", prefixesOf("elevation"), "elevation");
  return plots;
}

std::vector<std::string> PlotsDef::validate() const {
  std::vector<std::string> problems;
  if (width < 200 || width > 8000) problems.push_back("plots.width must be in 200..8000 px");
  if (height < 150 || height > 8000) problems.push_back("plots.height must be in 150..8000 px");
  if (panel_height < 60 || panel_height > 4000) problems.push_back("plots.panel_height must be in 60..4000 px");
  if (program.empty()) problems.push_back("plots.program must not be empty");
  if (max_event_labels < 0) problems.push_back("plots.max_event_labels must not be negative");
  return problems;
}

std::vector<PlotFile> writePlots(const fs::path& run_dir_in, const PlotsDef& def) {
  const std::vector<std::string> problems = def.validate();
  if (!problems.empty()) {
    std::string text = "invalid plots definition:";
    for (const std::string& p : problems) text += " " + p + ";";
    throw PlotError(text);
  }
  const fs::path run_dir = fs::absolute(run_dir_in);
  const TimeSeries series = readRunTimeSeries(run_dir);

  // summary.json gives units and events; without it the plots have neither
  nlohmann::json summary = nlohmann::json::object();
  const fs::path summary_path = run_dir / "summary.json";
  if (fs::exists(summary_path)) {
    std::ifstream in(summary_path);
    try {
      summary = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw PlotError("cannot read " + summary_path.string() + ": " + e.what());
    }
  }
  std::map<std::string, std::string> units;
  if (summary.contains("channels") && summary["channels"].is_object()) {
    for (const auto& [name, c] : summary["channels"].items()) {
      if (c.is_object() && c.contains("unit") && c["unit"].is_string()) units[name] = c["unit"].get<std::string>();
    }
  }
  const std::vector<PlotSpec> plan = planPlots(series, units);
  if (plan.empty() || series.t.empty()) return {};

  ScratchFiles temp;
  const std::string tag = ".moonpool_plots_" + std::to_string(getpid());
  const fs::path data_path = run_dir / (tag + ".dat");
  const fs::path script_path = run_dir / (tag + ".gp");
  temp.paths = {data_path, script_path};

  // data file: t, then every plotted channel once; data_column maps a channel to its column
  std::vector<std::size_t> used;
  for (const PlotSpec& p : plan) used.insert(used.end(), p.columns.begin(), p.columns.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::map<std::size_t, std::size_t> data_column;
  for (std::size_t k = 0; k < used.size(); ++k) data_column[used[k]] = k + 2;
  {
    std::ofstream data(data_path, std::ios::binary);
    std::string line;
    for (std::size_t r = 0; r < series.t.size(); ++r) {
      line = formatDouble(series.t[r]);
      for (const std::size_t c : used) {
        line += ' ';
        line += formatDouble(series.values[c][r]);
      }
      line += '\n';
      data << line;
    }
    if (!data) throw PlotError("cannot write " + data_path.string());
  }

  const auto [t_lo, t_hi] = std::minmax_element(series.t.begin(), series.t.end());
  double t0 = *t_lo, t1 = *t_hi;
  if (!(t1 > t0)) {
    // a single row: give the axis some width around it
    t0 -= 0.5;
    t1 += 0.5;
  }
  std::vector<PlotEvent> events = readEvents(summary);
  std::erase_if(events, [&](const PlotEvent& e) { return e.t < t0 || e.t > t1; });

  std::ostringstream gp;
  gp << "set grid lc rgb '#dddddd'\n"
     << "set xrange [" << formatDouble(t0) << ":" << formatDouble(t1) << "]\n"
     // fixed margins so that the time axes of all panels and plots line up
     << "set lmargin at screen 0.10\nset rmargin at screen 0.80\n";
  std::vector<PlotFile> files;
  for (std::size_t first = 0; first < plan.size();) {
    std::size_t end = first;
    while (end < plan.size() && plan[end].stem == plan[first].stem) ++end;
    const std::size_t n_panels = end - first;
    char index[24];
    std::snprintf(index, sizeof index, "%02zu", files.size() + 1);
    const fs::path png = run_dir / ("plot_" + std::string(index) + "_" + plan[first].stem + ".png");
    files.push_back({png, plan[first].title});

    // the lane: the events of the plot's subjects, one row per type in order of first occurrence;
    // types beyond max_event_labels share a last row "other"
    const std::vector<std::string>& subjects = plan[first].event_subjects;
    std::vector<std::string> types;
    std::vector<std::pair<double, std::size_t>> marks;  // (t, row)
    for (const PlotEvent& e : events) {
      if (!subjects.empty() && std::find(subjects.begin(), subjects.end(), e.subject) == subjects.end()) continue;
      auto it = std::find(types.begin(), types.end(), e.type);
      if (it == types.end()) {
        if (static_cast<int>(types.size()) >= def.max_event_labels) {
          it = std::find(types.begin(), types.end(), std::string("other"));
          if (it == types.end()) it = types.insert(types.end(), "other");
        } else {
          it = types.insert(types.end(), e.type);
        }
      }
      marks.emplace_back(e.t, static_cast<std::size_t>(it - types.begin()) + 1);
    }

    // layout in pixels from the top: title, lane, panels, the time axis labels
    const double lane_px = types.empty() ? 0.0 : 30.0 + 16.0 * static_cast<double>(types.size());
    const double height_px = def.height + static_cast<double>(n_panels - 1) * def.panel_height + lane_px;
    const double title_px = 34.0, axis_px = 48.0, gap_px = 10.0;
    const double panel_px = (height_px - title_px - axis_px - lane_px - gap_px * static_cast<double>(n_panels)) /
                            static_cast<double>(n_panels);
    const auto screen = [&](double px_from_top) { return formatDouble(1.0 - px_from_top / height_px); };
    gp << "set terminal pngcairo size " << def.width << "," << std::lround(height_px)
       << " noenhanced background '#ffffff' font 'sans,10'\n"
       << "set output " << gnuplotQuoted(png.string()) << "\n"
       << "set multiplot title " << gnuplotQuoted(plan[first].title) << " font ',12'\n";
    double y = title_px;
    if (!types.empty()) {
      gp << "$events << EOD\n";
      for (const auto& [t, row] : marks) gp << formatDouble(t) << " " << row << "\n";
      gp << "EOD\n"
         << "set tmargin at screen " << screen(y) << "\nset bmargin at screen " << screen(y + lane_px - 4.0) << "\n"
         << "set yrange [" << types.size() << ".5:0.5]\nset ytics (";  // the first type on top
      for (std::size_t k = 0; k < types.size(); ++k) gp << (k ? ", " : "") << gnuplotQuoted(types[k]) << " " << k + 1;
      gp << ") font ',9'\nset format x ''\nunset xlabel\nunset ylabel\nunset key\nset grid xtics ytics\n"
         << "plot $events using 1:2 with points pt 9 ps 1.3 lc rgb '" << kEventColour << "' notitle\n"
         << "set yrange [*:*]\nset ytics autofreq font ',10'\n";
      y += lane_px;
    }
    for (std::size_t i = first; i < end; ++i) {
      const PlotSpec& p = plan[i];
      const bool last = i + 1 == end;
      gp << "set tmargin at screen " << screen(y + gap_px) << "\nset bmargin at screen " << screen(y + gap_px + panel_px)
         << "\nset ylabel " << gnuplotQuoted(p.y_label) << "\n"
         << (last ? "set format x '%g'\nset xlabel 't [s]'\n" : "set format x ''\nunset xlabel\n")
         << "set key outside right top\nset grid xtics ytics\n"
         // headroom above and below so that a flat peak does not hide in the border
         << "set offsets 0, 0, graph 0.05, graph 0.05\n"
         << "plot ";
      for (std::size_t k = 0; k < p.columns.size(); ++k) {
        const std::size_t col = data_column.at(p.columns[k]);
        const std::string yv = p.scale == 1.0 ? std::to_string(col)
                                              : "($" + std::to_string(col) + "*" + formatDouble(p.scale) + ")";
        const std::string rgb = k < p.colours.size() ? p.colours[k] : kPalette[k % std::size(kPalette)];
        const std::string key = k < p.keys.size() ? p.keys[k] : series.names[p.columns[k]];
        gp << (k ? ", \\\n     " : "") << gnuplotQuoted(data_path.string()) << " using 1:" << yv
           << " with lines lw 1.5 lc rgb '" << rgb << "' title " << gnuplotQuoted(key);
      }
      gp << "\nset offsets 0, 0, 0, 0\n";
      y += gap_px + panel_px;
    }
    gp << "unset multiplot\nset output\n";
    first = end;
  }

  {
    std::ofstream script(script_path, std::ios::binary);
    script << gp.str();
    if (!script) throw PlotError("cannot write " + script_path.string());
  }

  // a stale plot of an earlier call must not pass for a new one
  for (const PlotFile& f : files) {
    std::error_code ec;
    fs::remove(f.path, ec);
  }
  if (const std::string failed = runGnuplot(script_path, def.program); !failed.empty())
    throw PlotError("cannot make plots: " + failed);
  for (const PlotFile& f : files) {
    std::error_code ec;
    if (fs::file_size(f.path, ec) == 0 || ec) throw PlotError("gnuplot did not write " + f.path.string());
  }
  return files;
}

}  // namespace moonpool::render
