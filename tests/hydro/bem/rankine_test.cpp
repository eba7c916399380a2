#include "hydro/bem/rankine.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/tri_mesh.hpp"

namespace moonpool::hydro::bem {
namespace {

constexpr double kPi = std::numbers::pi;

Panel square(double a) {
  return makePanel({Vec3(-a / 2, -a / 2, 0), Vec3(a / 2, -a / 2, 0), Vec3(a / 2, a / 2, 0), Vec3(-a / 2, a / 2, 0)});
}

// every triangle of a closed mesh as a panel
std::vector<Panel> panelsOf(const TriMesh& m) {
  std::vector<Panel> out;
  for (const auto& t : m.triangles)
    out.push_back(makePanel({m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], m.vertices[t[2]]}));
  return out;
}

// sum over a closed surface of int d/dn_xi (1/|x - xi|) dS = -n_j . grad_x int_j 1/R (flat
// panels): Gauss's theorem gives -4 pi inside, 0 outside, and the principal value -2 pi at a
// point of the surface where it is smooth (a panel centroid)
double fluxOf(const std::vector<Panel>& panels, const Vec3& x, int self) {
  double sum = 0.0;
  for (int j = 0; j < static_cast<int>(panels.size()); ++j)
    sum -= panels[j].normal.dot(rankineExact(panels[j], x, j == self).gradient);
  return sum;
}

TEST(Rankine, SolidAngleOfClosedSurfaces) {
  const std::vector<Panel> sphere = panelsOf(makeSphere(2.0, 8));
  const std::vector<Panel> box = panelsOf(makeBox(Vec3(3.0, 2.0, 1.0), 0.5));
  // the formulas are exact for flat panels: round-off only
  for (const auto* mesh : {&sphere, &box}) {
    EXPECT_NEAR(fluxOf(*mesh, Vec3(0.1, -0.2, 0.05), -1), -4.0 * kPi, 1e-10);
    EXPECT_NEAR(fluxOf(*mesh, Vec3(5.0, 1.0, -0.3), -1), 0.0, 1e-10);
    EXPECT_NEAR(fluxOf(*mesh, (*mesh)[7].centroid, 7), -2.0 * kPi, 1e-10);
  }
}

TEST(Rankine, SquareSelfIntegralClosedForm) {
  // int over a square of side a of 1/r from its centre: 4 a ln(1 + sqrt 2)
  const double a = 1.7;
  const RankineIntegral r = rankineExact(square(a), Vec3::Zero(), true);
  EXPECT_NEAR(r.value, 4.0 * a * std::log(1.0 + std::sqrt(2.0)), 1e-12);
  // the in-plane gradient vanishes at the centre by symmetry, the normal part is the principal value 0
  EXPECT_NEAR(r.gradient.norm(), 0.0, 1e-12);
  // above the centre at height h the normal gradient is minus the solid angle of the square,
  // 4 asin(a^2 / (a^2 + 4 h^2)) (closed form for a rectangle seen from its axis)
  for (double h : {1e-6, 0.3 * a, 4.0 * a}) {
    const RankineIntegral above = rankineExact(square(a), Vec3(0, 0, h), false);
    EXPECT_NEAR(above.gradient.z(), -4.0 * std::asin(a * a / (a * a + 4.0 * h * h)), 1e-9);  // round-off near the fan diagonal
    EXPECT_NEAR(above.gradient.head<2>().norm(), 0.0, 1e-12);
  }
}

// the same integrals by Gauss quadrature on a fine subdivision (points not close to the panel)
RankineIntegral quadrature(const Panel& p, const Vec3& x) {
  static const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  const int n = 40;
  RankineIntegral out;
  // bilinear map of the quad (u, v) in [0, 1]^2
  const auto& v = p.vertices;
  for (int iu = 0; iu < n; ++iu)
    for (int iv = 0; iv < n; ++iv)
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          const double u = (iu + 0.5 + 0.5 * gx[a]) / n, w = (iv + 0.5 + 0.5 * gx[b]) / n;
          const Vec3 xu = (1 - w) * (v[1] - v[0]) + w * (v[2] - v[3]);
          const Vec3 xw = (1 - u) * (v[3] - v[0]) + u * (v[2] - v[1]);
          const Vec3 xi = (1 - u) * (1 - w) * v[0] + u * (1 - w) * v[1] + u * w * v[2] + (1 - u) * w * v[3];
          const double jac = xu.cross(xw).norm() * gw[a] * gw[b] / (4.0 * n * n);
          const Vec3 d = x - xi;
          const double r = d.norm();
          out.value += jac / r;
          out.gradient -= jac * d / (r * r * r);
        }
  return out;
}

