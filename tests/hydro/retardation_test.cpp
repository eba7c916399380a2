#include "hydro/retardation.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "hydro/database_checks.hpp"
#include "hydro/wamit_reader.hpp"
#include "tests/support/wamit_data.hpp"

namespace moonpool::hydro {
namespace {

namespace fs = std::filesystem;

fs::path data(const char* rel) { return test::wamitData(rel); }


TEST(Retardation, KernelAtZeroIsTheIntegralOfB) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(data("sphere_r5_depth50/sphere"));
  const RetardationDef def;
  const RetardationKernel kernel(db, def);
  // trapezoid of the piecewise-linear B: ramp from 0, the band, the ramp tail
  double area = 0.5 * db.omega.front() * db.damping.front()(2, 2);
  for (std::size_t k = 1; k < db.omega.size(); ++k)
    area += 0.5 * (db.omega[k] - db.omega[k - 1]) * (db.damping[k](2, 2) + db.damping[k - 1](2, 2));
  area += 0.5 * def.tail_extension * db.omega.back() * db.damping.back()(2, 2);
  // same integral by two exact routes: round-off only
  EXPECT_NEAR(kernel.at(0.0)(2, 2), 2.0 / std::numbers::pi * area, 1e-10 * area);
  // K decays: after 40 s the heave kernel is below 1 % of K(0)
  double late = 0.0;
  for (double t = 40.0; t <= 60.0; t += 0.1) late = std::max(late, std::abs(kernel.at(t)(2, 2)));
  EXPECT_LT(late, 1e-2 * kernel.at(0.0)(2, 2));
}

TEST(Retardation, OgilvieRebuildsAddedMass) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(data("sphere_r5_depth50/sphere"));
  const RetardationKernel kernel(db);
  std::vector<double> band;
  for (double w = 0.3; w <= 2.0 + 1e-9; w += 0.1) band.push_back(w);
  const auto rebuilt = ogilvieAddedMass(kernel, db.ainf, band, 60.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < band.size(); ++i) {
    const Eigen::MatrixXd a = db.addedMassAt(band[i]);
    for (int d : {0, 2, 4}) worst = std::max(worst, std::abs(rebuilt[i](d, d) - a(d, d)) / a(d, d));
  }
  std::printf("ogilvie: worst relative error of A11, A33, A55 over 0.3..2 rad/s: %.4f %%\n", 100.0 * worst);
  // brief's acceptance: 2 % over the wave band (measured about 0.7 %)
  EXPECT_LT(worst, 0.02);
  // A(inf) by Ogilvie averaging when the database lacks it: 2 % (truncation of B at the top)
  HydroDatabase without = db;
  without.has_ainf = false;
  const Eigen::MatrixXd ainf = infiniteFrequencyAddedMass(without);
  std::printf("ogilvie A33(inf) %.1f vs WAMIT %.1f\n", ainf(2, 2), db.ainf(2, 2));
  EXPECT_NEAR(ainf(2, 2), db.ainf(2, 2), 0.02 * db.ainf(2, 2));
}

// RMS of a - b relative to RMS of b
double rmsRelative(const std::vector<double>& a, const std::vector<double>& b) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += (a[i] - b[i]) * (a[i] - b[i]);
    den += b[i] * b[i];
  }
  return std::sqrt(num / den);
}

TEST(Retardation, ConvolutionIndependentOfTimeStep) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(data("sphere_r5_depth50/sphere"));
  auto run = [&](double dt) {
    RadiationConvolution conv(db, {dt, 40.0, {}});
    std::vector<double> f;
    const int stride = static_cast<int>(std::round(0.1 / dt));
    for (int n = 0; n <= static_cast<int>(std::round(60.0 / dt)); ++n) {
      const double t = n * dt;
      Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
      v(2) = std::exp(-0.05 * t) * std::sin(0.8 * t);  // heave velocity [m/s]
      const Eigen::VectorXd force = conv.step(v);
      if (n % stride == 0) f.push_back(force(2));
    }
    return f;
  };
  const auto fine = run(0.01), coarse = run(0.05);
  ASSERT_EQ(fine.size(), coarse.size());
  const double e = rmsRelative(coarse, fine);
  std::printf("convolution dt 0.05 vs 0.01: RMS relative %.4f %%\n", 100.0 * e);
  // trapezoid error ~ dt^2 K''/12 on a kernel of time scale ~1 s: well under 1 % at dt = 0.05
  EXPECT_LT(e, 0.01);
}

