// End to end: a database solved by the panel method, written as WAMIT files and read back by
// the database readers, drives the same free heave decay as the public WAMIT database of the
// same body (the box barge 80 x 10 x 5 m).

#include "tests/support/wamit_data.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "hydro/bem/hull_generators.hpp"
#include "hydro/bem/panel_mesh.hpp"
#include "hydro/bem/solver.hpp"
#include "hydro/database_body.hpp"
#include "hydro/database_file.hpp"
#include "hydro/wamit_writer.hpp"

namespace moonpool::hydro::bem {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// the barge as the WAMIT run has it: body origin on the waterline at mid-ship, centre of
// gravity there too (barge.out), rho = 1000 kg/m^3, g = 9.81 m/s^2, deep water, and like that
// run without irregular-frequency removal (WAMIT's IRR = 0: both databases carry the same
// spike near 1.84 rad/s, which the lid would take out of ours alone); the panel count goes to
// `panels`
HydroDatabase solveBarge(double panel_size, const std::vector<double>& omegas, int& panels) {
  BemBody body;
  body.mesh = makeBoxBargeHull(BoxBargeDef{80.0, 10.0, 5.0, 8.0, panel_size}).immersed;
  SolveSettings settings;
  settings.rho = 1000.0;
  settings.g = 9.81;
  const Solver solver({body}, settings);
  panels = solver.systemInfo().panels;
  const std::vector<double> headings{0.0};
  std::vector<FrequencyResult> results;
  for (double w : omegas) results.push_back(solver.solve(w, headings));
  return makeDatabase(solver, results, headings);
}

// a free-floating body (mass rho V, centre of gravity from the database) with every dof but
// heave held, driven by the database (linear hydrostatics, radiation by convolution), released
// from z0 above equilibrium; the heave displacement [m] at every step of dt [s] for duration [s]
std::vector<double> heaveDecay(std::shared_ptr<const HydroDatabase> db, double z0, double dt, double duration) {
  SimulationSettings s;
  s.dt = dt;
  s.duration = 1e6;
  s.output_interval = dt;
  s.gravity = db->g;
  Simulation sim(s, WorldSettings{});
  const BodyInfo& info = db->bodies[0];
  BodyDef body;
  body.name = "barge";
  body.mass = db->rho * info.volume;
  body.p_BCg = info.p_RG;
  body.radii_of_gyration = Vec3(3.0, 20.0, 20.0);
  body.locked = {true, true, false, true, true, true};
  body.X_WB = makePose(info.p_WR + Vec3(0.0, 0.0, z0), Mat3::Identity());
  const BodyId id = sim.world().addBody(body);
  DatabaseBodyDef def;
  def.database = db;
  def.radiation = RadiationMethod::convolution;
  def.memory = 40.0;
  def.bodies.push_back(DatabaseBodyMap{0, id, Pose::Identity(), makePose(info.p_WR, Mat3::Identity()), nullptr});
  sim.addModel(std::make_unique<DatabaseBodyModel>(sim.world(), def, dt));
  sim.finalize();
  std::vector<double> z;
  const long n = std::lround(duration / dt);
  for (long i = 0; i < n; ++i) {
    z.push_back(sim.world().X_WB(id).translation().z() - info.p_WR.z());
    sim.step();
  }
  return z;
}

struct DecayFigures {
  double period = 0.0;          // damped period, mean over the cycles [s]
  double log_decrement = 0.0;   // ln of the ratio of successive maxima, mean over the cycles [-]
};

// from upward zero crossings (linear interpolation) and maxima (parabola through three samples)
// over the first `cycles` full cycles of a decay record sampled at dt [s]
DecayFigures measure(const std::vector<double>& z, double dt, int cycles) {
  std::vector<double> up, peaks;
  for (std::size_t i = 1; i + 1 < z.size(); ++i) {
    if (z[i - 1] < 0.0 && z[i] >= 0.0) up.push_back(dt * (static_cast<double>(i - 1) + z[i - 1] / (z[i - 1] - z[i])));
    if (z[i] > z[i - 1] && z[i] >= z[i + 1] && z[i] > 0.0) {
      const double a = 0.5 * (z[i - 1] - 2.0 * z[i] + z[i + 1]), b = 0.5 * (z[i + 1] - z[i - 1]);
      peaks.push_back(z[i] - b * b / (4.0 * a));
    }
  }
  DecayFigures out;
  if (static_cast<int>(up.size()) < cycles + 1 || static_cast<int>(peaks.size()) < cycles + 1) return out;
  out.period = (up[cycles] - up[0]) / cycles;
  out.log_decrement = std::log(peaks[0] / peaks[cycles]) / cycles;
  return out;
}

// undamped natural heave period, omega^2 (m + A33(omega)) = C33 by fixed point [s]
double naturalPeriod(const HydroDatabase& db) {
  const double m = db.rho * db.bodies[0].volume, C = db.stiffness(2, 2);
  double w = 1.0;
  for (int i = 0; i < 100; ++i) w = std::sqrt(C / (m + db.addedMassAt(w)(2, 2)));
  return 2.0 * kPi / w;
}

TEST(BemDatabaseDecay, BargeHeaveDecayMatchesWamit) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const fs::path wamit_stem = test::wamitData("barge_80x10x5/barge");
  if (!fs::exists(wamit_stem.parent_path())) GTEST_SKIP() << "no WAMIT barge at " << wamit_stem.parent_path();
  const auto wamit = std::make_shared<const HydroDatabase>(readDatabase(wamit_stem));