TEST(Rankine, ExactMatchesQuadrature) {
  // an irregular, non-planar-free quad (planar: all z = 0 after a rotation)
  const Mat3 R = rotationFromRpy(Vec3(0.3, -0.5, 0.9));
  const Panel p = makePanel({R * Vec3(0, 0, 0), R * Vec3(2.0, 0.2, 0), R * Vec3(1.7, 1.5, 0), R * Vec3(0.2, 1.1, 0)});
  for (const Vec3& local : {Vec3(0.8, 0.6, 0.4), Vec3(3.0, -0.5, 0.0), Vec3(-0.4, 2.0, -1.0), Vec3(1.0, 0.7, -0.3)}) {
    const Vec3 x = R * local;
    const RankineIntegral e = rankineExact(p, x), q = quadrature(p, x);
    // the 40 x 40 x 16-point rule resolves 1/r at 0.3 panel sizes to better than 1e-8
    EXPECT_NEAR(e.value, q.value, 1e-8 * std::abs(q.value));
    EXPECT_NEAR((e.gradient - q.gradient).norm(), 0.0, 1e-7 * q.gradient.norm());
  }
}

TEST(Rankine, FarFieldConvergesToExact) {
  const Panel p = square(1.0);
  const Vec3 dir = Vec3(0.6, 0.3, 0.74).normalized();
  double previous = 0.0;
  for (double radii : {kFarFieldRadii, 2 * kFarFieldRadii}) {
    const Vec3 x = radii * p.radius * dir;
    const RankineIntegral e = rankineExact(p, x), f = rankineOnePoint(p, x);
    const double err = std::abs(f.value - e.value) / e.value;
    // the one-point rule's error is the panel's second moment over distance^2: below 0.2 % at 7 radii
    EXPECT_LT(err, 2e-3);
    EXPECT_LT((f.gradient - e.gradient).norm() / e.gradient.norm(), 1e-2);  // gradient: three times the value's error
    // and falls as 1 / distance^2 (ratio 4 when doubling, within 10 %)
    if (previous > 0.0) {
      EXPECT_NEAR(previous / err, 4.0, 0.4);
    }
    previous = err;
    // rankine() picks one-point beyond kFarFieldRadii
    EXPECT_EQ(rankine(p, x * 1.01).value, rankineOnePoint(p, x * 1.01).value);
  }
}

TEST(Rankine, TriangleWithRepeatedVertex) {
  const Panel t = makePanel({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 1, 0)});
  ASSERT_TRUE(t.triangle());
  const Vec3 x(0.2, 0.3, 0.5);
  const RankineIntegral e = rankineExact(t, x);
  // a quad whose fourth vertex is the midpoint of the hypotenuse covers the same triangle
  const Panel q = makePanel({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0, 1, 0)});
  const RankineIntegral f = rankineExact(q, x);
  EXPECT_NEAR(e.value, f.value, 1e-13);  // round-off
  EXPECT_NEAR((e.gradient - f.gradient).norm(), 0.0, 1e-13);
}

}  // namespace
}  // namespace moonpool::hydro::bem
