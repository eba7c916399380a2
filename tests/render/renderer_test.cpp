#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "render/text.hpp"

namespace moonpool::render {
namespace {

constexpr int kW = 320;
constexpr int kH = 180;

// an 8-bit colour channel must match a float computation within 2 counts: 0.5 of 8-bit
// rounding plus float (gpu) against double (test) arithmetic
constexpr int kColourTol = 2;

int maxChannelDiff(Rgba8 p, const Eigen::Vector3d& expected) {
  const Eigen::Vector3d e = (expected.cwiseMax(0.0).cwiseMin(1.0) * 255.0).array().round();
  return static_cast<int>(
      std::max({std::abs(p.r - e.x()), std::abs(p.g - e.y()), std::abs(p.b - e.z())}));
}

std::unique_ptr<Renderer> makeRenderer(int w = kW, int h = kH,
                                       ContextKind kind = ContextKind::osmesa) {
  RendererDef def;
  def.width = w;
  def.height = h;
  def.context = kind;
  return std::make_unique<Renderer>(def);
}

// skip (not fail) where this machine has no context or font: the engine runs on without video
#define MOONPOOL_MAKE_RENDERER_OR_SKIP(var, ...) \
  std::unique_ptr<Renderer> var;                 \
  try {                                          \
    var = makeRenderer(__VA_ARGS__);             \
  } catch (const ContextError& e) {              \
    GTEST_SKIP() << e.what();                    \
  } catch (const FontError& e) {                 \
    GTEST_SKIP() << e.what();                    \
  }

// world direction of the ray through the centre of pixel (x, y)
Eigen::Vector3d pixelRay(const CameraState& c, int w, int h, int x, int y) {
  const double t = std::tan(0.5 * c.fov_y);
  const double aspect = static_cast<double>(w) / h;
  const double nx = 2.0 * (x + 0.5) / w - 1.0;
  const double ny = 1.0 - 2.0 * (y + 0.5) / h;
  return (rotationCW(c).transpose() * Eigen::Vector3d(nx * t * aspect, ny * t, -1.0)).normalized();
}

// the background of the shaders, in double: sky gradient up, deep water down (no seabed)
Eigen::Vector3d expectedBackground(const RenderScene& s, const Eigen::Vector3d& d) {
  if (d.z() >= 0.0) return s.sky.horizon + std::sqrt(d.z()) * (s.sky.zenith - s.sky.horizon);
  return s.sea.deep_colour;
}

RenderScene levelView() {
  RenderScene s;
  s.camera.p_WC = Eigen::Vector3d(0.0, 0.0, 10.0);
  s.camera.p_WT = Eigen::Vector3d(100.0, 0.0, 10.0);
  s.camera.fov_y = 0.8;
  return s;
}

TEST(Renderer, SkyAboveHorizonAndDeepWaterBelowFollowTheirFormula) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  const RenderScene s = levelView();
  const Image img = r->render(s);
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  int sky = 0, sea = 0;
  for (int y = 0; y < kH; y += 3) {
    for (int x = 0; x < kW; x += 7) {
      const Eigen::Vector3d d = pixelRay(s.camera, kW, kH, x, y);
      if (std::abs(d.z()) < 0.01) continue;  // the horizon row itself
      (d.z() > 0 ? sky : sea) += 1;
      ASSERT_LE(maxChannelDiff(img.pixel(x, y), expectedBackground(s, d)), kColourTol)
          << "pixel " << x << "," << y;
      EXPECT_EQ(img.pixel(x, y).a, 255);
    }
  }
  // the level camera puts the horizon across the middle: both halves were sampled
  EXPECT_GT(sky, 500);
  EXPECT_GT(sea, 500);
}

TEST(Renderer, SeabedSeenThroughWaterFadesWithPathLength) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  s.camera.p_WT = Eigen::Vector3d(100.0, 0.0, -30.0);
  s.seabed.enabled = true;
  s.seabed.depth = 20.0;
  s.sea.visibility = 30.0;
  const Image img = r->render(s);
  const Eigen::Vector3d sun = s.light.to_sun_W.normalized();
  const Eigen::Vector3d lit = s.seabed.colour.cwiseProduct(
      Eigen::Vector3d::Constant(s.light.ambient) + std::max(sun.z(), 0.0) * s.light.sun_colour);
  int checked = 0;
  for (int y = kH / 2 + 5; y < kH; y += 4) {
    for (int x = 0; x < kW; x += 9) {
      const Eigen::Vector3d d = pixelRay(s.camera, kW, kH, x, y);
      ASSERT_LT(d.z(), 0.0);
      // ray from z = 10 to z = -20: length 30 / -d_z, of which the part below z = 0 is 20 / 30
      const double under = (30.0 / -d.z()) * (20.0 / 30.0);
      const double keep = std::exp(-under / s.sea.visibility);
      const Eigen::Vector3d expected = keep * lit + (1.0 - keep) * s.sea.deep_colour;
      ASSERT_LE(maxChannelDiff(img.pixel(x, y), expected), kColourTol) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(Renderer, FlatSeaReflectsTheSkyAndBlendsWithFresnelOpacity) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  s.camera.p_WT = Eigen::Vector3d(30.0, 0.0, 0.0);
  s.light.specular = 0.0;
  // a light surface colour far from the deep-water colour makes the blend weight visible
  s.sea.colour = Eigen::Vector3d(0.9, 0.8, 0.7);
  s.sea.opacity = 0.3;
  sampleSeaGrid(
      s.sea, [](double, double) { return 0.0; }, Eigen::Vector2d(-2000.0, -2000.0),
      Eigen::Vector2d(2000.0, 2000.0), 9, 9);
  const Image img = r->render(s);
  const Eigen::Vector3d sun = s.light.to_sun_W.normalized();
  const Eigen::Vector3d lit = s.sea.colour.cwiseProduct(
      Eigen::Vector3d::Constant(s.light.ambient) + std::max(sun.z(), 0.0) * s.light.sun_colour);
  int checked = 0;
  for (int y = 0; y < kH; y += 4) {
    for (int x = 0; x < kW; x += 9) {
      const Eigen::Vector3d d = pixelRay(s.camera, kW, kH, x, y);
      // only rays meeting the water well inside the grid and the far plane
      if (d.z() > -0.05) continue;
      // schlick fresnel with cos = n . to_eye = -d_z weighs the sky reflected about the level
      // surface (elevation -d_z) against the lit water, then "over" compositing on deep water
      const double f = 0.02 + 0.98 * std::pow(1.0 + d.z(), 5.0);
      const double alpha = s.sea.opacity + f * (1.0 - s.sea.opacity);
      const Eigen::Vector3d sky = s.sky.horizon + std::sqrt(-d.z()) * (s.sky.zenith - s.sky.horizon);
      const Eigen::Vector3d surface = (1.0 - f) * lit + f * sky;
      const Eigen::Vector3d expected = alpha * surface + (1.0 - alpha) * s.sea.deep_colour;
      ASSERT_LE(maxChannelDiff(img.pixel(x, y), expected), kColourTol) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

// Under the surface: water all round in the deep-water colour (no sky), and a body fading
// towards it with its distance, 1 - exp(-L / visibility).
TEST(Renderer, UnderwaterEyeSeesWaterColourAndFog) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  s.camera.p_WC = Eigen::Vector3d(0.0, 0.0, -5.0);
  s.camera.p_WT = Eigen::Vector3d(100.0, 0.0, -5.0);
  s.light.specular = 0.0;
  s.sea.visibility = 20.0;
  const TriMesh box = makeBox(Eigen::Vector3d(4.0, 4.0, 4.0));
  s.meshes.push_back(MeshItem{&box, Eigen::Isometry3d(Eigen::Translation3d(20.0, 0.0, -5.0)),
                              Eigen::Vector3d(0.9, 0.9, 0.2), 1.0});
  const Image img = r->render(s);
  int water = 0;
  for (int y = 0; y < kH; y += 5) {
    for (int x = 0; x < kW; x += 7) {
      const Eigen::Vector3d d = pixelRay(s.camera, kW, kH, x, y);
      // rays that miss the box (its face spans |y|, |z + 5| < 2 at x = 18): water up and down
      const Eigen::Vector3d hit = d * (18.0 / d.x());
      if (d.x() > 0.0 && std::abs(hit.y()) < 2.5 && std::abs(hit.z()) < 2.5) continue;
      ASSERT_LE(maxChannelDiff(img.pixel(x, y), s.sea.deep_colour), kColourTol) << x << "," << y;
      ++water;
    }
  }
  EXPECT_GT(water, 500);
  // the face towards the eye (normal -x, away from the sun: ambient only) 18 m off along the axis
  const Eigen::Vector3d lit = s.light.ambient * Eigen::Vector3d(0.9, 0.9, 0.2);
  const int cx = kW / 2, cy = kH / 2;
  const Eigen::Vector3d d = pixelRay(s.camera, kW, kH, cx, cy);
  const double keep = std::exp(-(18.0 / d.x()) / s.sea.visibility);
  EXPECT_LE(maxChannelDiff(img.pixel(cx, cy), keep * lit + (1.0 - keep) * s.sea.deep_colour), kColourTol);
}

// convex hull (andrew's monotone chain) of projected points, counter-clockwise in (x, y)
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// signed distance to a counter-clockwise convex polygon: positive inside [px]
double insideDistance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  double d = 1e300;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i];
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - a;
    d = std::min(d, (e.x() * (q - a).y() - e.y() * (q - a).x()) / e.norm());
  }
  return d;
}

TEST(Renderer, BoxSilhouetteSitsWhereItsCornersProject) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s;
  s.camera.p_WC = Eigen::Vector3d(-45.0, -25.0, 14.0);
  s.camera.p_WT = Eigen::Vector3d(0.0, 0.0, 9.0);
  s.light.specular = 0.0;
  const Eigen::Vector3d size(12.0, 8.0, 6.0);
  const TriMesh box = makeBox(size);
  MeshItem item;
  item.mesh = &box;
  item.X_WB =
      Eigen::Translation3d(2.0, 1.0, 9.0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  item.colour = Eigen::Vector3d(0.85, 0.15, 0.1);
  s.meshes.push_back(item);
  const Image img = r->render(s);

  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p_B(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(),
                              ((i & 4) ? 0.5 : -0.5) * size.z());
    const auto px = projectToPixel(s.camera, kW, kH, item.X_WB * p_B);
    ASSERT_TRUE(px.has_value());
    corners.emplace_back(px->x, px->y);
  }
  const auto hull = convexHull(corners);
  int inside = 0, outside = 0;
  for (int y = 0; y < kH; y += 2) {
    for (int x = 0; x < kW; x += 2) {
      const double d = insideDistance(hull, Eigen::Vector2d(x + 0.5, y + 0.5));
      const Eigen::Vector3d bg = expectedBackground(s, pixelRay(s.camera, kW, kH, x, y));
      // 1.5 px keeps clear of the rasterised edge (pixel centres within ~0.7 px may go either way)
      if (d > 1.5) {
        ++inside;
        // a lit red face is far from any sky or water colour
        EXPECT_GT(maxChannelDiff(img.pixel(x, y), bg), 40) << x << "," << y;
      } else if (d < -1.5) {
        ++outside;
        ASSERT_LE(maxChannelDiff(img.pixel(x, y), bg), kColourTol) << x << "," << y;
      }
    }
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 5000);

