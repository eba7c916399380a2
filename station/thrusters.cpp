#include "station/thrusters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "engine/error.hpp"
#include "engine/problems.hpp"

namespace moonpool::station {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kPolygonSides = 48;
constexpr double kSlackWeight = 1e4;     // K of the slack term, on normalised forces
constexpr double kSaturationTol = 1e-6;  // of the capacity
constexpr int kMaxIterations = 500;

using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// linear inequalities a . y <= b on the normalised thrust vector y
struct Constraints {
  std::vector<VecX> a;
  std::vector<double> b;
  void add(const VecX& row, double bound) {
    a.push_back(row);
    b.push_back(bound);
  }
};

// primal active-set method for min 1/2 y' H y + g' y subject to a_i . y <= b_i, from a feasible
// y (Nocedal and Wright, Numerical Optimization, alg. 16.3); returns the working set at the end
std::vector<int> activeSet(const MatX& H, const VecX& g, const Constraints& c, VecX& y) {
  const int n = static_cast<int>(y.size());
  std::vector<int> working;
  for (int iter = 0; iter < kMaxIterations; ++iter) {
    // equality-constrained step: [H A'; A 0] [p; lambda] = [-(H y + g); 0]
    const int m = static_cast<int>(working.size());
    MatX K = MatX::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = H;
    for (int j = 0; j < m; ++j) {
      K.block(0, n + j, n, 1) = c.a[working[j]];
      K.block(n + j, 0, 1, n) = c.a[working[j]].transpose();
    }
    VecX rhs = VecX::Zero(n + m);
    rhs.head(n) = -(H * y + g);
    const VecX sol = K.partialPivLu().solve(rhs);
    const VecX p = sol.head(n);
    // y is of order one (thrusts over the largest max thrust); the multipliers grow with the
    // slack weight and the KKT solve leaves round-off of 1e-12 of them in p
    if (p.lpNorm<Eigen::Infinity>() < 1e-12 * std::max(1.0, sol.lpNorm<Eigen::Infinity>())) {
      // stationary on the working set: done when every multiplier is >= 0, else drop the
      // most negative
      const double scale = m > 0 ? sol.tail(m).lpNorm<Eigen::Infinity>() : 0.0;
      int drop = -1;
      double most = -1e-9 * std::max(1.0, scale);
      for (int j = 0; j < m; ++j)
        if (sol[n + j] < most) {
          most = sol[n + j];
          drop = j;
        }
      if (drop < 0) return working;
      working.erase(working.begin() + drop);
      continue;
    }
    // longest step along p that keeps every constraint
    double alpha = 1.0;
    int blocking = -1;
    for (int i = 0; i < static_cast<int>(c.a.size()); ++i) {
      if (std::find(working.begin(), working.end(), i) != working.end()) continue;
      const double ap = c.a[i].dot(p);
      if (ap <= 1e-14) continue;
      const double step = std::max(0.0, (c.b[i] - c.a[i].dot(y)) / ap);
      if (step < alpha) {
        alpha = step;
        blocking = i;
      }
    }
    y += alpha * p;
    if (blocking >= 0) working.push_back(blocking);
  }
  return working;
}

}  // namespace

std::vector<std::string> ThrusterDef::validate() const {
  std::vector<std::string> p;
  const std::string t = "thruster '" + name + "'";
  need(p, !name.empty(), "name: is empty");
  need(p, name.find_first_of(".,") == std::string::npos, "name: must not contain '.' or ','");
  need(p, p_VT.allFinite(), "position: " + t + ": must be finite");
  need(p, std::isfinite(direction), "direction: " + t + ": must be finite");
  need(p, max_thrust > 0.0 && std::isfinite(max_thrust), "max_thrust: " + t + ": must be > 0 N");
  need(p, reverse_fraction >= 0.0 && reverse_fraction <= 1.0, "reverse_fraction: " + t + ": must be in [0, 1]");
  need(p, max_thrust_rate > 0.0, "max_thrust_rate: " + t + ": must be > 0 N/s");
  need(p, max_azimuth_rate > 0.0, "max_azimuth_rate: " + t + ": must be > 0 rad/s");
  need(p, std::isfinite(azimuth), "azimuth: " + t + ": must be finite");
  return p;
}

