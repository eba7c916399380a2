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
  if (!(rate >= 0.0)) out.push_back("rate: must be >= 0");
  return out;
}

OperationScript::OperationScript(std::vector<ActionDef> actions, LiftingGear* gear, Couplings* couplings)
    : actions_(std::move(actions)),
      done_(actions_.size(), false),
      channels_(actions_.size(), nullptr),
      gear_(gear),
      couplings_(couplings) {
  for (ActionDef& a : actions_) {
    if (a.name.empty()) a.name = std::string(kindName(a.kind)) + " " + a.target;
    const std::string who = "operation: action '" + a.name + "': ";
    const bool on_gear = a.kind == ActionKind::WinchSpeed || a.kind == ActionKind::Slew || a.kind == ActionKind::Luff ||
                         a.kind == ActionKind::HeaveCompensation;
    if (on_gear && !gear_) throw Error(who + "it moves lifting gear, and the scene has none");
    if (!on_gear && !couplings_) throw Error(who + "it acts on a coupling, and the scene has no couplings");
    // unknown or unfit targets fail here, before the run
    try {
      switch (a.kind) {
        case ActionKind::WinchSpeed: gear_->winch(a.target); break;
        case ActionKind::Slew:
        case ActionKind::Luff: gear_->crane(a.target); break;
        case ActionKind::HeaveCompensation:
          if (gear_->winch(a.target).def().mode != WinchMode::Speed)
            throw Error("wire '" + a.target + "' has a constant-tension winch: heave compensation needs the speed mode");
          break;
        case ActionKind::Release: {
          const CouplingKind k = couplings_->kind(a.target);
          if (k != CouplingKind::SeaFastening && k != CouplingKind::Gripper)
            throw Error("'" + a.target + "' is neither a sea fastening nor a gripper");
          break;
        }
        case ActionKind::Engage:
          if (couplings_->kind(a.target) != CouplingKind::Gripper) throw Error("'" + a.target + "' is not a gripper");
          break;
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
    if (!channels_[i]) missing.push_back(actions_[i].channel);
  }
  return missing;
}

void OperationScript::take(const ActionDef& a, double t, std::vector<Event>& events) {
  std::vector<std::pair<std::string, double>> values;
  switch (a.kind) {
    case ActionKind::WinchSpeed: gear_->winch(a.target).setSpeed(a.amount); break;
    case ActionKind::Slew: gear_->crane(a.target).setSlewTarget(a.amount, a.rate); break;
    case ActionKind::Luff: gear_->crane(a.target).setLuffTarget(a.amount, a.rate); break;
    case ActionKind::HeaveCompensation: gear_->winch(a.target).setHeaveCompensation(a.on); break;
    case ActionKind::Release: couplings_->release(a.target); break;
    case ActionKind::Engage: couplings_->engage(a.target); break;
  }
  if (a.kind == ActionKind::HeaveCompensation) values.push_back({"heave_compensation_on", a.on ? 1.0 : 0.0});
  else if (a.kind != ActionKind::Release && a.kind != ActionKind::Engage) values.push_back({kindName(a.kind), a.amount});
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
