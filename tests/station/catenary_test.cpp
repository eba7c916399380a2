// The elastic catenary solver against the textbook closed form, evaluated here on its own:
// geometry from a chosen (H, V), then the solver must give (H, V) back from that geometry.

#include "station/catenary.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>

#include <gtest/gtest.h>

namespace moonpool::station {
namespace {

// a chain-like line in 320 m of water (the OC3 spar's lines: 902.2 m, 698.094 N/m, EA 384.243 MN)
CatenaryLine oc3Line() {
  CatenaryLine l;
  l.length = 902.2;
  l.w = 698.094;
  l.EA = 384.243e6;
  return l;
}

// fairlead (x, z) from the anchor of a fully suspended line, textbook form (Irvine 1981)
Eigen::Vector2d suspendedEnd(const CatenaryLine& l, double H, double V) {
  const double Va = V - l.w * l.length;
  const double x = H / l.w * (std::asinh(V / H) - std::asinh(Va / H)) + H * l.length / l.EA;
  const double z = H / l.w * (std::sqrt(1.0 + (V / H) * (V / H)) - std::sqrt(1.0 + (Va / H) * (Va / H))) +
                   (V * l.length - 0.5 * l.w * l.length * l.length) / l.EA;
  return {x, z};
}

// the same with L - V/w lying on a frictionless seabed
Eigen::Vector2d touchdownEnd(const CatenaryLine& l, double H, double V) {
  const double x = l.length - V / l.w + H / l.w * std::asinh(V / H) + H * l.length / l.EA;
  const double z = H / l.w * (std::sqrt(1.0 + (V / H) * (V / H)) - 1.0) + V * V / (2.0 * l.EA * l.w);
  return {x, z};
}

// the same with seabed friction C_B (the form of FAST's and MAP's quasi-static line):
// x gains C_B w / (2 EA) [max(lam, 0) lam - L_B^2] with lam = L_B - H / (C_B w)
Eigen::Vector2d frictionEnd(const CatenaryLine& l, double H, double V) {
  const double L_B = l.length - V / l.w, cb = l.seabed_friction;
  const double lam = L_B - H / (cb * l.w);
  Eigen::Vector2d p = touchdownEnd(l, H, V);
  p.x() += cb * l.w / (2.0 * l.EA) * (-L_B * L_B + lam * std::max(lam, 0.0));
  return p;
}

// the fairlead by integrating the line's equilibrium along its unstretched length (Simpson):
// tension T(s) = sqrt(H^2 + (V_A + w s)^2), dx/ds = H/T (1 + T/EA), dz/ds = (V_A + w s)/T (1 + T/EA)
Eigen::Vector2d integratedEnd(const CatenaryLine& l, double H, double V) {
  const int n = 4000;
  const double Va = V - l.w * l.length, ds = l.length / n;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i <= n; ++i) {
    const double Vs = Va + l.w * ds * i;
    const double T = std::hypot(H, Vs);
    const double c = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += c * Eigen::Vector2d(H / T, Vs / T) * (1.0 + T / l.EA);
  }
  return sum * ds / 3.0;
}

void expectRelative(double got, double want, double tol, const char* what) {
  EXPECT_NEAR(got, want, tol * std::abs(want)) << what;
}

TEST(Catenary, ClosedFormAgreesWithIntegratedLineEquilibrium) {
  // checks the reference the other tests use, independently of the solver
  const CatenaryLine l = oc3Line();
  const Eigen::Vector2d a = suspendedEnd(l, 1.5e6, 1.2e6), b = integratedEnd(l, 1.5e6, 1.2e6);
  // Simpson with 4000 intervals on a smooth integrand: error far below 1e-9 of the span
  EXPECT_NEAR(a.x(), b.x(), 1e-9 * l.length);
  EXPECT_NEAR(a.y(), b.y(), 1e-9 * l.length);
}

TEST(Catenary, TautLineRecoversTensionsAndOffset) {
  CatenaryLine l = oc3Line();
  // V > w L: the anchor is lifted (no seabed contact even though the seabed is there)
  const double H = 1.5e6, V = 1.2e6;
  const Eigen::Vector2d p = suspendedEnd(l, H, V);
  const CatenarySolution s = solveCatenary(l, p.x(), p.y());
  EXPECT_EQ(s.regime, CatenaryRegime::Suspended);
  // solver tolerance 1e-10 relative; the issue asks for 0.5 %
  expectRelative(s.H, H, 1e-10, "H");
  expectRelative(s.V, V, 1e-10, "V");
  expectRelative(s.fairlead_tension, std::hypot(H, V), 1e-10, "fairlead tension");
  expectRelative(s.anchor_tension, std::hypot(H, V - l.w * l.length), 1e-10, "anchor tension");
  EXPECT_DOUBLE_EQ(s.suspended_length, l.length);
  // the horizontal offset the solution implies, through the independent closed form
  const Eigen::Vector2d q = suspendedEnd(l, s.H, s.V);
  EXPECT_NEAR(q.x(), p.x(), 1e-9 * p.x());  // solver tolerance
  EXPECT_NEAR(q.y(), p.y(), 1e-9 * p.x());
  std::printf("[ taut ] h = %.4f m, v = %.4f m, H = %.6e N (error %.2e), V = %.6e N (error %.2e), %d iterations\n",
              p.x(), p.y(), s.H, s.H / H - 1.0, s.V, s.V / V - 1.0, s.iterations);
  // the same line without a seabed gives the same answer
  l.seabed = false;
  const CatenarySolution f = solveCatenary(l, p.x(), p.y());
  expectRelative(f.H, H, 1e-10, "H without seabed");
}

TEST(Catenary, SlackLineRecoversTensionsAndTouchdownPoint) {
  const CatenaryLine l = oc3Line();
  // V < w L: 902.2 - 2e5 / 698.094 = 615.7 m unstretched on the seabed
  const double H = 1e5, V = 2e5;
  const Eigen::Vector2d p = touchdownEnd(l, H, V);
  const CatenarySolution s = solveCatenary(l, p.x(), p.y());
  EXPECT_EQ(s.regime, CatenaryRegime::Touchdown);
  expectRelative(s.H, H, 1e-10, "H");  // solver tolerance
  expectRelative(s.V, V, 1e-10, "V");
  expectRelative(s.fairlead_tension, std::hypot(H, V), 1e-10, "fairlead tension");
  // frictionless seabed: the anchor only feels H
  EXPECT_DOUBLE_EQ(s.V_anchor, 0.0);
  expectRelative(s.anchor_tension, H, 1e-10, "anchor tension");
  const double L_B = l.length - V / l.w;
  expectRelative(s.suspended_length, V / l.w, 1e-10, "suspended length");
  // touchdown: the seabed part stretched by H / EA
  expectRelative(s.touchdown, L_B * (1.0 + H / l.EA), 1e-10, "touchdown");
  std::printf("[ slack ] h = %.4f m, v = %.4f m, H = %.6e N (error %.2e), V = %.6e N (error %.2e), touchdown %.4f m\n",
              p.x(), p.y(), s.H, s.H / H - 1.0, s.V, s.V / V - 1.0, s.touchdown);
  // the drawn shape passes through the touchdown point and ends at the fairlead
  const auto shape = catenaryShape(l, s, p.x(), p.y(), 50);
  bool has_touchdown = false;
  for (const Eigen::Vector2d& q : shape) has_touchdown |= std::abs(q.x() - s.touchdown) < 1e-9 && q.y() == 0.0;
  EXPECT_TRUE(has_touchdown);
  EXPECT_NEAR(shape.back().x(), p.x(), 1e-8 * p.x());  // closed-form shape at the solver's (H, V)
  EXPECT_NEAR(shape.back().y(), p.y(), 1e-8 * p.x());
}

TEST(Catenary, SeabedFrictionRecoversTensionsAndTouchdownPoint) {
  CatenaryLine l = oc3Line();
  l.seabed_friction = 1.0;
  // 615.7 m on the seabed can hold C_B w L_B = 4.3e5 N: H = 1e5 N dies out before the anchor,
  // H = 6e5 N reaches it with 1.7e5 N left
  const double V = 2e5, L_B = l.length - V / l.w, hold = l.seabed_friction * l.w * L_B;
  for (const double H : {1e5, 6e5}) {
    const Eigen::Vector2d p = frictionEnd(l, H, V);
    const CatenarySolution s = solveCatenary(l, p.x(), p.y());
    EXPECT_EQ(s.regime, CatenaryRegime::Touchdown);
    expectRelative(s.H, H, 1e-10, "H");  // solver tolerance
    expectRelative(s.V, V, 1e-10, "V");
    EXPECT_NEAR(s.H_anchor, std::max(H - hold, 0.0), 1e-9 * H);
    // touchdown: L_B plus the seabed part's stretch, (1/EA) int T over the part in tension
    const double stretch = H < hold ? H * H / (2.0 * hold / L_B * l.EA) : (H * L_B - 0.5 * hold * L_B) / l.EA;
    EXPECT_NEAR(s.touchdown, L_B + stretch, 1e-9 * L_B);
    const auto shape = catenaryShape(l, s, p.x(), p.y(), 40);
    EXPECT_NEAR(shape.back().x(), p.x(), 1e-8 * p.x());  // solver tolerance
    EXPECT_NEAR(shape.back().y(), p.y(), 1e-8 * p.x());
    std::printf("[ friction ] H = %.6e N (error %.2e), anchor H = %.6e N, touchdown %.4f m\n", s.H, s.H / H - 1.0,
                s.H_anchor, s.touchdown);
    // frictionless, the seabed part stretches more: the same geometry needs less tension
    CatenaryLine smooth = l;
    smooth.seabed_friction = 0.0;
    EXPECT_LT(solveCatenary(smooth, p.x(), p.y()).H, s.H);
  }
  // a line stretched along the seabed: e = (1/EA) int T with T falling C_B w per metre
  const double e = 0.5;
  const CatenarySolution flat = solveCatenary(l, l.length + e, 0.0);
  EXPECT_EQ(flat.regime, CatenaryRegime::OnSeabed);
  const double H = flat.H;
  const double int_T = H < l.seabed_friction * l.w * l.length
                           ? H * H / (2.0 * l.seabed_friction * l.w)
                           : l.length * H - 0.5 * l.seabed_friction * l.w * l.length * l.length;
  EXPECT_NEAR(int_T / l.EA, e, 1e-12);  // rounding
}

TEST(Catenary, SuspendedShapeEndsAtTheFairlead) {
  const CatenaryLine l = oc3Line();
  const Eigen::Vector2d p = suspendedEnd(l, 8e5, 9e5);
  const CatenarySolution s = solveCatenary(l, p.x(), p.y());
  const auto shape = catenaryShape(l, s, p.x(), p.y(), 30);
  ASSERT_EQ(shape.size(), 30u);
  // the anchor: the shape's formula at s = 0 cancels to round-off of the line's length scale
  EXPECT_NEAR(shape.front().norm(), 0.0, 1e-12 * l.length);
  EXPECT_NEAR(shape.back().x(), p.x(), 1e-8 * p.x());  // solver tolerance
  EXPECT_NEAR(shape.back().y(), p.y(), 1e-8 * p.x());
}

TEST(Catenary, LineLongerThanNeededLiesSlackOnTheSeabed) {
  const CatenaryLine l = oc3Line();
  // 300 m up and 200 m across: hanging 300 m plus 200 m along the seabed is less than 902 m
  const CatenarySolution s = solveCatenary(l, 200.0, 300.0);
  EXPECT_EQ(s.regime, CatenaryRegime::Slack);
  EXPECT_EQ(s.H, 0.0);
  // hanging length s0 with s0 + w s0^2 / (2 EA) = v
  const double s0 = s.suspended_length;
  EXPECT_NEAR(s0 + l.w * s0 * s0 / (2.0 * l.EA), 300.0, 1e-9);  // rounding
  EXPECT_NEAR(s.V, l.w * s0, 1e-9 * l.w * s0);
  // exactly above the anchor: the same hanging line
  const CatenarySolution above = solveCatenary(l, 0.0, 300.0);
  EXPECT_EQ(above.regime, CatenaryRegime::Slack);
  EXPECT_DOUBLE_EQ(above.V, s.V);
  for (const auto& q : catenaryShape(l, above, 0.0, 300.0, 20)) EXPECT_TRUE(q.allFinite());
}

TEST(Catenary, NoNanExactlyAboveTheAnchorOrBeyondReach) {
  CatenaryLine l = oc3Line();
  for (const bool seabed : {true, false}) {
    l.seabed = seabed;
    // stretched vertically 10 m beyond its length: V = (v - L) EA / L + w L / 2
    const double v = l.length + 10.0;
    const CatenarySolution s = solveCatenary(l, 0.0, v);
    EXPECT_EQ(s.regime, CatenaryRegime::Vertical);
    EXPECT_EQ(s.H, 0.0);
    const double V = 10.0 * l.EA / l.length + 0.5 * l.w * l.length;
    expectRelative(s.V, V, 1e-12, "vertical V");  // rounding
    // continuity: a millimetre off the vertical gives nearly the same tension
    const CatenarySolution n = solveCatenary(l, 1e-3, v);
    EXPECT_TRUE(std::isfinite(n.H) && std::isfinite(n.V));
    expectRelative(n.V, V, 1e-6, "near-vertical V");  // the lean changes V by O((h/L)^2)
    // the horizontal stiffness of the vertical line is the limit of the near-vertical one
    expectRelative(n.dH_dh, s.dH_dh, 1e-3, "near-vertical dH/dh");  // converges like 1/ln(L/h)
    // beyond reach along a slope: the taut solution, consistent with the closed form
    const CatenarySolution t = solveCatenary(l, 900.0, 300.0);
    EXPECT_EQ(t.regime, CatenaryRegime::Suspended);
    const Eigen::Vector2d p = suspendedEnd(l, t.H, t.V);
    EXPECT_NEAR(p.x(), 900.0, 1e-8);  // solver tolerance on 900 m
    EXPECT_NEAR(p.y(), 300.0, 1e-8);
  }
  // a line without seabed whose fairlead is below its anchor hangs in a U: V < 0 at the fairlead
  l.seabed = false;
  const CatenarySolution u = solveCatenary(l, 300.0, -100.0);
  const Eigen::Vector2d p = suspendedEnd(l, u.H, u.V);
  EXPECT_NEAR(p.x(), 300.0, 1e-8);  // solver tolerance
  EXPECT_NEAR(p.y(), -100.0, 1e-8);
}

TEST(Catenary, EveryGeometryGivesFiniteConsistentTensions) {
  CatenaryLine l = oc3Line();
  int solved = 0;
  for (const double cb : {0.0, 1.0})
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 60; ++j) {
      const double h = 1.1 * l.length * i / 60.0, v = -10.0 + 1.1 * l.length * j / 60.0;
      l.seabed_friction = cb;
      const CatenarySolution s = solveCatenary(l, h, v);
      ASSERT_TRUE(std::isfinite(s.H) && std::isfinite(s.V) && std::isfinite(s.dH_dh) && std::isfinite(s.dV_dv))
          << "h " << h << " v " << v;
      ASSERT_GE(s.H, 0.0);
      for (const auto& q : catenaryShape(l, s, h, v, 10)) ASSERT_TRUE(q.allFinite()) << "h " << h << " v " << v;
      if (s.regime == CatenaryRegime::Suspended || s.regime == CatenaryRegime::Touchdown) {
        const Eigen::Vector2d p =
            s.regime == CatenaryRegime::Suspended ? suspendedEnd(l, s.H, s.V)
                                                  : (cb > 0.0 ? frictionEnd(l, s.H, s.V) : touchdownEnd(l, s.H, s.V));
        // solver tolerance, on a span up to 1 km
        ASSERT_NEAR(p.x(), h, 1e-7) << "h " << h << " v " << v;
        ASSERT_NEAR(p.y(), v, 1e-7) << "h " << h << " v " << v;
        ++solved;
      }
    }
  EXPECT_GT(solved, 2000);
}