  // each face seen by the eye shows exactly lambert: colour (ambient + max(n . sun, 0) sun)
  const Eigen::Vector3d sun = s.light.to_sun_W.normalized();
  int faces_seen = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const Eigen::Vector3d n_W = item.X_WB.linear() * (sign * Eigen::Vector3d::Unit(axis));
      const Eigen::Vector3d c_W =
          item.X_WB * (0.5 * sign * size(axis) * Eigen::Vector3d::Unit(axis));
      if (n_W.dot(s.camera.p_WC - c_W) <= 0.0) continue;
      const auto px = projectToPixel(s.camera, kW, kH, c_W);
      ASSERT_TRUE(px.has_value());
      const Eigen::Vector3d expected =
          item.colour.cwiseProduct(Eigen::Vector3d::Constant(s.light.ambient) +
                                   std::max(n_W.dot(sun), 0.0) * s.light.sun_colour);
      EXPECT_LE(
          maxChannelDiff(img.pixel(static_cast<int>(px->x), static_cast<int>(px->y)), expected),
          kColourTol)
          << "face axis " << axis << " sign " << sign;
      ++faces_seen;
    }
  }
  EXPECT_EQ(faces_seen, 3);
}

TEST(Renderer, TranslucentMeshBlendsOverTheBackground) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  s.light.specular = 0.0;
  // one square facing the eye (normal -x), 20 m ahead, spanning 4 m around the view axis
  TriMesh quad;
  quad.vertices = {{20, -2, 8}, {20, 2, 8}, {20, 2, 12}, {20, -2, 12}};
  quad.triangles = {{0, 2, 1}, {0, 3, 2}};
  MeshItem item;
  item.mesh = &quad;
  item.colour = Eigen::Vector3d(0.9, 0.9, 0.2);
  item.opacity = 0.4;
  s.meshes.push_back(item);
  const Image img = r->render(s);
  const Eigen::Vector3d sun = s.light.to_sun_W.normalized();
  const Eigen::Vector3d lit = item.colour.cwiseProduct(
      Eigen::Vector3d::Constant(s.light.ambient) + std::max(-sun.x(), 0.0) * s.light.sun_colour);
  for (int y = kH / 2 - 10; y < kH / 2 + 10; y += 3) {
    const int x = kW / 2;
    const Eigen::Vector3d bg = expectedBackground(s, pixelRay(s.camera, kW, kH, x, y));
    EXPECT_LE(maxChannelDiff(img.pixel(x, y), 0.4 * lit + 0.6 * bg), kColourTol) << y;
  }
}

