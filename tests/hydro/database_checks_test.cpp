// Reciprocity and passivity checks of frequency-domain databases: a synthetic coupled database
// with a known bad band, and R3's built-in coupled database.

#include "hydro/database_checks.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "hydro/database_file.hpp"

namespace moonpool::hydro {
namespace {

// two bodies, 12 dofs: diagonal B plus a body-to-body coupling b12 between the two yaws
HydroDatabase twoBodies(const std::vector<double>& coupling, const std::vector<double>& skew) {
  HydroDatabase db;
  db.source = "synthetic";
  db.bodies = {BodyInfo{"a", 0, 6}, BodyInfo{"b", 6, 6}};
  for (std::size_t k = 0; k < coupling.size(); ++k) {
    db.omega.push_back(0.2 * (k + 1));
    Eigen::MatrixXd b = Eigen::MatrixXd::Identity(12, 12);
    b(5, 11) = coupling[k] + skew[k];
    b(11, 5) = coupling[k] - skew[k];
    db.damping.push_back(1e6 * b);
    db.added_mass.push_back(1e7 * Eigen::MatrixXd::Identity(12, 12));
  }
  return db;
}

TEST(DatabaseChecks, FindsTheBandWhereTheCoupledDampingIsNotPassive) {
  // |b12| > 1 makes the yaw pair [[1, b12], [b12, 1]] indefinite (eigenvalue 1 - |b12|); each
  // body's own 6x6 block stays positive: only the whole 12x12 matrix shows it
  const HydroDatabase db = twoBodies({0.2, 0.5, 0.9, 1.5, 3.0, 0.5}, {0, 0, 0, 0, 0, 0.3});
  const DatabaseCheck c = checkDatabase(db);
  ASSERT_EQ(c.frequencies.size(), 6u);
  EXPECT_TRUE(c.frequencies[2].ok());
  EXPECT_FALSE(c.frequencies[3].passive);
  EXPECT_NEAR(c.frequencies[4].min_eigen_b, 1.0 - 3.0, 1e-12);
  EXPECT_FALSE(c.frequencies[5].symmetric);  // skew 0.3 of the diagonal > 5 %
  EXPECT_NEAR(c.frequencies[5].asymmetry_b, 0.3, 1e-12);
  EXPECT_EQ(c.valid_count, 3);
  EXPECT_DOUBLE_EQ(c.valid_omega_max, 0.6);
  const auto f = c.failures();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NE(f[0].find("not positive semi-definite at 0.8..1 rad/s"), std::string::npos) << f[0];
  EXPECT_NE(f[1].find("not symmetric at 1.2 rad/s"), std::string::npos) << f[1];
  // the kernels' band
  const HydroDatabase band = bandLimited(db, c.valid_omega_max);
  EXPECT_EQ(band.omega.size(), 3u);
  EXPECT_EQ(band.damping.size(), 3u);
}

// R3's coupled database (6 m panels, solved to 3 rad/s): the panels resolve waves up to about
// 1.35 rad/s (radius 4.2 m at most an eighth of the wavelength), and above 1.44 rad/s the coupled
// B is indefinite and A, B not reciprocal (issue 13); the kernels keep 0.1..1.364 rad/s
TEST(DatabaseChecks, R3CoupledDatabaseFailsAboveItsMeshsBand) {
  // the repository root: tests/data's grandparent
  const std::filesystem::path root = std::filesystem::path(MOONPOOL_TEST_DATA).parent_path().parent_path();
  const std::filesystem::path file = root / "assets" / "hydro" / "r3_coupled.1";
  const DatabaseCheck c = checkDatabase(readDatabase(file));
  EXPECT_NEAR(c.valid_omega_max, 1.3641, 1e-3);
  const auto f = c.failures();
  ASSERT_FALSE(f.empty());
  EXPECT_NE(f[0].find("not positive semi-definite at 1.44"), std::string::npos) << f[0];
}

}  // namespace
}  // namespace moonpool::hydro
