// hydro.database.solve: a scene that names a hull gets its database from the built-in panel
// method, solved on the first load into the BEM cache and read from it afterwards.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>

#include "engine/error.hpp"
#include "engine/simulation.hpp"
#include "hydro/bem/hull_generators.hpp"
#include "hydro/bem/mesh_formats.hpp"
#include "hydro/bem/solve_cache.hpp"
#include "hydro/bem/solver.hpp"
#include "hydro/database_file.hpp"
#include "scenes/scene.hpp"

namespace moonpool::scene {
namespace {

namespace fs = std::filesystem;
namespace bem = hydro::bem;

constexpr double kRho = 1025.0;  // [kg/m^3]
constexpr double kG = 9.81;      // [m/s^2]

// a 20 x 8 m box barge at 2 m draft in 2 m panels: 68 hull panels, solves in well under a second
bem::BoxBargeDef bargeDef() {
  bem::BoxBargeDef d;
  d.length = 20.0;
  d.beam = 8.0;
  d.draft = 2.0;
  d.depth = 4.0;
  d.panel_size = 2.0;
  return d;
}

// the floating mass rho V; the database origin (the hull's midship on the waterline) 2 m forward
// of the body origin and the centre of gravity 0.5 m above it, so in the BEM frame the centre of
// gravity is (0, 0, 0.5), above the centre of buoyancy: in equilibrium
const double kMass = kRho * 20.0 * 8.0 * 2.0;  // [kg]
const Vec3 kCog_B(2.0, 0.0, 0.5);               // [m]
const Vec3 kOrigin_B(2.0, 0.0, 0.0);            // [m]
const std::vector<double> kOmegas{0.5, 1.0, 1.5};  // [rad/s]
const std::vector<double> kHeadings{0.0, std::numbers::pi / 2.0};  // [rad]

std::string bargeScene(const std::string& solve) {
  return R"(simulation: {dt: 0.05, duration: 1}
environment:
  water: {density: 1025}
  gravity: 9.81
bodies:
  - name: barge
    mass: )" + std::to_string(kMass) + R"(
    cog: [2, 0, 0.5]
    radii_of_gyration: [3, 6, 6]
    shapes:
      - type: box
        size: [20, 8, 4]
        position: [2, 0, 0]
    hydro:
      database:
        origin: [2, 0, 0]
        solve: )" + solve + "\n";
}

class DatabaseSolve : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moonpool_dbsolve_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const char* old = std::getenv("MOONPOOL_CACHE");
    if (old) old_cache_ = old;
    had_cache_ = old != nullptr;
    setenv("MOONPOOL_CACHE", (dir_ / "cache").c_str(), 1);
  }
  void TearDown() override {
    if (had_cache_) setenv("MOONPOOL_CACHE", old_cache_.c_str(), 1);
    else unsetenv("MOONPOOL_CACHE");
    fs::remove_all(dir_);
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string errorOf(const fs::path& file) {
    try {
      loadScene(file);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  // loads file and gives its stderr and the wall time of the load [s]
  DatabaseLink load(const fs::path& file, std::string& err, double& seconds) {
    ::testing::internal::CaptureStderr();
    const auto t0 = std::chrono::steady_clock::now();
    const SceneDef def = loadScene(file);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(def.databases.size(), 1u);
    EXPECT_TRUE(def.databases.at(0).has_value());
    return *def.databases.at(0);
  }
  fs::path dir_;
  std::string old_cache_;
  bool had_cache_ = false;
};

// the body as the scene should hand it to the solver: named after the engine body, lid at the
// hull's mean panel size, centre of gravity and mass from the body definition in the BEM frame
bem::BemBody expectedBody(bem::PanelMesh mesh) {
  bem::BemBody b;
  mesh.name = "barge";
  double area = 0.0;
  for (const bem::Panel& p : mesh.panels) area += p.area;
  bem::addLid(mesh, std::sqrt(area / static_cast<double>(mesh.panels.size())));
  b.mesh = std::move(mesh);
  b.p_cog = kCog_B - kOrigin_B;
  b.mass = kMass;
  return b;
}

// entry-wise |a - b| <= rel * max |a|; gives max |a - b| / max |a|
template <class M>
double expectClose(const M& a, const M& b, double rel, const std::string& what) {
  EXPECT_EQ(a.rows(), b.rows()) << what;
  EXPECT_EQ(a.cols(), b.cols()) << what;
  if (a.rows() != b.rows() || a.cols() != b.cols()) return 1.0;
  const double err = (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
  EXPECT_LE(err, rel) << what;
  return err;
}

// the database the scene links to against the panel method run directly on the same body
void expectSameAsDirectSolve(const fs::path& file, const bem::BemBody& body) {
  bem::SolveSettings settings;
  settings.rho = kRho;
  settings.g = kG;
  const bem::Solver solver({body}, settings);
  std::vector<bem::FrequencyResult> results;
  for (double w : kOmegas) results.push_back(solver.solve(w, kHeadings));
  const hydro::HydroDatabase direct = bem::makeDatabase(solver, results, kHeadings);
  const hydro::HydroDatabase linked = hydro::readDatabase(file);
  ASSERT_EQ(linked.omega.size(), direct.omega.size());
  ASSERT_EQ(linked.headings.size(), direct.headings.size());
  ASSERT_EQ(linked.bodyCount(), 1);
  // the WAMIT files hold 7 significant digits: 1e-5 of a matrix's largest entry is far above
  // their rounding and far below any physical difference
  constexpr double kRel = 1e-5;
  double worst = 0.0;
  for (std::size_t k = 0; k < direct.omega.size(); ++k) {
    EXPECT_NEAR(linked.omega[k], direct.omega[k], kRel * direct.omega[k]);
    const std::string at = " at omega " + std::to_string(direct.omega[k]);
    worst = std::max(worst, expectClose(direct.added_mass[k], linked.added_mass[k], kRel, "A" + at));
    worst = std::max(worst, expectClose(direct.damping[k], linked.damping[k], kRel, "B" + at));
    ASSERT_TRUE(linked.has_excitation);
    worst = std::max(worst, expectClose(direct.excitation[k], linked.excitation[k], kRel, "X" + at));
  }
  ASSERT_TRUE(linked.has_stiffness);
  worst = std::max(worst, expectClose(direct.stiffness, linked.stiffness, kRel, "C"));
  ASSERT_TRUE(linked.has_ainf && linked.has_a0);
  worst = std::max(worst, expectClose(direct.ainf, linked.ainf, kRel, "A(inf)"));
  worst = std::max(worst, expectClose(direct.a0, linked.a0, kRel, "A(0)"));
  std::printf("linked database vs direct solve: largest difference %.2g of a matrix's largest entry\n", worst);
}

TEST_F(DatabaseSolve, MeshIsSolvedOnceThenReadFromTheCache) {
  const bem::Hull hull = bem::makeBoxBargeHull(bargeDef(), "box");
  bem::GdfHeader header;
  header.symmetry = bem::detectSymmetry(hull.immersed);
  bem::writeGdf(dir_ / "barge.gdf", hull.immersed, header);
  const fs::path scene =
      write("s.yaml", bargeScene("{mesh: barge.gdf, omega: [0.5, 1.0, 1.5], headings_deg: [0, 90]}"));

  std::string err1, err2;
  double t1 = 0.0, t2 = 0.0;
  const DatabaseLink first = load(scene, err1, t1);
  std::printf("first load's stderr:\n%s", err1.c_str());
  EXPECT_NE(err1.find("bodies.barge.hydro.database.solve: solving 3 of 3 frequencies"), std::string::npos) << err1;
  const fs::path folder = first.file.parent_path();
  EXPECT_EQ(folder.parent_path(), dir_ / "cache" / "bem");
  for (const char* f : {"frequency_000.txt", "frequency_001.txt", "frequency_002.txt", "database.txt"})
    EXPECT_TRUE(fs::exists(folder / f)) << f;
  const auto written = fs::last_write_time(folder / "database.txt");

  // the scene runs on the database: floating at rest at its equilibrium, it stays there
  {
    auto sim = buildSimulation(loadScene(scene));
    sim->finalize();
    for (int n = 0; n < 40; ++n) sim->step();
    // mass rho V and linear hydrostatics balance at the start pose: round-off only
    EXPECT_NEAR(sim->world().X_WB(sim->world().find("barge")).translation().z(), 0.0, 1e-9);
  }

  const DatabaseLink second = load(scene, err2, t2);
  EXPECT_EQ(err2.find("solving"), std::string::npos) << err2;
  EXPECT_EQ(second.file, first.file);
  EXPECT_EQ(fs::last_write_time(folder / "database.txt"), written);
  std::printf("first load (solve) %.3f s, second load (cache) %.3f s\n", t1, t2);
  EXPECT_EQ(second.X_BR.translation(), kOrigin_B);
  EXPECT_EQ(second.body, 0);

  // the cache key of the body as the scene must have built it: the folder is that key's
  const bem::BemBody body = expectedBody(bem::readGdf(dir_ / "barge.gdf"));
  bem::SolveSettings settings;
  settings.rho = kRho;
  settings.g = kG;
  EXPECT_EQ(folder.filename().string(), bem::solveKey({body}, settings, kOmegas, kHeadings));
  expectSameAsDirectSolve(first.file, body);
}

TEST_F(DatabaseSolve, GeneratorHullGivesTheGeneratorsDatabase) {
  const fs::path scene = write("s.yaml", bargeScene(
      "{hull: {kind: box, length: 20, beam: 8, draft: 2, depth: 4, panel_size: 2}, omega: {min: 0.5, max: 1.5, "
      "count: 3}, headings_deg: [0, 90]}"));
  std::string err;
  double t = 0.0;
  const DatabaseLink link = load(scene, err, t);
  EXPECT_NE(err.find("solving 3 of 3"), std::string::npos) << err;
  expectSameAsDirectSolve(link.file, expectedBody(bem::makeBoxBargeHull(bargeDef()).immersed));
}

// the closed hull as an ASCII STL, for assimp
void writeStl(const fs::path& path, const TriMesh& mesh) {
  std::ofstream f(path);
  f.precision(17);
  f << "solid hull\n";
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    f << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\nouter loop\n";
    for (const Vec3* v : {&a, &b, &c}) f << "vertex " << v->x() << " " << v->y() << " " << v->z() << "\n";
    f << "endloop\nendfacet\n";
  }
  f << "endsolid hull\n";
}

TEST_F(DatabaseSolve, WholeHullMeshIsClippedAtTheWaterline) {
  writeStl(dir_ / "barge.stl", bem::makeBoxBargeHull(bargeDef()).surface);
  const fs::path scene =
      write("s.yaml", bargeScene("{mesh: barge.stl, omega: [0.5, 1.0, 1.5], headings_deg: [0, 90]}"));
  std::string err;
  double t = 0.0;
  const DatabaseLink link = load(scene, err, t);
  EXPECT_NE(err.find("solving 3 of 3"), std::string::npos) << err;
  // the part below z = 0 of the 20 x 8 x 4 m box, keel at -2 m: V = L B T, C33 = rho g L B
  const hydro::HydroDatabase db = hydro::readDatabase(link.file);
  ASSERT_TRUE(db.bodies.at(0).has_volume && db.has_stiffness);
  // flat panels give a box's volume and waterplane exactly; the WAMIT files' 7 digits remain
  EXPECT_NEAR(db.bodies[0].volume, 320.0, 1e-6 * 320.0);
  EXPECT_NEAR(db.stiffness(2, 2), kRho * kG * 160.0, 1e-6 * kRho * kG * 160.0);
  std::printf("clipped STL: V %.9g m^3 (320), C33 %.9g N/m (%.9g)\n", db.bodies[0].volume, db.stiffness(2, 2),
              kRho * kG * 160.0);
  expectSameAsDirectSolve(link.file, expectedBody(bem::readPanelMesh(dir_ / "barge.stl")));
}

TEST_F(DatabaseSolve, ErrorsNameTheFileLineAndKey) {
  // a mesh that is not there
  std::string e = errorOf(write("a.yaml", bargeScene("{mesh: nowhere.gdf}")));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("a.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("bodies.barge.hydro.database.solve.mesh"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.gdf"), std::string::npos) << e;
  // a malformed mesh file: the reader's message, at the key
  std::ofstream(dir_ / "bad.gdf") << "title\n1 9.81\n0 0\nnot a count\n";
  e = errorOf(write("b.yaml", bargeScene("{mesh: bad.gdf}")));
  EXPECT_NE(e.find("bodies.barge.hydro.database.solve.mesh"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.gdf"), std::string::npos) << e;
  // neither or both hull forms
  e = errorOf(write("c.yaml", bargeScene("{omega: [1]}")));
  EXPECT_NE(e.find("bodies.barge.hydro.database.solve"), std::string::npos) << e;
  EXPECT_NE(e.find("either mesh:"), std::string::npos) << e;
  // a frequency that is not positive
  e = errorOf(write("d.yaml", bargeScene("{hull: {kind: box}, omega: [0, 1]}")));
  EXPECT_NE(e.find("bodies.barge.hydro.database.solve.omega"), std::string::npos) << e;
  // a generator field out of range, at its key
  e = errorOf(write("e.yaml", bargeScene("{hull: {kind: box, draft: -1}}")));
  EXPECT_NE(e.find("bodies.barge.hydro.database.solve.hull.draft"), std::string::npos) << e;
  EXPECT_EQ(e.find("e.yaml:"), e.rfind("e.yaml:")) << "the place is named once: " << e;
  // a file and a solve at once
  e = errorOf(write("f.yaml", bargeScene("{mesh: barge.gdf}\n        file: x.out")));
  EXPECT_NE(e.find("bodies.barge.hydro.database"), std::string::npos) << e;
  EXPECT_NE(e.find("either file:"), std::string::npos) << e;
  // nothing was solved for any of these
  EXPECT_FALSE(fs::exists(dir_ / "cache" / "bem"));
}

}  // namespace
}  // namespace moonpool::scene
