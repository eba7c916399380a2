#include "hydro/bem/solver.hpp"
#include "tests/support/wamit_data.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "hydro/bem/hull_generators.hpp"
#include "hydro/wamit_reader.hpp"

namespace moonpool::hydro::bem {
namespace {

constexpr double kPi = std::numbers::pi;

BemBody sphereBody(double panel_size, bool lid, double centre_z = 0.0, double radius = 5.0) {
  BemBody b;
  b.mesh = makeSphereHull(SphereDef{radius, centre_z, panel_size}).immersed;
  if (lid) addLid(b.mesh, panel_size);
  return b;
}

SolveSettings wamitSettings() {
  SolveSettings s;
  s.rho = 1000.0;  // the public WAMIT runs
  s.g = 9.81;
  return s;
}

// database frequencies in [lo, hi] where the damping of every listed dof exceeds 5 % of its
// peak over the whole set (the wave band), thinned to at most `count`
std::vector<int> waveBand(const HydroDatabase& db, const std::vector<int>& dofs, double lo, double hi, int count) {
  std::vector<int> band;
  for (int k = 0; k < static_cast<int>(db.omega.size()); ++k) {
    if (db.omega[k] < lo || db.omega[k] > hi) continue;
    bool ok = true;
    for (int d : dofs) {
      double peak = 0.0;
      for (const auto& b : db.damping) peak = std::max(peak, b(d, d));
      ok = ok && db.damping[k](d, d) > 0.05 * peak;
    }
    if (ok) band.push_back(k);
  }
  std::vector<int> out;
  for (int i = 0; i < count && !band.empty(); ++i)
    out.push_back(band[(band.size() - 1) * i / std::max(1, count - 1)]);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// largest error of our values against WAMIT's over the band, relative to the peak of WAMIT's
// values over the band (relative to the local value would blow up where a coefficient crosses 0)
struct BandError {
  std::vector<double> ours, theirs;
  void add(double a, double b) {
    ours.push_back(a);
    theirs.push_back(b);
  }
  double relative() const {
    double peak = 0.0, err = 0.0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      peak = std::max(peak, std::abs(theirs[i]));
      err = std::max(err, std::abs(ours[i] - theirs[i]));
    }
    return err / peak;
  }
};

TEST(BemSolver, RejectsFiniteDepthAndEmptyMeshes) {
  SolveSettings s;
  s.depth = 50.0;
  const std::vector<std::string> problems = s.validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("finite water depth is not implemented"), std::string::npos);
  EXPECT_THROW(Solver({sphereBody(2.0, false)}, s), Error);
  EXPECT_THROW(Solver({BemBody{}}, SolveSettings{}), Error);
  EXPECT_THROW(Solver({}, SolveSettings{}), Error);
}

TEST(BemSolver, HemisphereLimitsClosedFormAndConvergence) {
  // floating hemisphere r = 5: A33(inf) = A11(0) = rho pi a^3 / 3 (half the added mass of the
  // whole sphere, see the wamit_reader test for why)
  const double closed = 1000.0 * kPi * 125.0 / 3.0;
  double previous_heave = 1.0, previous_surge = 1.0;
  for (double size : {1.0, 0.5}) {
    const Solver s({sphereBody(size, false)}, wamitSettings());
    const double heave = std::abs(s.addedMassInfinite()(2, 2) / closed - 1.0);
    const double surge = std::abs(s.addedMassZero()(0, 0) / closed - 1.0);
    // flat panels on a curved hull converge like the panel size: 5 % at 1 m, 3 % at 0.5 m
    EXPECT_LT(heave, 5e-2 * size + 5e-3);
    EXPECT_LT(surge, 5e-2 * size + 5e-3);
    EXPECT_LT(heave, previous_heave);
    EXPECT_LT(surge, previous_surge);
    previous_heave = heave;
    previous_surge = surge;
  }
}

TEST(BemSolver, SymmetryPlanesGiveTheSameResult) {
  // a hemisphere shifted along x (xz plane only) and its lid: one plane used; then no planes
  BemBody b = sphereBody(1.25, true);
  for (Panel& p : b.mesh.panels) {
    for (Vec3& v : p.vertices) v.x() += 1.0;
    p = makePanel(p.vertices, p.lid);
  }
  b.p_ref = Vec3(0.5, 0.2, -1.0);  // off the planes: every mode couples
  SolveSettings with = wamitSettings(), without = with;
  without.use_symmetry = false;
  const Solver s1({b}, with), s0({b}, without);
  EXPECT_EQ(s1.systemInfo().symmetry_planes, 1);
  EXPECT_EQ(s0.systemInfo().symmetry_planes, 0);
  const FrequencyResult r1 = s1.solve(1.3, {0.4, 2.0}), r0 = s0.solve(1.3, {0.4, 2.0});
  // the same linear system reordered: round-off of the LU only
  EXPECT_LT((r1.added_mass - r0.added_mass).norm(), 1e-9 * r0.added_mass.norm());
  EXPECT_LT((r1.damping - r0.damping).norm(), 1e-9 * r0.damping.norm());
  EXPECT_LT((r1.excitation - r0.excitation).norm(), 1e-9 * r0.excitation.norm());
  EXPECT_LT((s1.addedMassInfinite() - s0.addedMassInfinite()).norm(), 1e-9 * s0.addedMassInfinite().norm());
  // threads own whole columns: bit-identical results
  SolveSettings threaded = with;
  threaded.threads = 3;
  const FrequencyResult r3 = Solver({b}, threaded).solve(1.3, {0.4, 2.0});
  EXPECT_EQ(r3.added_mass, r1.added_mass);
  EXPECT_EQ(r3.damping, r1.damping);
  EXPECT_EQ(r3.excitation, r1.excitation);
}

TEST(BemSolver, SubmergedSphereTendsToTheLimits) {
  // fully submerged sphere r = 1 at depth 2: the finite-frequency Green function must tend to
  // the zero-frequency one as omega -> 0 and to the infinite-frequency one as omega grows. The
  // wave term decays like exp(2 k z) (z <= -1 here) but keeps a local part of order
  // 1 / (k R'^3), so A(omega) - A(inf) falls like 1 / k = g / omega^2
  const Solver s({sphereBody(0.3, false, -2.0, 1.0)}, wamitSettings());
  const Eigen::MatrixXd a0 = s.addedMassZero(), ainf = s.addedMassInfinite();
  const double scale = a0(0, 0);
  // at omega = 0.02 (k = 4e-5) the wave term is of order k: 1e-3 leaves room
  EXPECT_LT((s.solve(0.02, {}).added_mass - a0).cwiseAbs().maxCoeff(), 1e-3 * scale);
  double previous = 0.0;
  for (double w : {6.0, 12.0, 24.0}) {
    const FrequencyResult r = s.solve(w, {});
    const double gap = (r.added_mass - ainf).cwiseAbs().maxCoeff() / scale;
    // damping: the radiated waves vanish like exp(2 k z)
    EXPECT_LT(r.damping.cwiseAbs().maxCoeff(), 1e-3 * scale * w);
    if (previous > 0.0) {
      EXPECT_LT(gap, previous);
    }
    // from 12 to 24 rad/s the 1 / omega^2 term dominates (faster terms make 6 -> 12 steeper)
    if (w == 24.0) {
      EXPECT_NEAR(previous / gap, 4.0, 1.0);
    }
    previous = gap;
  }
  EXPECT_LT(previous, 5e-3);  // at omega = 24
  // the limits differ by the image sign: a visible gap (the test above could not pass by chance)
  EXPECT_GT(std::abs(a0(2, 2) - ainf(2, 2)), 2e-2 * scale);
  // and both near the unbounded-fluid value rho V / 2 (image effect at depth 2 r: ~1/16)
  const double unbounded = 0.5 * 1000.0 * 4.0 / 3.0 * kPi;
  EXPECT_NEAR(a0(0, 0), unbounded, 0.1 * unbounded);
}

TEST(BemSolver, HemisphereAgainstWamit) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(test::wamitData("sphere_r5_deep/sphere.out"));
  // 0.5 m panels (1024 hull + 400 lid panels, 356 unknowns per quarter system): their radius
  // 0.37 m is an eighth of the wavelength at 4.6 rad/s; the test stops at 3 rad/s
  BemBody body = sphereBody(0.5, true);
  body.p_ref = Vec3(0, 0, -2);  // the WAMIT body origin
  const Solver s({body}, wamitSettings());
  const std::vector<int> band = waveBand(db, {0, 2}, 0.3, 3.0, 6);
  ASSERT_GE(band.size(), 5u);
  BandError a11, a33, b11, b33, x1, x3, a15;
  BandError haskind1, haskind3, haskind5;  // |Haskind - direct| and |direct|, per dof
  for (int k : band) {
    const FrequencyResult r = s.solve(db.omega[k], {0.0});
    a11.add(r.added_mass(0, 0), db.added_mass[k](0, 0));
    a33.add(r.added_mass(2, 2), db.added_mass[k](2, 2));
    a15.add(r.added_mass(0, 4), db.added_mass[k](0, 4));
    b11.add(r.damping(0, 0), db.damping[k](0, 0));
    b33.add(r.damping(2, 2), db.damping[k](2, 2));
    x1.add(std::abs(r.excitation(0, 0)), std::abs(db.excitation[k](0, 0)));
    x3.add(std::abs(r.excitation(2, 0)), std::abs(db.excitation[k](2, 0)));
    // phase convention: WAMIT's, so the phases agree too (heave: within 0.1 rad)
    EXPECT_NEAR(std::arg(r.excitation(2, 0) / db.excitation[k](2, 0)), 0.0, 0.1) << db.omega[k];
    haskind1.add(std::abs(r.haskind(0, 0) - r.excitation(0, 0)), std::abs(r.excitation(0, 0)));
    haskind3.add(std::abs(r.haskind(2, 0) - r.excitation(2, 0)), std::abs(r.excitation(2, 0)));
    haskind5.add(std::abs(r.haskind(4, 0) - r.excitation(4, 0)), std::abs(r.excitation(4, 0)));
  }
  RecordProperty("a11", a11.relative());
  RecordProperty("b33", b33.relative());
  // targets of the issue: A within 3 %, B within 5 %, |X| within 5 % of WAMIT (relative to the
  // peak over the band, see BandError)
  EXPECT_LT(a11.relative(), 0.03);
  EXPECT_LT(a33.relative(), 0.03);
  EXPECT_LT(a15.relative(), 0.03);
  EXPECT_LT(b11.relative(), 0.05);
  EXPECT_LT(b33.relative(), 0.05);
  EXPECT_LT(x1.relative(), 0.05);
  EXPECT_LT(x3.relative(), 0.05);
  // Haskind against the direct excitation: two routes through the same potentials, 1 % (of
  // the direct excitation's peak over the band)
  const auto haskindError = [](const BandError& e) {
    double peak = 0.0, err = 0.0;
    for (std::size_t i = 0; i < e.ours.size(); ++i) {
      peak = std::max(peak, e.theirs[i]);
      err = std::max(err, e.ours[i]);
    }
    return err / peak;
  };
  const double haskind = std::max({haskindError(haskind1), haskindError(haskind3), haskindError(haskind5)});
  EXPECT_LT(haskind, 0.01);
  std::printf("sphere r5 vs WAMIT, %zu frequencies: A11 %.4f A33 %.4f A15 %.4f B11 %.4f B33 %.4f |X1| %.4f |X3| %.4f haskind %.4f\n",
              band.size(), a11.relative(), a33.relative(), a15.relative(), b11.relative(), b33.relative(),
              x1.relative(), x3.relative(), haskind);
}

