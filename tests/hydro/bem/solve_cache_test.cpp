#include "hydro/bem/solve_cache.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>

#include "engine/error.hpp"
#include "hydro/bem/hull_generators.hpp"

namespace moonpool::hydro::bem {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "moonpool_solve_cache_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// bit-identical, -0 and +0 told apart
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same(a.data()[i], b.data()[i])) return false;
  return true;
}
bool same(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return same(Eigen::MatrixXd(a.real()), Eigen::MatrixXd(b.real())) && same(Eigen::MatrixXd(a.imag()), Eigen::MatrixXd(b.imag()));
}

bool sameDatabase(const HydroDatabase& a, const HydroDatabase& b) {
  if (a.source != b.source || !same(a.rho, b.rho) || !same(a.g, b.g) || !same(a.ulen, b.ulen) ||
      a.water_depth != b.water_depth || a.omega != b.omega || a.headings != b.headings ||
      a.bodyCount() != b.bodyCount() || a.has_a0 != b.has_a0 || a.has_ainf != b.has_ainf ||
      a.has_stiffness != b.has_stiffness || a.has_excitation != b.has_excitation)
    return false;
  for (int i = 0; i < a.bodyCount(); ++i) {
    const BodyInfo &x = a.bodies[i], &y = b.bodies[i];
    if (x.name != y.name || x.dof_offset != y.dof_offset || x.dof_count != y.dof_count || x.p_WR != y.p_WR ||
        !same(x.volume, y.volume) || x.p_RB != y.p_RB || x.p_RG != y.p_RG || x.has_volume != y.has_volume)
      return false;
  }
  for (std::size_t k = 0; k < a.omega.size(); ++k)
    if (!same(a.added_mass[k], b.added_mass[k]) || !same(a.damping[k], b.damping[k])) return false;
  if (a.has_excitation)
    for (std::size_t k = 0; k < a.omega.size(); ++k)
      if (!same(a.excitation[k], b.excitation[k])) return false;
  return (!a.has_a0 || same(a.a0, b.a0)) && (!a.has_ainf || same(a.ainf, b.ainf)) &&
         (!a.has_stiffness || same(a.stiffness, b.stiffness));
}

// awkward doubles: thirds, extremes, a subnormal, negative zero
Eigen::MatrixXd awkward(int rows, int cols, double salt) {
  Eigen::MatrixXd m(rows, cols);
  const double specials[] = {1.0 / 3.0, -0.0, 1e-310, 1.2345678901234567e300, -kPi, 0.1};
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = specials[(i + 2 * j) % 6] * (1.0 + salt * (i - j));
  return m;
}

FrequencyResult awkwardResult() {
  FrequencyResult r;
  r.omega = 2.0 * kPi / 7.3;
  r.added_mass = awkward(6, 6, 0.1);
  r.damping = awkward(6, 6, 0.2);
  r.excitation = Eigen::MatrixXcd(6, 3);
  r.excitation.real() = awkward(6, 3, 0.3);
  r.excitation.imag() = awkward(6, 3, 0.4);
  r.froude_krylov = r.excitation * std::complex<double>(0.5, -1.0 / 3.0);
  r.haskind = r.excitation.conjugate();
  return r;
}

TEST(SolveCache, FrequencyFileRoundTripIsBitExact) {
  const fs::path dir = freshDir("file");
  const fs::path path = dir / "frequency_000.txt";
  const FrequencyResult r = awkwardResult();
  writeFrequencyFile(path, r);
  const auto back = readFrequencyFile(path);
  ASSERT_TRUE(back);
  EXPECT_TRUE(same(back->omega, r.omega));
  EXPECT_TRUE(same(back->added_mass, r.added_mass));
  EXPECT_TRUE(same(back->damping, r.damping));
  EXPECT_TRUE(same(back->excitation, r.excitation));
  EXPECT_TRUE(same(back->froude_krylov, r.froude_krylov));
  EXPECT_TRUE(same(back->haskind, r.haskind));
  // written through a temporary file renamed into place: nothing else is left
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
  // a truncated or missing file is not a result
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "cut.txt") << text.substr(0, text.size() / 2);
  EXPECT_FALSE(readFrequencyFile(dir / "cut.txt"));
  EXPECT_FALSE(readFrequencyFile(dir / "absent.txt"));
}

TEST(SolveCache, DatabaseFileRoundTripIsBitExact) {
  HydroDatabase db;
  db.source = "two words";
  db.rho = 1025.0;
  db.g = 9.80665;
  db.water_depth = std::numeric_limits<double>::infinity();
  BodyInfo b;
  b.name = "ship 100% ";
  b.p_WR = {1.0 / 3.0, -0.0, 2.5};
  b.volume = 12345.678;
  b.has_volume = true;
  b.p_RB = {0.1, 0.2, -3.3};
  b.p_RG = {0.0, 0.0, 4.0};
  db.bodies.push_back(b);
  for (int k = 0; k < 3; ++k) {
    db.omega.push_back(0.3 + k);
    db.added_mass.push_back(awkward(6, 6, 0.01 * k));
    db.damping.push_back(awkward(6, 6, 0.02 * k));
    Eigen::MatrixXcd x(6, 2);
    x.real() = awkward(6, 2, 0.03 * k);
    x.imag() = awkward(6, 2, 0.04 * k);
    db.excitation.push_back(x);
  }
  db.headings = {0.0, 0.5 * kPi};
  db.has_excitation = db.has_a0 = db.has_ainf = db.has_stiffness = true;
  db.a0 = awkward(6, 6, 0.5);
  db.ainf = awkward(6, 6, 0.6);
  db.stiffness = awkward(6, 6, 0.7);
  ASSERT_TRUE(db.validate().empty());
  const fs::path path = freshDir("db") / "database.txt";
  writeDatabaseFile(path, db);
  const auto back = readDatabaseFile(path);
  ASSERT_TRUE(back);
  EXPECT_TRUE(sameDatabase(db, *back));
  EXPECT_EQ(back->bodies[0].name, "ship 100% ");
}

