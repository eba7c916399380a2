#include "hydro/bem/hull_generators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "engine/error.hpp"

namespace moonpool::hydro::bem {
namespace {

constexpr double kPi = std::numbers::pi;

// volume properties of the immersed panels closed by the waterplane, exact for the panels'
// triangles: V = int z n_z dS, V p_B = int (x^2/2 n_x, y^2/2 n_y, z^2/2 n_z) dS,
// A_wp = -int n_z dS (the divergence theorem; the lid at z = 0 adds nothing to z-weighted terms)
struct WetProperties {
  double volume = 0.0, waterplane = 0.0;
  Vec3 centre = Vec3::Zero();
};

WetProperties wetProperties(const PanelMesh& mesh) {
  WetProperties w;
  Vec3 moment = Vec3::Zero();
  auto tri = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 an = 0.5 * (b - a).cross(c - a);
    // mean of a quadratic over a triangle: the mean of its values at the edge midpoints
    const Vec3 m1 = 0.5 * (a + b), m2 = 0.5 * (b + c), m3 = 0.5 * (c + a);
    const Vec3 sq = (m1.cwiseProduct(m1) + m2.cwiseProduct(m2) + m3.cwiseProduct(m3)) / 3.0;
    w.volume += an.z() * (a.z() + b.z() + c.z()) / 3.0;
    w.waterplane -= an.z();
    moment += 0.5 * an.cwiseProduct(sq);
  };
  for (const Panel& p : mesh.panels) {
    if (p.lid) continue;
    const auto& v = p.vertices;
    tri(v[0], v[1], v[2]);
    if (!p.triangle()) tri(v[0], v[2], v[3]);
  }
  w.centre = moment / w.volume;
  return w;
}

// the same volume from the panels' own centroids, normals and areas (what the solver sees)
double panelVolume(const PanelMesh& mesh) {
  double v = 0.0;
  for (const Panel& p : mesh.panels) v += p.centroid.z() * p.normal.z() * p.area;
  return v;
}

// every panel has a mirror image, vertex for vertex, in y = 0 (flip_y) or x = 0
bool exactlySymmetric(const PanelMesh& mesh, bool flip_y) {
  using Key = std::vector<double>;
  // the distinct vertices, sorted (a triangle's repeated vertex counts once)
  auto key = [](std::array<Vec3, 4> v) {
    for (Vec3& x : v) x += Vec3::Zero();  // -0 becomes +0, so that mirror images sort alike
    std::set<std::array<double, 3>> unique;
    for (const Vec3& x : v) unique.insert({x.x(), x.y(), x.z()});
    Key k;
    for (const auto& x : unique) k.insert(k.end(), x.begin(), x.end());
    return k;
  };
  std::set<Key> all;
  for (const Panel& p : mesh.panels) all.insert(key(p.vertices));
  for (const Panel& p : mesh.panels) {
    auto v = p.vertices;
    for (Vec3& x : v) {
      if (flip_y) x.y() = -x.y();
      else x.x() = -x.x();
    }
    if (!all.count(key(v))) return false;
  }
  return true;
}

void expectClosedAndSymmetric(const Hull& hull) {
  const auto report = checkWatertight(hull.surface);
  EXPECT_TRUE(report.ok()) << report.describe();
  EXPECT_TRUE(exactlySymmetric(hull.immersed, true));
  EXPECT_TRUE(exactlySymmetric(hull.immersed, false));
  const Symmetry found = detectSymmetry(hull.immersed);
  EXPECT_TRUE(found.xz && found.yz);
  // closed at the waterline, normals out (checkMesh's own volume test), no size warning at 0.5 rad/s
  const MeshReport report_bem = checkMesh(hull.immersed, 0.5, 9.81);
  EXPECT_TRUE(report_bem.errors.empty()) << report_bem.errors.front();
  EXPECT_GT(report_bem.volume, 0.0);
  for (const Panel& p : hull.immersed.panels) {
    EXPECT_LE(p.centroid.z(), 0.0);
    EXPECT_GT(p.area, 0.0);
  }
}

TEST(HullGenerators, BoxBargeIsExact) {
  BoxBargeDef d;
  d.length = 80.0;
  d.beam = 10.0;
  d.draft = 5.0;
  d.depth = 8.0;
  d.panel_size = 2.0;
  const Hull hull = makeBoxBargeHull(d);
  expectClosedAndSymmetric(hull);
  const WetProperties w = wetProperties(hull.immersed);
  // flat faces: exact to round-off
  EXPECT_NEAR(w.volume, 80.0 * 10.0 * 5.0, 1e-9);
  EXPECT_NEAR(panelVolume(hull.immersed), 4000.0, 1e-9);
  EXPECT_NEAR(w.waterplane, 800.0, 1e-9);
  EXPECT_NEAR(w.centre.z(), -2.5, 1e-12);
  EXPECT_NEAR(w.centre.x(), 0.0, 1e-12);
  EXPECT_NEAR(meshVolume(hull.surface).volume, 80.0 * 10.0 * 8.0, 1e-8);
  // every panel within the target size: 2 m squares at most
  for (const Panel& p : hull.immersed.panels) EXPECT_LE(p.area, 4.0 + 1e-9);
  for (const Panel& p : hull.immersed.panels) EXPECT_FALSE(p.triangle());
}

TEST(HullGenerators, SphereVolumeConvergesAtSecondOrder) {
  const double r = 5.0, exact = 2.0 / 3.0 * kPi * r * r * r;
  std::vector<double> errors;
  for (double h : {2.0, 1.0, 0.5}) {
    SphereDef d;
    d.radius = r;
    d.panel_size = h;
    const Hull hull = makeSphereHull(d);
    expectClosedAndSymmetric(hull);
    const WetProperties w = wetProperties(hull.immersed);
    errors.push_back(std::abs(w.volume - exact) / exact);
    // the inscribed waterline polygon is smaller than the circle
    EXPECT_LT(w.waterplane, kPi * r * r);
    EXPECT_GT(w.waterplane, 0.97 * kPi * r * r);
    // outward: every normal points away from the centre
    for (const Panel& p : hull.immersed.panels) EXPECT_GT(p.normal.dot(p.centroid), 0.0);
    // centre of buoyancy of a hemisphere: -3 r / 8, to the discretisation error
    EXPECT_NEAR(w.centre.z(), -3.0 * r / 8.0, 0.05 * r);
    std::printf("sphere h = %.2f m: %zu panels, volume error %.3e\n", h, hull.immersed.panels.size(), errors.back());
  }
  // flat panels inscribed in a curved surface: error proportional to h^2, so a ratio near 4
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    EXPECT_GT(errors[i] / errors[i + 1], 3.0);
    EXPECT_LT(errors[i] / errors[i + 1], 5.0);
  }
  EXPECT_LT(errors.back(), 0.01);
}