TEST(BemSolver, EllipsoidAgainstWamit) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(test::wamitData("ellipsoid_deep/ellipsoid"));
  // the WAMIT body (from its .out and .hst): C33 = rho g pi a b with a = b, V = 2/3 pi a b c,
  // z_B = -3 c / 8 give semi-axes 4.5, 4.5, 1.8 m, centre on the waterline; IRR = 1 there, a lid here
  BemBody body;
  body.mesh = makeEllipsoidHull(EllipsoidDef{Vec3(4.5, 4.5, 1.8), 0.0, 0.45}).immersed;
  addLid(body.mesh, 0.45);
  const Solver s({body}, wamitSettings());
  EXPECT_NEAR(s.buoyancyStiffness()(2, 2), db.stiffness(2, 2), 1e-2 * db.stiffness(2, 2));  // faceted waterline
  // 0.45 m panels resolve an eighth of the wavelength up to 4.6 rad/s; the band stops at 3
  const std::vector<int> band = waveBand(db, {0, 2}, 0.3, 3.0, 5);
  ASSERT_GE(band.size(), 4u);
  BandError a11, a33, b11, b33, x1, x3;
  for (int k : band) {
    const FrequencyResult r = s.solve(db.omega[k], {0.0});
    a11.add(r.added_mass(0, 0), db.added_mass[k](0, 0));
    a33.add(r.added_mass(2, 2), db.added_mass[k](2, 2));
    b11.add(r.damping(0, 0), db.damping[k](0, 0));
    b33.add(r.damping(2, 2), db.damping[k](2, 2));
    x1.add(std::abs(r.excitation(0, 0)), std::abs(db.excitation[k](0, 0)));
    x3.add(std::abs(r.excitation(2, 0)), std::abs(db.excitation[k](2, 0)));
  }
  std::printf("ellipsoid vs WAMIT, %d panels, %zu frequencies: A11 %.4f A33 %.4f B11 %.4f B33 %.4f |X1| %.4f |X3| %.4f\n",
              s.systemInfo().panels, band.size(), a11.relative(), a33.relative(), b11.relative(), b33.relative(),
              x1.relative(), x3.relative());
  // the targets, relative to the peak over the band
  EXPECT_LT(std::max(a11.relative(), a33.relative()), 0.03);
  EXPECT_LT(std::max(b11.relative(), b33.relative()), 0.05);
  EXPECT_LT(std::max(x1.relative(), x3.relative()), 0.05);
  // A(0) and A(inf) of the same solver against WAMIT's: heave 3 %; surge 5 %, because the
  // flat body (draft 1.8 m, 4 panels deep) has a small surge added mass (5 % of heave's), whose
  // relative error the same absolute mesh error makes larger
  const Eigen::MatrixXd a0 = s.addedMassZero(), ainf = s.addedMassInfinite();
  std::printf("ellipsoid A(0) 11 %.4g/%.4g 33 %.4g/%.4g, A(inf) 11 %.4g/%.4g 33 %.4g/%.4g (ours/WAMIT)\n", a0(0, 0),
              db.a0(0, 0), a0(2, 2), db.a0(2, 2), ainf(0, 0), db.ainf(0, 0), ainf(2, 2), db.ainf(2, 2));
  for (int d : {0, 2}) {
    const double tol = d == 0 ? 0.05 : 0.03;
    EXPECT_NEAR(a0(d, d), db.a0(d, d), tol * db.a0(d, d)) << d;
    EXPECT_NEAR(ainf(d, d), db.ainf(d, d), tol * db.ainf(d, d)) << d;
  }
}

