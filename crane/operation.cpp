#include "crane/operation.hpp"

#include <cmath>

#include "crane/crane.hpp"
#include "crane/winch.hpp"
#include "engine/error.hpp"

namespace moonpool::crane {
namespace {

const char* kindName(ActionKind k) {
  switch (k) {
    case ActionKind::WinchSpeed: return "winch_speed";
    case ActionKind::Slew: return "slew";
    case ActionKind::Luff: return "luff";
    case ActionKind::HeaveCompensation: return "heave_compensation";
    case ActionKind::Release: return "release";
    case ActionKind::Engage: return "engage";
    case ActionKind::Setpoint: return "setpoint";
  }
  return "?";
}

}  // namespace

std::vector<std::string> ActionDef::validate() const {
  std::vector<std::string> out;
  if (at.has_value() == !channel.empty()) out.push_back("at: give a time (at) or a condition (when), one of them");
  if (at && !(*at >= 0.0)) out.push_back("at: must be >= 0 [s]");
  if (target.empty()) out.push_back("target: which wire, crane or coupling the action moves");
  if (!std::isfinite(amount)) out.push_back("amount: must be finite");
  if (!setpoint.allFinite()) out.push_back("setpoint: must be finite");
  if (!(rate >= 0.0)) out.push_back("rate: must be >= 0");
  return out;
}

OperationScript::OperationScript(std::vector<ActionDef> actions, ScriptTargets targets)
    : actions_(std::move(actions)),
      done_(actions_.size(), false),
      channels_(actions_.size(), nullptr),
      targets_(targets) {
  LiftingGear* gear = targets_.gear;
  Couplings* couplings = targets_.couplings;
  for (ActionDef& a : actions_) {
    if (a.name.empty()) a.name = std::string(kindName(a.kind)) + " " + a.target;
    const std::string who = "operation: action '" + a.name + "': ";
    const bool on_gear = a.kind == ActionKind::WinchSpeed || a.kind == ActionKind::Slew || a.kind == ActionKind::Luff ||
                         a.kind == ActionKind::HeaveCompensation;
    const bool on_dp = a.kind == ActionKind::Setpoint;
    if (on_gear && !gear) throw Error(who + "it moves lifting gear, and the scene has none");
    if (on_dp && !targets_.positioning) throw Error(who + "it moves a DP setpoint, and the scene has no dynamic positioning");
    if (!on_gear && !on_dp && !couplings) throw Error(who + "it acts on a coupling, and the scene has no couplings");
    // unknown or unfit targets fail here, before the run
    try {
      switch (a.kind) {
        case ActionKind::WinchSpeed: gear->winch(a.target); break;
        case ActionKind::Slew:
        case ActionKind::Luff: gear->crane(a.target); break;
        case ActionKind::HeaveCompensation:
          if (gear->winch(a.target).def().mode != WinchMode::Speed)
            throw Error("wire '" + a.target + "' has a constant-tension winch: heave compensation needs the speed mode");
          break;
        case ActionKind::Release: {
          const CouplingKind k = couplings->kind(a.target);
          if (k != CouplingKind::SeaFastening && k != CouplingKind::Gripper)
            throw Error("'" + a.target + "' is neither a sea fastening nor a gripper");
          break;
        }
        case ActionKind::Engage:
          if (couplings->kind(a.target) != CouplingKind::Gripper) throw Error("'" + a.target + "' is not a gripper");
          break;
        case ActionKind::Setpoint: targets_.positioning->setpoint(a.target); break;
      }
    } catch (const Error& e) {
      throw Error(who + e.what());
    }
  }
}

std::vector<std::string> OperationScript::bind(const ChannelSet& channels) {
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    if (actions_[i].channel.empty()) continue;
    for (const Channel& c : channels.all())
      if (c.name == actions_[i].channel) channels_[i] = &c;
    if (!channels_[i])
      missing.push_back("operation: action '" + actions_[i].name + "': when: no output channel named '" + actions_[i].channel + "'");
  }
  return missing;
}

void OperationScript::take(const ActionDef& a, double t, std::vector<Event>& events) {
  std::vector<std::pair<std::string, double>> values;
  LiftingGear* gear = targets_.gear;
  Couplings* couplings = targets_.couplings;
  switch (a.kind) {
    case ActionKind::WinchSpeed: gear->winch(a.target).setSpeed(a.amount); break;
    case ActionKind::Slew: gear->crane(a.target).setSlewTarget(a.amount, a.rate); break;
    case ActionKind::Luff: gear->crane(a.target).setLuffTarget(a.amount, a.rate); break;
    case ActionKind::HeaveCompensation: gear->winch(a.target).setHeaveCompensation(a.on); break;
    case ActionKind::Release: couplings->release(a.target); break;
    case ActionKind::Engage: couplings->engage(a.target); break;
    case ActionKind::Setpoint: targets_.positioning->setSetpoint(a.target, a.setpoint); break;
  }
  if (a.kind == ActionKind::HeaveCompensation) {
    values.push_back({"heave_compensation_on", a.on ? 1.0 : 0.0});
  } else if (a.kind == ActionKind::Setpoint) {
    values = {{"setpoint_x_m", a.setpoint.x()}, {"setpoint_y_m", a.setpoint.y()}, {"setpoint_heading_rad", a.setpoint.z()}};
  } else if (a.kind != ActionKind::Release && a.kind != ActionKind::Engage) {
    values.push_back({kindName(a.kind), a.amount});
  }
  events.push_back(Event{t, "action", a.target, a.name, std::move(values)});
}

void OperationScript::observe(double t, std::vector<Event>& events) {
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    if (done_[i]) continue;
    const ActionDef& a = actions_[i];
    bool due = false;
    if (a.at) due = t >= *a.at - 1e-9;
    else if (channels_[i]) {
      const double v = channels_[i]->read();
      due = a.above ? v > a.value : v < a.value;
    }
    if (!due) continue;
    done_[i] = true;
    take(a, t, events);
  }
}

}  // namespace moonpool::crane