TEST(HullGenerators, SphereCapBelowTheWaterline) {
  SphereDef d;
  d.radius = 5.0;
  d.centre_z = 2.0;
  d.panel_size = 0.4;
  const Hull hull = makeSphereHull(d);
  expectClosedAndSymmetric(hull);
  const double cap = d.radius - d.centre_z;  // height of the immersed cap [m]
  const double exact = kPi * cap * cap * (3.0 * d.radius - cap) / 3.0;
  const WetProperties w = wetProperties(hull.immersed);
  // second-order discretisation error, about 0.2 % at 0.4 m panels on a 5 m sphere
  EXPECT_NEAR(w.volume / exact, 1.0, 0.005);
  EXPECT_NEAR(w.waterplane / (kPi * (25.0 - 4.0)), 1.0, 0.005);
  // the waterline ring lies exactly on z = 0
  double z_top = -1.0;
  for (const Panel& p : hull.immersed.panels)
    for (const Vec3& v : p.vertices) z_top = std::max(z_top, v.z());
  EXPECT_EQ(z_top, 0.0);
  EXPECT_NEAR(meshVolume(hull.surface).volume / (4.0 / 3.0 * kPi * 125.0), 1.0, 0.005);
}

TEST(HullGenerators, SubmergedSphereIsWhollyImmersed) {
  SphereDef d;
  d.radius = 2.0;
  d.centre_z = -3.0;
  d.panel_size = 0.25;
  const Hull hull = makeSphereHull(d);
  EXPECT_TRUE(exactlySymmetric(hull.immersed, true));
  const WetProperties w = wetProperties(hull.immersed);
  // second-order discretisation error, about 0.6 % at 0.25 m panels on a 2 m sphere (h / r as
  // the 5 m sphere's 0.4 % at 0.5 m, scaled by (h / r)^2)
  EXPECT_NEAR(w.volume / (4.0 / 3.0 * kPi * 8.0), 1.0, 0.01);
  EXPECT_NEAR(w.waterplane, 0.0, 1e-9);  // no waterline
  EXPECT_NEAR(w.centre.z(), -3.0, 1e-9);
  EXPECT_NEAR(meshVolume(hull.surface).volume / w.volume, 1.0, 1e-9);  // the whole hull is wet
}

