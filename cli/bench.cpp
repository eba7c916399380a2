#include "cli/bench.hpp"
#include "cli/study.hpp"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "engine/error.hpp"
#include "engine/results.hpp"
#include "render/run_video.hpp"
#include "hydro/bem/hull_generators.hpp"
#include "hydro/bem/panel_mesh.hpp"
#include "hydro/bem/solver.hpp"
#include "hydro/database_body.hpp"
#include "hydro/state_space.hpp"
#include "hydro/database_file.hpp"
#include "hydro/waves.hpp"
#include "hydro/wetted_surface.hpp"
#include "scenes/catalog.hpp"
#include "scenes/scene.hpp"

namespace moonpool::cli {
namespace {

namespace bem = hydro::bem;

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// a memory line of /proc/self/status ("VmRSS", "VmHWM") [MiB]; -1 when it cannot be read
double procStatusMiB(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;  // in kB
  return -1.0;
}

// lowers the process's peak resident set (VmHWM) to the current one (Linux clear_refs, value 5);
// false when the kernel does not allow it
bool resetPeakMemory() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// what a row is measured against: the target real-time factor on one core (0: none) and the
// figure recorded in docs/performance.md (0: none)
struct RowFigures {
  double target = 0.0;
  double recorded = 0.0;
};

// one benchmark scene run without video, printed as a table row: wall and cpu real-time
// factors (the cpu one is what one core gives, whatever else the machine runs), the peak
// resident set of this row (reset before it), and the cpu figure against its target and the
// recorded one
void benchRow(const std::filesystem::path& file, const std::vector<std::string>& overrides,
              const std::filesystem::path& tmp, const std::string& label = "", RowFigures figures = {}) {
  const bool peak_reset = resetPeakMemory();
  const double cpu0 = processCpuSeconds();
  const scene::SceneDef def = scene::loadScene(file, overrides);
  auto sim = scene::buildSimulation(def);
  sim->finalize();
  RunOutput out(tmp / def.name, RunInfo{def.name, file.string(), def.sha256, def.seed, def.simulation.dt,
                                        def.simulation.duration, def.simulation.output_interval, def.statistics_from},
                sim->channels().all());
  const double cpu1 = processCpuSeconds();
  const RunStatus s = sim->run(&out);
  const double cpu = processCpuSeconds() - cpu1;
  if (s.state != "completed") throw Error(def.name + ": benchmark run " + s.state + ": " + s.reason);
  const double rtf_cpu = s.simulated_time / cpu;
  std::printf("  %-24s %7d %8ld %9.1fs %9.1fs %9.1f %9.1f %9.1f", def.name.c_str(), sim->world().bodyCount(), s.steps,
              cpu1 - cpu0, s.wall_time, s.simulated_time / s.wall_time, rtf_cpu,
              peak_reset ? procStatusMiB("VmHWM") : peakMemoryMiB());
  if (figures.target > 0.0) std::printf("  target %gx (%s)", figures.target, rtf_cpu >= figures.target ? "met" : "not met");
  if (figures.recorded > 0.0) std::printf(", %.2f x the recorded %gx", rtf_cpu / figures.recorded, figures.recorded);
  std::printf("\n");
  if (!label.empty()) std::printf("  %-24s %s\n", "", label.c_str());
  std::fflush(stdout);
}

void tableHeader() {
  std::printf("  %-24s %7s %8s %10s %10s %9s %9s %9s\n", "scene", "bodies", "steps", "start-up", "run wall",
              "RTF wall", "RTF cpu", "peak MiB");
}

void sceneBenchmarks() {
  const auto dir = scene::builtinDir() / "bench";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::printf("scenes (scenes/bench/):\n");
  tableHeader();
  const auto tmp = std::filesystem::temp_directory_path() / ("moonpool-bench-" + std::to_string(::getpid()));
  for (const auto& f : files) benchRow(f, {}, tmp);
  std::filesystem::remove_all(tmp);
}

// the reference operations as a user runs them (the scenes' own seas and settings, video off);
// where a row differs from the scene's defaults its label says how. Targets: issue 14 (one
// core); recorded: the cpu figures of docs/performance.md
void operationBenchmarks() {
  std::printf("operations (built-in scenes, their own seas and defaults, video off; RTF cpu = simulated time\n"
              "over the run's cpu time, start-up apart):\n");
  tableHeader();
  const auto tmp = std::filesystem::temp_directory_path() / ("moonpool-bench-ops-" + std::to_string(::getpid()));
  benchRow(scene::resolveScene("r1_lift_off"), {"video.enabled=false"}, tmp, "", {300.0, 0.0});
  benchRow(scene::resolveScene("r2b_splash_zone"), {"video.enabled=false"}, tmp);
  // R4 in sea state EC2 of seed 002 Table 7 as the r4_table7 study runs it (JONSWAP Hs 1 m,
  // Tp 10 s, the scene's 200 components, wind 5 m/s with NPD gusts, lowering at WS3's 0.05 m/s
  // from 200 s), its first 300 s
  benchRow(scene::resolveScene("r4_turbine_mating"),
           {"video.enabled=false", "simulation.duration=300", "environment.waves.type=jonswap",
            "environment.waves.hs=1", "environment.waves.tp=10", "environment.wind.speed=5",
            "environment.wind.gust=npd", "operation.lower.speed=0.05", "operation.stop.at=520",
            "dynamic_positioning.0.filter.period=10"},
           tmp, "EC2 (Hs 1 m, Tp 10 s, 200 components, wind 5 m/s NPD), WS3 lowering: the first 300 s of 2100 s",
           {200.0, 0.0});
  // R3 in its Table 3 sea (A1: 80 components, NPD gusts, current, two DP systems)
  benchRow(scene::resolveScene("r3_dual_vessel_lift"), {"video.enabled=false", "simulation.duration=300"}, tmp,
           "its Table 3 sea: the first 300 s of 3600 s", {200.0, 0.0});
  std::filesystem::remove_all(tmp);
}

// wave-field cost per component and point, for the elevation alone and for full kinematics
void waveBenchmark() {
  hydro::SeaDef sea;
  hydro::WaveSystemDef w;
  w.hs = 3.0;
  w.tp = 9.0;
  w.spreading = hydro::Spreading::cos2s;
  w.n_directions = 10;
  w.n_components = 20;
  sea.systems.push_back(w);
  hydro::WaterDef water;
  water.depth = 100.0;
  const hydro::WaveField field(sea, water, 1);
  const std::size_t nc = field.components().size(), np = 2000;
  std::vector<Eigen::Vector2d> xy(np);
  std::vector<Eigen::Vector3d> p(np);
  for (std::size_t i = 0; i < np; ++i) {
    xy[i] = Eigen::Vector2d(0.37 * i, 0.11 * i);
    p[i] = Eigen::Vector3d(0.37 * i, 0.11 * i, -0.01 * i);
  }
  std::vector<double> eta(np);
  std::vector<hydro::WavePoint> out(np);
  const int reps = 20;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) field.elevations(field.at(0.1 * r), xy, eta);
  const double t_eta = seconds(t0);
  t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) field.points(field.at(0.1 * r), p, out);
  const double t_kin = seconds(t0);
  const double per = 1e9 / (static_cast<double>(reps) * np * nc);
  std::printf("wave field (%zu components, %zu points):\n", nc, np);
  std::printf("  elevation            %8.1f ns per component and point\n", t_eta * per);
  std::printf("  full kinematics      %8.1f ns per component and point (velocity, acceleration, pressure)\n",
              t_kin * per);
}