TEST(BemSolver, BoxHydrostaticsExact) {
  // box barge L x B x T about a reference point off the centre, with a centre of gravity
  const double L = 30.0, B = 8.0, T = 3.0, rho = 1025.0, g = 9.81;
  BemBody body;
  body.mesh = makeBoxBargeHull(BoxBargeDef{L, B, T, 6.0, 1.5}).immersed;
  body.p_ref = Vec3(2.0, -1.0, -0.5);
  body.p_cog = Vec3(0.5, 0.25, 1.2);
  body.mass = 0.9 * rho * L * B * T;
  const Solver s({body}, SolveSettings{});
  const Eigen::MatrixXd C = s.hydrostaticStiffness();
  const Vec3 c = body.p_ref, G = body.p_cog;
  const double V = L * B * T, zb = -T / 2, mg = body.mass * g;
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(6, 6);
  e(2, 2) = rho * g * L * B;
  e(2, 3) = e(3, 2) = rho * g * L * B * (0.0 - c.y());
  e(2, 4) = e(4, 2) = -rho * g * L * B * (0.0 - c.x());
  e(3, 4) = e(4, 3) = -rho * g * L * B * (0.0 - c.x()) * (0.0 - c.y());
  e(3, 3) = rho * g * (L * B * B * B / 12.0 + L * B * c.y() * c.y() + V * (zb - c.z())) - mg * (G.z() - c.z());
  e(4, 4) = rho * g * (B * L * L * L / 12.0 + L * B * c.x() * c.x() + V * (zb - c.z())) - mg * (G.z() - c.z());
  e(3, 5) = -rho * g * V * (0.0 - c.x()) + mg * (G.x() - c.x());
  e(4, 5) = -rho * g * V * (0.0 - c.y()) + mg * (G.y() - c.y());
  // flat panels, quadratic-exact waterplane integrals: round-off only
  EXPECT_LT((C - e).cwiseAbs().maxCoeff(), 1e-9 * e.cwiseAbs().maxCoeff());
  // without the weight terms
  const Eigen::MatrixXd Cb = s.buoyancyStiffness();
  EXPECT_NEAR(Cb(3, 3), rho * g * (L * B * B * B / 12.0 + L * B * c.y() * c.y() + V * (zb - c.z())), 1e-9 * std::abs(e(3, 3)));
}

