#include "station/thrusters.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "hydro/rng.hpp"

namespace moonpool::station {
namespace {

constexpr double kPi = std::numbers::pi;

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

ThrusterDef tunnel(const std::string& name, double x, double T_max) {
  ThrusterDef d;
  d.name = name;
  d.kind = ThrusterKind::Tunnel;
  d.p_VT = Vec3(x, 0, 0);
  d.direction = kPi / 2;
  d.max_thrust = T_max;
  return d;
}

ThrusterDef azimuth(const std::string& name, double x, double y, double T_max) {
  ThrusterDef d;
  d.name = name;
  d.kind = ThrusterKind::Azimuth;
  d.p_VT = Vec3(x, y, 0);
  d.max_thrust = T_max;
  return d;
}

// seed 001 Table 2: two bow tunnel thrusters, three retractable azimuths, four stern azimuths;
// x from midships [m], max thrust [kN]
std::vector<ThrusterDef> seed001Table2() {
  std::vector<ThrusterDef> t = {tunnel("t1", 108.75, 429e3), tunnel("t2", 103.95, 429e3),
                                azimuth("t3", 95.95, 0.0, 795e3),  azimuth("t4", 83.95, 0.0, 795e3),
                                azimuth("t5", 71.95, 0.0, 795e3),  azimuth("t6", -104.05, 16.8, 781e3),
                                azimuth("t7", -111.25, 6.4, 781e3), azimuth("t8", -111.25, -6.4, 781e3),
                                azimuth("t9", -104.05, -16.8, 781e3)};
  return t;
}

// (Fx, Fy, Mz) of a thruster's force f_V at its position
Vec3 generalised(const ThrusterDef& d, const Vec3& f) {
  return Vec3(f.x(), f.y(), d.p_VT.x() * f.y() - d.p_VT.y() * f.x());
}

// the small configuration of the brute-force checks: bow and stern tunnels, one stern azimuth;
// four thrust components for three equations leave a one-parameter family of exact solutions
struct SmallShip {
  std::vector<ThrusterDef> defs = {tunnel("bow", 40.0, 2e5), tunnel("stern", -35.0, 2e5),
                                   azimuth("main", -45.0, 0.0, 5e5)};
  // B u = tau for u = (T_bow, T_stern, ux, uy)
  Eigen::Matrix<double, 3, 4> B() const {
    Eigen::Matrix<double, 3, 4> b;
    b << 0, 0, 1, 0,  //
        1, 1, 0, 1,   //
        40, -35, 0, -45;
    return b;
  }
  double power(const Eigen::Vector4d& u) const {
    return u[0] * u[0] / std::sqrt(2e5) + u[1] * u[1] / std::sqrt(2e5) + (u[2] * u[2] + u[3] * u[3]) / std::sqrt(5e5);
  }
  bool withinLimits(const Eigen::Vector4d& u) const {
    return std::abs(u[0]) <= 2e5 && std::abs(u[1]) <= 2e5 && std::hypot(u[2], u[3]) <= 5e5;
  }
  // brute force: scan the family u0 + s n of exact solutions, keep the least power within the
  // limits, then refine by golden section (the power is convex in s, the feasible s an interval)
  Eigen::Vector4d bruteForce(const Vec3& tau) const {
    const auto b = B();
    const Eigen::Vector4d u0 = b.completeOrthogonalDecomposition().solve(tau);
    const Eigen::Vector4d nv = Eigen::FullPivLU<Eigen::Matrix<double, 3, 4>>(b).kernel().col(0).normalized();
    double best_s = 0, best = std::numeric_limits<double>::infinity();
    const int N = 200000;
    const double range = 2e6, ds = 2 * range / N;
    for (int i = 0; i <= N; ++i) {
      const double s = -range + i * ds;
      const Eigen::Vector4d u = u0 + s * nv;
      if (withinLimits(u) && power(u) < best) {
        best = power(u);
        best_s = s;
      }
    }
    double lo = best_s - ds, hi = best_s + ds;
    auto f = [&](double s) {
      const Eigen::Vector4d u = u0 + s * nv;
      return withinLimits(u) ? power(u) : std::numeric_limits<double>::infinity();
    };
    for (int i = 0; i < 200; ++i) {
      const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
      if (f(m1) < f(m2)) hi = m2; else lo = m1;
    }
    return u0 + 0.5 * (lo + hi) * nv;
  }
};

Eigen::Vector4d components(const Allocation& a) {
  const Vec3 f = ThrustAllocator::force_V(a.thrusters[2]);
  return Eigen::Vector4d(a.thrusters[0].thrust, a.thrusters[1].thrust, f.x(), f.y());
}

TEST(ThrustAllocation, FeasibleCommandIsMetExactlyWithTheLeastPower) {
  const SmallShip ship;
  ThrustAllocator alloc(ship.defs);
  const Vec3 tau(2e5, 1.2e5, -3e6);  // no limit binds at the optimum
  const Allocation a = alloc.solve(tau, 1.0);
  EXPECT_FALSE(a.saturated);
  EXPECT_LT((a.delivered_V - tau).cwiseQuotient(Vec3(1, 1, 45)).lpNorm<Eigen::Infinity>(), 1e-6);  // round-off of N-sized sums
  // closed form: the weighted pseudo-inverse u = W^-1 B' (B W^-1 B')^-1 tau
  const auto b = ship.B();
  const Eigen::Vector4d winv(std::sqrt(2e5), std::sqrt(2e5), std::sqrt(5e5), std::sqrt(5e5));
  const Eigen::Matrix4d Wi = winv.asDiagonal();
  const Eigen::Vector4d u_pinv = Wi * b.transpose() * (b * Wi * b.transpose()).inverse() * tau;
  const Eigen::Vector4d u = components(a), u_brute = ship.bruteForce(tau);
  RecordProperty("feasible_max_abs_diff_to_pinv_N", sci((u - u_pinv).lpNorm<Eigen::Infinity>()));
  EXPECT_LT((u - u_pinv).lpNorm<Eigen::Infinity>(), 1e-4);  // round-off of the KKT solve on 1e5 N values
  EXPECT_LT((u - u_brute).lpNorm<Eigen::Infinity>(), 1.0);  // golden-section end bracket of the brute force, well below 1 N
  EXPECT_NEAR(a.power_proxy, ship.power(u_brute), 1e-8 * ship.power(u_brute));  // same point: round-off
}

TEST(ThrustAllocation, BindingLimitGivesTheLeastPowerFeasibleSolution) {
  const SmallShip ship;
  ThrustAllocator alloc(ship.defs);
  const Vec3 tau(1e5, 3.2e5, 4e6);  // the pseudo-inverse would ask 2.1e5 N of the bow tunnel
  const auto b = ship.B();
  const Eigen::Vector4d winv(std::sqrt(2e5), std::sqrt(2e5), std::sqrt(5e5), std::sqrt(5e5));
  const Eigen::Matrix4d Wi = winv.asDiagonal();
  const Eigen::Vector4d u_pinv = Wi * b.transpose() * (b * Wi * b.transpose()).inverse() * tau;
  ASSERT_GT(std::abs(u_pinv[0]), 2e5);  // the case is what it says
  const Allocation a = alloc.solve(tau, 1.0);
  EXPECT_FALSE(a.saturated);
  const Eigen::Vector4d u = components(a), u_brute = ship.bruteForce(tau);
  RecordProperty("binding_max_abs_diff_to_brute_force_N", sci((u - u_brute).lpNorm<Eigen::Infinity>()));
  EXPECT_NEAR(u[0], 2e5, 1e-6);  // at its limit, exactly (clamped)
  EXPECT_LT((u - u_brute).lpNorm<Eigen::Infinity>(), 1.0);  // golden-section bracket of the brute force
  EXPECT_LE(a.power_proxy, ship.power(u_brute) * (1 + 1e-9));  // no better point exists: round-off
}

TEST(ThrustAllocation, RandomCommandsNeverExceedALimitAndSaturationIsReported) {
  std::vector<ThrusterDef> defs = seed001Table2();
  for (ThrusterDef& d : defs) {
    d.max_thrust_rate = 0.1 * d.max_thrust;  // 10 s from zero to full
    d.max_azimuth_rate = 2 * kPi / 30;       // a turn in 30 s
  }
  ThrustAllocator alloc(defs);
  std::mt19937_64 rng(hydro::mixSeed(8, 0));
  const double dt = 0.5;
  int saturated = 0, met = 0;
  double worst = 0.0;  // largest use of any limit, 1 = at it
  std::vector<ThrusterState> prev = alloc.state();
  const auto t0 = std::chrono::steady_clock::now();
  for (int step = 0; step < 1500; ++step) {
    // hold each command for 20 steps, so some are reached and some are beyond the thrusters
    static Vec3 tau;
    if (step % 20 == 0) {
      const double scale = hydro::uniform01(rng) < 0.5 ? 2e6 : 8e6;
      tau = Vec3(scale * (2 * hydro::uniform01(rng) - 1), scale * (2 * hydro::uniform01(rng) - 1),
                 100 * scale * (2 * hydro::uniform01(rng) - 1));
    }
    const Allocation& a = alloc.allocate(tau, dt);
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < defs.size(); ++i) {
      const ThrusterDef& d = defs[i];
      const ThrusterState& s = a.thrusters[i];
      worst = std::max(worst, std::abs(s.thrust) / d.max_thrust);
      worst = std::max(worst, std::abs(s.thrust - prev[i].thrust) / (d.max_thrust_rate * dt));
      if (d.kind == ThrusterKind::Azimuth) {
        EXPECT_GE(s.thrust, 0.0);
        worst = std::max(worst, std::abs(std::remainder(s.azimuth - prev[i].azimuth, 2 * kPi)) / (d.max_azimuth_rate * dt));
      } else {
        EXPECT_EQ(s.azimuth, d.direction);
      }
      sum += generalised(d, ThrustAllocator::force_V(s));
    }
    EXPECT_LT((sum - a.delivered_V).norm(), 1e-6 * 1e8);  // the report is what the thrusters give
    const bool differs = (a.delivered_V - tau).cwiseQuotient(Vec3(1, 1, 111.25)).lpNorm<Eigen::Infinity>() > 1e-6 * 795e3;
    EXPECT_EQ(a.saturated, differs);
    (a.saturated ? saturated : met)++;
    prev = a.thrusters;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("largest_limit_use_minus_1", sci(worst - 1));
  RecordProperty("microseconds_per_allocation", std::to_string(seconds / 1500 * 1e6));
  EXPECT_LE(worst, 1.0 + 1e-12);  // clamped: every limit kept, round-off of the ratios only
  EXPECT_GT(worst, 0.999);        // and the limits were reached: the test exercised them
  EXPECT_GT(saturated, 100);      // both kinds of command occurred
  EXPECT_GT(met, 100);
}

TEST(ThrustAllocation, RateLimitsShapeTheResponseToAStep) {
  ThrusterDef d = azimuth("single", 0.0, 0.0, 1e5);
  d.max_thrust_rate = 1e4;    // [N/s]
  d.max_azimuth_rate = 0.1;   // [rad/s]
  ThrustAllocator alloc({d});
  // a pure Fy command while the thruster points along +x: it turns at its rate limit
  for (int k = 1; k <= 20; ++k) {
    const Allocation& a = alloc.allocate(Vec3(0, 5e4, 0), 1.0);
    const double expected_az = std::min(0.1 * k, kPi / 2);
    EXPECT_NEAR(a.thrusters[0].azimuth, expected_az, 1e-9) << k;  // clamped at the rate: round-off
    EXPECT_LE(a.thrusters[0].thrust, std::min(1e4 * k, 1e5) + 1e-6);
    // the command is not reached before the thruster points along y (step 16)
    EXPECT_EQ(a.saturated, k < 16) << k;
  }
  // once along y, the thrust settles to the command exactly
  const Allocation& a = alloc.allocate(Vec3(0, 5e4, 0), 1.0);
  EXPECT_FALSE(a.saturated);
  EXPECT_NEAR(a.thrusters[0].thrust, 5e4, 1e-6);  // round-off
  EXPECT_NEAR(a.thrusters[0].azimuth, kPi / 2, 1e-9);  // round-off
  // a step down is limited by the thrust rate: 1e4 N per second
  const Allocation& b = alloc.allocate(Vec3(0, 0, 0), 1.0);
  EXPECT_NEAR(b.thrusters[0].thrust, 4e4, 1e-6);  // one rate step below 5e4 N: round-off
  EXPECT_TRUE(b.saturated);
}

// the largest force along +y with Fx = Mz = 0 the thrusters can give, by convex duality: it is
// min over lambda = (lx, 1, lm) of the sum of each thruster's support function, T_max |b . lambda|
// for a tunnel and T_max |B_i' lambda| for an azimuth (nested golden sections, convex)
double dualMaxFy(const std::vector<ThrusterDef>& defs) {
  auto g = [&](double lx, double lm) {
    double sum = 0;
    for (const ThrusterDef& d : defs) {
      const double x = d.p_VT.x(), y = d.p_VT.y();
      if (d.kind == ThrusterKind::Tunnel)
        sum += d.max_thrust * std::abs(std::cos(d.direction) * lx + std::sin(d.direction) + (x * std::sin(d.direction) - y * std::cos(d.direction)) * lm);
      else
        sum += d.max_thrust * std::hypot(lx - y * lm, 1.0 + x * lm);
    }
    return sum;
  };
  auto golden = [](auto f, double lo, double hi) {
    for (int i = 0; i < 120; ++i) {
      const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
      if (f(m1) < f(m2)) hi = m2; else lo = m1;
    }
    return f(0.5 * (lo + hi));
  };
  return golden([&](double lx) { return golden([&](double lm) { return g(lx, lm); }, -0.05, 0.05); }, -2.0, 2.0);
}

TEST(ThrustAllocation, Seed001NineThrustersGiveWhatTheGeometryImplies) {
  const std::vector<ThrusterDef> defs = seed001Table2();
  ThrustAllocator alloc(defs);
  // along x only the seven azimuths push, all at full thrust: 3 x 795 + 4 x 781 = 5509 kN, and
  // the layout is symmetric in y so no moment is left
  for (double sign : {1.0, -1.0}) {
    const Allocation a = alloc.solve(Vec3(sign * 1e8, 0, 0), 1.0);
    EXPECT_TRUE(a.saturated);
    EXPECT_NEAR(a.delivered_V.x(), sign * 5509e3, 1e-3);  // a polygon vertex lies along x: round-off
    EXPECT_NEAR(a.delivered_V.y(), 0.0, 1e-3);
    EXPECT_NEAR(a.delivered_V.z(), 0.0, 1e-1);
  }
  // along y: the largest command met exactly, by bisection, against the dual bound
  const double bound = dualMaxFy(defs);
  double lo = 0, hi = 8e6;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (alloc.solve(Vec3(0, mid, 0), 1.0).saturated ? hi : lo) = mid;
  }
  RecordProperty("max_fy_N", std::to_string(lo));
  RecordProperty("dual_bound_fy_N", std::to_string(bound));
  EXPECT_LT(lo, 2 * 429e3 + 3 * 795e3 + 4 * 781e3);  // the moment balance costs some of the sum
  EXPECT_LE(lo, bound * (1 + 1e-9));                 // no allocation beats the bound: round-off
  // the 48-gon loses at most 1 - cos(pi/48) = 0.21 % of a disc's radius
  EXPECT_GE(lo, bound * (1 - 0.0022));
}

TEST(ThrustAllocation, BadDefinitionsAreRefused) {
  ThrusterDef d = azimuth("a", 0, 0, -1.0);
  EXPECT_EQ(d.validate().size(), 1u);
  EXPECT_EQ(d.validate()[0].rfind("max_thrust:", 0), 0u);
  EXPECT_THROW(ThrustAllocator({d}), Error);
  EXPECT_THROW(ThrustAllocator({}), Error);
}

}  // namespace
}  // namespace moonpool::station