TEST(Catenary, WarmStartDoesNotChangeTheAnswer) {
  const CatenaryLine l = oc3Line();
  const CatenarySolution cold = solveCatenary(l, 800.0, 250.0);
  for (const auto& [h, v] : {std::pair{700.0, 250.0}, {850.0, 300.0}, {400.0, 600.0}, {880.0, 100.0}}) {
    const CatenarySolution other = solveCatenary(l, h, v);
    const CatenarySolution warm = solveCatenary(l, 800.0, 250.0, &other);
    expectRelative(warm.H, cold.H, 1e-10, "H");  // solver tolerance
    expectRelative(warm.V, cold.V, 1e-10, "V");
  }
}

TEST(Catenary, StiffnessMatchesFiniteDifferences) {
  const CatenaryLine l = oc3Line();
  // touchdown, taut, and a steep suspended case
  for (const auto& [h, v] : {std::pair{800.0, 250.0}, {870.0, 300.0}, {300.0, 850.0}}) {
    const CatenarySolution s = solveCatenary(l, h, v);
    const double d = 1e-3;  // [m]; central differences err by O(d^2)
    const CatenarySolution xp = solveCatenary(l, h + d, v), xm = solveCatenary(l, h - d, v);
    const CatenarySolution zp = solveCatenary(l, h, v + d), zm = solveCatenary(l, h, v - d);
    // relative 1e-5: the difference quotient's rounding (1e-10 H / 1e-3 m) and truncation
    const double scale = std::abs(s.dH_dh) + std::abs(s.dV_dv);
    EXPECT_NEAR(s.dH_dh, (xp.H - xm.H) / (2 * d), 1e-5 * scale) << regimeName(s.regime);
    EXPECT_NEAR(s.dV_dh, (xp.V - xm.V) / (2 * d), 1e-5 * scale) << regimeName(s.regime);
    EXPECT_NEAR(s.dH_dv, (zp.H - zm.H) / (2 * d), 1e-5 * scale) << regimeName(s.regime);
    EXPECT_NEAR(s.dV_dv, (zp.V - zm.V) / (2 * d), 1e-5 * scale) << regimeName(s.regime);
    std::printf("[ stiffness %s ] dH/dh = %.6e N/m (finite difference %.6e)\n", regimeName(s.regime).c_str(), s.dH_dh,
                (xp.H - xm.H) / (2 * d));
  }
}

