#include "render/plots.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>

#include "render/image.hpp"
#include "render/video_writer.hpp"

namespace moonpool::render {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = std::numbers::pi;

fs::path scratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("moonpool_plots_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool haveGnuplot() {
  try {
    return runProgram({"gnuplot", "--version"}).exit_code == 0;
  } catch (const VideoError&) {
    return false;
  }
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// the probe's wave: unit amplitude, 5 s period, phase 0.3 rad, so that in 0..10 s it crosses
// zero at t = 2.5 k - 0.239 s: 4 times inside the range
double elevation(double t) { return std::sin(2.0 * kPi * t / 5.0 + 0.3); }

// a small run: 10 s at 0.02 s with one body, a wire, slamming, buoyancy rate and a probe;
// y, attitude and contact stay zero (left out); events at 2 s, 6 s (twice), 9 s, 50 s
fs::path writeRun(const std::string& name) {
  const fs::path dir = scratchDir(name);
  std::string csv =
      "t,box.x,box.y,box.z,box.roll,box.pitch,box.yaw,box.vz,box.contact.fz,main_wire.tension,"
      "box.slamming.fz,box.buoyancy_rate,probe.elevation\n";
  char line[512];
  for (int i = 0; i <= 500; ++i) {
    const double t = 0.02 * i;
    const double tension = 1e5 + 1e4 * std::sin(t);
    const double slam = (t > 4.0 && t < 4.5) ? 2e4 : 0.0;
    std::snprintf(line, sizeof line, "%.12g,%.17g,0,%.17g,0,0,0,%.17g,0,%s,%.17g,%.17g,%.17g\n", t, 0.1 * t,
                  -2.0 + 0.5 * std::sin(t), 0.5 * std::cos(t), i == 100 ? "nan" : std::to_string(tension).c_str(),
                  slam, 300.0 * std::cos(t), elevation(t));
    csv += line;
  }
  writeText(dir / "timeseries.csv", csv);
  writeText(dir / "summary.json", R"({
  "scene": {"name": "plots test", "file": "x.yaml", "sha256": "0"},
  "status": "completed",
  "channels": {
    "box.x": {"unit": "m"}, "box.y": {"unit": "m"}, "box.z": {"unit": "m"},
    "box.roll": {"unit": "rad"}, "box.pitch": {"unit": "rad"}, "box.yaw": {"unit": "rad"},
    "box.vz": {"unit": "m/s"}, "box.contact.fz": {"unit": "N"}, "main_wire.tension": {"unit": "N"},
    "box.slamming.fz": {"unit": "N"}, "box.buoyancy_rate": {"unit": "N/s"}, "probe.elevation": {"unit": "m"}
  },
  "events": [
    {"t": 2.0, "type": "lift_off", "subject": "box", "detail": "it's off"},
    {"t": 6.0, "type": "contact_start", "subject": "box", "detail": "a"},
    {"t": 6.0, "type": "slack", "subject": "main_wire", "detail": "b"},
    {"t": 9.0, "type": "stopped", "subject": "", "detail": "c"},
    {"t": 50.0, "type": "late", "subject": "box", "detail": "outside the series"}
  ]
})");
  return dir;
}

struct PngHeader {
  bool signature_ok = false;
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, colour_type = -1;
};

// the PNG signature and the IHDR chunk, which must come first
PngHeader readPngHeader(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[29] = {};
  in.read(reinterpret_cast<char*>(b), sizeof b);
  PngHeader h;
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto be32 = [&b](int at) {
    return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) | (std::uint32_t(b[at + 2]) << 8) |
           std::uint32_t(b[at + 3]);
  };
  h.signature_ok = in.gcount() == 29 && std::equal(sig, sig + 8, b) && be32(8) == 13 && b[12] == 'I' &&
                   b[13] == 'H' && b[14] == 'D' && b[15] == 'R';
  h.width = be32(16);
  h.height = be32(20);
  h.bit_depth = b[24];
  h.colour_type = b[25];
  return h;
}

// within a small distance of an RGB colour: antialiased edges blend towards the background, the
// line cores keep the colour
bool near(const Rgba8& p, int r, int g, int b) {
  return std::abs(p.r - r) + std::abs(p.g - g) + std::abs(p.b - b) <= 40;
}

const PlotFile& findPlot(const std::vector<PlotFile>& plots, const std::string& title) {
  for (const PlotFile& p : plots) {
    if (p.title == title) return p;
  }
  ADD_FAILURE() << "no plot titled " << title;
  return plots.front();
}

