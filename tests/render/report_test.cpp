#include "render/report.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "render/image.hpp"
#include "render/video_writer.hpp"

namespace moonpool::render {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("moonpool_report_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool haveProgram(const std::vector<std::string>& argv) {
  try {
    return runProgram(argv).exit_code == 0;
  } catch (const VideoError&) {
    return false;
  }
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// a stopped run with criteria, a splash-zone section, events with markup in their text,
// a probe series, one still and a video file
fs::path writeRun(const std::string& name) {
  const fs::path dir = scratchDir(name);
  std::string csv = "t,probe.elevation,main_wire.tension\n";
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.05 * i;
    csv += std::to_string(t) + "," + std::to_string(std::sin(2.0 * std::numbers::pi * t / 5.0)) + "," +
           std::to_string(1e5 + 1e3 * t) + "\n";
  }
  writeText(dir / "timeseries.csv", csv);
  // the engine's summary format: criteria verdicts as "yes"/"no", the sea state, a lift-off,
  // two re-contacts and a slack line
  writeText(dir / "summary.json", R"({
  "scene": {"name": "deck <&> \"lift\"", "file": "scenes/deck.yaml", "sha256": "abc123",
            "description": "box lifted off a deck <quickly>"},
  "seed": 7,
  "dt": 0.005,
  "duration": 10.0,
  "output_interval": 0.05,
  "status": "stopped",
  "reason": "wire <main_wire> went slack",
  "simulated_time": 10.0,
  "steps": 2000,
  "channels": {
    "probe.elevation": {"unit": "m", "min": -1.0, "t_min": 3.75, "max": 1.0, "t_max": 1.25, "mean": 0.0,
                        "std": 0.7071, "range": 2.0, "samples": 201},
    "main_wire.tension": {"unit": "N", "min": 100000.0, "t_min": 0.0, "max": 110000.0, "t_max": 10.0,
                          "mean": null, "std": 2900.0, "range": 10000.0, "samples": 201},
    "clearance.box.deck": {"unit": "m", "min": 0.2, "t_min": 6.5, "max": 3.0, "t_max": 9.0, "mean": 1.1,
                           "std": 0.9, "range": 2.8, "samples": 201}
  },
  "events": [
    {"t": 0.0, "type": "contact_start", "subject": "box.deck", "detail": "resting"},
    {"t": 0.5, "type": "contact_start", "subject": "box.deck", "detail": "settling, before the lift-off"},
    {"t": 1.5, "type": "lift_off", "subject": "box.deck", "detail": "box.deck lift-off"},
    {"t": 2.5, "type": "contact_start", "subject": "box.deck", "detail": "<script>alert(1)</script> & more",
     "relative_normal_velocity_m_per_s": 0.4},
    {"t": 2.75, "type": "contact_end", "subject": "box.deck", "detail": "", "peak_force_N": 12345.5},
    {"t": 4.25, "type": "contact_start", "subject": "box.deck", "detail": "again"},
    {"t": 9.0, "type": "slack", "subject": "main_wire", "detail": "tension below 1 kN", "tension_before_N": 900.0}
  ],
  "sea_state": {"waves": {"type": "jonswap", "hs_m": 1.5, "tp_s": 8.0, "heading_deg": 90.0},
                "current": {"speed_m_s": 0.5, "heading_deg": 45.0}},
  "splash_zone": {"box": {"max_slamming_force_N": 1234.5, "max_buoyancy_rate_N_per_s": 99.0}},
  "criteria": {"max_tension": {"met": "yes", "worst_value": 110000.0, "t_worst": 10.0, "limit": 200000.0,
                               "kind": "max_channel", "target": "main_wire.tension"},
               "min_clearance": {"met": "no", "worst_value": 0.2, "t_worst": 6.5, "limit": 0.5,
                                 "kind": "min_clearance", "target": "clearance.box.deck"},
               "no_recontact": {"met": "no", "worst_value": 2, "t_worst": 2.5, "limit": 0,
                                "kind": "no_event", "target": "contact_start"}},
  "performance": {"wall_time_s": 1.5, "real_time_factor": 6.6, "peak_memory_MiB": 40.0}
})");
  Image still(64, 48);
  for (int y = 0; y < still.height; ++y) {
    for (int x = 0; x < still.width; ++x) still.setPixel(x, y, {static_cast<std::uint8_t>(4 * x), 90, 200, 255});
  }
  writePng((dir / "still_0001.png").string(), still);
  writeText(dir / "video.mp4", "not decoded by these tests");
  return dir;
}