TEST(Catenary, StiffnessWithSeabedFrictionMatchesFiniteDifferences) {
  CatenaryLine l = oc3Line();
  l.seabed_friction = 1.0;
  // tension dying out on the seabed, and reaching the anchor
  for (const auto& [h, v] : {std::pair{800.0, 250.0}, {850.0, 250.0}}) {
    const CatenarySolution s = solveCatenary(l, h, v);
    ASSERT_EQ(s.regime, CatenaryRegime::Touchdown);
    const double d = 1e-3;  // [m]
    const CatenarySolution xp = solveCatenary(l, h + d, v), xm = solveCatenary(l, h - d, v);
    const CatenarySolution zp = solveCatenary(l, h, v + d), zm = solveCatenary(l, h, v - d);
    const double scale = std::abs(s.dH_dh) + std::abs(s.dV_dv);
    // as without friction: rounding of the difference quotient and O(d^2)
    EXPECT_NEAR(s.dH_dh, (xp.H - xm.H) / (2 * d), 1e-5 * scale);
    EXPECT_NEAR(s.dV_dh, (xp.V - xm.V) / (2 * d), 1e-5 * scale);
    EXPECT_NEAR(s.dH_dv, (zp.H - zm.H) / (2 * d), 1e-5 * scale);
    EXPECT_NEAR(s.dV_dv, (zp.V - zm.V) / (2 * d), 1e-5 * scale);
    std::printf("[ stiffness friction ] anchor H = %.4e N: dH/dh = %.6e N/m (finite difference %.6e)\n", s.H_anchor,
                s.dH_dh, (xp.H - xm.H) / (2 * d));
  }
}

TEST(Catenary, SolveTimePerLineAndStep) {
  const CatenaryLine l = oc3Line();
  // a fairlead surging +-5 m with 0.1 m steps, each solve warm-started from the last
  CatenarySolution s = solveCatenary(l, 850.0, 250.0);
  const int n = 20000;
  int iterations = 0;
  double sum = 0.0;
  // processor time, not wall time: the machine may be shared
  const std::clock_t t0 = std::clock();
  for (int i = 0; i < n; ++i) {
    const double h = 850.0 + 5.0 * std::sin(0.02 * i);
    s = solveCatenary(l, h, 250.0, &s);
    iterations += s.iterations;
    sum += s.H;
  }
  const double us = 1e6 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC / n;
  EXPECT_GT(sum, 0.0);
  std::printf("[ timing ] %.3f us of CPU per warm-started solve, %.2f Newton iterations on H\n", us,
              static_cast<double>(iterations) / n);
  // warm-started Newton converges quadratically from a 0.1 m step
  EXPECT_LE(static_cast<double>(iterations) / n, 5.0);
  // generous bound for a shared machine; the target is a few microseconds
  EXPECT_LT(us, 100.0);
}

}  // namespace
}  // namespace moonpool::station