void clippingBenchmark() {
  const TriMesh box = makeBox(Eigen::Vector3d(80, 20, 10), 1.44);
  std::printf("wetted-surface clipping (%zu triangles):\n", box.triangles.size());
  for (double z : {-10.0, -2.0, 0.0}) {
    const TriMesh m = transformed(box, makePose(Vec3(0, 0, z), rotationFromRpy(Vec3(0.05, 0.02, 0.3))));
    const char* where = z < -6 ? "submerged" : z < 0 ? "floating" : "half in";
    std::printf("  %-20s %8.1f ns per triangle\n", where, hydro::benchmarkWettedSurfaceNsPerTriangle(m, 200));
  }
}

// radiation memory: convolution against state space, and a database body in an irregular sea
void radiationBenchmark(const std::filesystem::path& database) {
  if (database.empty()) {
    std::printf("radiation: skipped (give --database FILE, a WAMIT set)\n");
    return;
  }
  const auto db = std::make_shared<hydro::HydroDatabase>(hydro::readDatabase(database));
  std::printf("radiation (%s, 60 s memory, dt = 0.01 s):\n", database.c_str());
  std::printf("  %6s %8s %8s %16s %16s\n", "DOF", "lags", "states", "convolution us", "state space us");
  for (const auto& r : hydro::benchmarkRadiation(*db, {6, 12, 18}))
    std::printf("  %6d %8d %8d %16.2f %16.2f\n", r.ndof, r.lags, r.states, r.convolution_us, r.state_space_us);
  for (const auto method : {hydro::RadiationMethod::convolution, hydro::RadiationMethod::state_space}) {
    const double rtf =
        hydro::databaseBodyRealTimeFactor(db, method, Vec3(4, 4, 4), 2.0, 8.0, 200, 60.0, 0.01);
    std::printf("  one body, 6 DOF, JONSWAP 200 components: %8.0fx real time (%s)\n", rtf,
                method == hydro::RadiationMethod::convolution ? "convolution" : "state space");
  }
}