TEST(BemSolver, BargeAgainstWamitAndMeshConvergence) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(test::wamitData("barge_80x10x5/barge"));
  // the WAMIT run has no irregular-frequency removal (IRR = 0), nor have we here; its first
  // irregular frequency is 1.84 rad/s, so the band stops at 1.7 rad/s
  const std::vector<int> band = waveBand(db, {2}, 0.3, 1.7, 5);
  ASSERT_GE(band.size(), 4u);
  SolveSettings settings = wamitSettings();
  std::vector<double> errors;
  for (double size : {2.0, 1.0}) {
    BemBody body;
    body.mesh = makeBoxBargeHull(BoxBargeDef{80.0, 10.0, 5.0, 8.0, size}).immersed;
    const Solver s({body}, settings);
    // the WAMIT hydrostatics of the box: C33 exact (the file's 7 digits); C44 and C55 within
    // 0.2 %: WAMIT's waterplane second moments carry a one-point error L B dy^2 / 12 (its 0.25 m
    // panels: 4.2 m^4 of B^3 L / 12 - V zB = 3333 m^4), ours are exact (BoxHydrostaticsExact)
    const Eigen::MatrixXd C = s.buoyancyStiffness();
    EXPECT_NEAR(C(2, 2), db.stiffness(2, 2), 1e-6 * db.stiffness(2, 2));
    EXPECT_NEAR(C(3, 3), db.stiffness(3, 3), 2e-3 * std::abs(db.stiffness(3, 3)));
    EXPECT_NEAR(C(4, 4), db.stiffness(4, 4), 2e-3 * db.stiffness(4, 4));
    BandError a11, a22, a33, a55, b22, b33, x1, x3;
    for (int k : band) {
      const FrequencyResult r = s.solve(db.omega[k], {0.0});
      a11.add(r.added_mass(0, 0), db.added_mass[k](0, 0));
      a22.add(r.added_mass(1, 1), db.added_mass[k](1, 1));
      a33.add(r.added_mass(2, 2), db.added_mass[k](2, 2));
      a55.add(r.added_mass(4, 4), db.added_mass[k](4, 4));
      b22.add(r.damping(1, 1), db.damping[k](1, 1));
      b33.add(r.damping(2, 2), db.damping[k](2, 2));
      x1.add(std::abs(r.excitation(0, 0)), std::abs(db.excitation[k](0, 0)));
      x3.add(std::abs(r.excitation(2, 0)), std::abs(db.excitation[k](2, 0)));
    }
    const double worst_a = std::max({a11.relative(), a22.relative(), a33.relative(), a55.relative()});
    const double worst_b = std::max(b22.relative(), b33.relative());
    const double worst_x = std::max(x1.relative(), x3.relative());
    std::printf("barge %.0f m panels (%d): A %.4f (A11 %.4f A22 %.4f A33 %.4f A55 %.4f) B %.4f |X| %.4f\n", size,
                s.systemInfo().panels, worst_a, a11.relative(), a22.relative(), a33.relative(), a55.relative(), worst_b,
                worst_x);
    errors.push_back(worst_a + worst_b + worst_x);
    if (size == 1.0) {
      // the targets at 1 m panels (1700 panels, 425 unknowns per quarter system)
      EXPECT_LT(worst_a, 0.03);
      EXPECT_LT(worst_b, 0.05);
      EXPECT_LT(worst_x, 0.05);
    }
  }
  // halving the panel size reduces the error (first order: by about half)
  EXPECT_LT(errors[1], 0.75 * errors[0]);
}

