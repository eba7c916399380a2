#include "engine/statics.hpp"

#include <Eigen/SVD>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/error.hpp"
#include "engine/world.hpp"

namespace moonpool {
namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// a rigid group of bodies: one body and those resting on it (transitively)
struct Group {
  std::vector<int> members;
  int root = -1;              // the member the step is taken about (its centre of gravity)
  std::array<bool, 6> held{};
  double weight = 1.0;        // [N]
  double size = 1.0;          // [m]
};

class Solver {
 public:
  Solver(Simulation& sim, const StaticsSettings& settings)
      : sim_(sim), world_(sim.world()), set_(settings), n_(world_.bodyCount()), support_(n_, -1) {
    for (int i = 0; i < n_; ++i) X0_.push_back(world_.X_WB(BodyId{i}));
    X_ = X0_;
  }

  StaticsResult run() {
    findResting();
    // passes of the active set: a resting contact that would pull is released
    for (int pass = 0;; ++pass) {
      buildGroups();
      if (!newton()) throw Error(diagnosis());
      if (!releasePulling() || pass > n_) break;
    }
    finish();
    return std::move(result_);
  }

 private:
  bool dynamic(int i) const { return world_.info(BodyId{i}).kind == BodyKind::Dynamic; }
  const std::string& name(int i) const { return world_.info(BodyId{i}).name; }
  Vec3 cog(int i, const Pose& X) const { return X * world_.info(BodyId{i}).mass.p_BCg; }
  double weightOf(int i) const { return world_.info(BodyId{i}).mass.mass * sim_.settings().gravity; }
  // radius of gyration, at least 1 m: the lever that makes moments comparable with forces
  double sizeOf(int i) const {
    const MassProperties& m = world_.info(BodyId{i}).mass;
    return m.mass > 0.0 ? std::max(1.0, std::sqrt(m.I_Cg_B.trace() / (2.0 * m.mass))) : 1.0;
  }

  // A body within rest_gap of a body below it (contact normal within 60 deg of vertical) rests
  // on the closest such body; it is placed rest_overlap into it along the normal.
  void findResting() {
    std::vector<double> gap(n_, set_.rest_gap);
    std::vector<Vec3> normal(n_, Vec3::UnitZ());
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) {
        if (!dynamic(i) && !dynamic(j)) continue;
        Vec3 n_W;
        const double d = world_.distance(BodyId{i}, BodyId{j}, nullptr, nullptr, &n_W);
        if (!(std::abs(d) < set_.rest_gap) || std::abs(n_W.z()) < 0.5) continue;
        const int upper = n_W.z() > 0.0 ? j : i, lower = upper == j ? i : j;
        if (!dynamic(upper) || support_[lower] == upper || !(std::abs(d) < std::abs(gap[upper]))) continue;
        support_[upper] = lower;
        gap[upper] = d;
        normal[upper] = n_W.z() > 0.0 ? n_W : Vec3(-n_W);
      }
    for (int i = 0; i < n_; ++i) {
      if (support_[i] < 0) continue;
      // twice: the second move corrects what the first left of the curvature and the margins
      for (int k = 0; k < 2; ++k) {
        Vec3 n_W;
        const double d = world_.distance(BodyId{support_[i]}, BodyId{i}, nullptr, nullptr, &n_W);
        if (!std::isfinite(d)) break;
        X_[i] = Eigen::Translation3d(-(d + set_.rest_overlap) * normal[i]) * X_[i];
        world_.setPose(BodyId{i}, X_[i]);
      }
    }
  }