std::vector<BemBody> tinySphere() {
  SphereDef d;
  d.radius = 1.0;
  d.panel_size = 0.5;
  BemBody body;
  body.mesh = makeSphereHull(d).immersed;
  return {body};
}

TEST(SolveCache, KeyChangesWithEveryInput) {
  const auto bodies = tinySphere();
  const SolveSettings s;
  const std::vector<double> w{0.8, 1.5}, h{0.0};
  const std::string key = solveKey(bodies, s, w, h);
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(solveKey(bodies, s, w, h), key);
  auto moved = bodies;
  moved[0].mesh.panels[3].vertices[1].x() = std::nextafter(moved[0].mesh.panels[3].vertices[1].x(), 10.0);
  EXPECT_NE(solveKey(moved, s, w, h), key);
  auto heavier = bodies;
  heavier[0].mass = 1.0;
  EXPECT_NE(solveKey(heavier, s, w, h), key);
  SolveSettings denser;
  denser.rho = 1000.0;
  EXPECT_NE(solveKey(bodies, denser, w, h), key);
  EXPECT_NE(solveKey(bodies, s, {0.8, 1.6}, h), key);
  EXPECT_NE(solveKey(bodies, s, w, {0.1}), key);
}

TEST(SolveCache, ResumesAfterAnInterruption) {
  const auto bodies = tinySphere();
  SolveSettings s;
  s.rho = 1000.0;
  const std::vector<double> omegas{0.8, 1.5, 2.5}, headings{0.0, 0.5 * kPi};
  const fs::path dir = freshDir("resume");

  // stopped after the first frequency (the flag a SIGINT handler would set)
  std::atomic<bool> stop{false};
  std::vector<CacheProgress> seen;
  const CachedSolve first = solveCached(bodies, s, omegas, headings, dir, [&](const CacheProgress& p) {
    seen.push_back(p);
    if (p.omega > 0.0) stop = true;
  }, &stop);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.solved, 1);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1].done, 1);
  EXPECT_EQ(seen[1].total, 3);
  EXPECT_GT(seen[1].remaining, 0.0);
  EXPECT_TRUE(fs::exists(first.folder / "frequency_000.txt"));
  EXPECT_FALSE(fs::exists(first.folder / "frequency_001.txt"));
  EXPECT_FALSE(fs::exists(first.folder / "database.txt"));

  // resumed: the finished frequency is read, the others solved
  stop = false;
  seen.clear();
  const CachedSolve second = solveCached(bodies, s, omegas, headings, dir, [&](const CacheProgress& p) { seen.push_back(p); });
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.solved, 2);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen[0].cached, 1);
  EXPECT_EQ(second.folder, first.folder);

  // the same as an uninterrupted solve, bit for bit (deterministic)
  const CachedSolve fresh = solveCached(bodies, s, omegas, headings, freshDir("fresh"));
  EXPECT_EQ(fresh.solved, 3);
  EXPECT_TRUE(sameDatabase(second.database, fresh.database));

  // a third call solves nothing
  const auto t0 = std::chrono::steady_clock::now();
  const CachedSolve third = solveCached(bodies, s, omegas, headings, dir);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(third.solved, 0);
  EXPECT_TRUE(third.complete);
  EXPECT_TRUE(sameDatabase(third.database, fresh.database));
  std::printf("cache hit in %.4f s\n", seconds);

  // the WAMIT set beside it reads back to its print precision (7 digits)
  ASSERT_FALSE(third.wamit.radiation.empty());
  const HydroDatabase wamit = readWamit(third.wamit.radiation);
  ASSERT_EQ(wamit.omega.size(), 3u);
  EXPECT_NEAR(wamit.added_mass[1](2, 2), fresh.database.added_mass[1](2, 2), 5e-7 * std::abs(fresh.database.added_mass[1](2, 2)));
  EXPECT_EQ(wamit.rho, 1000.0);
  // heave added mass of a floating hemisphere of radius 1 m is of order rho pi r^3 / 3 (A(inf))
  EXPECT_GT(fresh.database.added_mass[1](2, 2), 0.5 * 1000.0 * kPi / 3.0);
}

TEST(SolveCache, RejectsBadFrequencies) {
  const auto bodies = tinySphere();
  const fs::path dir = freshDir("bad");
  EXPECT_THROW(solveCached(bodies, {}, {1.0, 1.0}, {0.0}, dir), Error);
  EXPECT_THROW(solveCached(bodies, {}, {-1.0}, {0.0}, dir), Error);
}

}  // namespace
}  // namespace moonpool::hydro::bem
