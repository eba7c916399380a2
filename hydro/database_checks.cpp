#include "hydro/database_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

namespace moonpool::hydro {

namespace {

std::string band(const std::vector<double>& w) {
  char buf[96];
  if (w.size() == 1) std::snprintf(buf, sizeof buf, "%.3g rad/s", w.front());
  else std::snprintf(buf, sizeof buf, "%.3g..%.3g rad/s (%zu frequencies)", w.front(), w.back(), w.size());
  return buf;
}

}  // namespace

Eigen::VectorXd checkScaling(const HydroDatabase& db, const std::vector<Eigen::MatrixXd>& series) {
  const int n = db.dofCount();
  Eigen::VectorXd s = Eigen::VectorXd::Ones(n);
  for (const BodyInfo& b : db.bodies) {
    const double length = b.has_volume && b.volume > 0.0 ? std::cbrt(b.volume) : 1.0;
    for (int i = 3; i < std::min(6, b.dof_count); ++i) s(b.dof_offset + i) = 1.0 / length;
  }
  double peak = 0.0;
  for (const Eigen::MatrixXd& x : series) peak = std::max(peak, (s.asDiagonal() * x * s.asDiagonal()).diagonal().cwiseAbs().maxCoeff());
  return peak > 0.0 ? Eigen::VectorXd(s / std::sqrt(peak)) : s;
}

DatabaseCheck checkDatabase(const HydroDatabase& db, const DatabaseCheckDef& def) {
  DatabaseCheck c;
  if (!db.hasRadiation()) return c;
  const Eigen::VectorXd sa = checkScaling(db, db.added_mass), sb = checkScaling(db, db.damping);
  bool valid = true;
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    FrequencyCheck f;
    f.omega = db.omega[k];
    const Eigen::MatrixXd a = sa.asDiagonal() * db.added_mass[k] * sa.asDiagonal();
    const Eigen::MatrixXd b = sb.asDiagonal() * db.damping[k] * sb.asDiagonal();
    f.asymmetry_a = 0.5 * (a - a.transpose()).cwiseAbs().maxCoeff();
    f.asymmetry_b = 0.5 * (b - b.transpose()).cwiseAbs().maxCoeff();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (b + b.transpose()), Eigen::EigenvaluesOnly);
    f.min_eigen_b = eig.eigenvalues().minCoeff();
    f.max_eigen_b = eig.eigenvalues().maxCoeff();
    f.symmetric = f.asymmetry_a <= def.asymmetry_tolerance && f.asymmetry_b <= def.asymmetry_tolerance;
    f.passive = f.min_eigen_b >= -def.negative_tolerance;
    valid = valid && f.passive;
    if (valid) {
      ++c.valid_count;
      c.valid_omega_max = f.omega;
    }
    c.frequencies.push_back(f);
  }
  return c;
}

std::vector<std::string> DatabaseCheck::failures() const {
  std::vector<double> asym, neg;
  double worst_asym = 0.0, worst_neg = 0.0;
  for (const FrequencyCheck& f : frequencies) {
    if (!f.symmetric) {
      asym.push_back(f.omega);
      worst_asym = std::max({worst_asym, f.asymmetry_a, f.asymmetry_b});
    }
    if (!f.passive) {
      neg.push_back(f.omega);
      worst_neg = std::min(worst_neg, f.min_eigen_b);
    }
  }
  std::vector<std::string> out;
  char buf[160];
  if (!neg.empty()) {
    std::snprintf(buf, sizeof buf, " (smallest eigenvalue %.3g of the largest diagonal term)", worst_neg);
    out.push_back("B not positive semi-definite at " + band(neg) + buf);
  }
  if (!asym.empty()) {
    std::snprintf(buf, sizeof buf, " (|X - X^T| / 2 up to %.3g of the largest diagonal term)", worst_asym);
    out.push_back("A or B not symmetric at " + band(asym) + buf);
  }
  return out;
}

HydroDatabase bandLimited(const HydroDatabase& db, double omega_max) {
  HydroDatabase out = db;
  std::size_t keep = 0;
  while (keep < db.omega.size() && db.omega[keep] <= omega_max) ++keep;
  out.omega.resize(keep);
  out.added_mass.resize(std::min(keep, out.added_mass.size()));
  out.damping.resize(std::min(keep, out.damping.size()));
  if (out.has_excitation) out.excitation.resize(std::min(keep, out.excitation.size()));
  return out;
}

}  // namespace moonpool::hydro