TEST(Renderer, MarkerShowsItsColourAtItsProjectedCentre) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  Marker m;
  m.p_W = Eigen::Vector3d(40.0, 5.0, 14.0);
  m.radius = 2.0;
  m.colour = Eigen::Vector3d(1.0, 0.5, 0.0);
  s.markers.push_back(m);
  const Image img = r->render(s);
  const auto c = projectToPixel(s.camera, kW, kH, m.p_W);
  ASSERT_TRUE(c.has_value());
  // the rim shade is 1 where the (interpolated, tessellated) normal faces the eye: within
  // 0.4 (1 - cos(pi / 16)) = 0.8 % of the colour, plus rounding
  EXPECT_LE(maxChannelDiff(img.pixel(static_cast<int>(c->x), static_cast<int>(c->y)), m.colour), 4);
  // apparent radius: atan(r / d) in pixels, and just outside it the sky again
  const double radius_px = std::atan(m.radius / c->depth) / (0.5 * s.camera.fov_y) * 0.5 * kH;
  const int x_out = static_cast<int>(c->x + radius_px + 2.0);
  const Eigen::Vector3d bg =
      expectedBackground(s, pixelRay(s.camera, kW, kH, x_out, static_cast<int>(c->y)));
  EXPECT_LE(maxChannelDiff(img.pixel(x_out, static_cast<int>(c->y)), bg), kColourTol);
  const int x_in = static_cast<int>(c->x + radius_px - 2.0);
  EXPECT_GT(maxChannelDiff(img.pixel(x_in, static_cast<int>(c->y)), bg), 40);
}