// one dof whose B is a resonance peak of half width g (a gap's piston mode) on a smooth floor
HydroDatabase resonance(double g) {
  HydroDatabase db;
  db.source = "resonance";
  db.bodies = {BodyInfo{"a", 0, 1}};
  for (double w = 0.02; w <= 3.0 + 1e-9; w += 0.01) {
    db.omega.push_back(w);
    const double peak = 1.0 / (1.0 + ((w - 1.0) / g) * ((w - 1.0) / g));
    db.damping.push_back(Eigen::MatrixXd::Constant(1, 1, 1e6 * (0.05 * w * std::exp(-w) + peak)));
    db.added_mass.push_back(Eigen::MatrixXd::Constant(1, 1, 1e7));
  }
  return db;
}

// smallest Re H(w) of the discrete kernel over the band, relative to the largest B [-]
double smallestDamping(const RadiationConvolution& conv) {
  double m = 0.0;
  for (double w = 0.005; w <= 4.0; w += 0.005) m = std::min(m, conv.transfer(w)(0, 0).real() / 1e6);
  return m;
}

TEST(Retardation, WindowOnlyWhereTheTruncationIsNotPassive) {
  // a peak of half width 0.01 rad/s rings for ~1/g = 100 s: cut at 20 s, the rectangle's sinc
  // lobes make Re H negative (measured -0.019 of the peak, beyond the checks' 1 %); the
  // triangle's transform is positive
  ConvolutionDef def{0.05, 20.0, {}};
  def.window = KernelWindow::rectangular;
  const double cut = smallestDamping(RadiationConvolution(resonance(0.01), def));
  def.window = KernelWindow::automatic;
  const RadiationConvolution ringing(resonance(0.01), def);
  std::printf("ringing kernel: rectangle %.4f, automatic %s %.4f\n", cut, ringing.windowed() ? "triangle" : "rectangle",
              smallestDamping(ringing));
  EXPECT_LT(cut, -0.01);
  EXPECT_TRUE(ringing.windowed());
  // 1e-3 of the peak: the trapezoid's sampling of the windowed kernel, not the window, is left
  EXPECT_GT(smallestDamping(ringing), -1e-3);
  // a broad peak (half width 0.5 rad/s) has decayed long before 20 s: the kernel is kept whole
  const RadiationConvolution smooth(resonance(0.5), def);
  EXPECT_FALSE(smooth.windowed());
  EXPECT_GT(smooth.passivityMargin(), smooth.dataMargin() - 0.01);
}

TEST(Retardation, PublicDatabaseKeepsItsWholeKernel) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  // the sphere's B is passive to 8.38 rad/s (hydro/database_checks): the truncation at 40 s
  // keeps it so to the checks' 1 %, so the kernel is not windowed (the accuracy tests rely on it)
  const HydroDatabase db = bandLimited(readWamit(data("sphere_r5_depth50/sphere")), 8.381);
  const RadiationConvolution conv(db, {0.05, 40.0, {}});
  std::printf("sphere: truncated kernel's margin %.4f, data's %.4f\n", conv.passivityMargin(), conv.dataMargin());
  EXPECT_FALSE(conv.windowed());
}

TEST(Retardation, DefValidation) {
  ConvolutionDef def;
  def.dt = 0.0;
  ASSERT_FALSE(def.validate().empty());
  EXPECT_NE(def.validate().front().find("dt"), std::string::npos);
  EXPECT_TRUE(ConvolutionDef{}.validate().empty());
}

}  // namespace
}  // namespace moonpool::hydro