TEST(BemSolver, LidRemovesTheIrregularFrequency) {
  // box 10 x 10 x 5: first irregular frequency omega1^2 = g kappa coth(kappa T),
  // kappa = pi sqrt(1/L^2 + 1/B^2) (2.112 rad/s)
  const double L = 10.0, B = 10.0, T = 5.0, g = 9.81;
  const double kappa = kPi * std::sqrt(1.0 / (L * L) + 1.0 / (B * B));
  const double w1 = std::sqrt(g * kappa / std::tanh(kappa * T));
  BemBody open;
  open.mesh = makeBoxBargeHull(BoxBargeDef{L, B, T, 8.0, 1.0}).immersed;
  BemBody lidded = open;
  addLid(lidded.mesh, 1.0);
  const Solver s0({open}, SolveSettings{}), s1({lidded}, SolveSettings{});
  const std::vector<double> f = {0.96, 0.98, 1.0, 1.02, 1.04};
  std::vector<double> b0, b1, a1;
  for (double x : f) {
    const FrequencyResult r0 = s0.solve(x * w1, {}), r1 = s1.solve(x * w1, {});
    b0.push_back(r0.damping(2, 2));
    b1.push_back(r1.damping(2, 2));
    a1.push_back(r1.added_mass(2, 2));
  }
  // without the lid: the heave damping is spoiled most at the predicted frequency, by more than
  // its own value (it even turns negative there)
  std::vector<double> spoil;
  for (std::size_t i = 0; i < f.size(); ++i) spoil.push_back(std::abs(b0[i] - b1[i]));
  EXPECT_EQ(std::max_element(spoil.begin(), spoil.end()) - spoil.begin(), 2);
  EXPECT_GT(spoil[2], b1[2]);
  // with the lid: smooth, the second difference over 2 % steps is below 2 % of the value
  for (std::size_t i = 1; i + 1 < f.size(); ++i) {
    EXPECT_LT(std::abs(b1[i] - 0.5 * (b1[i - 1] + b1[i + 1])), 0.02 * b1[i]);
    EXPECT_LT(std::abs(a1[i] - 0.5 * (a1[i - 1] + a1[i + 1])), 0.02 * a1[i]);
  }
  // and away from it the lid changes little: 2 % at 0.6 omega1 on this mesh
  const double w = 0.6 * w1;
  EXPECT_NEAR(s1.solve(w, {}).added_mass(2, 2), s0.solve(w, {}).added_mass(2, 2), 0.02 * s0.solve(w, {}).added_mass(2, 2));
}

