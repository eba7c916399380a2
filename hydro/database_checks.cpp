#include "hydro/database_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

namespace moonpool::hydro {

namespace {

// S = diag(1/sqrt(peak_i)) of a matrix series; 0 for round-off dofs
Eigen::VectorXd scaling(const HydroDatabase& db, const std::vector<Eigen::MatrixXd>& m) {
  const int n = db.dofCount();
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(n);
  for (const Eigen::MatrixXd& x : m) peak = peak.cwiseMax(x.diagonal().cwiseAbs());
  // kind of each dof: rigid translation, rigid rotation, generalized (each its own)
  std::vector<int> kind(n, 2);
  for (const BodyInfo& b : db.bodies)
    for (int i = 0; i < std::min(6, b.dof_count); ++i) kind[b.dof_offset + i] = i < 3 ? 0 : 1;
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    double largest = 0.0;
    for (int j = 0; j < n; ++j)
      if (kind[j] == kind[i] && (kind[i] != 2 || j == i)) largest = std::max(largest, peak(j));
    // a dof far smaller than the largest of its kind weighs as 1e-3 of it, so that its
    // round-off (e.g. the yaw of a near-axisymmetric body) is not blown up to order one
    if (peak(i) > 1e-6 * largest && peak(i) > 0.0) s(i) = 1.0 / std::sqrt(std::max(peak(i), 1e-3 * largest));
  }
  return s;
}

std::string band(const std::vector<double>& w) {
  char buf[96];
  if (w.size() == 1) std::snprintf(buf, sizeof buf, "%.3g rad/s", w.front());
  else std::snprintf(buf, sizeof buf, "%.3g..%.3g rad/s (%zu frequencies)", w.front(), w.back(), w.size());
  return buf;
}

}  // namespace

DatabaseCheck checkDatabase(const HydroDatabase& db, const DatabaseCheckDef& def) {
  DatabaseCheck c;
  if (!db.hasRadiation()) return c;
  const Eigen::VectorXd sa = scaling(db, db.added_mass), sb = scaling(db, db.damping);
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
    valid = valid && f.ok();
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