  const double dt = 0.02, z0 = 1.0;
  const int cycles = 3;
  const double duration = (cycles + 1.5) * naturalPeriod(*wamit);
  const DecayFigures ref = measure(heaveDecay(wamit, z0, dt, duration), dt, cycles);
  ASSERT_GT(ref.period, 0.0) << "the WAMIT decay record has fewer than " << cycles << " cycles";
  std::printf("barge heave decay from z0 = %.1f m, dt = %.2f s, %d cycles; WAMIT: period %.4f s, log decrement %.4f\n",
              z0, dt, cycles, ref.period, ref.log_decrement);

  // 30 frequencies 0.1-3.0 rad/s cover the heave damping (peak near 0.7 rad/s, a few % of it
  // at 2 rad/s) for the retardation kernel; A(inf) is solved directly. Panels of 2 m and 1.5 m
  // (516 and 928 hull panels, both symmetry planes: 4 systems a frequency; about 2 s CPU in all)
  std::vector<double> omegas;
  for (int i = 1; i <= 30; ++i) omegas.push_back(0.1 * i);
  const fs::path dir = fs::temp_directory_path() / ("moonpool_database_decay_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<double> period_error, decrement_error;
  for (double panel_size : {2.0, 1.5}) {
    const double cpu0 = cpuSeconds();
    int panels = 0;
    const HydroDatabase solved = solveBarge(panel_size, omegas, panels);
    const double cpu_solve = cpuSeconds() - cpu0;
    // write, then read back through the reader any WAMIT set goes through
    const fs::path stem = dir / ("barge_" + std::to_string(panels));
    writeWamit(solved, stem);
    const auto ours = std::make_shared<const HydroDatabase>(readDatabase(stem));
    ASSERT_EQ(ours->omega.size(), omegas.size());
    const DecayFigures got = measure(heaveDecay(ours, z0, dt, duration), dt, cycles);
    ASSERT_GT(got.period, 0.0) << "our decay record has fewer than " << cycles << " cycles";
    period_error.push_back(got.period / ref.period - 1.0);
    decrement_error.push_back(got.log_decrement / ref.log_decrement - 1.0);
    std::printf("  %.1f m panels (%d), solve %.1f s CPU: period %.4f s (%+.2f %%), log decrement %.4f (%+.2f %%)\n",
                panel_size, panels, cpu_solve, got.period, 100.0 * period_error.back(), got.log_decrement,
                100.0 * decrement_error.back());
  }
  fs::remove_all(dir);
  // the 3 % at 1.5 m panels: same body, same time-domain model; the databases differ by
  // the mesh (1.5 m flat panels against WAMIT's 0.25 m) and the frequency sampling of the kernel
  EXPECT_LT(std::abs(period_error.back()), 0.03);
  EXPECT_LT(std::abs(decrement_error.back()), 0.03);
  // and the difference is the mesh's: it shrinks as the panels do
  EXPECT_LT(std::abs(decrement_error.back()), std::abs(decrement_error.front()));
}

}  // namespace
}  // namespace moonpool::hydro::bem