TEST(Plots, ReadsTimeSeriesWithNanAndACutLastLine) {
  const fs::path dir = scratchDir("read");
  writeText(dir / "timeseries.csv", "t,a.z,b.tension\n0,1.5,nan\n0.5,-2,3e4\n1,7,8");
  const TimeSeries s = readTimeSeries(dir / "timeseries.csv");
  ASSERT_EQ(s.names, (std::vector<std::string>{"a.z", "b.tension"}));
  // the cut last line "1,7,8" has all its fields but no newline: it is still a full row
  ASSERT_EQ(s.t.size(), 3u);
  EXPECT_EQ(s.values[0][1], -2.0);
  EXPECT_TRUE(std::isnan(s.values[1][0]));
  EXPECT_EQ(s.values[1][1], 3e4);

  writeText(dir / "timeseries.csv", "t,a.z,b.tension\n0,1.5,nan\n0.5,-2,3e4\n1,7");
  EXPECT_EQ(readTimeSeries(dir / "timeseries.csv").t.size(), 2u);  // a row cut short is dropped

  writeText(dir / "timeseries.csv", "t,a.z\n0,1\n0.5,x\n1,2\n");
  try {
    readTimeSeries(dir / "timeseries.csv");
    FAIL() << "a malformed line must throw";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("timeseries.csv:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readTimeSeries(dir / "missing.csv"), PlotError);
  fs::remove_all(dir);
}

TEST(Plots, PlanHasOneQuantityPerPanelLeavesOutConstantChannelsAndKeepsColours) {
  const fs::path dir = writeRun("plan");
  TimeSeries s = readTimeSeries(dir / "timeseries.csv");
  std::map<std::string, std::string> units = {
      {"box.x", "m"},         {"box.y", "m"},         {"box.z", "m"},   {"box.roll", "rad"},
      {"box.pitch", "rad"},   {"box.yaw", "rad"},     {"box.vz", "m/s"}, {"box.contact.fz", "N"},
      {"main_wire.tension", "N"}, {"box.slamming.fz", "N"}, {"box.buoyancy_rate", "N/s"},
      {"probe.elevation", "m"}};
  std::vector<PlotSpec> plan = planPlots(s, units);
  std::vector<std::string> stems, labels;
  for (const PlotSpec& p : plan) {
    stems.push_back(p.stem);
    labels.push_back(p.y_label);
  }
  // y and the attitude stay zero: left out; slamming [N] and buoyancy rate [N/s] are two panels of one plot
  EXPECT_EQ(stems, (std::vector<std::string>{"box_motion", "box_motion", "tensions", "slamming_buoyancy",
                                             "slamming_buoyancy", "wave_probes"}));
  EXPECT_EQ(labels, (std::vector<std::string>{"surge x [m]", "heave z [m]", "tension [N]", "slamming force z [N]",
                                              "buoyancy rate [N/s]", "surface elevation [m]"}));
  ASSERT_EQ(plan.size(), 6u);
  EXPECT_EQ(plan[0].columns, (std::vector<std::size_t>{0}));
  EXPECT_EQ(plan[0].title, "box: motion");
  // one colour per subject in every plot: the box's panels share one, the wire and the probe have their own
  for (const std::size_t i : {0, 1, 3, 4}) {
    ASSERT_EQ(plan[i].colours.size(), 1u);
    EXPECT_EQ(plan[i].colours[0], plan[0].colours[0]);
    EXPECT_EQ(plan[i].keys[0], "box");
  }
  EXPECT_NE(plan[2].colours[0], plan[0].colours[0]);
  EXPECT_NE(plan[5].colours[0], plan[0].colours[0]);
  EXPECT_NE(plan[5].colours[0], plan[2].colours[0]);

  // a rolling body gets its roll panel, in degrees; a constant roll is still left out
  for (double& v : s.values[3]) v = 0.1;
  EXPECT_EQ(planPlots(s, units).size(), 6u);
  for (std::size_t r = 0; r < s.t.size(); ++r) s.values[3][r] = 0.1 * std::sin(s.t[r]);
  plan = planPlots(s, units);
  ASSERT_GE(plan.size(), 3u);
  EXPECT_EQ(plan[2].stem, "box_motion");
  EXPECT_EQ(plan[2].y_label, "roll [deg]");
  EXPECT_NEAR(plan[2].scale, 180.0 / kPi, 1e-12);  // only round-off of 180/pi
  fs::remove_all(dir);
}

TEST(Plots, CouplingsGetAPlotPerMatingArmGroupAndBumper) {
  TimeSeries s;
  s.names = {"LAS1.force", "LAS1.vertical_force", "LAS1.lateral_force", "LAS1.compression",
             "LAS2.force", "LAS2.vertical_force", "LAS2.lateral_force", "LAS2.compression",
             "bumpers_lower.force", "bumpers_lower.compression", "DC1.force", "DC1.radial_offset",
             "DC1.axial_position", "DC1.engaged", "flange.surge", "flange.sway", "flange.heave",
             "flange.heave_velocity", "flange.contact_force", "flange.in_contact",
             "contact.a.b.force", "contact.a.b.fx", "contact.c.d.force", "clearance.a.b"};
  s.t = {0.0, 1.0, 2.0};
  for (std::size_t c = 0; c < s.names.size(); ++c) s.values.push_back({0.0, 1.0 + c, 0.5});
  s.values[22] = {0.0, 0.0, 0.0};  // contact.c.d.force stays zero
  std::map<std::string, std::string> units;
  for (const std::string& n : s.names) units[n] = "N";
  const std::vector<PlotSpec> plan = planPlots(s, units);
  std::vector<std::string> stems;
  for (const PlotSpec& p : plan)
    if (stems.empty() || stems.back() != p.stem) stems.push_back(p.stem);
  EXPECT_EQ(stems, (std::vector<std::string>{"contact", "mating_flange", "lifting_arms", "docking_cones",
                                             "bumper_bumpers_lower"}));
  for (const PlotSpec& p : plan) {
    if (p.stem == "contact") {
      // the normal force of the pairs that touched, not their components, and the clearance in the pair's colour
      EXPECT_EQ(p.keys, (std::vector<std::string>{"a.b"}));
    }
    if (p.stem == "lifting_arms") {
      EXPECT_EQ(p.keys, (std::vector<std::string>{"LAS1", "LAS2"}));
      EXPECT_EQ(p.event_subjects, (std::vector<std::string>{"LAS1", "LAS2"}));
    }
  }
  EXPECT_EQ(plan[0].colours, plan[1].colours);  // contact force and clearance of a.b
}

TEST(Plots, WritesValidPngsAndRemovesTemporaryFiles) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot not installed (Debian package gnuplot-nox)";
  const fs::path dir = writeRun("write");
  PlotsDef def;
  def.width = 900;
  def.height = 400;
  const std::vector<PlotFile> plots = writePlots(dir, def);
  ASSERT_EQ(plots.size(), 4u);
  EXPECT_EQ(plots[0].path, fs::absolute(dir) / "plot_01_box_motion.png");
  EXPECT_EQ(plots[3].title, "Wave probes");
  // the lane of 4 event types (lift_off, contact_start, slack, stopped) is 30 + 4 x 16 px high
  const std::uint32_t lane = 30 + 4 * 16;
  const std::vector<std::uint32_t> heights = {400 + 200 + lane, 400 + lane, 400 + 200 + lane, 400 + lane};
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const PlotFile& p = plots[i];
    ASSERT_TRUE(fs::exists(p.path)) << p.path;
    const PngHeader h = readPngHeader(p.path);
    EXPECT_TRUE(h.signature_ok) << p.path;
    EXPECT_EQ(h.width, 900u);
    EXPECT_EQ(h.height, heights[i]) << p.path;
    EXPECT_EQ(h.bit_depth, 8);
    // a plot with axes, curves and text compresses to more than a few kilobytes
    EXPECT_GT(fs::file_size(p.path), 5000u) << p.path;
  }
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".moonpool_plots_"), std::string::npos) << e.path();
  }
  fs::remove_all(dir);
}