ThrustAllocator::ThrustAllocator(std::vector<ThrusterDef> thrusters) : defs_(std::move(thrusters)) {
  if (defs_.empty()) throw Error("thrust allocation: no thrusters");
  for (const ThrusterDef& d : defs_)
    if (auto p = d.validate(); !p.empty()) throw Error("thruster '" + d.name + "': " + p.front());
  force_scale_ = 0.0;
  arm_scale_ = 1.0;
  for (const ThrusterDef& d : defs_) {
    column_.push_back(variables_);
    variables_ += d.kind == ThrusterKind::Azimuth ? 2 : 1;
    force_scale_ = std::max(force_scale_, d.max_thrust);
    arm_scale_ = std::max(arm_scale_, d.p_VT.head<2>().norm());
    state_.push_back(ThrusterState{0.0, d.kind == ThrusterKind::Azimuth ? wrap(d.azimuth) : d.direction});
  }
  // normalised capacity per axis: what all thrusters together could give if aligned
  capacity_ = Vec3::Zero();
  for (const ThrusterDef& d : defs_)
    capacity_ += Vec3(1.0, 1.0, d.p_VT.head<2>().norm() / arm_scale_) * d.max_thrust / force_scale_;
  last_.thrusters = state_;
}

Vec3 ThrustAllocator::force_V(const ThrusterState& s) {
  return Vec3(s.thrust * std::cos(s.azimuth), s.thrust * std::sin(s.azimuth), 0.0);
}

