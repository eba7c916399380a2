#include "hydro/wamit_reader.hpp"
#include "tests/support/wamit_data.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <unistd.h>

namespace moonpool::hydro {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

fs::path data(const char* rel) { return test::wamitData(rel); }


// index of the database frequency nearest w
int nearest(const HydroDatabase& db, double w) {
  int best = 0;
  for (int k = 0; k < static_cast<int>(db.omega.size()); ++k)
    if (std::abs(db.omega[k] - w) < std::abs(db.omega[best] - w)) best = k;
  return best;
}

TEST(WamitReader, BargeHydrostaticsAndGeneralizedModes) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(data("barge_80x10x5/barge.1"));
  EXPECT_TRUE(db.validate().empty());
  ASSERT_EQ(db.bodyCount(), 1);
  EXPECT_EQ(db.dofCount(), 10);
  EXPECT_EQ(db.omega.size(), 1000u);
  // the files print 7 significant digits, so 1e-6 relative is the reading precision
  EXPECT_NEAR(db.stiffness(2, 2), 1000.0 * 9.81 * 80.0 * 10.0, 1e-6 * 7.848e6);
  EXPECT_NEAR(db.bodies[0].volume, 80.0 * 10.0 * 5.0, 1e-6 * 4000.0);
  // centre of buoyancy of the box at half draft; printed with 6 decimals
  EXPECT_NEAR(db.bodies[0].p_RB.z(), -2.5, 1e-6);
  const Eigen::MatrixXd rigid = db.rigidBlock(db.ainf, 0);
  ASSERT_EQ(rigid.rows(), 6);
  EXPECT_EQ(rigid, db.ainf.topLeftCorner(6, 6));
  // sample line 2 of barge.1: "-1.000000E+00 1 1 3.557943E+02" (omega = 0, A = Abar rho)
  EXPECT_DOUBLE_EQ(db.a0(0, 0), 3.557943e2 * 1000.0);
  // barge.3 line 200: "3.0 0.0 9 ... Re 2.036791E-01 Im -1.479992E+00" (X = Xbar rho g)
  const int k = nearest(db, 2.0 * kPi / 3.0);
  EXPECT_NEAR(db.omega[k], 2.0 * kPi / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(db.excitation[k](8, 0).real(), 2.036791e-1 * 1000.0 * 9.81);
  EXPECT_DOUBLE_EQ(db.excitation[k](8, 0).imag(), -1.479992 * 1000.0 * 9.81);
}

TEST(WamitReader, HemisphereClosedForms) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  // sphere r = 5 centred on the waterline, .out only. At omega -> inf (phi = 0 on z = 0) the
  // heave potential of a full sphere in unbounded fluid, -U a^3 cos(theta) / (2 r^2), is odd in
  // z, so the floating hemisphere gets half the sphere's added mass (1/2)(2/3) pi a^3 rho:
  // A33(inf) = rho pi a^3 / 3 = 0.5 rho V. At omega -> 0 (d phi/dz = 0) the surge potential is
  // even in z, so A11(0) takes the same value.
  const double a = 5.0;
  const double closed = 1000.0 * kPi * a * a * a / 3.0;
  WamitFiles files;
  const HydroDatabase db = readWamit(data("sphere_r5_deep/sphere.out"), {}, &files);
  EXPECT_TRUE(files.radiation.empty());
  EXPECT_TRUE(db.validate().empty());
  ASSERT_TRUE(db.has_ainf && db.has_a0 && db.has_excitation && db.has_stiffness);
  EXPECT_EQ(db.omega.size(), 240u);
  // 14400 flat panels on a curved hull: discretisation error of order 0.1 %; allow 0.5 %
  EXPECT_NEAR(db.ainf(2, 2), closed, 5e-3 * closed);
  EXPECT_NEAR(db.a0(0, 0), closed, 5e-3 * closed);
  // waterplane of the faceted hull: same 0.5 %
  const double c33 = 1000.0 * 9.81 * kPi * a * a;
  EXPECT_NEAR(db.stiffness(2, 2), c33, 5e-3 * c33);
  EXPECT_NEAR(db.bodies[0].volume, 2.0 / 3.0 * kPi * a * a * a, 5e-3 * 261.8);
  // the body origin is 2 m below the waterline (XBODY line of the .out)
  EXPECT_DOUBLE_EQ(db.bodies[0].p_WR.z(), -2.0);

