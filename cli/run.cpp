#include "cli/run.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <unistd.h>
#include <algorithm>
#include <array>

#include "cli/progress.hpp"
#include "engine/error.hpp"
#include "engine/results.hpp"
#include "scenes/catalog.hpp"
#include "render/report.hpp"
#include "render/run_video.hpp"
#include "scenes/scene.hpp"
#include "scenes/scene_tree.hpp"
#include <fstream>
#include <nlohmann/json.hpp>

namespace moonpool::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop.store(true); }

std::filesystem::path defaultOutDir(const std::string& scene_name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  std::filesystem::path dir = std::filesystem::path("runs") / (scene_name + "-" + stamp);
  // two runs in the same second get distinct folders
  for (int i = 2; std::filesystem::exists(dir); ++i)
    dir = std::filesystem::path("runs") / (scene_name + "-" + stamp + "-" + std::to_string(i));
  return dir;
}

// dt: the internal step the simulation runs at [s]
// the sea state as the report's first screen states it: summary section "sea_state"
std::vector<SummaryItem> seaStateItems(const scene::SceneDef& def) {
  std::vector<SummaryItem> items;
  const auto num = [&](const std::string& subject, const std::string& key, double v) {
    items.push_back({"sea_state", subject, key, v, {}});
  };
  const auto text = [&](const std::string& subject, const std::string& key, const std::string& v) {
    items.push_back({"sea_state", subject, key, 0.0, v});
  };
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  if (def.ocean) {
    const auto& systems = def.ocean->sea.systems;
    for (std::size_t i = 0; i < systems.size(); ++i) {
      const hydro::WaveSystemDef& w = systems[i];
      const std::string subject = i == 0 ? "waves" : i == 1 ? "swell" : "waves_" + std::to_string(i + 1);
      switch (w.kind) {
        case hydro::WaveKind::regular:
          text(subject, "type", "regular");
          num(subject, "height_m", w.height);
          num(subject, "period_s", w.period);
          break;
        case hydro::WaveKind::jonswap:
        case hydro::WaveKind::pierson_moskowitz:
          text(subject, "type", w.kind == hydro::WaveKind::jonswap ? "jonswap" : "pierson_moskowitz");
          num(subject, "hs_m", w.hs);
          num(subject, "tp_s", w.tp);
          break;
        case hydro::WaveKind::table:
          text(subject, "type", "table");
          break;
      }
      num(subject, "heading_deg", w.heading * kDeg);
    }
    if (systems.empty()) text("waves", "type", "still water");
    if (def.ocean->current && def.ocean->current->speed > 0.0) {
      num("current", "speed_m_s", def.ocean->current->speed);
      num("current", "heading_deg", def.ocean->current->direction * kDeg);
    }
    if (!def.ocean->water.deep()) num("water", "depth_m", def.ocean->water.depth);
  }
  if (def.wind && def.wind->speed > 0.0) {
    num("wind", "speed_m_s", def.wind->speed);
    num("wind", "heading_deg", def.wind->direction * kDeg);
  }
  return items;
}

RunInfo runInfo(const scene::SceneDef& def, double dt) {
  return RunInfo{def.name, def.file.string(), def.sha256, def.seed, dt, def.simulation.duration,
                 def.simulation.output_interval, def.statistics_from};
}

