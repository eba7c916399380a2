#pragma once
// The lifting system as one force model: cranes (tip kinematics), lifting wires with their
// winches from a crane tip to a hook or payload, slings from a hook to lift points, and tugger
// lines. Every line is an explicit tension-only spring-damper (no Bullet joints):
//   stretch e = d - L (d: distance between the end points, L: unstretched length),
//   stiffness of a wire 1/k = L/EA + 1/k0 (k0: the crane's flexibility), of a sling k = EA/L,
//   material damping c = damping_fraction k, i.e. a damping stress damping_fraction EA times
//   the strain rate (damping_fraction [s]: 0.01-0.02 s is "1-2 % of EA"),
//   tension T = max(0, k e + c de/dt) while e > 0, else 0 (slack).
// A wire going slack gives a "slack" event; when it tightens again, its tension peak gives a
// "snap_load" event. Stability: the force is explicit, so each body's omega = sqrt(sum k / m)
// (and sum c / m) over the lines on it must satisfy omega dt < 1 (c dt / m < 1); the
// constructor checks this at the stiffest setting and throws Error naming the line and the dt
// it needs.
//
// Sources (accumulators): "wire", "slings", "tugger" (only those present). Channels:
// <crane>.tip_x/y/z [m], <crane>.slew/luff [rad]; <wire>.tension [N], .length [m] (unstretched,
// as the winch sets it), .paid_out [m], .angle [rad] (from the vertical below the tip);
// <sling>.tension [N]; <tugger>.tension [N]; <payload>.pendulum_angle [rad] for a body hanging
// in slings from a wire's hook (tip to payload centre of gravity, from the vertical).

#include <memory>
#include <string>
#include <vector>

#include "crane/crane.hpp"
#include "crane/winch.hpp"
#include "engine/forces.hpp"
#include "engine/world.hpp"

namespace moonpool::crane {

struct WireDef {
  std::string name = "wire";
  std::string crane;                // crane whose tip the wire leaves
  std::string end_body;             // hook (or payload) at the lower end
  Vec3 p_BE = Vec3::Zero();         // attachment point in the end body's frame [m]
  double EA = 4e8;                  // axial stiffness [N]
  double damping_fraction = 0.01;   // material damping c = damping_fraction k [s]
  WinchDef winch;                   // sets the unstretched length
  std::vector<std::string> validate() const;
};

struct SlingDef {
  std::string name = "sling";
  std::string hook;                 // upper body
  Vec3 p_HA = Vec3::Zero();         // attachment on the hook, hook frame [m]
  std::string payload;              // lower body
  Vec3 p_PL = Vec3::Zero();         // lift point, payload frame [m]
  double EA = 1e8;                  // [N]
  double length = 10.0;             // unstretched [m]
  double damping_fraction = 0.01;   // [s]
  std::vector<std::string> validate() const;
};

enum class TuggerMode { ConstantTension, Spring };

// a (usually horizontal) line from an anchor on the vessel or in the world to a payload point
struct TuggerDef {
  std::string name = "tugger";
  std::string anchor_body;          // empty: the anchor is fixed in W
  Vec3 p_AA = Vec3::Zero();         // anchor in the anchor body's frame (or W) [m]
  std::string body;                 // the body pulled
  Vec3 p_BT = Vec3::Zero();         // attachment in the body frame [m]
  TuggerMode mode = TuggerMode::ConstantTension;
  double tension = 1e4;             // constant-tension mode [N]
  double stiffness = 1e5;           // spring mode [N/m]
  double length = 10.0;             // spring mode, unstretched [m]
  double damping_fraction = 0.0;    // spring mode, c = damping_fraction stiffness [s]
  std::vector<std::string> validate() const;
};

struct LiftingGearDef {
  std::vector<CraneDef> cranes;
  std::vector<WireDef> wires;
  std::vector<SlingDef> slings;
  std::vector<TuggerDef> tuggers;
  // problems of every part and of the references between them (names, not bodies)
  std::vector<std::string> validate() const;
};

class LiftingGear : public ForceModel {
 public:
  // Throws Error when the definition has problems, a body is unknown, or dt [s] is too large
  // for the stiffest line on a body (dt = 0: no step check, for asking stableStep()).
  LiftingGear(const LiftingGearDef& def, const World& world, double dt);
  ~LiftingGear() override;

  std::vector<std::string> sources() const override;
  void compute(const StepContext& ctx, std::span<ForceAccumulator> out) override;
  void addChannels(ChannelSet& channels) const override;
  void summarize(std::vector<SummaryItem>& out) const override;
  // every wire from its crane tip, every sling and tugger between its end points
  void lines(const World& world, std::vector<std::vector<Vec3>>& out) const override;

  // for the operation script; throw Error on an unknown name
  Crane& crane(const std::string& name);
  Winch& winch(const std::string& wire);

  // the largest step [s] at which every line is stable (omega dt < 1 and c dt / m < 1 on every
  // body at the stiffest setting)
  double stableStep() const { return stable_step_; }

  // last computed values
  double tension(const std::string& line) const;  // wire, sling or tugger [N]
  Vec3 tipPosition(const std::string& crane) const;  // p_WT [m]

 private:
  struct CraneState;
  struct WireState;
  struct LineState;
  // the largest stable step [s]; throws when dt [s] is not below it (dt = 0: no check)
  double checkStability(const World& world, double dt) const;
  const LineState* findLine(const std::string& name) const;

  std::vector<std::unique_ptr<CraneState>> cranes_;
  std::vector<std::unique_ptr<WireState>> wires_;
  std::vector<std::unique_ptr<LineState>> slings_;
  std::vector<std::unique_ptr<LineState>> tuggers_;
  struct Pendulum {
    std::string payload;
    BodyId body;
    int wire = -1;
    double angle = 0.0;
  };
  std::vector<Pendulum> pendulums_;
  double stable_step_ = 0.0;
};

}  // namespace moonpool::crane