// frames per second at 1280 x 720 of the default scene, rendering alone and with encoding
void renderBenchmark() {
  const scene::SceneDef def = scene::loadScene(scene::resolveScene(scene::kDefaultScene));
  auto sim = scene::buildSimulation(def);
  sim->finalize();
  // the frames as a run records them: poses, wires and slings, each crane's slew and luff
  const render::RunLook look = scene::runLook(def);
  std::vector<std::array<const Channel*, 2>> crane_angles;
  for (const render::CraneLook& c : look.cranes) {
    std::array<const Channel*, 2> a{nullptr, nullptr};
    for (const Channel& ch : sim->channels().all()) {
      if (ch.name == c.name + ".slew") a[0] = &ch;
      if (ch.name == c.name + ".luff") a[1] = &ch;
    }
    if (a[0] && a[1]) crane_angles.push_back(a);
  }
  std::vector<render::FrameRecord> frames;
  for (int n = 0; n < 90; ++n) {
    for (int k = 0; k < 3; ++k) sim->step();
    render::FrameRecord f;
    f.t = sim->time();
    for (int i = 0; i < sim->world().bodyCount(); ++i) f.X_WB.push_back(render::recordedPose(sim->world().X_WB(BodyId{i})));
    f.labels = {"t = " + std::to_string(f.t) + " s"};
    f.lines = sim->lines();
    if (crane_angles.size() == look.cranes.size())
      for (const auto& a : crane_angles) f.cranes.push_back({a[0]->read(), a[1]->read()});
    frames.push_back(std::move(f));
  }
  render::VideoDef v = def.video;
  v.width = 1280;
  v.height = 720;
  std::printf("rendering (%s, 1280 x 720, %zu frames):\n", def.name.c_str(), frames.size());
  const auto tmp = std::filesystem::temp_directory_path() / ("moonpool-bench-video-" + std::to_string(::getpid()));
  for (const bool encode : {false, true}) {
    // without an encoder the frames are rendered and dropped
    v.ffmpeg = encode ? def.video.ffmpeg : "/nonexistent/ffmpeg";
    render::RunVideo video(v, look, def.simulation.dt, tmp, false);
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& f : frames) video.frame(f);
    const std::string problem = video.finish();
    const double wall = seconds(t0);
    if (video.framesWritten() == 0 || (encode && !problem.empty())) {
      std::printf("  %-20s not measured: %s\n", encode ? "render + encode" : "render", problem.c_str());
      continue;
    }
    std::printf("  %-20s %8.1f frames per second (%.1f ms a frame)\n", encode ? "render + encode" : "render only",
                frames.size() / wall, 1e3 * wall / frames.size());
  }
  std::filesystem::remove_all(tmp);
}

// the box barge 80 x 10 x 5 m (hull panels, no lid) with the panel count closest to `target`:
// the generator rounds each face to whole rows, so panel sizes around the one the immersed
// area suggests are tried in 1 % steps
bem::PanelMesh bargeWithPanels(int target) {
  const double area = 80.0 * 10.0 + 2.0 * 5.0 * (80.0 + 10.0);  // immersed [m^2]
  const double guess = std::sqrt(area / target);
  const auto miss = [target](const bem::PanelMesh& m) { return std::abs(static_cast<int>(m.panels.size()) - target); };
  bem::PanelMesh best;
  for (int i = -15; i <= 15; ++i) {
    const bem::BoxBargeDef def{80.0, 10.0, 5.0, 8.0, guess * (1.0 + 0.01 * i)};
    bem::PanelMesh mesh = bem::makeBoxBargeHull(def).immersed;
    if (best.panels.empty() || miss(mesh) < miss(best)) best = std::move(mesh);
  }
  return best;
}