Allocation ThrustAllocator::solve(const Vec3& tau_V, double dt) const {
  const int n = variables_;
  const double F = force_scale_;
  // normalised thrusts y = u / F and effectiveness Bn = S B (S: yaw over the arm scale)
  MatX Bn = MatX::Zero(3, n);
  VecX c = VecX::Zero(n);  // power weights sqrt(F / T_max) on y^2
  Constraints cons;
  VecX y = VecX::Zero(n);  // the previous state, feasible
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    const ThrusterDef& d = defs_[i];
    const ThrusterState& s = state_[i];
    const int k = column_[i];
    const double x = d.p_VT.x(), yv = d.p_VT.y();
    const double w = std::sqrt(F / d.max_thrust);
    const double dT = d.max_thrust_rate * dt;  // may be infinite
    if (d.kind != ThrusterKind::Azimuth) {
      const double cs = std::cos(d.direction), sn = std::sin(d.direction);
      Bn.col(k) << cs, sn, (x * sn - yv * cs) / arm_scale_;
      c[k] = w;
      const double back = d.kind == ThrusterKind::Tunnel ? d.max_thrust : d.reverse_fraction * d.max_thrust;
      const double hi = std::min(d.max_thrust, s.thrust + dT), lo = std::max(-back, s.thrust - dT);
      VecX row = VecX::Zero(n);
      row[k] = 1.0;
      cons.add(row, hi / F);
      cons.add(-row, -lo / F);
      y[k] = s.thrust / F;
      continue;
    }
    Bn.col(k) << 1.0, 0.0, -yv / arm_scale_;
    Bn.col(k + 1) << 0.0, 1.0, x / arm_scale_;
    c[k] = c[k + 1] = w;
    const double a0 = s.azimuth;
    // inscribed polygon of the disc |u| <= R, a vertex at the present azimuth
    const double R = std::min(d.max_thrust, s.thrust + dT) / F;
    for (int j = 0; j < kPolygonSides; ++j) {
      const double an = a0 + 2.0 * kPi * (j + 0.5) / kPolygonSides;
      VecX row = VecX::Zero(n);
      row[k] = std::cos(an);
      row[k + 1] = std::sin(an);
      cons.add(row, R * std::cos(kPi / kPolygonSides));
    }
    // azimuth rate: the wedge a0 - h <= azimuth <= a0 + h (convex for h <= pi/2)
    const double da = d.max_azimuth_rate * dt;
    if (da < kPi) {
      const double h = std::min(da, kPi / 2.0);
      const double a1 = a0 - h, a2 = a0 + h;
      VecX row = VecX::Zero(n);
      row[k] = std::sin(a1);
      row[k + 1] = -std::cos(a1);
      cons.add(row, 0.0);  // left of e(a1)
      row[k] = -std::sin(a2);
      row[k + 1] = std::cos(a2);
      cons.add(row, 0.0);  // right of e(a2)
    }
    // thrust may fall by dT at most: e0 . u >= T - dT (|u| >= e0 . u)
    if (s.thrust - dT > 0.0) {
      VecX row = VecX::Zero(n);
      row[k] = -std::cos(a0);
      row[k + 1] = -std::sin(a0);
      cons.add(row, -(s.thrust - dT) / F);
    }
    y[k] = s.thrust * std::cos(a0) / F;
    y[k + 1] = s.thrust * std::sin(a0) / F;
  }
  // a command beyond twice the capacity is clipped to it: it cannot be met either way, and the
  // clipping keeps the slack's gradient, and so the round-off of the solve, bounded
  const Vec3 S(1.0, 1.0, 1.0 / arm_scale_);
  const Eigen::Vector3d tn = (S.cwiseProduct(tau_V) / F).cwiseMax(-2.0 * capacity_).cwiseMin(2.0 * capacity_);

  // the penalised program: 1/2 y' H y + g' y with H = C + K Bn' Bn, g = -K Bn' tn
  const MatX H = MatX(c.asDiagonal()) + kSlackWeight * Bn.transpose() * Bn;
  const VecX g = -kSlackWeight * Bn.transpose() * tn;
  const std::vector<int> working = activeSet(H, g, cons, y);

  // when the command is met, the penalty leaves a residual of order w / K: solve the same
  // active set with the force balance as an equality, and take it if it keeps every limit
  if ((Bn * y - tn).lpNorm<Eigen::Infinity>() < 1e-3) {
    const int m = static_cast<int>(working.size());
    MatX K = MatX::Zero(n + 3 + m, n + 3 + m);
    K.topLeftCorner(n, n) = MatX(c.asDiagonal());
    K.block(0, n, n, 3) = Bn.transpose();
    K.block(n, 0, 3, n) = Bn;
    VecX rhs = VecX::Zero(n + 3 + m);
    rhs.segment(n, 3) = tn;
    for (int j = 0; j < m; ++j) {
      K.block(0, n + 3 + j, n, 1) = cons.a[working[j]];
      K.block(n + 3 + j, 0, 1, n) = cons.a[working[j]].transpose();
      rhs[n + 3 + j] = cons.b[working[j]];
    }
    // the force balance may have dependent rows (no thruster arm for a moment): least squares
    const VecX sol = K.completeOrthogonalDecomposition().solve(rhs);
    const VecX exact = sol.head(n);
    bool keeps = sol.allFinite() && (K * sol - rhs).lpNorm<Eigen::Infinity>() < 1e-9 &&
                 (Bn * exact - tn).lpNorm<Eigen::Infinity>() <= (Bn * y - tn).lpNorm<Eigen::Infinity>();
    for (std::size_t i = 0; keeps && i < cons.a.size(); ++i) keeps = cons.a[i].dot(exact) <= cons.b[i] + 1e-12;
    if (keeps) y = exact;
  }

  // the directions the thrusters would take without limits: an idle azimuth thruster turns
  // towards its own (at its rate), so it can push there later
  const VecX y_free = H.ldlt().solve(-g);

  // back to thrusts and azimuths, clamped once more to every limit
  Allocation out;
  out.commanded_V = tau_V;
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    const ThrusterDef& d = defs_[i];
    const ThrusterState& s = state_[i];
    const int k = column_[i];
    const double dT = d.max_thrust_rate * dt;
    ThrusterState r = s;
    if (d.kind != ThrusterKind::Azimuth) {
      const double back = d.kind == ThrusterKind::Tunnel ? d.max_thrust : d.reverse_fraction * d.max_thrust;
      r.thrust = std::clamp(F * y[k], std::max(-back, s.thrust - dT), std::min(d.max_thrust, s.thrust + dT));
    } else {
      const double ux = F * y[k], uy = F * y[k + 1];
      const double T = std::hypot(ux, uy);
      const double da = d.max_azimuth_rate * dt;
      if (T > 1e-9 * F)
        r.azimuth = wrap(s.azimuth + std::clamp(wrap(std::atan2(uy, ux) - s.azimuth), -da, da));
      else if (std::hypot(y_free[k], y_free[k + 1]) > 1e-9)
        r.azimuth = wrap(s.azimuth + std::clamp(wrap(std::atan2(y_free[k + 1], y_free[k]) - s.azimuth), -da, da));
      r.thrust = std::clamp(T, std::max(0.0, s.thrust - dT), std::min(d.max_thrust, s.thrust + dT));
    }
    const Vec3 f = force_V(r);
    out.delivered_V += Vec3(f.x(), f.y(), d.p_VT.x() * f.y() - d.p_VT.y() * f.x());
    out.power_proxy += r.thrust * r.thrust / std::sqrt(d.max_thrust);
    out.thrusters.push_back(r);
  }
  out.saturated = (S.cwiseProduct(out.delivered_V - tau_V)).lpNorm<Eigen::Infinity>() > kSaturationTol * F;
  return out;
}

const Allocation& ThrustAllocator::allocate(const Vec3& tau_V, double dt) {
  last_ = solve(tau_V, dt);
  state_ = last_.thrusters;
  return last_;
}

}  // namespace moonpool::station