TEST(BemSolver, TwoBodiesCoupledSymmetricPassive) {
  // two hemispheres r = 2 with centres at y = +-3.5: the xz plane maps one body onto the other
  std::vector<BemBody> bodies;
  for (double y : {3.5, -3.5}) {
    BemBody b = sphereBody(0.6, true, 0.0, 2.0);
    for (Panel& p : b.mesh.panels) {
      for (Vec3& v : p.vertices) v.y() += y;
      p = makePanel(p.vertices, p.lid);
    }
    b.mesh.name = y > 0 ? "port" : "starboard";
    b.p_ref = Vec3(0.0, y, 0.0);
    bodies.push_back(b);
  }
  SolveSettings with, without;
  without.use_symmetry = false;
  const Solver s1(bodies, with), s0(bodies, without);
  EXPECT_EQ(s1.systemInfo().symmetry_planes, 2);
  const std::vector<double> headings = {0.0, kPi / 3};
  const FrequencyResult r1 = s1.solve(1.6, headings), r0 = s0.solve(1.6, headings);
  ASSERT_EQ(r1.added_mass.rows(), 12);
  // symmetry planes across bodies: the same system reordered (round-off)
  EXPECT_LT((r1.added_mass - r0.added_mass).norm(), 1e-9 * r0.added_mass.norm());
  EXPECT_LT((r1.excitation - r0.excitation).norm(), 1e-9 * r0.excitation.norm());
  // Green's second identity: A and B symmetric up to the discretisation (1 % of the diagonal scale)
  const double sa = r1.added_mass.diagonal().cwiseAbs().maxCoeff(), sb = r1.damping.diagonal().cwiseAbs().maxCoeff();
  EXPECT_LT((r1.added_mass - r1.added_mass.transpose()).cwiseAbs().maxCoeff(), 1e-2 * sa);
  EXPECT_LT((r1.damping - r1.damping.transpose()).cwiseAbs().maxCoeff(), 1e-2 * sb);
  // radiated energy is never negative: B positive semi-definite (to 1e-3 of its scale)
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (r1.damping + r1.damping.transpose()));
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-3 * sb);
  // interaction: the coupled heave added mass differs from the body alone, and the cross terms exist
  const Solver alone({bodies[0]}, with);
  const FrequencyResult ra = alone.solve(1.6, headings);
  EXPECT_GT(std::abs(r1.added_mass(2, 2) - ra.added_mass(2, 2)), 1e-2 * ra.added_mass(2, 2));
  EXPECT_GT(std::abs(r1.added_mass(2, 8)), 1e-2 * ra.added_mass(2, 2));
  // the mirror image body has the mirrored coefficients: A33 equal, A22 equal
  EXPECT_NEAR(r1.added_mass(8, 8), r1.added_mass(2, 2), 1e-9 * sa);
  // Haskind against the direct excitation for every rigid mode of both bodies, 1 % of the
  // largest force or moment of that kind
  for (int h = 0; h < 2; ++h)
    for (int d = 0; d < 12; ++d) {
      const double scale = r1.excitation.col(h).segment(d < 6 ? (d / 3) * 3 : 6 + ((d - 6) / 3) * 3, 3).cwiseAbs().maxCoeff();
      EXPECT_LT(std::abs(r1.haskind(d, h) - r1.excitation(d, h)), 1e-2 * scale) << "dof " << d << " heading " << h;
    }
  // a database from these results is valid and carries A(0), A(inf) and the hydrostatics
  const HydroDatabase db = makeDatabase(s1, {r1}, headings);
  EXPECT_TRUE(db.validate().empty());
  EXPECT_EQ(db.bodyCount(), 2);
  EXPECT_TRUE(db.has_a0 && db.has_ainf && db.has_stiffness && db.has_excitation);
  EXPECT_NEAR(db.stiffness(2, 2), 1025.0 * 9.81 * kPi * 4.0, 3e-2 * 1025.0 * 9.81 * kPi * 4.0);  // faceted waterplane
}