  void buildGroups() {
    groups_.clear();
    dofs_.clear();
    std::vector<int> root(n_);
    for (int i = 0; i < n_; ++i) {
      int r = i;
      while (support_[r] >= 0) r = support_[r];
      root[i] = r;
    }
    std::vector<int> slot(n_, -1);
    for (int i = 0; i < n_; ++i) {
      if (!dynamic(i)) continue;
      int& s = slot[root[i]];
      if (s < 0) {
        s = static_cast<int>(groups_.size());
        groups_.emplace_back();
        groups_.back().weight = 0.0;
      }
      Group& g = groups_[s];
      g.members.push_back(i);
      if (!dynamic(root[i])) g.held.fill(true);  // resting on a static body
      g.weight += weightOf(i);
      if (g.root < 0 || weightOf(i) > weightOf(g.root)) g.root = i;
      if (static_cast<std::size_t>(i) < set_.bodies.size())
        for (int k = 0; k < 6; ++k) g.held[k] = g.held[k] || set_.bodies[i].held[k];
    }
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
      Group& g = groups_[gi];
      g.weight = std::max(g.weight, 1.0);
      g.size = sizeOf(g.root);
      for (int k = 0; k < 6; ++k)
        if (!g.held[k]) dofs_.emplace_back(static_cast<int>(gi), k);
    }
  }

  // net wrench on group g about its root's centre of gravity, from the last evaluation
  Wrench groupWrench(const Group& g, const std::vector<Pose>& X) const {
    const Vec3 c_r = cog(g.root, X[g.root]);
    Wrench w;
    for (int m : g.members) {
      w.F_W += wrench_[m].F_W;
      w.M_W += wrench_[m].M_W + (cog(m, X[m]) - c_r).cross(wrench_[m].F_W);
    }
    return w;
  }

  // the scaled residual over the free DOFs at poses X: force / weight, moment / (weight * size)
  Eigen::VectorXd residual(const std::vector<Pose>& X) {
    for (int i = 0; i < n_; ++i)
      if (dynamic(i)) world_.setPose(BodyId{i}, X[i]);
    try {
      const std::span<const Wrench> w = sim_.evaluateWrenches();
      wrench_.assign(w.begin(), w.end());
    } catch (const Error& e) {
      throw Error(std::string("statics: ") + e.what());
    }
    ++result_.evaluations;
    for (int i = 0; i < n_; ++i) {
      if (wrench_[i].F_W.allFinite() && wrench_[i].M_W.allFinite()) continue;
      std::string source;
      for (const ForceAccumulator& a : sim_.accumulators())
        if (!a[i].F_W.allFinite() || !a[i].M_W.allFinite()) source = a.source();
      throw Error("statics: body '" + name(i) + "': force '" + source + "' is not finite at the pose tried");
    }
    Eigen::VectorXd r(dofs_.size());
    std::vector<Wrench> gw(groups_.size());
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) gw[gi] = groupWrench(groups_[gi], X);
    for (std::size_t d = 0; d < dofs_.size(); ++d) {
      const auto [gi, k] = dofs_[d];
      const Group& g = groups_[gi];
      r[d] = k < 3 ? gw[gi].F_W[k] / g.weight : gw[gi].M_W[k - 3] / (g.weight * g.size);
    }
    return r;
  }

  // the poses after a step u over the free DOFs: translations [m], rotations times size [m]
  std::vector<Pose> moved(const std::vector<Pose>& X, const Eigen::VectorXd& u) const {
    std::vector<Pose> out = X;
    std::vector<Vec3> dp(groups_.size(), Vec3::Zero()), dth(groups_.size(), Vec3::Zero());
    for (std::size_t d = 0; d < dofs_.size(); ++d) {
      const auto [gi, k] = dofs_[d];
      if (k < 3) dp[gi][k] = u[d];
      else dth[gi][k - 3] = u[d] / groups_[gi].size;
    }
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
      const Group& g = groups_[gi];
      const double angle = dth[gi].norm();
      const Mat3 Q = angle > 0.0 ? Eigen::AngleAxisd(angle, dth[gi] / angle).toRotationMatrix() : Mat3::Identity();
      const Vec3 c_r = cog(g.root, X[g.root]);
      for (int m : g.members) {
        const Mat3 R = Q * X[m].linear();
        const Vec3 c = c_r + dp[gi] + Q * (cog(m, X[m]) - c_r);
        out[m] = makePose(c - R * world_.info(BodyId{m}).mass.p_BCg, R);
      }
    }
    return out;
  }

  // the largest scaled residual of a group (force or moment)
  double error(const Eigen::VectorXd& r, int* worst = nullptr) const {
    std::vector<Vec3> f(groups_.size(), Vec3::Zero()), m(groups_.size(), Vec3::Zero());
    for (std::size_t d = 0; d < dofs_.size(); ++d) {
      const auto [gi, k] = dofs_[d];
      (k < 3 ? f[gi][k] : m[gi][k - 3]) = r[d];
    }
    double e = 0.0;
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
      const double eg = std::max(f[gi].norm(), m[gi].norm());
      if (eg >= e) {
        e = eg;
        if (worst) *worst = static_cast<int>(gi);
      }
    }
    return e;
  }

  bool newton() {
    last_r_ = residual(X_);
    const int m = static_cast<int>(dofs_.size());
    // [m] central-difference step: well above the round-off of the forces; central, so that a
    // line at the edge of slack (a wire at its unstretched length) shows half its stiffness
    // rather than none
    constexpr double h = 1e-5;
    for (int it = 0; it < set_.max_iterations; ++it) {
      if (error(last_r_) <= set_.tolerance) return true;
      Eigen::MatrixXd J(m, m);
      for (int j = 0; j < m; ++j) {
        Eigen::VectorXd u = Eigen::VectorXd::Zero(m);
        u[j] = h;
        const Eigen::VectorXd r_plus = residual(moved(X_, u));
        J.col(j) = (r_plus - residual(moved(X_, -u))) / (2.0 * h);
      }
      // least-squares Newton step; directions without stiffness (and without load) get none
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
      svd.setThreshold(1e-9);
      Eigen::VectorXd du = -svd.solve(last_r_);
      double scale = 1.0;
      for (std::size_t d = 0; d < dofs_.size(); ++d) {
        const auto [gi, k] = dofs_[d];
        const double limit = k < 3 ? set_.max_step : set_.max_rotation * groups_[gi].size;
        if (std::abs(du[d]) > limit) scale = std::min(scale, limit / std::abs(du[d]));
      }
      du *= scale;
      ++result_.iterations;
      // backtracking on the residual norm along the Newton step; where that finds no descent
      // (a kink of a tension-only line or a capture region in the step), Levenberg-Marquardt
      // steps that turn towards the steepest descent as the damping grows
      const double f0 = last_r_.squaredNorm();
      bool accepted = false;
      auto search = [&](Eigen::VectorXd step, int halvings) {
        for (int k = 0; k < halvings && !accepted; ++k, step *= 0.5) {
          const std::vector<Pose> X = moved(X_, step);
          const Eigen::VectorXd r = residual(X);
          if (r.squaredNorm() < f0) {
            X_ = X;
            last_r_ = r;
            accepted = true;
          }
        }
      };
      search(du, 20);
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      const double d_max = JtJ.diagonal().maxCoeff();
      for (double lambda = 1e-6; lambda <= 1e6 && !accepted; lambda *= 100.0) {
        Eigen::MatrixXd A = JtJ;
        A.diagonal() += lambda * (JtJ.diagonal().array() + 1e-12 * d_max).matrix();
        Eigen::VectorXd step = -A.ldlt().solve(J.transpose() * last_r_);
        double s = 1.0;
        for (std::size_t d = 0; d < dofs_.size(); ++d) {
          const double limit = dofs_[d].second < 3 ? set_.max_step : set_.max_rotation * groups_[dofs_[d].first].size;
          if (std::abs(step[d]) > limit) s = std::min(s, limit / std::abs(step[d]));
        }
        search(s * step, 8);
      }
      // no descent left: at the round-off of the forces, or no equilibrium
      if (!accepted) {
        residual(X_);
        return error(last_r_) <= 100.0 * set_.tolerance;
      }
    }
    return error(last_r_) <= set_.tolerance;
  }

  // what keeps a group from its equilibrium, naming its body
  std::string diagnosis() {
    int gi = 0;
    error(last_r_, &gi);
    const Group& g = groups_[gi];
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    for (std::size_t d = 0; d < dofs_.size(); ++d) {
      if (dofs_[d].first != gi) continue;
      const int k = dofs_[d].second;
      if (k < 3) F[k] = last_r_[d] * g.weight;
      else M[k - 3] = last_r_[d] * g.weight * g.size;
    }
    std::string who = "body '" + name(g.root) + "'";
    for (int m : g.members)
      if (m != g.root) who += " (with '" + name(m) + "' resting on it)";
    std::string what;
    if (F.norm() / g.weight >= M.norm() / (g.weight * g.size)) {
      const double W = g.weight, carried = W + F.z();
      if (F.z() < -0.5 * F.norm())
        what = "it sinks: of its weight of " + fmt(W) + " N its buoyancy, lines and supports carry only " + fmt(carried) + " N";
      else if (F.z() > 0.5 * F.norm())
        what = "it rises: its buoyancy and lines lift it " + fmt(F.z()) + " N more than its weight of " + fmt(W) + " N";
      else
        what = "a horizontal force of " + fmt(std::hypot(F.x(), F.y())) +
               " N remains that nothing holds (moor it, put it on DP or lock the DOF)";
    } else {
      what = "a moment of " + fmt(M.norm()) + " N m remains: nothing rights it (it capsizes, or nothing holds its yaw)";
    }
    return "statics: no equilibrium for " + who + ": " + what + " (after " + std::to_string(result_.iterations) +
           " iterations)";
  }

  // sum of the wrenches of body i and of everything resting on it, about the world origin
  Wrench carried(int i) const {
    Wrench w;
    w.F_W = wrench_[i].F_W;
    w.M_W = wrench_[i].M_W + cog(i, X_[i]).cross(wrench_[i].F_W);
    for (int j = 0; j < n_; ++j)
      if (support_[j] == i) w += carried(j);
    return w;
  }

  // release resting contacts that would pull; an error when one needs more friction than it has
  bool releasePulling() {
    residual(X_);
    bool released = false;
    for (int i = 0; i < n_; ++i) {
      if (support_[i] < 0) continue;
      Vec3 n_W;
      world_.distance(BodyId{support_[i]}, BodyId{i}, nullptr, nullptr, &n_W);
      const Vec3 F = -carried(i).F_W;  // on i from its support
      const double normal = F.dot(n_W);
      if (normal <= 0.0) {
        support_[i] = -1;
        released = true;
        continue;
      }
      const double mu = friction(i) * friction(support_[i]);  // Bullet's combined friction
      const double tangential = (F - normal * n_W).norm();
      if (tangential > mu * normal * (1.0 + 1e-9))
        throw Error("statics: body '" + name(i) + "' slides on '" + name(support_[i]) + "': holding it needs a friction coefficient of " +
                    fmt(tangential / normal) + ", the pair has " + fmt(mu));
    }
    return released;
  }

  double friction(int i) const {
    return static_cast<std::size_t>(i) < set_.bodies.size() ? set_.bodies[i].friction : 0.5;
  }

  void finish() {
    residual(X_);
    result_.bodies.resize(n_);
    for (int i = 0; i < n_; ++i) {
      StaticsBody& b = result_.bodies[i];
      b.name = name(i);
      b.X_WB = X_[i];
      b.dynamic = dynamic(i);
      if (!b.dynamic) continue;
      b.weight = weightOf(i);
      b.size = sizeOf(i);
      const Vec3 c = cog(i, X_[i]);
      // own wrench, plus the reactions of what rests on it, minus what its support carries
      Wrench w{wrench_[i].F_W, wrench_[i].M_W + c.cross(wrench_[i].F_W)};
      for (int j = 0; j < n_; ++j)
        if (support_[j] == i) w += carried(j);
      if (support_[i] >= 0) {
        const Wrench up = carried(i);
        w.F_W -= up.F_W;
        w.M_W -= up.M_W;
        b.rests_on = name(support_[i]);
        b.contact_F_W = -up.F_W;
        result_.resting.emplace_back(BodyId{i}, BodyId{support_[i]});
      }
      w.M_W -= c.cross(w.F_W);  // about the centre of gravity again
      const Group* g = nullptr;
      for (const Group& gr : groups_)
        for (int m : gr.members)
          if (m == i) g = &gr;
      for (int k = 0; k < 3; ++k) {
        (g->held[k] ? b.held_F_W : b.residual_F_W)[k] = w.F_W[k];
        (g->held[3 + k] ? b.held_M_W : b.residual_M_W)[k] = w.M_W[k];
      }
      b.moved = (c - cog(i, X0_[i])).norm();
      b.rotated = Eigen::AngleAxisd(X_[i].linear() * X0_[i].linear().transpose()).angle();
    }
  }

  Simulation& sim_;
  World& world_;
  const StaticsSettings& set_;
  int n_;
  std::vector<Pose> X0_, X_;      // given and current poses of B
  std::vector<int> support_;      // per body: the body it rests on, or -1
  std::vector<Group> groups_;
  std::vector<std::pair<int, int>> dofs_;  // (group, DOF) of the free DOFs
  std::vector<Wrench> wrench_;    // of the last evaluation, per body
  Eigen::VectorXd last_r_;        // scaled residual at X_
  StaticsResult result_;
};

}  // namespace

