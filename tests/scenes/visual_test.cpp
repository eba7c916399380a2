// A body's visual: read and checked like every scene key, and drawn where the body collides.

#include "scenes/visual.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/error.hpp"
#include "scenes/scene.hpp"

namespace moonpool::scene {
namespace {

class VisualKeys : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("moonpool_visual_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // a 20 x 4 x 4 m box body with the given visual mapping
  std::filesystem::path scene(const std::string& visual) {
    const auto path = dir_ / "s.yaml";
    std::ofstream(path) << "simulation: {dt: 0.01, duration: 1}\nbodies:\n  - name: jacket\n    mass: 1000\n"
                           "    shapes: [{type: box, size: [20, 4, 4]}]\n    visual: "
                        << visual << "\n";
    return path;
  }
  std::string errorOf(const std::filesystem::path& file) {
    try {
      loadScene(file);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(VisualKeys, LatticeAndShipFillTheBoxOfTheShapes) {
  for (const char* visual : {"{kind: lattice, bays: 5}", "{kind: ship, draft: 2, block_coefficient: 0.8}"}) {
    const SceneDef def = loadScene(scene(visual));
    ASSERT_TRUE(def.visuals.at(0).has_value()) << visual;
    const render::RunLook look = runLook(def);
    const TriMesh& mesh = look.bodies.at(0).mesh_B;
    ASSERT_GT(mesh.triangles.size(), 100u) << visual;  // more than a box's 12
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const Vec3& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    // the drawn body spans its contact box: 20 x 4 x 4 m about the origin, to 1 mm
    EXPECT_LT((lo - Vec3(-10, -2, -2)).cwiseAbs().maxCoeff(), 1e-3) << visual << " lo " << lo.transpose();
    EXPECT_LT((hi - Vec3(10, 2, 2)).cwiseAbs().maxCoeff(), 1e-3) << visual << " hi " << hi.transpose();
  }
}

TEST_F(VisualKeys, BadVisualsAreErrorsAtTheirKey) {
  std::string e = errorOf(scene("{kind: latice}"));
  EXPECT_NE(e.find("s.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("bodies.jacket.visual.kind: expected one of ship, lattice, mesh, got 'latice' (did you mean 'lattice'?)"),
            std::string::npos)
      << e;
  e = errorOf(scene("{kind: lattice, bayz: 3}"));
  EXPECT_NE(e.find("bodies.jacket.visual.bayz: unknown key (did you mean 'bays'?)"), std::string::npos) << e;
  e = errorOf(scene("{kind: lattice, leg_diameter: -1}"));
  EXPECT_NE(e.find("bodies.jacket.visual"), std::string::npos) << e;
  EXPECT_NE(e.find("leg_diameter"), std::string::npos) << e;
  e = errorOf(scene("{kind: mesh, file: no_such_hull.obj}"));
  EXPECT_NE(e.find("bodies.jacket.visual.file"), std::string::npos) << e;
  EXPECT_NE(e.find("no_such_hull.obj"), std::string::npos) << e;
}

}  // namespace
}  // namespace moonpool::scene
