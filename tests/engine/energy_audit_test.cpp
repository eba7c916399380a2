// The energy audit: the work of each force source against a closed form (a damped heave
// decay), and the health warning of a radiation source that feeds energy in.

#include "engine/energy_audit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/simulation.hpp"

namespace moonpool {
namespace {

// a linear spring and a linear damper on the heave of body 0, as two named sources
class HeaveSpringDamper : public ForceModel {
 public:
  HeaveSpringDamper(double k, double c, std::string damper) : k_(k), c_(c), damper_(std::move(damper)) {}
  std::vector<std::string> sources() const override { return {"spring", damper_}; }
  void compute(const StepContext& ctx, std::span<ForceAccumulator> out) override {
    const BodyId b{0};
    const double z = ctx.world.p_WCg(b).z();
    const double w = ctx.world.velocity(b).z();  // mid-step, as the models read it
    out[0].add(0, Wrench{Vec3(0, 0, -k_ * z), Vec3::Zero()});
    out[1].add(0, Wrench{Vec3(0, 0, -c_ * w), Vec3::Zero()});
  }

 private:
  double k_, c_;
  std::string damper_;
};

struct Decay {
  std::unique_ptr<Simulation> sim;
  EnergyAudit* audit = nullptr;
};

Decay makeDecay(double m, double k, double c, const std::string& damper, double duration) {
  SimulationSettings s;
  s.dt = 0.005;
  s.duration = duration;
  s.output_interval = s.dt;
  s.gravity = 0.0;
  Decay d;
  d.sim = std::make_unique<Simulation>(s, WorldSettings{});
  BodyDef b;
  b.name = "float";
  b.mass = m;
  b.inertia = Vec3(1, 1, 1);
  b.shapes.push_back(ShapeDef{});
  b.X_WB.translation() = Vec3(0, 0, 1.0);
  d.sim->world().addBody(b);
  d.sim->addModel(std::make_unique<HeaveSpringDamper>(k, c, damper));
  auto audit = std::make_unique<EnergyAudit>(*d.sim);
  d.audit = audit.get();
  d.sim->addInspector(std::move(audit));
  d.sim->finalize();
  return d;
}

TEST(EnergyAudit, DampingWorkOfAHeaveDecayEqualsTheEnergyLost) {
  // m z'' + c z' + k z = 0 from z = 1 m at rest: omega_n = 1 rad/s, zeta = 0.05
  const double m = 1000.0, k = 1000.0, zeta = 0.05, c = 2.0 * zeta * std::sqrt(k * m);
  Decay d = makeDecay(m, k, c, "damping", 30.0);
  d.sim->run(nullptr);
  const auto& work = d.audit->work();
  // closed form: z(t) = e^{-zeta wn t} (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t)
  const double wn = 1.0, wd = wn * std::sqrt(1 - zeta * zeta), t = d.sim->time();
  const double e = std::exp(-zeta * wn * t);
  const double z = e * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  const double v = -e * wn * wn / wd * std::sin(wd * t);
  const double e0 = 0.5 * k, et = 0.5 * k * z * z + 0.5 * m * v * v;
  const EnergyAudit::Work damping = work.at("damping"), spring = work.at("spring");
  // a damper only takes energy out
  EXPECT_EQ(damping.in, 0.0);
  // its work is the energy lost, 1 - e^{-2 zeta wn t} ~ 95 % of E0 here; leapfrog's energy
  // error is O((wn dt)^2) ~ 3e-5 of E0 and the damper reads the mid-step velocity: 0.2 %
  EXPECT_NEAR(damping.out, et - e0, 2e-3 * e0);
  // the spring's net work is minus its potential energy change
  EXPECT_NEAR(spring.in + spring.out, -(0.5 * k * z * z - e0), 2e-3 * e0);
  // against the run's own final state the books balance to the leapfrog's kinetic energy
  // representation (synchronised against mid-step velocity), O(wn dt) ~ 5e-3 of the last
  // half-step's energy: 1e-4 of E0 is ample
  const BodyId b{0};
  const double zs = d.sim->world().p_WCg(b).z(), vs = d.sim->world().velocityOut(b).z();
  const double es = 0.5 * k * zs * zs + 0.5 * m * vs * vs;
  EXPECT_NEAR(damping.out + spring.in + spring.out, 0.5 * m * vs * vs, 1e-4 * e0);
  EXPECT_NEAR(damping.out, es - e0, 1e-4 * e0);
  EXPECT_TRUE(d.audit->healthWarning().empty());
  // the summary has in, out and net per source
  std::vector<SummaryItem> items;
  d.audit->summarize(items, {});
  int found = 0;
  for (const SummaryItem& i : items)
    if (i.section == "energy" && i.subject == "damping" && i.key == "net_J") {
      EXPECT_DOUBLE_EQ(i.value, damping.in + damping.out);
      ++found;
    }
  EXPECT_EQ(found, 1);
}

TEST(EnergyAudit, WarnsWhenTheRadiationFeedsEnergyIn) {
  // a "radiation" source with negative damping: the oscillation grows, its work is positive
  // (1,000 t on 1e6 N/m from 1 m: E0 = 0.5 MJ, above the audit's 1 kJ floor)
  const double m = 1e6, k = 1e6, c = -2.0 * 0.02 * std::sqrt(k * m);
  Decay d = makeDecay(m, k, c, "radiation", 20.0);
  d.sim->run(nullptr);
  const auto& r = d.audit->work().at("radiation");
  EXPECT_GT(r.in + r.out, 0.0);
  EXPECT_NE(d.audit->healthWarning().find("net positive work"), std::string::npos);
  // and a passive one does not warn
  Decay p = makeDecay(m, k, -c, "radiation", 20.0);
  p.sim->run(nullptr);
  EXPECT_TRUE(p.audit->healthWarning().empty());
}

}  // namespace
}  // namespace moonpool