TEST(Report, EscapesHtml) {
  EXPECT_EQ(escapeHtml("a<b>&\"c'd"), "a&lt;b&gt;&amp;&quot;c&#39;d");
  EXPECT_EQ(escapeHtml("plain"), "plain");
}

TEST(Report, HtmlHasTablesReferencesAndEscapedText) {
  const fs::path dir = writeRun("html");
  const std::vector<PlotFile> plots = {{dir / "plot_01_wave probes.png", "Wave <probes>"}};
  const fs::path path = writeReportHtml(dir, plots);
  EXPECT_EQ(path, dir / "report.html");
  EXPECT_FALSE(fs::exists(dir / "report.html.tmp"));
  const std::string html = readText(path);

  EXPECT_NE(html.find("<title>Moonpool run: deck &lt;&amp;&gt; &quot;lift&quot;</title>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"status stopped\">stopped</span>"), std::string::npos);
  EXPECT_NE(html.find("wire &lt;main_wire&gt; went slack"), std::string::npos);
  // the first screen: operation, sea state, verdicts with the governing values, key events
  EXPECT_NE(html.find("<h1 id=\"operation\">box lifted off a deck &lt;quickly&gt;</h1>"), std::string::npos);
  EXPECT_NE(html.find("waves: JONSWAP Hs 1.5 m, Tp 8 s, towards 90 deg"), std::string::npos);
  EXPECT_NE(html.find("current: 0.5 m/s, towards 45 deg"), std::string::npos);
  EXPECT_NE(html.find("Criteria met: 1 of 3 (2 not met)"), std::string::npos);
  EXPECT_NE(html.find("<tr data-criterion=\"min_clearance\"><td>min_clearance</td><td class=\"not-met\">not met</td>"
                      "<td class=\"governing\">min clearance.box.deck 0.2 m at t = 6.50 s; limit &gt;= 0.5 m</td>"),
            std::string::npos);
  EXPECT_NE(html.find("max main_wire.tension 110 kN at t = 10.00 s; limit &lt;= 200 kN"), std::string::npos);
  EXPECT_NE(html.find("2 contact_start events (allowed 0), the first at t = 2.50 s"), std::string::npos);
  EXPECT_NE(html.find("<li data-key-event=\"first_impact\"><b>first impact</b> <span class=\"t\">t = 2.50 s</span> "
                      "contact_start box.deck (2 in all)</li>"),
            std::string::npos);
  EXPECT_LT(html.find("id=\"overview\""), html.find("id=\"criteria\""));
  // the extra section as a subjects x keys table
  EXPECT_NE(html.find("<h2>splash_zone</h2>"), std::string::npos);
  EXPECT_NE(html.find("<th>max_slamming_force_N</th>"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>box</th><td>1234.5</td><td>99</td></tr>"), std::string::npos);
  // events: markup in the detail is text, extra figures are listed
  EXPECT_NE(html.find("<table class=\"events\">"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt; &amp; more"), std::string::npos);
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_NE(html.find("peak_force_N = 12345.5"), std::string::npos);
  // statistics: one row per channel, null (non-finite) shown as n/a
  EXPECT_NE(html.find("<table class=\"statistics\">"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>probe.elevation</th><td>m</td><td>-1</td><td>3.75</td><td>1</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>110000</td><td>10</td><td>n/a</td><td>2900</td><td>201</td>"), std::string::npos);
  // plots (percent-encoded relative src), still, video
  EXPECT_NE(html.find("<img src=\"plot_01_wave%20probes.png\" alt=\"Wave &lt;probes&gt;\">"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"still_0001.png\""), std::string::npos);
  EXPECT_NE(html.find("<video controls src=\"video.mp4\"></video>"), std::string::npos);
  // offline: nothing fetched from elsewhere
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find("//"), std::string::npos);
  EXPECT_EQ(count(html, "<script>"), 1u);  // only the page's own check script

  // the same inputs give the same bytes
  writeReportHtml(dir, plots);
  EXPECT_EQ(readText(path), html);
  fs::remove_all(dir);
}

TEST(Report, LeavesOutMissingMediaAndSaysWhyPlotsAreMissing) {
  const fs::path dir = writeRun("nomedia");
  fs::remove(dir / "video.mp4");
  fs::remove(dir / "still_0001.png");
  PlotsDef def;
  def.program = "moonpool-no-such-gnuplot";
  const ReportResult r = writeReport(dir, def);
  EXPECT_TRUE(r.plots.empty());
  EXPECT_NE(r.plot_error.find("moonpool-no-such-gnuplot"), std::string::npos) << r.plot_error;
  const std::string html = readText(r.path);
  EXPECT_EQ(html.find("<video"), std::string::npos);
  EXPECT_EQ(html.find("still_"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("No plots: "), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, MissingSummaryIsAnError) {
  const fs::path dir = scratchDir("nosummary");
  EXPECT_THROW(writeReportHtml(dir, {}), ReportError);
  writeText(dir / "summary.json", "{ not json");
  EXPECT_THROW(writeReportHtml(dir, {}), ReportError);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

// --- reading the page as Chromium rendered it --------------------------------------------------

std::string decodeEntities(std::string s) {
  const std::vector<std::pair<std::string, std::string>> entities = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&nbsp;", " "}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

// the text of a piece of markup: tags dropped, entities decoded, white space collapsed
std::string textOf(const std::string& html) {
  std::string out;
  bool in_tag = false;
  for (const char c : html) {
    if (c == '<') in_tag = true;
    else if (c == '>') in_tag = false;
    else if (!in_tag) out += c;
  }
  out = decodeEntities(out);
  std::string collapsed;
  for (const char c : out) {
    const bool space = c == ' ' || c == '\n' || c == '\t';
    if (space && (collapsed.empty() || collapsed.back() == ' ')) continue;
    collapsed += space ? ' ' : c;
  }
  while (!collapsed.empty() && collapsed.back() == ' ') collapsed.pop_back();
  return collapsed;
}

// the element that carries `attribute` (e.g. id="verdict"), from its start tag to its end tag
std::string element(const std::string& dom, const std::string& attribute, std::size_t from = 0) {
  const std::size_t at = dom.find(attribute, from);
  if (at == std::string::npos) return {};
  const std::size_t open = dom.rfind('<', at);
  std::size_t name_end = open + 1;
  while (name_end < dom.size() && std::isalnum(static_cast<unsigned char>(dom[name_end]))) ++name_end;
  const std::string tag = dom.substr(open + 1, name_end - open - 1);
  int depth = 0;
  for (std::size_t i = open; i < dom.size(); ++i) {
    if (dom.compare(i, tag.size() + 1, "<" + tag) == 0 && !std::isalnum(static_cast<unsigned char>(dom[i + tag.size() + 1]))) ++depth;
    if (dom.compare(i, tag.size() + 3, "</" + tag + ">") == 0 && --depth == 0) return dom.substr(open, i + tag.size() + 3 - open);
  }
  return {};
}

std::string attributeOf(const std::string& start_tag, const std::string& name) {
  const std::size_t at = start_tag.find(" " + name + "=\"");
  if (at == std::string::npos) return {};
  const std::size_t begin = at + name.size() + 3;
  return decodeEntities(start_tag.substr(begin, start_tag.find('"', begin) - begin));
}

struct Row {
  std::string start_tag;           // <tr ...>
  std::vector<std::string> cells;  // the text of each th and td
};

// the rows of a table's body
std::vector<Row> bodyRows(const std::string& table) {
  std::vector<Row> rows;
  const std::string body = element(table, "<tbody");
  for (std::size_t at = body.find("<tr"); at != std::string::npos; at = body.find("<tr", at + 1)) {
    const std::string tr = element(body, "<tr", at);
    Row r;
    r.start_tag = tr.substr(0, tr.find('>') + 1);
    for (std::size_t c = tr.find("<t", 3); c != std::string::npos; c = tr.find("<t", c + 1)) {
      if (tr.compare(c, 3, "<th") != 0 && tr.compare(c, 3, "<td") != 0) continue;
      r.cells.push_back(textOf(element(tr, tr.substr(c, 3), c)));
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

// a shown quantity ("110 kN", "0.2 m", "5 deg") back in the summary's SI unit
double siValue(const std::string& text) {
  std::istringstream in(text);
  double v = NAN;
  std::string unit;
  in >> v >> unit;
  if (unit == "kN") return v * 1e3;
  if (unit == "MN") return v * 1e6;
  if (unit == "deg") return v * std::numbers::pi / 180.0;
  return v;
}

// the number that follows `before` in text
double numberAfter(const std::string& text, const std::string& before) {
  const std::size_t at = text.find(before);
  return at == std::string::npos ? NAN : std::strtod(text.c_str() + at + before.size(), nullptr);
}

// a summary value as the page must show it (6 significant digits, null as n/a)
void expectShows(const std::string& shown, const nlohmann::json& v, const std::string& what) {
  if (v.is_null()) {
    EXPECT_EQ(shown, "n/a") << what;
  } else if (v.is_number()) {
    const double x = v.get<double>();
    // 6 significant digits on the page: relative 5e-6 of the value
    EXPECT_NEAR(std::strtod(shown.c_str(), nullptr), x, 5e-6 * std::abs(x) + 1e-300) << what << ": " << shown;
  } else if (v.is_string()) {
    EXPECT_EQ(shown, v.get<std::string>()) << what;
  }
}

// load a page in headless Chromium (fresh profile, no network services) and return its DOM
// after the page's scripts and images have had 5 s of virtual time
std::string dumpDom(const fs::path& page, const fs::path& profile) {
  const ProgramResult r = runProgram(
      {"timeout", "-k", "5", "30", "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
       "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync",
       "--user-data-dir=" + profile.string(), "--virtual-time-budget=5000", "--dump-dom",
       "file://" + fs::absolute(page).string()});
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  return r.stdout_text;
}

TEST(Report, LoadsInHeadlessChromiumWithImagesAndWithoutScriptErrors) {
  if (!haveProgram({"chromium", "--version"}))
    GTEST_SKIP() << "chromium not installed (Debian package chromium)";
  const fs::path dir = writeRun("chromium");
  const ReportResult r = writeReport(dir);
  // with gnuplot there are two plots: the wave probe and the wire tension
  if (haveProgram({"gnuplot", "--version"})) {
    EXPECT_EQ(r.plots.size(), 2u) << r.plot_error;
  }
  const std::size_t images = r.plots.size() + 1;  // the plots and one still
  char profile_name[] = "/tmp/moonpool_report_chromium_XXXXXX";
  ASSERT_NE(mkdtemp(profile_name), nullptr);
  const fs::path profile = profile_name;

  const auto start = std::chrono::steady_clock::now();
  const std::string dom = dumpDom(r.path, profile);
  EXPECT_NE(dom.find("data-js-errors=\"0\""), std::string::npos) << dom.substr(0, 600);
  EXPECT_NE(dom.find("data-images-loaded=\"true\""), std::string::npos) << dom.substr(0, 2000);
  EXPECT_NE(dom.find("data-images-ok=\"" + std::to_string(images) + "/" + std::to_string(images) + "\""),
            std::string::npos);
  EXPECT_NE(dom.find("<table class=\"events\">"), std::string::npos);
  EXPECT_NE(dom.find("<table class=\"statistics\">"), std::string::npos);
  EXPECT_NE(dom.find("<video controls=\"\" src=\"video.mp4\">"), std::string::npos);

  // the checks can fail: a page with a broken image and a failing script reports both
  std::string broken = readText(r.path);
  const std::size_t body = broken.find("<body>");
  ASSERT_NE(body, std::string::npos);
  broken.insert(body + 6, "<img src=\"no_such_image.png\" alt=\"missing\"><script>noSuchFunction();</script>\n");
  writeText(dir / "broken.html", broken);
  const std::string broken_dom = dumpDom(dir / "broken.html", profile);
  EXPECT_NE(broken_dom.find("data-js-errors=\"1\""), std::string::npos) << broken_dom.substr(0, 600);
  EXPECT_NE(broken_dom.find("data-images-loaded=\"false\""), std::string::npos);
  EXPECT_NE(broken_dom.find("data-images-ok=\"" + std::to_string(images) + "/" + std::to_string(images + 1) + "\""),
            std::string::npos);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("two headless chromium loads: %.1f s\n", seconds);
  fs::remove_all(profile);
  fs::remove_all(dir);
}

// What the planner reads, as Chromium renders it, against summary.json: every criterion's
// verdict and governing value, the key events, the event count and every event, the run table
// and the channel statistics.
TEST(Report, PageShowsWhatTheSummarySays) {
  if (!haveProgram({"chromium", "--version"}))
    GTEST_SKIP() << "chromium not installed (Debian package chromium)";
  const fs::path dir = writeRun("content");
  const fs::path page = writeReportHtml(dir, {});
  const nlohmann::json summary = nlohmann::json::parse(readText(dir / "summary.json"));
  char profile_name[] = "/tmp/moonpool_report_chromium_XXXXXX";
  ASSERT_NE(mkdtemp(profile_name), nullptr);
  const std::string dom = dumpDom(page, profile_name);
  fs::remove_all(profile_name);
  ASSERT_NE(dom.find("data-js-errors=\"0\""), std::string::npos) << dom.substr(0, 600);

  // the operation and the sea state
  EXPECT_EQ(textOf(element(dom, "id=\"operation\"")), summary["scene"]["description"].get<std::string>());
  const std::string sea = textOf(element(dom, "id=\"sea-state\""));
  EXPECT_DOUBLE_EQ(numberAfter(sea, "Hs "), summary["sea_state"]["waves"]["hs_m"].get<double>()) << sea;
  EXPECT_DOUBLE_EQ(numberAfter(sea, "Tp "), summary["sea_state"]["waves"]["tp_s"].get<double>()) << sea;

  // the verdicts: the headline count and one row per criterion with its verdict and worst value
  const nlohmann::json& criteria = summary["criteria"];
  int met = 0;
  for (const auto& [name, c] : criteria.items()) met += c["met"] == "yes";
  const std::string verdict = element(dom, "id=\"verdict\"");
  EXPECT_EQ(attributeOf(verdict, "data-met"), std::to_string(met));
  EXPECT_EQ(attributeOf(verdict, "data-total"), std::to_string(criteria.size()));
  EXPECT_NE(textOf(verdict).find("Criteria met: " + std::to_string(met) + " of " + std::to_string(criteria.size())),
            std::string::npos) << textOf(verdict);
  const std::vector<Row> rows = bodyRows(element(dom, "id=\"criteria-overview\""));
  ASSERT_EQ(rows.size(), criteria.size());
  for (const Row& r : rows) {
    const std::string name = attributeOf(r.start_tag, "data-criterion");
    ASSERT_TRUE(criteria.contains(name)) << name;
    const nlohmann::json& c = criteria[name];
    ASSERT_EQ(r.cells.size(), 3u);
    EXPECT_EQ(r.cells[0], name);
    EXPECT_EQ(r.cells[1], c["met"] == "yes" ? "met" : "not met") << name;
    const std::string& governing = r.cells[2];
    const double worst = c["worst_value"].get<double>();
    if (c["kind"] == "no_event") {
      EXPECT_EQ(std::strtod(governing.c_str(), nullptr), worst) << governing;
    } else {
      // shown with 4 significant digits: relative 5e-4
      const std::string shown = governing.substr(governing.find(c["target"].get<std::string>()) + c["target"].get<std::string>().size());
      EXPECT_NEAR(siValue(shown), worst, 5e-4 * std::abs(worst)) << governing;
    }
    // the time to the shown 0.01 s
    EXPECT_NEAR(numberAfter(governing, "t = "), c["t_worst"].get<double>(), 0.005) << governing;
  }

  // the key events and the event count
  const nlohmann::json& events = summary["events"];
  const auto firstOf = [&](const std::string& type, double after) {
    for (const auto& e : events)
      if (e["type"] == type && e["t"].get<double>() > after) return e["t"].get<double>();
    return std::numeric_limits<double>::quiet_NaN();
  };
  const double lift_off = firstOf("lift_off", -1.0);
  const auto keyEventTime = [&](const std::string& id) {
    return numberAfter(textOf(element(dom, "data-key-event=\"" + id + "\"")), "t = ");
  };
  EXPECT_NEAR(keyEventTime("lift_off"), lift_off, 0.005);
  EXPECT_NEAR(keyEventTime("first_impact"), firstOf("contact_start", lift_off), 0.005);
  EXPECT_NEAR(keyEventTime("slack"), firstOf("slack", -1.0), 0.005);
  EXPECT_EQ(textOf(element(dom, "class=\"count\"")), std::to_string(events.size()));
  const std::vector<Row> event_rows = bodyRows(element(dom, "class=\"events\""));
  ASSERT_EQ(event_rows.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    expectShows(event_rows[i].cells[0], events[i]["t"], "event " + std::to_string(i) + " t");
    EXPECT_EQ(event_rows[i].cells[1], events[i]["type"].get<std::string>());
    EXPECT_EQ(event_rows[i].cells[2], events[i]["subject"].get<std::string>());
  }

  // the run table: every row it shows is the summary's value under its key
  const std::vector<Row> run_rows = bodyRows(element(dom, "class=\"summary\""));
  std::size_t checked = 0;
  for (const Row& r : run_rows) {
    std::string key = attributeOf(r.start_tag, "data-key");
    nlohmann::json v = summary;
    for (std::size_t dot; (dot = key.find('.')) != std::string::npos; key = key.substr(dot + 1)) v = v[key.substr(0, dot)];
    ASSERT_TRUE(v.contains(key)) << attributeOf(r.start_tag, "data-key");
    expectShows(r.cells[1], v[key], attributeOf(r.start_tag, "data-key"));
    ++checked;
  }
  EXPECT_GE(checked, 12u);  // scene (4), seed, dt, duration, output interval, simulated time, steps, status, reason, performance

  // the statistics: min, t_min, max, t_max, mean, std, samples of every channel
  const std::vector<Row> stats = bodyRows(element(dom, "class=\"statistics\""));
  ASSERT_EQ(stats.size(), summary["channels"].size());
  for (const Row& r : stats) {
    const nlohmann::json& c = summary["channels"][r.cells[0]];
    EXPECT_EQ(r.cells[1], c["unit"].get<std::string>());
    const char* keys[] = {"min", "t_min", "max", "t_max", "mean", "std", "samples"};
    for (std::size_t k = 0; k < std::size(keys); ++k) expectShows(r.cells[2 + k], c[keys[k]], r.cells[0] + " " + keys[k]);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace moonpool::render