// Frames for the video and the replay record: poses, overlay text, contacts, stills.
class FrameMaker {
 public:
  FrameMaker(const Simulation& sim, const RunOutput& out, const render::VideoDef& def,
             const std::vector<render::CraneLook>& cranes)
      : sim_(sim), out_(out), def_(def) {
    // each crane's slew and luff channels, for drawing it where its kinematics put it
    for (const render::CraneLook& c : cranes) {
      std::array<const Channel*, 2> angles{nullptr, nullptr};
      for (const Channel& ch : sim.channels().all()) {
        if (ch.name == c.name + ".slew") angles[0] = &ch;
        if (ch.name == c.name + ".luff") angles[1] = &ch;
      }
      crane_angles_.push_back(angles);
    }
    for (const std::string& name : def.overlay) {
      const Channel* found = nullptr;
      std::vector<std::string> names;
      for (const Channel& c : sim.channels().all()) {
        if (c.name == name) found = &c;
        names.push_back(c.name);
      }
      if (!found) {
        const std::string near = scene::closestMatch(name, names);
        throw Error("video.overlay: no output channel '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      overlay_.push_back(found);
    }
  }
  render::FrameRecord operator()(double t) {
    render::FrameRecord f;
    f.t = t;
    for (int i = 0; i < sim_.world().bodyCount(); ++i) f.X_WB.push_back(render::recordedPose(sim_.world().X_WB(BodyId{i})));
    char buf[160];
    std::snprintf(buf, sizeof buf, "t = %.2f s", t);
    f.labels.push_back(buf);
    for (const Channel* c : overlay_) {
      std::snprintf(buf, sizeof buf, "%s = %.4g %s", c->name.c_str(), c->read(), c->unit.c_str());
      f.labels.push_back(buf);
    }
    // event markers: what happened in the last two simulated seconds
    for (const Event& e : out_.events())
      if (e.t > t - 2.0 && e.t <= t) f.labels.push_back("> " + e.type + " " + e.subject);
    f.lines = sim_.lines();
    for (const auto& angles : crane_angles_)
      if (angles[0] && angles[1]) f.cranes.push_back({angles[0]->read(), angles[1]->read()});
    if (f.cranes.size() != crane_angles_.size()) f.cranes.clear();  // one per crane of the look, or none
    for (const ContactReport& r : sim_.world().contacts())
      if (r.normal_force > 0.0) f.contacts.emplace_back(r.p_W, r.normal_force);
    // stills at the first frame at or after each asked time, and at the first contact
    for (double ts : def_.stills) f.still |= ts <= t && ts > last_t_;
    if (def_.still_at_first_contact && !contact_seen_ && !f.contacts.empty()) f.still = contact_seen_ = true;
    last_t_ = t;
    return f;
  }

 private:
  const Simulation& sim_;
  const RunOutput& out_;
  const render::VideoDef& def_;
  std::vector<const Channel*> overlay_;
  std::vector<std::array<const Channel*, 2>> crane_angles_;  // slew, luff per crane of the look
  double last_t_ = -1e300;
  bool contact_seen_ = false;
};

}  // namespace

int runScene(const RunRequest& req) {
  const TimeSeriesFormat format = parseTimeSeriesFormat(req.timeseries);
  const auto file = scene::resolveScene(req.scene);
  scene::SceneDef def = scene::loadScene(file, req.overrides, req.seed);
  if (req.video) def.video.enabled = true;
  auto sim = scene::buildSimulation(def);
  scene::finalizeScene(*sim, def.channel_references);
  const auto dir = req.out.value_or(defaultOutDir(def.name));
  if (const auto moved = prepareRunFolder(dir); !moved.empty())
    std::fprintf(stderr, "note: %s held an earlier run: moved it to %s\n", dir.c_str(), moved.c_str());
  RunInfo info = runInfo(def, sim->settings().dt);
  info.timeseries = format;
  RunOutput out(dir, info, sim->channels().all());
  out.describeScene(def.description, seaStateItems(def));

  std::unique_ptr<render::RunVideo> video;
  std::unique_ptr<FrameMaker> frames;
  if (def.video.enabled) {
    render::RunLook look = scene::runLook(def);
    frames = std::make_unique<FrameMaker>(*sim, out, def.video, look.cranes);
    video = std::make_unique<render::RunVideo>(def.video, std::move(look), sim->settings().dt, dir, true);
    // what `moonpool render` needs to draw the recorded frames again
    nlohmann::ordered_json replay = {{"scene_file", std::filesystem::absolute(file).string()},
                                     {"overrides", req.overrides},
                                     {"seed", def.seed}};
    std::ofstream(dir / "replay" / "run.json") << replay.dump(2) << "\n";
    const long every = video->frameEvery();
    video->frame((*frames)(0.0));
    sim->addObserver([&, every](double t, std::vector<Event>&) {
      if (sim->steps() % every == 0) video->frame((*frames)(t));
    });
  }

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::fprintf(stderr, "running %s (%s): %.0f s at dt = %g s, seed %llu\n", def.name.c_str(), file.c_str(),
               def.simulation.duration, sim->settings().dt, def.seed);
  Progress progress(def.simulation.duration);
  const RunStatus status = sim->run(&out, [&](double t, double wall) { progress.update(t, wall); }, &g_stop);
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  std::string video_line;
  if (video) {
    const std::string problem = video->finish();
    std::vector<SummaryItem> items = sim->summaryItems(out.events());
    items.push_back({"video", "video.mp4", "frames", static_cast<double>(video->framesWritten()), ""});
    items.push_back({"video", "video.mp4", "status", 0.0, problem.empty() ? "written" : problem});
    out.writeSummary(status, items);
    video_line = problem.empty() ? "  video:       " + (dir / "video.mp4").string() + "\n"
                                 : "  video:       not rendered: " + problem + "\n";
  }

  // plots and report.html from what is on disk; a missing gnuplot costs the plots only
  std::string report_line;
  try {
    const render::ReportResult report = render::writeReport(dir);
    report_line = "  report:      " + report.path.string() + "\n";
    if (!report.plot_error.empty()) report_line += "  plots:       none: " + report.plot_error + "\n";
  } catch (const std::exception& e) {
    report_line = std::string("  report:      not written: ") + e.what() + "\n";
  }

  const double rtf = status.wall_time > 0 ? status.simulated_time / status.wall_time : 0.0;
  std::printf("%s: %s at t = %g s in %.2f s wall (%.1fx real time)\n", def.name.c_str(), status.state.c_str(),
              status.simulated_time, status.wall_time, rtf);
  if (!status.reason.empty()) std::printf("  reason: %s\n", status.reason.c_str());
  std::printf("results: %s\n  time series: %s\n  summary:     %s\n%s%s", dir.c_str(), (dir / timeSeriesFile(format)).c_str(),
              (dir / "summary.json").c_str(), video_line.c_str(), report_line.c_str());
  if (!out.writeError().empty()) {
    std::fprintf(stderr, "error: %s; summary.json says stopped, not completed\n", out.writeError().c_str());
    return 1;
  }
  if (status.state == "completed") return 0;
  return g_stop.load() ? 130 : 2;
}

int renderRun(const RenderRequest& req) {
  const auto run_file = req.run_dir / "replay" / "run.json";
  std::ifstream in(run_file);
  if (!in) throw Error(run_file.string() + ": not found: render needs a run made with video on (--video)");
  nlohmann::json run;
  try {
    run = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw Error(run_file.string() + ": unreadable: " + e.what());
  }
  scene::SceneDef def = scene::loadScene(run.at("scene_file").get<std::string>(),
                                         run.at("overrides").get<std::vector<std::string>>(),
                                         run.at("seed").get<unsigned long long>());
  if (!req.camera.empty()) {
    def.video.camera = req.camera;
    if (const auto p = def.video.problems(); !p.empty()) throw Error("--camera: " + p.front());
  }
  std::vector<render::FrameRecord> all = render::readFrames(req.run_dir);
  if (all.empty()) throw Error(req.run_dir.string() + ": the run recorded no frames");
  const std::string name = "replay_" + (def.video.camera.empty() ? std::string("default") : def.video.camera);
  render::RunVideo video(def.video, scene::runLook(def), def.simulation.dt, req.run_dir / name, false);
  int n = 0;
  for (const render::FrameRecord& f : all) {
    if ((req.from && f.t < *req.from) || (req.to && f.t > *req.to)) continue;
    video.frame(f);
    ++n;
  }
  const std::string problem = video.finish();
  if (!problem.empty()) throw Error("render: " + problem);
  std::printf("rendered %d frames: %s\n", n, (req.run_dir / name / "video.mp4").c_str());
  return 0;
}

int checkScene(const std::string& arg, const std::vector<std::string>& overrides) {
  const auto file = scene::resolveScene(arg);
  const scene::SceneDef def = scene::loadScene(file, overrides);
  // building the simulation runs the remaining checks (meshes, body definitions)
  auto sim = scene::buildSimulation(def);
  scene::finalizeScene(*sim, def.channel_references);
  std::printf("%s: valid. %zu bodies, %.0f s at dt = %g s, %zu output channels every %g s\n", file.c_str(),
              def.bodies.size(), def.simulation.duration, sim->settings().dt, sim->channels().all().size(),
              def.simulation.output_interval);
  return 0;
}

int listScenes() {
  for (const scene::CatalogEntry& c : scene::builtinScenes())
    std::printf("%-24s %s%s\n", c.name.c_str(), c.description.c_str(),
                c.name == scene::kDefaultScene ? " [default: moonpool demo]" : "");
  return 0;
}

}  // namespace moonpool::cli
