#pragma once
// Contact inspection after every Bullet step: per-pair contact episodes (start, end, peak
// force, impulse, duration), impact velocities, lift-off of a payload from its support with the
// re-contacts that follow, and the clearance between named pairs.
//
// A pair touches in a step when Bullet's normal impulse of the step, divided by dt, exceeds
// min_force. An episode is a run of touching steps: contact_start is stamped with the start of
// the first of them, contact_end (seen one step later) with the end of the last, so that its
// duration is the number of touching steps times dt; its impulse is the sum of normal force * dt
// over them (Bullet's normal impulses themselves). The impact velocity is the relative normal
// velocity at the contact point before the first touching step (Bullet's mid-step velocity of
// the step before), along the normal of the distance query after it; Bullet finds box and hull
// contacts once they overlap, so the touch lies up to one step before the episode's start.
//
// Wiring (the monitor must keep its address: hold it in a unique_ptr):
//   auto cm = std::make_unique<ContactMonitor>(sim.world(), def);
//   sim.addObserver([m = cm.get()](double t, std::vector<Event>& ev) { m->observe(t, ev); });
//   cm->addChannels(sim.channels());  // after sim.finalize()
//   ... items from cm->summarize(items) with the other summary items.

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/channels.hpp"
#include "engine/forces.hpp"
#include "engine/world.hpp"

namespace moonpool {

// Two bodies by name.
struct BodyPairDef {
  std::string a, b;
};

struct ContactMonitorDef {
  // channels contact.<a>.<b>.force (normal force [N]) and .fx .fy .fz (force on a from b, W)
  std::vector<BodyPairDef> force_pairs;
  // channels clearance.<a>.<b> [m], the signed distance measured after every step
  std::vector<BodyPairDef> clearance_pairs;
  // a = payload, b = support: lift-off, the re-contacts after it and the clearance after it
  std::vector<BodyPairDef> lift_pairs;
  bool all_pairs = true;     // episodes of every touching pair, or only of the declared pairs
  double min_force = 0.0;    // a pair touches when its normal force exceeds this [N]
  // hoisting starts here [s]: the first end of a lift pair's contact from then on is the
  // lift-off (earlier ends are the payload settling)
  double hoist_start = 0.0;
  // pairs resting on each other at the start (the statics' resting contacts, a = payload): in
  // contact from the start, so their touching opens an episode without a contact_start event
  std::vector<BodyPairDef> resting;
  // problems, each naming the field; body names must exist in the world
  std::vector<std::string> validate(const World& world) const;
};

class ContactMonitor : public Inspector {
 public:
  // create after every body is added; throws Error when def.validate(world) has problems; the
  // world must outlive the monitor
  ContactMonitor(const World& world, ContactMonitorDef def);
  ContactMonitor(const ContactMonitor&) = delete;
  ContactMonitor& operator=(const ContactMonitor&) = delete;

  // per-step hook, after the Bullet step that ended at t [s]; records contact_start,
  // contact_end and lift_off events
  void observe(double t, std::vector<Event>& events) override;
  // contact.<a>.<b>.force/.fx/.fy/.fz [N] and clearance.<a>.<b> [m], values of the last step
  void addChannels(ChannelSet& channels) const override;
  // sections "contacts" (per pair, and lift-off figures per lift pair) and "clearance"
  void summarize(std::vector<SummaryItem>& out, std::span<const Event> run_events) const override;

  // the last step's clearance of a declared clearance pair [m] (NaN before the first step)
  double clearance(std::size_t clearance_pair) const { return clearances_[clearance_pair].now; }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  struct Pair {
    BodyId first, second;          // display order: as declared, else by index
    std::string subject;           // "<first>.<second>"
    double force = 0.0;            // normal force of the last step [N]
    Vec3 F_first_W = Vec3::Zero(); // force on first from second in the last step [N]
    bool touching = false;
    double t_start = 0.0, peak = 0.0, impulse = 0.0;  // current episode [s, N, N s]
    // over the run
    int episodes = 0;
    double first_start = kNaN, last_end = kNaN, total_duration = 0.0;
    double max_peak = 0.0, max_impulse = 0.0, max_impact_velocity = kNaN;
  };
  struct Clearance {
    BodyId a, b;
    std::string subject;
    double now = kNaN, min = kNaN, t_min = kNaN;  // [m, m, s]
  };
  struct Lift {
    std::pair<int, int> key;  // of pairs_
    std::string subject;
    double t_lift = kNaN;     // [s], NaN until lift-off
    int recontacts = 0;
    double duration = 0.0, max_force = 0.0, max_impact_velocity = kNaN;  // [s, N, m/s]
    double min_clearance = kNaN, t_min_clearance = kNaN;                // [m, s]
  };

  Pair& pair(BodyId a, BodyId b);
  std::string name(BodyId id) const { return world_.info(id).name; }
  // relative normal velocity [m/s] of first towards second at p_W, from the state before the step
  double approachVelocity(const Pair& p, const Vec3& p_W) const;
  void start(Pair& p, const Vec3& p_W, std::vector<Event>& events);
  void end(Pair& p, std::vector<Event>& events);

  const World& world_;
  ContactMonitorDef def_;
  std::map<std::pair<int, int>, Pair> pairs_;  // by (lower index, higher index)
  std::vector<std::pair<int, int>> declared_;  // keys of the declared pairs
  std::vector<std::pair<int, int>> force_keys_;
  std::vector<Clearance> clearances_;
  std::vector<Lift> lifts_;
  // every body's state after the previous step: centre of gravity, velocities (mid-step)
  std::vector<Vec3> prev_p_, prev_v_, prev_w_;
  double t_prev_ = 0.0;  // [s]
};

}  // namespace moonpool