TEST(Renderer, LineHasItsWidthInPixels) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  Polyline line;
  line.points_W = {Eigen::Vector3d(50.0, -40.0, 16.0), Eigen::Vector3d(50.0, 40.0, 16.0)};
  line.colour = Eigen::Vector3d(0.1, 0.9, 0.2);
  line.width = 5.0;
  s.lines.push_back(line);
  const Image img = r->render(s);
  const auto mid = projectToPixel(s.camera, kW, kH, Eigen::Vector3d(50.0, 0.0, 16.0));
  ASSERT_TRUE(mid.has_value());
  const int x = static_cast<int>(mid->x);
  int covered = 0;
  for (int y = 0; y < kH; ++y) {
    if (maxChannelDiff(img.pixel(x, y), line.colour) <= kColourTol) ++covered;
  }
  // a 5 px ribbon covers 5 pixel centres per column (a horizontal line: exactly, up to edge ties)
  EXPECT_NEAR(covered, 5, 1);
  EXPECT_LE(maxChannelDiff(img.pixel(x, static_cast<int>(mid->y)), line.colour), kColourTol);
}

TEST(Renderer, LineThroughTheEyeIsClippedNotDropped) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  Polyline line;
  // from behind the eye to far ahead, offset below the view axis
  line.points_W = {Eigen::Vector3d(-20.0, 0.0, 8.0), Eigen::Vector3d(200.0, 0.0, 8.0)};
  line.colour = Eigen::Vector3d(1.0, 0.0, 1.0);
  line.width = 3.0;
  s.lines.push_back(line);
  const Image img = r->render(s);
  const auto far_end = projectToPixel(s.camera, kW, kH, Eigen::Vector3d(150.0, 0.0, 8.0));
  ASSERT_TRUE(far_end.has_value());
  EXPECT_LE(maxChannelDiff(img.pixel(static_cast<int>(far_end->x), static_cast<int>(far_end->y)),
                           line.colour),
            kColourTol);
}

