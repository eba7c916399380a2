#pragma once
// Energy audit: the work each named force source does on the bodies over the run.
//
// The World steps leapfrog (world.hpp): the force F_n of step n kicks the mid-step velocity from
// v_{n-1/2} to v_{n+1/2}, which changes the kinetic energy by exactly F_n . (v_{n-1/2} +
// v_{n+1/2}) / 2 dt. So the power of a source in step n is its wrench on each body (force at the
// centre of gravity and moment about it, W) dotted with the mean of the mid-step linear and
// angular velocities before and after the step, and the work is that times dt: summed over all
// sources it is the discrete kinetic energy change, with no integration error of its own.
// Per source the positive and negative parts are summed apart (joules in and out).
//
// Summary section "energy", subject = source: in_J (>= 0, work put into the bodies), out_J
// (<= 0, work taken out), net_J. Contact forces and the constraints of joints are not named
// sources and are not in the audit.
//
// Health: the radiation memory force of a passive body set takes energy out over any stretch of
// time that starts from rest (passivity: integral of v . (K * v) dt >= 0 for every v), so net
// positive radiation work means a kernel or a database that is not passive. When it exceeds 1 %
// of the radiation's gross work and 1 kJ (above the round-off of the discrete sums of a body at
// rest), the audit warns once on stderr and keeps a warning in the summary (energy -> health).

#include <map>
#include <span>
#include <string>
#include <vector>

#include "engine/forces.hpp"

namespace moonpool {

class Simulation;

class EnergyAudit : public Inspector {
 public:
  // after the bodies are added, with their initial velocities
  explicit EnergyAudit(const Simulation& sim);
  void observe(double t, std::vector<Event>& events) override;
  void summarize(std::vector<SummaryItem>& out, std::span<const Event> run_events) const override;

  struct Work {
    double in = 0.0;   // sum of positive power x dt [J]
    double out = 0.0;  // sum of negative power x dt [J]
  };
  // per source name, over all bodies, since the start
  const std::map<std::string, Work>& work() const { return work_; }
  // empty while the radiation is passive over the run
  std::string healthWarning() const;

 private:
  const Simulation& sim_;
  std::vector<Vec3> v_prev_, w_prev_;  // mid-step velocities before the last step
  std::map<std::string, Work> work_;
  bool warned_ = false;
};

}  // namespace moonpool
