#include "hydro/wamit_writer.hpp"
#include "tests/support/wamit_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "engine/error.hpp"
#include "hydro/rng.hpp"

namespace moonpool::hydro {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "moonpool_wamit_writer_test";
  fs::create_directories(dir);
  return dir / name;
}

// E13.6 keeps 7 significant digits: half a unit of the 7th digit relative to the entry, plus a
// floor relative to the matrix for entries printed near zero
void expectClose(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  const double floor = 1e-12 * std::max(1.0, a.cwiseAbs().maxCoeff());
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j)
      EXPECT_NEAR(b(i, j), a(i, j), 5.0e-7 * std::abs(a(i, j)) + floor) << what << " (" << i << ", " << j << ")";
}

void expectClose(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, const std::string& what) {
  expectClose(Eigen::MatrixXd(a.real()), Eigen::MatrixXd(b.real()), what + " re");
  expectClose(Eigen::MatrixXd(a.imag()), Eigen::MatrixXd(b.imag()), what + " im");
}

void expectSame(const HydroDatabase& a, const HydroDatabase& b) {
  ASSERT_EQ(b.bodyCount(), a.bodyCount());
  ASSERT_EQ(b.dofCount(), a.dofCount());
  EXPECT_EQ(b.rho, a.rho);
  EXPECT_EQ(b.g, a.g);
  EXPECT_EQ(b.ulen, a.ulen);
  EXPECT_EQ(b.water_depth, a.water_depth);
  ASSERT_EQ(b.omega.size(), a.omega.size());
  // periods printed to 7 digits
  for (std::size_t k = 0; k < a.omega.size(); ++k) EXPECT_NEAR(b.omega[k], a.omega[k], 5e-7 * a.omega[k]);
  ASSERT_EQ(b.headings.size(), a.headings.size());
  for (std::size_t h = 0; h < a.headings.size(); ++h) EXPECT_NEAR(b.headings[h], a.headings[h], 5e-7 * std::max(1.0, a.headings[h]));
  for (std::size_t k = 0; k < a.omega.size(); ++k) {
    expectClose(a.added_mass[k], b.added_mass[k], "A[" + std::to_string(k) + "]");
    // B is written as B / omega: the period's rounding enters once more
    expectClose(a.damping[k], b.damping[k] * (a.omega[k] / b.omega[k]), "B[" + std::to_string(k) + "]");
  }
  EXPECT_EQ(b.has_a0, a.has_a0);
  EXPECT_EQ(b.has_ainf, a.has_ainf);
  if (a.has_a0) expectClose(a.a0, b.a0, "A(0)");
  if (a.has_ainf) expectClose(a.ainf, b.ainf, "A(inf)");
  EXPECT_EQ(b.has_excitation, a.has_excitation);
  if (a.has_excitation)
    for (std::size_t k = 0; k < a.omega.size(); ++k) expectClose(a.excitation[k], b.excitation[k], "X[" + std::to_string(k) + "]");
  EXPECT_EQ(b.has_stiffness, a.has_stiffness);
  if (a.has_stiffness) expectClose(a.stiffness, b.stiffness, "C");
  for (int i = 0; i < a.bodyCount(); ++i) {
    EXPECT_EQ(b.bodies[i].dof_offset, a.bodies[i].dof_offset);
    EXPECT_EQ(b.bodies[i].p_WR, a.bodies[i].p_WR);
    EXPECT_EQ(b.bodies[i].has_volume, a.bodies[i].has_volume);
    EXPECT_EQ(b.bodies[i].volume, a.bodies[i].volume);
    EXPECT_EQ(b.bodies[i].p_RB, a.bodies[i].p_RB);
    EXPECT_EQ(b.bodies[i].p_RG, a.bodies[i].p_RG);
  }
}

// two coupled bodies with values spread over many decades, some entries zero everywhere
HydroDatabase syntheticDatabase() {
  std::mt19937_64 rng(mixSeed(7, 0));
  auto value = [&] { return (uniform01(rng) - 0.5) * std::pow(10.0, 6.0 * uniform01(rng)); };
  HydroDatabase db;
  db.source = "synthetic";
  db.rho = 1025.0;
  db.g = 9.80665;
  db.ulen = 10.0;
  db.water_depth = std::numeric_limits<double>::infinity();
  for (int b = 0; b < 2; ++b) {
    BodyInfo info;
    info.name = "body" + std::to_string(b);
    info.dof_offset = 6 * b;
    info.p_WR = Eigen::Vector3d(12.5 * b, -3.25, 0.0);
    info.volume = 1234.5 + b;
    info.has_volume = true;
    info.p_RB = Eigen::Vector3d(0.1, 0.0, -2.75);
    info.p_RG = Eigen::Vector3d(0.0, 0.0, 1.5 + b);
    db.bodies.push_back(info);
  }
  const int n = 12;
  auto matrix = [&] {
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = (i + j) % 5 == 1 ? 0.0 : value();
    return m;
  };
  for (int k = 0; k < 5; ++k) {
    db.omega.push_back(0.2 + 0.37 * k);
    db.added_mass.push_back(matrix());
    db.damping.push_back(matrix());
  }
  db.headings = {0.0, kPi / 6.0, 0.5 * kPi, kPi};
  db.has_excitation = true;
  for (int k = 0; k < 5; ++k) {
    Eigen::MatrixXcd x(n, 4);
    for (int i = 0; i < n; ++i)
      for (int h = 0; h < 4; ++h) x(i, h) = {value(), value()};
    db.excitation.push_back(x);
  }
  db.has_a0 = db.has_ainf = db.has_stiffness = true;
  db.a0 = matrix();
  db.ainf = matrix();
  db.stiffness = matrix();
  return db;
}

TEST(WamitWriter, SyntheticRoundTripThroughTheReader) {
  const HydroDatabase db = syntheticDatabase();
  ASSERT_TRUE(db.validate().empty());
  const fs::path stem = scratch("synthetic");
  const WamitFiles written = writeWamit(db, stem);
  EXPECT_FALSE(written.radiation.empty());
  EXPECT_FALSE(written.excitation.empty());
  EXPECT_FALSE(written.hydrostatics.empty());
  const HydroDatabase back = readWamit(stem);
  expectSame(db, back);
  // the limits come first, as WAMIT writes them: line 2 starts with PER = -1
  std::ifstream in(written.radiation);
  std::string title, first;
  std::getline(in, title);
  in >> first;
  EXPECT_EQ(first, "-1.000000E+00");
}

TEST(WamitWriter, PublicBargeRoundTrip) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(test::wamitData("barge_80x10x5/barge.1"));
  const fs::path stem = scratch("barge");
  writeWamit(db, stem);
  const HydroDatabase back = readWamit(stem);
  expectSame(db, back);
  // WAMIT's own numbers, written again in its format: the same text for a sample row
  EXPECT_DOUBLE_EQ(back.a0(0, 0), 3.557943e2 * 1000.0);
}

TEST(WamitWriter, RefusesAnInvalidDatabase) {
  HydroDatabase db = syntheticDatabase();
  db.omega[2] = db.omega[1];
  EXPECT_THROW(writeWamit(db, scratch("invalid")), Error);
}

}  // namespace
}  // namespace moonpool::hydro