TEST(HullGenerators, EllipsoidVolume) {
  EllipsoidDef d;
  d.semi_axes = {10.0, 2.5, 2.5};
  d.panel_size = 0.5;
  const Hull hull = makeEllipsoidHull(d);
  expectClosedAndSymmetric(hull);
  const WetProperties w = wetProperties(hull.immersed);
  // second-order discretisation error at 0.5 m panels on 2.5 m semi-axes
  EXPECT_NEAR(w.volume / (2.0 / 3.0 * kPi * 10.0 * 2.5 * 2.5), 1.0, 0.01);
  EXPECT_NEAR(w.waterplane / (kPi * 10.0 * 2.5), 1.0, 0.01);
  EXPECT_NEAR(panelVolume(hull.immersed) / w.volume, 1.0, 1e-9);  // planar quads: the same
}

TEST(HullGenerators, MonohullHasTheBlockCoefficient) {
  MonohullDef d;  // 160.5 x 27.5 x 9 m, Cb 0.58
  d.panel_size = 4.0;
  const Hull hull = makeMonohullHull(d);
  expectClosedAndSymmetric(hull);
  const double lbt = d.length * d.beam * d.draft;
  const WetProperties w = wetProperties(hull.immersed);
  // the tuned exponent makes the triangulated hull exact (bisection to round-off)
  EXPECT_NEAR(w.volume / lbt, d.block_coefficient, 1e-9);
  // the panels' centroid rule on non-planar quads differs from the triangles by far less than 1 %
  EXPECT_NEAR(panelVolume(hull.immersed) / lbt / d.block_coefficient, 1.0, 0.01);
  double x_max = 0.0, y_max = 0.0, z_min = 0.0;
  for (const Panel& p : hull.immersed.panels) {
    for (const Vec3& v : p.vertices) {
      x_max = std::max(x_max, v.x());
      y_max = std::max(y_max, v.y());
      z_min = std::min(z_min, v.z());
    }
  }
  EXPECT_EQ(x_max, 0.5 * d.length);
  EXPECT_EQ(y_max, 0.5 * d.beam);
  EXPECT_EQ(z_min, -d.draft);
  EXPECT_NEAR(w.centre.x(), 0.0, 1e-9);  // fore-aft symmetric
  EXPECT_LT(w.centre.z(), -0.4 * d.draft);
  EXPECT_GT(w.centre.z(), -0.6 * d.draft);
  // rows by girth and columns by length: no panel much larger than the size asked for (a
  // square of side h has radius 0.71 h; skewed panels near the stem a little more)
  double r_max = 0.0;
  for (const Panel& p : hull.immersed.panels) r_max = std::max(r_max, p.radius);
  EXPECT_LT(r_max, 0.9 * d.panel_size);
  std::printf("monohull: %zu panels, largest radius %.2f m at %.1f m panels\n", hull.immersed.panels.size(), r_max, d.panel_size);
  for (double cb : {0.4, 0.7}) {
    d.block_coefficient = cb;
    const WetProperties wc = wetProperties(makeMonohullHull(d).immersed);
    EXPECT_NEAR(wc.volume / lbt, cb, 1e-9);
  }
  // a very full hull needs more panels than 10 m ones: the end columns and keel rows taper to
  // zero breadth, which caps the fullness a coarse mesh can reach
  d.block_coefficient = 0.95;
  d.panel_size = 10.0;
  EXPECT_THROW(makeMonohullHull(d), Error);
  d.panel_size = 4.0;
  EXPECT_NEAR(wetProperties(makeMonohullHull(d).immersed).volume / lbt, 0.95, 1e-9);
}

