#include "engine/energy_audit.hpp"

#include <cmath>
#include <cstdio>

#include "engine/simulation.hpp"

namespace moonpool {

namespace {

constexpr const char* kRadiation = "radiation";

}  // namespace

EnergyAudit::EnergyAudit(const Simulation& sim) : sim_(sim) {
  // the initial velocities stand for v_{-1/2} of the first step
  for (int b = 0; b < sim.world().bodyCount(); ++b) {
    v_prev_.push_back(sim.world().velocity(BodyId{b}));
    w_prev_.push_back(sim.world().angularVelocity(BodyId{b}));
  }
}

void EnergyAudit::observe(double t, std::vector<Event>&) {
  const World& world = sim_.world();
  const int n = world.bodyCount();
  const double dt = sim_.settings().dt;
  std::vector<Vec3> v(n), w(n);
  for (int b = 0; b < n; ++b) {
    v[b] = world.velocity(BodyId{b});
    w[b] = world.angularVelocity(BodyId{b});
  }
  for (const ForceAccumulator& acc : sim_.accumulators()) {
    Work& work = work_[acc.source()];
    for (int b = 0; b < acc.bodyCount() && b < n; ++b) {
      if (world.info(BodyId{b}).kind != BodyKind::Dynamic) continue;
      const double p = 0.5 * (acc[b].F_W.dot(v[b] + v_prev_[b]) + acc[b].M_W.dot(w[b] + w_prev_[b]));
      (p > 0.0 ? work.in : work.out) += p * dt;
    }
  }
  v_prev_ = std::move(v);
  w_prev_ = std::move(w);
  if (!warned_) {
    const std::string warning = healthWarning();
    if (!warning.empty()) {
      warned_ = true;
      std::fprintf(stderr, "warning: at t = %.6g s: %s\n", t, warning.c_str());
    }
  }
}

std::string EnergyAudit::healthWarning() const {
  const auto it = work_.find(kRadiation);
  if (it == work_.end()) return {};
  const double net = it->second.in + it->second.out, gross = it->second.in - it->second.out;
  if (!(net > 0.01 * gross && net > 1e3)) return {};
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "the radiation did net positive work (%.4g J in, %.4g J out): a passive radiation model can only "
                "take energy out; its kernel or database is not passive",
                it->second.in, it->second.out);
  return buf;
}

void EnergyAudit::summarize(std::vector<SummaryItem>& out, std::span<const Event>) const {
  for (const auto& [source, w] : work_) {
    out.push_back({"energy", source, "in_J", w.in, ""});
    out.push_back({"energy", source, "out_J", w.out, ""});
    out.push_back({"energy", source, "net_J", w.in + w.out, ""});
  }
  const std::string warning = healthWarning();
  out.push_back({"energy", "health", "radiation", 0.0, warning.empty() ? "passive" : warning});
}

}  // namespace moonpool