// two boxes 20 x 6 x 3 m side by side with a 2 m gap: the water in the gap resonates (piston
// mode, near omega^2 = g / (T + (b / pi)(1.5 - ln(pi b / 2L))) = 1.4 rad/s, Molin 2001), which
// shows as a sharp peak of the heave damping; a damping lid on the gap's free surface
std::vector<BemBody> boxesWithGap(double epsilon, bool damping_lid) {
  std::vector<BemBody> bodies;
  for (double y : {4.0, -4.0}) {
    BemBody b;
    b.mesh = makeBoxBargeHull(BoxBargeDef{20.0, 6.0, 3.0, 5.0, 1.0}).immersed;
    addLid(b.mesh, 1.0);
    for (Panel& p : b.mesh.panels) {
      for (Vec3& v : p.vertices) v.y() += y;
      p = makePanel(p.vertices, p.lid);
    }
    b.mesh.name = y > 0 ? "port" : "starboard";
    b.p_ref = Vec3(0.0, y, 0.0);
    bodies.push_back(b);
  }
  if (damping_lid) addDampingLid(bodies[0].mesh, Eigen::Vector2d(-10, -1), Eigen::Vector2d(10, 1), 1.0, epsilon);
  return bodies;
}

TEST(BemSolver, DampingLidRemovesTheGapResonancePeak) {
  const Solver none(boxesWithGap(0.0, false), SolveSettings{});
  const Solver zero(boxesWithGap(0.0, true), SolveSettings{});
  const Solver damped(boxesWithGap(0.2, true), SolveSettings{});
  EXPECT_EQ(damped.systemInfo().symmetry_planes, 2);  // the lid keeps both planes
  // epsilon = 0: the lid's sources vanish up to the discretisation (centroid collocation on
  // panels 1e-3 of their size below z = 0; measured 1.2e-4 of the norm), so nothing changes
  const FrequencyResult r0 = none.solve(1.2, {0.0}), rz = zero.solve(1.2, {0.0});
  EXPECT_LT((rz.damping - r0.damping).norm(), 1e-3 * r0.damping.norm());
  EXPECT_LT((rz.excitation - r0.excitation).norm(), 1e-3 * r0.excitation.norm());
  // sweep the heave damping of one box through the resonance
  std::vector<double> w, b_none, b_damped;
  for (double x = 1.0; x <= 1.9001; x += 0.05) {
    w.push_back(x);
    b_none.push_back(none.solve(x, {}).damping(2, 2));
    const FrequencyResult rd = damped.solve(x, {});
    b_damped.push_back(rd.damping(2, 2));
    // the lid dissipates: B of the pair stays positive semi-definite (1e-3 of its scale)
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (rd.damping + rd.damping.transpose()));
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-3 * rd.damping.diagonal().cwiseAbs().maxCoeff()) << "omega " << x;
  }
  // peak over the band ends' mean: a resonance without the lid (> 2), lowered by the lid
  const auto peakiness = [](const std::vector<double>& b) {
    return *std::max_element(b.begin(), b.end()) / (0.5 * (b.front() + b.back()));
  };
  const std::size_t at = std::max_element(b_none.begin(), b_none.end()) - b_none.begin();
  std::printf("gap resonance peak at %.2f rad/s: peak / ends %.3f without the lid, %.3f with epsilon 0.2\n", w[at],
              peakiness(b_none), peakiness(b_damped));
  EXPECT_GT(peakiness(b_none), 2.0) << "peak at " << w[at] << " rad/s";
  EXPECT_LT(peakiness(b_damped), 0.75 * peakiness(b_none));
  EXPECT_GT(at, 0u);
  EXPECT_LT(at, w.size() - 1);
}

}  // namespace
}  // namespace moonpool::hydro::bem
