#pragma once
// Watches a mating between two bodies: a lowered body a (the turbine assembly) landing on a
// receiving body b (the spar), each with its mating point (the bottom flange's centre, the spar
// top's centre). As seed 002 Table 6 reports it:
// - the relative position of a's mating point from b's, in W: surge (x), sway (y), heave (z);
// - contact from the sum of named force channels (the bumpers between the two): the pair is in
//   contact while that sum exceeds contact_force. Coupling forces rather than Bullet's contacts,
//   because the study's contact model is its bumpers and a landing on bumpers never lets the
//   shapes touch;
// - the first impact (the first step in contact), the wire paid out then (from a named channel),
//   every later onset of contact after a separation (a re-impact); the re-impacts end at the
//   onset of the last contact (the one that lasts, or the last before the run ended), their
//   duration is that time minus the first impact;
// - the largest rise of the relative heave above its value at the first impact (how far a
//   bounces back up), the largest |surge|, |sway| and |heave velocity|, and the largest summed
//   contact force, from from_time on.
//
// Wiring: construct after every body exists, add as an inspector; bind() (called by the
// Simulation's finalize) finds the channels.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "engine/forces.hpp"
#include "engine/world.hpp"

namespace moonpool::crane {

struct MatingDef {
  std::string name = "mating";             // channel prefix and summary subject
  std::string body_a;                      // the lowered body (required)
  Vec3 p_AM = Vec3::Zero();                // its mating point, a's frame [m]
  std::string body_b;                      // the receiving body (required)
  Vec3 p_BM = Vec3::Zero();                // its mating point, b's frame [m]
  std::vector<std::string> contact_channels;  // force channels whose sum is the contact force [N]
  double contact_force = 0.0;              // in contact while the sum exceeds this [N]
  std::string paid_out_channel;            // wire paid out [m], e.g. main_wire.paid_out; optional
  double from_time = 0.0;                  // maxima of surge, sway, velocity and force from here [s]
  // problems, each naming the field; empty when valid
  std::vector<std::string> validate() const;
};

class MatingMonitor : public Inspector {
 public:
  // throws Error when def has problems or a body is not in the world; the world must outlive it
  MatingMonitor(const World& world, MatingDef def);

  // after the step that ended at t_end [s]
  void observe(double t_end, std::vector<Event>& events) override;
  // <name>.surge, .sway, .heave [m], .heave_velocity [m/s], .contact_force [N], .in_contact [-]
  void addChannels(ChannelSet& channels) const override;
  std::vector<std::string> bind(const ChannelSet& channels) override;
  // section "mating", subject name: the Table 6 figures (NaN before a first impact)
  void summarize(std::vector<SummaryItem>& out, std::span<const Event> run_events) const override;

  // relative position of a's mating point from b's, W [m]
  Vec3 relativePosition() const;
  // relative velocity of the mating points, W, mid-step like World::velocityAt [m/s]
  Vec3 relativeVelocity() const;
  double contactForce() const;  // [N], 0 before bind

  struct Result {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    double first_impact_time = kNaN;     // [s]
    double reimpact_end_time = kNaN;     // [s]
    double reimpact_duration = kNaN;     // [s]
    double paid_out_at_first_impact = kNaN;  // [m]; NaN without paid_out_channel
    double max_heave_after_impact = kNaN;    // [m], above the relative heave at the first impact
    double max_surge = 0.0, max_sway = 0.0;  // |surge|, |sway| [m]
    double max_heave_velocity = 0.0;         // |d heave / dt| [m/s]
    double max_contact_force = 0.0;          // [N]
    int impacts = 0;                         // contact onsets, the first included
  };
  const Result& result() const { return result_; }

 private:
  const World& world_;
  MatingDef def_;
  BodyId a_, b_;
  std::vector<std::function<double()>> contact_reads_;
  std::function<double()> paid_out_read_;
  bool in_contact_ = false;
  double t_prev_ = 0.0;           // [s] end of the previous step
  double heave_at_impact_ = 0.0;  // [m]
  Result result_;
};

}  // namespace moonpool::crane