// the same mesh moved `dx` [m] along x: the body is unchanged but the plane x = 0 is no longer
// a symmetry plane, so the solver uses y = 0 alone
bem::PanelMesh shiftedAlongX(const bem::PanelMesh& mesh, double dx) {
  bem::PanelMesh out;
  out.name = mesh.name;
  for (const bem::Panel& p : mesh.panels) {
    std::array<Vec3, 4> v = p.vertices;
    for (Vec3& x : v) x.x() += dx;
    out.panels.push_back(bem::makePanel(v, p.lid));
  }
  return out;
}

// panel method: seconds per frequency (assembly and LU apart) and peak memory of one solve at
// about 1000, 2000 and 4000 panels, with both symmetry planes, one, and none (one thread, one
// heading); target: 2000 panels with one plane in at most 1 s per frequency. Each solver first
// solves a neighbouring frequency, which builds its wave-term table, so the timed frequency
// shows the cost every further frequency has.
void panelMethodBenchmark() {
  const double omega = 1.0;  // [rad/s], near the barge's heave resonance
  const std::vector<double> headings{0.0};
  const bool peak_resettable = resetPeakMemory();
  std::printf("panel method (box barge 80 x 10 x 5 m, hull panels, omega = %.1f rad/s, 1 heading, 1 thread):\n", omega);
  std::printf("  %7s %7s %14s %10s %9s %9s %9s %10s %10s\n", "panels", "planes", "systems", "assembly", "LU",
              "rest", "total", "peak MiB", "LU MiB");
  for (int target : {1000, 2000, 4000}) {
    const bem::PanelMesh both = bargeWithPanels(target);
    struct Case {
      bem::PanelMesh mesh;
      bool symmetry;
    };
    const std::vector<Case> cases{{both, true}, {shiftedAlongX(both, 10.0), true}, {both, false}};
    for (const Case& c : cases) {
      bem::BemBody body;
      body.mesh = c.mesh;
      bem::SolveSettings settings;
      settings.use_symmetry = c.symmetry;
      settings.threads = 1;
      // the process's peak resident set over this case (reset to the resident set before it)
      resetPeakMemory();
      const bem::Solver solver({body}, settings);
      solver.solve(0.9 * omega, headings);
      const bem::FrequencyResult r = solver.solve(omega, headings);
      const double peak = procStatusMiB("VmHWM");
      const bem::SystemInfo info = solver.systemInfo();
      // the complex matrices factorised: one of unknowns^2 per decoupled system
      const double lu_mib =
          info.systems * 16.0 * info.unknowns * static_cast<double>(info.unknowns) / (1024.0 * 1024.0);
      const std::string systems = std::to_string(info.systems) + " x " + std::to_string(info.unknowns);
      const double total = r.assembly_seconds + r.lu_seconds + r.solve_seconds;
      std::printf("  %7d %7d %14s %9.3fs %8.3fs %8.3fs %8.3fs ", info.panels, info.symmetry_planes, systems.c_str(),
                  r.assembly_seconds, r.lu_seconds, r.solve_seconds, total);
      if (peak_resettable)
        std::printf("%10.1f %10.1f\n", peak, lu_mib);
      else
        std::printf("%10s %10.1f\n", "n/a", lu_mib);
      std::fflush(stdout);
    }
  }
  std::printf("  (one plane: the same barge moved 10 m along x, so only y = 0 mirrors it; peak MiB: the peak of the\n"
              "  process's resident set over the case, VmHWM reset before it; LU MiB: the factorised\n"
              "  matrices alone)\n");
}
}  // namespace

int bench(const std::filesystem::path& database, const std::string& only) {
  if (only == "study") {
    studyBenchmark();
    return 0;
  }
  if (only == "r4_table7") {
    builtinStudyBenchmark("r4_table7");
    return 0;
  }
  if (only == "operations") {
    operationBenchmarks();
    return 0;
  }
  if (!only.empty()) throw Error("bench --only: the sections that run alone are: study, operations, r4_table7");
  sceneBenchmarks();
  operationBenchmarks();
  waveBenchmark();
  clippingBenchmark();
  radiationBenchmark(database);
  panelMethodBenchmark();
  renderBenchmark();
  studyBenchmark();
  return 0;
}

}  // namespace moonpool::cli
