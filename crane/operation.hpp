#pragma once
// The operation script: a timeline of actions on the lifting gear and the couplings, each taken
// at a time or when a condition on an output channel first holds ("when payload.z < -2"):
// winch speeds, slew and luff moves, heave compensation on or off, sea fastenings and grippers
// released, grippers engaged, DP setpoints moved. Every action taken is an event ("action"). It runs as an
// inspector, after every step: what it commands acts from the next step on.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crane/couplings.hpp"
#include "crane/lifting_gear.hpp"
#include "engine/channels.hpp"
#include "engine/forces.hpp"
#include "station/dynamic_positioning.hpp"

namespace moonpool::crane {

enum class ActionKind { WinchSpeed, Slew, Luff, HeaveCompensation, Release, Engage, Setpoint };

struct ActionDef {
  std::string name;                 // for the event; default "<kind> <target>"
  std::optional<double> at;         // time [s]
  std::string channel;              // or a condition: channel op value
  bool above = false;               // true: channel > value, false: channel < value
  double value = 0.0;
  ActionKind kind = ActionKind::WinchSpeed;
  std::string target;               // the wire (winch, heave compensation), crane, coupling or vessel
  double amount = 0.0;              // winch speed [m/s] (> 0 pays out), slew or luff [rad]
  double rate = 0.0;                // slew or luff rate [rad/s]; 0: the crane's limit
  bool on = true;                   // heave compensation switched on (true) or off
  Vec3 setpoint = Vec3::Zero();     // DP setpoint (x [m], y [m], heading [rad])
  std::vector<std::string> validate() const;
};

// what the script acts on; each may be null when the scene has none, and must outlive the script
struct ScriptTargets {
  LiftingGear* gear = nullptr;
  Couplings* couplings = nullptr;
  station::DynamicPositioning* positioning = nullptr;
};

class OperationScript : public Inspector {
 public:
  // throws Error naming the action when its wire, crane, coupling or vessel is unknown, of the
  // wrong kind, or the part it needs is missing
  OperationScript(std::vector<ActionDef> actions, ScriptTargets targets);

  void observe(double t, std::vector<Event>& events) override;
  std::vector<std::string> bind(const ChannelSet& channels) override;

 private:
  void take(const ActionDef& a, double t, std::vector<Event>& events);

  std::vector<ActionDef> actions_;
  std::vector<bool> done_;
  std::vector<const Channel*> channels_;  // per action, null for timed ones
  ScriptTargets targets_;
};

}  // namespace moonpool::crane