TEST(HullGenerators, CatamaranDisplacesTwoDemihulls) {
  CatamaranDef d;
  const Hull cat = makeCatamaranHull(d);
  const Hull one = makeMonohullHull(d.demihull);
  expectClosedAndSymmetric(cat);
  const WetProperties wc = wetProperties(cat.immersed), w1 = wetProperties(one.immersed);
  // the same panels, moved: equal to round-off
  EXPECT_NEAR(wc.volume / (2.0 * w1.volume), 1.0, 1e-12);
  EXPECT_NEAR(wc.waterplane / (2.0 * w1.waterplane), 1.0, 1e-12);
  EXPECT_EQ(cat.immersed.panels.size(), 2 * one.immersed.panels.size());
  // the closed surface: two demihulls and the deck box
  const double deck = d.demihull.length * (d.spacing + d.demihull.beam) * d.deck_thickness;
  EXPECT_NEAR(meshVolume(cat.surface).volume / (2.0 * meshVolume(one.surface).volume + deck), 1.0, 1e-12);
  double y_min = 1e9;
  for (const Panel& p : cat.immersed.panels)
    for (const Vec3& v : p.vertices) y_min = std::min(y_min, std::abs(v.y()));
  EXPECT_NEAR(y_min, 0.5 * (d.spacing - d.demihull.beam), 1e-12);
}

// sides of the waterline polygon: the triangles at the centre of the keel
int aroundCount(const PanelMesh& mesh, double z_keel) {
  int n = 0;
  for (const Panel& p : mesh.panels)
    if (p.triangle() && p.vertices[0].z() == z_keel && p.vertices[1].z() == z_keel && p.vertices[2].z() == z_keel) ++n;
  return n;
}

TEST(HullGenerators, SparIsAPolygonalPrism) {
  SparDef d;
  d.diameter = 10.0;
  d.draft = 20.0;
  d.freeboard = 10.0;
  d.top_diameter = 6.0;
  d.panel_size = 1.0;
  const Hull hull = makeSparHull(d);
  expectClosedAndSymmetric(hull);
  const int n = aroundCount(hull.immersed, -d.draft);
  ASSERT_GT(n, 8);
  const double polygon = 0.5 * n * std::sin(2.0 * kPi / n);  // area of the unit-radius n-gon
  const WetProperties w = wetProperties(hull.immersed);
  // flat faces on a polygonal prism: exact to round-off
  EXPECT_NEAR(w.volume / (polygon * 25.0 * 20.0), 1.0, 1e-12);
  EXPECT_NEAR(w.waterplane / (polygon * 25.0), 1.0, 1e-12);
  EXPECT_NEAR(w.centre.z(), -10.0, 1e-9);
  // above water a frustum from radius 5 to 3 over 10 m
  const double frustum = polygon * 10.0 / 3.0 * (25.0 + 15.0 + 9.0);
  EXPECT_NEAR(meshVolume(hull.surface).volume / (polygon * 25.0 * 20.0 + frustum), 1.0, 1e-12);
  // within 1 % of the circular cylinder at 1 m panels on a 5 m radius
  EXPECT_NEAR(w.volume / (kPi * 25.0 * 20.0), 1.0, 0.01);

  d.plate_diameter = 16.0;
  d.plate_thickness = 0.5;
  const Hull plated = makeSparHull(d);
  expectClosedAndSymmetric(plated);
  const int np = aroundCount(plated.immersed, -d.draft);
  const double poly_p = 0.5 * np * std::sin(2.0 * kPi / np);
  EXPECT_NEAR(wetProperties(plated.immersed).volume / (poly_p * (64.0 * 0.5 + 25.0 * 19.5)), 1.0, 1e-12);
}

TEST(HullGenerators, InvalidDefinitionsNameTheField) {
  SparDef d;
  d.plate_diameter = 5.0;
  const auto problems = d.validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("plate_diameter"), std::string::npos);
  BoxBargeDef b;
  b.depth = 1.0;
  EXPECT_THROW(makeBoxBargeHull(b), Error);
  EXPECT_TRUE(BoxBargeDef{}.validate().empty());
  EXPECT_TRUE(CatamaranDef{}.validate().empty());
  MonohullDef m;
  m.block_coefficient = 1.2;
  EXPECT_NE(m.validate().at(0).find("block_coefficient"), std::string::npos);
}

}  // namespace
}  // namespace moonpool::hydro::bem