StaticsResult solveStatics(Simulation& sim, const StaticsSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  StaticsResult r = Solver(sim, settings).run();
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void StaticsReport::summarize(std::vector<SummaryItem>& out, std::span<const Event>) const {
  auto num = [&](const std::string& subject, const std::string& key, double v) {
    out.push_back(SummaryItem{"statics", subject, key, v, {}});
  };
  num("solver", "iterations", result_.iterations);
  num("solver", "evaluations", result_.evaluations);
  num("solver", "tolerance", tolerance_);
  for (const StaticsBody& b : result_.bodies) {
    if (!b.dynamic) continue;
    num(b.name, "weight_N", b.weight);
    num(b.name, "residual_force_N", b.residual_F_W.norm());
    num(b.name, "residual_moment_N_m", b.residual_M_W.norm());
    if (!b.held_F_W.isZero() || !b.held_M_W.isZero()) {
      num(b.name, "held_force_N", b.held_F_W.norm());
      num(b.name, "held_moment_N_m", b.held_M_W.norm());
    }
    num(b.name, "moved_m", b.moved);
    num(b.name, "rotated_rad", b.rotated);
    if (!b.rests_on.empty()) {
      out.push_back(SummaryItem{"statics", b.name, "rests_on", 0.0, b.rests_on});
      num(b.name, "contact_force_N", b.contact_F_W.norm());
    }
  }
}

}  // namespace moonpool
