#include "render/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "crane/crane.hpp"
#include "render/renderer.hpp"
#include "render/text.hpp"

namespace moonpool::render {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Shapes, CraneTipIsWhereTheCraneKinematicsPutIt) {
  crane::CraneDef def;
  def.p_VP = Vec3(-20.0, 15.0, 8.0);
  def.tower_height = 12.0;
  def.boom_length = 60.0;
  def.slew = 1.1;
  def.luff = 0.7;
  const crane::Crane physics(def);
  const CraneLook look{"crane", 0, def.p_VP, def.tower_height, def.boom_length};
  // the same formula in both: equal to round-off of 100 m
  EXPECT_LT((craneTip(look, physics.slew(), physics.luff()) - physics.p_VT()).norm(), 1e-12);

  // the drawn crane reaches the tip and no further than the sheave around it
  const TriMesh mesh = craneMesh(look, def.slew, def.luff);
  EXPECT_TRUE(checkWatertight(beamMesh(Vec3::Zero(), Vec3(1, 2, 3), 0.5)).ok());
  const Vec3 tip = physics.p_VT();
  double nearest = 1e300, farthest_along = -1e300;
  const Vec3 along = (tip - (def.p_VP + Vec3(0, 0, def.tower_height))).normalized();
  for (const Vec3& v : mesh.vertices) {
    nearest = std::min(nearest, (v - tip).norm());
    farthest_along = std::max(farthest_along, (v - tip).dot(along));
  }
  const double sheave_r = 0.6 * 0.04 * def.boom_length;
  EXPECT_LE(farthest_along, sheave_r + 1e-9);
  EXPECT_LE(nearest, std::hypot(sheave_r, 0.3 * 0.04 * def.boom_length) + 1e-9);
}

// The boom seen from the side: its pixels run from the foot to the tip where the kinematics put
// them, and not where another slew would.
TEST(Shapes, CraneBoomIsDrawnWhereItsSlewAndLuffPutIt) {
  RendererDef rd;
  rd.width = 320;
  rd.height = 240;
  std::unique_ptr<Renderer> r;
  try {
    r = std::make_unique<Renderer>(rd);
  } catch (const ContextError& e) {
    GTEST_SKIP() << e.what();
  } catch (const FontError& e) {
    GTEST_SKIP() << e.what();
  }
  const CraneLook look{"crane", -1, Vec3::Zero(), 10.0, 40.0};
  const double slew = kPi / 2, luff = kPi / 4;  // the boom along +y, 45 deg up
  const TriMesh mesh = craneMesh(look, slew, luff);
  RenderScene s;
  s.camera.p_WC = Vec3(150.0, 15.0, 25.0);  // looking along -x: +y to the right, z up
  s.camera.p_WT = Vec3(0.0, 15.0, 25.0);
  s.camera.fov_y = 0.5;
  s.sky.zenith = s.sky.horizon = Vec3(1.0, 1.0, 1.0);  // a white background
  s.meshes.push_back(MeshItem{&mesh, Pose::Identity(), Vec3(0.9, 0.1, 0.1), 1.0});
  const Image img = r->render(s);
  const auto isCrane = [&](const Vec3& p_W) {
    const auto px = projectToPixel(s.camera, rd.width, rd.height, p_W);
    EXPECT_TRUE(px.has_value());
    const Rgba8 c = img.pixel(static_cast<int>(px->x), static_cast<int>(px->y));
    return c.g < 150 && c.b < 150;  // red-shaded, not the white sky
  };
  const Vec3 foot(0.0, 0.0, 10.0), tip = craneTip(look, slew, luff);
  // along the boom's axis, a little short of the tip (the sheave is there too)
  for (double u : {0.15, 0.4, 0.65, 0.9}) EXPECT_TRUE(isCrane(foot + u * (tip - foot))) << u;
  // beyond the tip and where a boom slewed the other way (-y) would be: sky
  EXPECT_FALSE(isCrane(foot + 1.15 * (tip - foot)));
  const Vec3 mirrored = craneTip(look, -slew, luff);
  EXPECT_FALSE(isCrane(foot + 0.7 * (mirrored - foot)));
  // the pedestal column under the foot
  EXPECT_TRUE(isCrane(Vec3(0.0, 0.0, 5.0)));
}

}  // namespace
}  // namespace moonpool::render