  // the r = 1 hemisphere: g = 9.80665 from its .out, its .1 has no zero-frequency block
  const HydroDatabase small = readWamit(data("sphere_r1_deep/sphere"));
  EXPECT_DOUBLE_EQ(small.g, 9.80665);
  EXPECT_FALSE(small.has_a0);
  ASSERT_TRUE(small.has_ainf);
  // r from the waterplane, C33 = rho g pi r^2; the same closed form holds to the panel error
  const double r = std::sqrt(small.stiffness(2, 2) / (1000.0 * 9.80665 * kPi));
  EXPECT_NEAR(small.ainf(2, 2), 1000.0 * kPi * r * r * r / 3.0, 1e-2 * 1047.0);  // coarser mesh: 1 %
  // sample line 2 of sphere.1: "0.0 1 1 5.817602E-01" is A11(inf)
  EXPECT_DOUBLE_EQ(small.ainf(0, 0), 5.817602e-1 * 1000.0);
}

TEST(WamitReader, TwoBodyCoupling) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(data("rm3_two_body/rm3"));
  EXPECT_TRUE(db.validate().empty());
  ASSERT_EQ(db.bodyCount(), 2);
  ASSERT_EQ(db.dofCount(), 12);
  EXPECT_EQ(db.bodies[1].dof_offset, 6);
  EXPECT_DOUBLE_EQ(db.bodies[1].p_WR.z(), -21.29);
  // coupling blocks: float-spar heave coupling is about 1 % of the diagonals, far above round-off
  const int k = nearest(db, 1.0);
  const Eigen::MatrixXd& a = db.added_mass[k];
  const Eigen::MatrixXd& b = db.damping[k];
  EXPECT_GT(std::abs(a(2, 8)), 1e-3 * std::sqrt(a(2, 2) * a(8, 8)));
  // rm3.1 sample line: "6.283188E+00 3 3 1.199987E+03 6.488324E+02" and "... 3 9 -3.071966E+01 -2.263187E+02"
  const double w = 2.0 * kPi / 6.283188;
  EXPECT_NEAR(db.omega[k], w, 1e-12);
  EXPECT_DOUBLE_EQ(a(2, 2), 1.199987e3 * 1000.0);
  EXPECT_DOUBLE_EQ(a(2, 8), -3.071966e1 * 1000.0);
  EXPECT_NEAR(b(2, 8), -2.263187e2 * 1000.0 * w, 1e-12 * 2.3e5);  // B = Bbar rho omega, round-off only
  // rm3.hst "9 9 2.823846E+01": spar heave stiffness
  EXPECT_DOUBLE_EQ(db.stiffness(8, 8), 2.823846e1 * 1000.0 * 9.81);
}

TEST(WamitReader, InterpolationIsLinear) {
  MOONPOOL_REQUIRE_WAMIT_DATA();
  const HydroDatabase db = readWamit(data("sphere_r5_depth50/sphere"));
  const double w = 0.5 * (db.omega[10] + db.omega[11]);
  // midpoint of a linear interpolation: exact up to round-off
  EXPECT_NEAR(db.addedMassAt(w)(2, 2), 0.5 * (db.added_mass[10](2, 2) + db.added_mass[11](2, 2)), 1e-9);
  EXPECT_NEAR(std::abs(db.excitationAt(w, 0.0)(2) - 0.5 * (db.excitation[10](2, 0) + db.excitation[11](2, 0))), 0.0,
              1e-9);
}

class Malformed : public ::testing::Test {
 protected:
  // one folder per test process: CTest runs the tests of this file in parallel processes
  fs::path dir_ = fs::temp_directory_path() / ("moonpool_wamit_reader_test_" + std::to_string(getpid()));
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const char* name, const char* text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  std::string error(const fs::path& p) {
    try {
      readWamit(p);
    } catch (const HydroFileError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(Malformed, BadNumberNamesFileAndLine) {
  const auto p = write("bad.1", " header\n 1.0 1 1 2.0 3.0\n 1.0 1 2 2.x 3.0\n");
  const std::string e = error(p);
  EXPECT_NE(e.find("bad.1:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("Abar"), std::string::npos) << e;
}

TEST_F(Malformed, WrongColumnCount) {
  const auto p = write("cols.3", " 1.0 0.0 1 1.0 0.0 1.0\n");
  const std::string e = error(p);
  EXPECT_NE(e.find("cols.3:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected 7 columns"), std::string::npos) << e;
}

TEST_F(Malformed, TruncatedFile) {
  const auto p = write("cut.1", " 2.0 1 1 1.0 1.0\n 2.0 3 3 1.0 1.0\n 1.0 1 1 1.0 1.0\n");
  const std::string e = error(p);
  EXPECT_NE(e.find("cut.1:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST_F(Malformed, MissingSet) {
  const std::string e = error(dir_ / "nothing");
  EXPECT_NE(e.find("no WAMIT file"), std::string::npos) << e;
}

}  // namespace
}  // namespace moonpool::hydro