TEST(Renderer, TextOverlayChangesPixelsOnlyWhereDrawn) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  const Image plain = r->render(s);
  TextLabel label;
  label.text = "t = 12.5 s";
  label.x = 20.0;
  label.y = 30.0;
  label.colour = Eigen::Vector3d(1.0, 1.0, 0.0);
  s.labels.push_back(label);
  const Image with_text = r->render(s);
  const GlyphAtlas atlas(findFontPath(), RendererDef().font_size);
  // text box: ten glyph advances wide, one line high, plus the 1 px shadow
  const int x0 = 20, x1 = 20 + 10 * atlas.glyph('t').advance + 2;
  const int y0 = 30, y1 = 30 + atlas.lineHeight() + 2;
  int changed = 0, yellow = 0, stray = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Rgba8 a = plain.pixel(x, y), b = with_text.pixel(x, y);
      if (a.r == b.r && a.g == b.g && a.b == b.b) continue;
      const bool in_box = x >= x0 && x < x1 && y >= y0 && y < y1;
      (in_box ? changed : stray) += 1;
      if (b.r > 240 && b.g > 240 && b.b < 40) ++yellow;
    }
  }
  EXPECT_EQ(stray, 0);
  // ten characters (eight with ink) of an 18 px font ink a few hundred pixels
  EXPECT_GT(changed, 150);
  // full-coverage texels show the label colour itself
  EXPECT_GT(yellow, 20);
}

TEST(Renderer, SameSceneGivesIdenticalImagesAndBothContextsAgree) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  const TriMesh box = makeBox(Eigen::Vector3d(5.0, 5.0, 5.0));
  MeshItem item;
  item.mesh = &box;
  item.X_WB =
      Eigen::Translation3d(30.0, 0.0, 9.0) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  s.meshes.push_back(item);
  sampleSeaGrid(
      s.sea, [](double x, double y) { return 0.5 * std::sin(0.2 * x + 0.1 * y); },
      Eigen::Vector2d(-100, -100), Eigen::Vector2d(100, 100), 40, 40);
  s.labels.push_back(TextLabel{"det", 5, 5, Eigen::Vector3d(1, 1, 1)});
  const Image a = r->render(s);
  const Image b = r->render(s);
  EXPECT_EQ(a.rgba, b.rgba);
  std::unique_ptr<Renderer> egl;
  try {
    egl = makeRenderer(kW, kH, ContextKind::egl_surfaceless);
  } catch (const ContextError& e) {
    GTEST_SKIP() << "egl: " << e.what();
  }
  EXPECT_EQ(egl->render(s).rgba, a.rgba);
}

TEST(Renderer, InvalidSceneIsRejectedWithTheFieldName) {
  MOONPOOL_MAKE_RENDERER_OR_SKIP(r);
  RenderScene s = levelView();
  s.meshes.push_back(MeshItem{});
  s.sea.heights = {0.0, 0.0, 0.0};
  try {
    r->render(s);
    FAIL() << "a null mesh must be rejected";
  } catch (const RenderError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("meshes[0].mesh"), std::string::npos) << message;
    EXPECT_NE(message.find("sea.heights"), std::string::npos) << message;
  }
}

TEST(Renderer, InvalidDefinitionAndMissingFontAreCleanErrors) {
  RendererDef def;
  def.width = 0;
  EXPECT_THROW(Renderer{def}, RenderError);
  RendererDef no_font;
  no_font.font_path = "/nonexistent/font.ttf";
  EXPECT_THROW(Renderer{no_font}, FontError);
}

}  // namespace
}  // namespace moonpool::render
