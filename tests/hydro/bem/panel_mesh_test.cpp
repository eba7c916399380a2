#include "hydro/bem/panel_mesh.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "engine/tri_mesh.hpp"

namespace moonpool::hydro::bem {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PanelMesh, MakePanel) {
  const Panel q = makePanel({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0)});
  EXPECT_DOUBLE_EQ(q.area, 2.0);
  EXPECT_NEAR((q.centroid - Vec3(1, 0.5, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((q.normal - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(q.radius, std::sqrt(1.25));
  EXPECT_FALSE(q.triangle());
  // triangle: centroid at the vertex mean, normal by the right-hand rule
  const Panel t = makePanel({Vec3(0, 0, 0), Vec3(0, 3, 0), Vec3(0, 0, 3), Vec3(0, 0, 3)});
  EXPECT_TRUE(t.triangle());
  EXPECT_DOUBLE_EQ(t.area, 4.5);
  EXPECT_NEAR((t.centroid - Vec3(0, 1, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((t.normal - Vec3::UnitX()).norm(), 0.0, 1e-15);
  // a trapezoid's area centroid is not its vertex mean
  const Panel z = makePanel({Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(3, 1, 0), Vec3(1, 1, 0)});
  EXPECT_NEAR(z.centroid.y(), (1.0 / 3.0) * (4.0 + 2.0 * 2.0) / (4.0 + 2.0), 1e-15);  // h (a + 2b) / 3 (a + b)
}

TEST(PanelMesh, ImmersedBoxHydrostaticsExact) {
  // box L x B x H centred at z = 0.5 (draft T = H/2 - 0.5), clipped at z = 0
  const double L = 6.0, B = 2.0, H = 4.0;
  TriMesh box = makeBox(Vec3(L, B, H), 1.0);
  for (auto& v : box.vertices) v.z() += 0.5;
  const PanelMesh mesh = immersedPanels(box, "box");
  const double T = H / 2 - 0.5;
  const PanelHydrostatics h = panelHydrostatics(mesh);
  // flat panels and the quadratic-exact rule: exact to round-off
  EXPECT_NEAR(h.volume, L * B * T, 1e-12 * L * B * T);
  EXPECT_NEAR((h.p_B - Vec3(0, 0, -T / 2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(h.waterplane_area, L * B, 1e-12);
  EXPECT_NEAR(h.waterplane_x, 0.0, 1e-12);
  EXPECT_NEAR(h.waterplane_xx, B * L * L * L / 12.0, 1e-11);
  EXPECT_NEAR(h.waterplane_yy, L * B * B * B / 12.0, 1e-11);
  EXPECT_NEAR(h.waterplane_xy, 0.0, 1e-12);
  const MeshReport r = checkMesh(mesh, 1.0, 9.81);
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_NEAR(r.volume, L * B * T, 1e-12);
  for (const Panel& p : mesh.panels) EXPECT_LE(p.centroid.z(), 0.0);
}

TEST(PanelMesh, LidCoversTheWaterplane) {
  TriMesh sphere = makeSphere(3.0, 12);
  for (auto& v : sphere.vertices) v.z() += 0.7;  // the waterline cuts through panels
  PanelMesh mesh = immersedPanels(sphere, "sphere");
  const int hull = mesh.hullCount();
  const PanelHydrostatics h = panelHydrostatics(mesh);
  addLid(mesh, 0.5);
  EXPECT_EQ(mesh.hullCount(), hull);
  ASSERT_GT(mesh.lidCount(), 20);
  double lid_area = 0.0, largest = 0.0;
  for (const Panel& p : mesh.panels) {
    if (!p.lid) continue;
    lid_area += p.area;
    largest = std::max(largest, p.radius);
    EXPECT_NEAR(p.normal.z(), -1.0, 1e-12);
    EXPECT_NEAR(p.centroid.z(), -kLidDepthFraction * 0.5, 1e-15);
  }
  // the cells are clipped exactly by the waterline polygon: the areas agree to round-off
  EXPECT_NEAR(lid_area, h.waterplane_area, 1e-10 * lid_area);
  // pieces of cells: a centroid is at most 2/3 of a cell diagonal from a vertex
  EXPECT_LE(largest, 2.0 / 3.0 * 0.5 * std::sqrt(2.0) + 1e-12);
  // volume and hydrostatics ignore the lid
  EXPECT_DOUBLE_EQ(panelHydrostatics(mesh).volume, h.volume);
  EXPECT_THROW(addLid(mesh, 0.5), Error);  // a second lid
}

TEST(PanelMesh, LidOfTwoHullsAndRejections) {
  // two boxes side by side: two waterline loops, each lidded
  TriMesh a = makeBox(Vec3(4, 1, 2), 0.5), b = a;
  for (auto& v : a.vertices) v.y() += 2.0;
  for (auto& v : b.vertices) v.y() -= 2.0;
  append(a, b);
  PanelMesh two = immersedPanels(a, "two");
  addLid(two, 0.5);
  double area = 0.0;
  for (const Panel& p : two.panels)
    if (p.lid) area += p.area;
  EXPECT_NEAR(area, 8.0, 1e-12);
  EXPECT_EQ(two.lidCount(), 2 * 8 * 2);
  // a fully submerged body has no waterline
  TriMesh deep = makeSphere(1.0, 8);
  for (auto& v : deep.vertices) v.z() -= 3.0;
  PanelMesh d = immersedPanels(deep, "deep");
  EXPECT_THROW(addLid(d, 0.3), Error);
  // an L-shaped waterline is not convex
  TriMesh l1 = makeBox(Vec3(4, 1, 2), 0.5), l2 = makeBox(Vec3(1, 3, 2), 0.5);
  for (auto& v : l2.vertices) v += Vec3(1.5, 2.0, 0.0);
  for (auto& v : l1.vertices) v.y() += 0.0;
  append(l1, l2);
  weldVertices(l1);
  PanelMesh l = immersedPanels(l1, "l");
  EXPECT_THROW(addLid(l, 0.5), Error);
}

// a box of quads, L x B x T below z = 0, n cells per metre
PanelMesh quadBox(double L, double B, double T, double x0, int n) {
  std::vector<std::array<Vec3, 4>> quads;
  const auto face = [&](const Vec3& o, const Vec3& u, const Vec3& v, int nu, int nv) {
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const Vec3 p = o + u * (double(i) / nu) + v * (double(j) / nv);
        quads.push_back({p, p + u / nu, p + u / nu + v / nv, p + v / nv});
      }
  };
  const Vec3 c(x0 - L / 2, -B / 2, -T);
  face(c, Vec3(0, B, 0), Vec3(L, 0, 0), int(B * n), int(L * n));                        // bottom, normal -z
  face(c, Vec3(L, 0, 0), Vec3(0, 0, T), int(L * n), int(T * n));                        // y = -B/2, normal -y
  face(c + Vec3(0, B, 0), Vec3(0, 0, T), Vec3(L, 0, 0), int(T * n), int(L * n));        // y = +B/2
  face(c, Vec3(0, 0, T), Vec3(0, B, 0), int(T * n), int(B * n));                        // x = -L/2
  face(c + Vec3(L, 0, 0), Vec3(0, B, 0), Vec3(0, 0, T), int(B * n), int(T * n));        // x = +L/2
  return panelsFromQuads(quads, "box");
}

TEST(PanelMesh, SymmetryAndFundamentalPart) {
  const PanelMesh box = quadBox(4, 2, 1, 0.0, 2);
  EXPECT_NEAR(checkMesh(box, 1.0, 9.81).volume, 8.0, 1e-12);  // outward quads
  const Symmetry s = detectSymmetry(box);
  EXPECT_TRUE(s.xz);
  EXPECT_TRUE(s.yz);
  EXPECT_EQ(4 * static_cast<int>(fundamentalPart(box, s).panels.size()), static_cast<int>(box.panels.size()));
  EXPECT_EQ(2 * static_cast<int>(fundamentalPart(box, Symmetry{true, false}).panels.size()),
            static_cast<int>(box.panels.size()));
  // shifted along x: the xz plane only
  const Symmetry t = detectSymmetry(quadBox(4, 2, 1, 0.3, 2));
  EXPECT_TRUE(t.xz);
  EXPECT_FALSE(t.yz);
}

TEST(PanelMesh, CheckMeshReportsProblems) {
  PanelMesh box = immersedPanels(makeBox(Vec3(4, 2, 2), 1.0), "box");
  // a panel missing: open below the waterline
  PanelMesh open = box;
  open.panels.erase(open.panels.begin() + 3);
  EXPECT_FALSE(checkMesh(open, 1.0, 9.81).errors.empty());
  // a waterline panel missing: the waterline no longer closes either
  PanelMesh notch = box;
  for (std::size_t i = 0; i < notch.panels.size(); ++i) {
    if (std::abs(notch.panels[i].centroid.x()) < 1.5 && notch.panels[i].normal.y() > 0.5 && notch.panels[i].centroid.z() > -0.5) {
      notch.panels.erase(notch.panels.begin() + static_cast<long>(i));
      break;
    }
  }
  bool waterline = false;
  for (const std::string& e : checkMesh(notch, 1.0, 9.81).errors) waterline = waterline || e.find("waterline is not closed") != std::string::npos;
  EXPECT_TRUE(waterline);
  // inside out: negative volume
  PanelMesh inverted = box;
  for (Panel& p : inverted.panels) {
    std::swap(p.vertices[1], p.vertices[3]);
    if (p.triangle()) std::swap(p.vertices[1], p.vertices[2]);
    p = makePanel(p.vertices);
  }
  const MeshReport r = checkMesh(inverted, 1.0, 9.81);
  ASSERT_FALSE(r.errors.empty());
  EXPECT_NE(r.errors.back().find("normals"), std::string::npos);
  // panels of radius 0.75 m against omega = 4 rad/s (lambda = 3.85 m, an eighth 0.48 m): warned
  EXPECT_FALSE(checkMesh(box, 4.0, 9.81).warnings.empty());
  EXPECT_TRUE(checkMesh(box, 2.0, 9.81).warnings.empty());
  // halves of 1 m squares: centroid to the far corner sqrt(5)/3
  EXPECT_NEAR(checkMesh(box, 2.0, 9.81).max_panel_radius, std::sqrt(5.0) / 3.0, 1e-12);
}

}  // namespace
}  // namespace moonpool::hydro::bem