int hexByte(const std::string& colour, int at) { return std::stoi(colour.substr(at, 2), nullptr, 16); }

TEST(Plots, SineCurveInItsPanelAndEventMarkersInTheirLane) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot not installed (Debian package gnuplot-nox)";
  const fs::path dir = writeRun("sine");
  const std::vector<PlotFile> plots = writePlots(dir);
  const Image img = readPng(findPlot(plots, "Wave probes").path.string());
  // one panel under a lane of 4 event types
  const int lane = 30 + 4 * 16;
  ASSERT_EQ(img.width, 1200);
  ASSERT_EQ(img.height, 480 + lane);
  // the plot area ends at 0.80 of the width; the key with its sample line lies beyond
  const int x_end = static_cast<int>(0.80 * img.width);

  // the curve in the probe's colour, as planned: mean row per column
  const std::vector<PlotSpec> plan =
      planPlots(readTimeSeries(dir / "timeseries.csv"), {{"probe.elevation", "m"}, {"box.x", "m"}});
  const std::string colour = plan.back().colours.at(0);
  const int r = hexByte(colour, 1), g = hexByte(colour, 3), b = hexByte(colour, 5);
  std::vector<double> mean_row(x_end, -1.0);
  int top = img.height, bottom = -1, left = img.width, right = -1;
  for (int x = 0; x < x_end; ++x) {
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < img.height; ++y) {
      if (!near(img.pixel(x, y), r, g, b)) continue;
      sum += y;
      ++n;
      top = std::min(top, y);
      bottom = std::max(bottom, y);
      left = std::min(left, x);
      right = std::max(right, x);
    }
    if (n > 0) mean_row[x] = sum / n;
  }
  // autoscaled to the wave's range, the curve spans most of the panel, below the lane
  EXPECT_GT(right - left, 0.6 * img.width);
  EXPECT_GT(bottom - top, 0.5 * (img.height - lane));
  EXPECT_GT(top, 34 + lane);
  // crossings of the mid row: the 4 zero crossings of the wave inside 0..10 s
  const double mid = 0.5 * (top + bottom);
  int crossings = 0, last_side = 0;
  for (int x = 0; x < x_end; ++x) {
    if (mean_row[x] < 0.0) continue;
    const int side = mean_row[x] < mid ? 1 : -1;
    if (last_side != 0 && side != last_side) ++crossings;
    last_side = side;
  }
  EXPECT_EQ(crossings, 4);

  // event markers (#d62728): all inside the lane, none over the panel
  struct Mark {
    double x = 0.0, y = 0.0;
    int n = 0;
  };
  std::vector<Mark> marks;  // clusters of red pixels
  int red_below_lane = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < x_end; ++x) {
      if (!near(img.pixel(x, y), 0xd6, 0x27, 0x28)) continue;
      if (y > 34 + lane) {
        ++red_below_lane;
        continue;
      }
      auto it = std::find_if(marks.begin(), marks.end(), [&](const Mark& m) {
        return std::abs(m.x / m.n - x) < 8.0 && std::abs(m.y / m.n - y) < 8.0;
      });
      if (it == marks.end()) it = marks.insert(marks.end(), Mark{});
      it->x += x;
      it->y += y;
      ++it->n;
    }
  }
  EXPECT_EQ(red_below_lane, 0);
  // events at 2 s (lift_off), 6 s (contact_start and slack, two rows) and 9 s (stopped); 50 s is outside the series
  ASSERT_EQ(marks.size(), 4u);
  std::sort(marks.begin(), marks.end(), [](const Mark& a, const Mark& c) { return a.x / a.n < c.x / c.n; });
  const auto mx = [&](int i) { return marks[i].x / marks[i].n; };
  const auto my = [&](int i) { return marks[i].y / marks[i].n; };
  EXPECT_NEAR(mx(1), mx(2), 2.0);  // the two at 6 s, one above the other
  EXPECT_GT(std::abs(my(1) - my(2)), 10.0);
  // rows in order of first occurrence: lift_off at the top, stopped at the bottom
  EXPECT_LT(my(0), std::min(my(1), my(2)));
  EXPECT_GT(my(3), std::max(my(1), my(2)));
  // the axis maps t linearly: from the markers at 2 s and 6 s, the one at 9 s follows
  const double px_per_s = (mx(1) - mx(0)) / 4.0;
  EXPECT_NEAR(mx(3), mx(1) + 3.0 * px_per_s, 2.0);  // 2 px: marker size and antialiasing
  fs::remove_all(dir);
}

TEST(Plots, MissingGnuplotIsAClearError) {
  const fs::path dir = writeRun("nognuplot");
  PlotsDef def;
  def.program = "moonpool-no-such-gnuplot";
  try {
    writePlots(dir, def);
    FAIL() << "a missing program must throw";
  } catch (const PlotError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("moonpool-no-such-gnuplot"), std::string::npos) << text;
    EXPECT_NE(text.find("not found"), std::string::npos) << text;
  }
  // the temporary files are gone also after the failure
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".moonpool_plots_"), std::string::npos) << e.path();
  }
  fs::remove_all(dir);
}

TEST(Plots, MissingSeriesAndBadDefinitionAreErrors) {
  const fs::path dir = scratchDir("empty");
  try {
    writePlots(dir);
    FAIL() << "a run folder without timeseries.csv must throw";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("timeseries.csv"), std::string::npos) << e.what();
  }
  PlotsDef def;
  def.width = 10;
  def.program.clear();
  const std::vector<std::string> problems = def.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("plots.width"), std::string::npos);
  EXPECT_NE(problems[1].find("plots.program"), std::string::npos);
  EXPECT_THROW(writePlots(dir, def), PlotError);
  EXPECT_TRUE(PlotsDef{}.validate().empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace moonpool::render
