#pragma once
// Station keeping by mooring, as one force model (source "mooring"):
// - catenary lines: each step every line is solved as a quasi-static elastic catenary
//   (station/catenary.hpp) in the vertical plane through its anchor and its fairlead, from the
//   fairlead's position alone (no line dynamics, no line damping, no history: independent of
//   the time step). The fairlead gets F_W = -H u - V e_z (u: horizontal unit vector from the
//   anchor to the fairlead); an anchor on a body gets H u + V_anchor e_z. An anchor fixed in W
//   lies on a flat seabed through it, on which the line may rest (with Coulomb friction if
//   set); a line between two bodies hangs free. A line's length is given, or found at construction so that the
//   horizontal tension at the initial fairlead position is pretension_horizontal.
// - linear moorings: F = F0 - K q about a reference point of a body, q = (displacement of the
//   point [m], rotation vector of the body [rad]) from the initial pose, all in W; F0 is the
//   pretension force and moment at the initial pose.
// Stability: the forces are explicit, so each body's sqrt(k / m) dt must stay below 1 for the
// line stiffness k at the start; the constructor checks this.
//
// Channels per line: <line>.fairlead_tension, .anchor_tension, .horizontal_tension,
// .vertical_tension [N], .suspended_length [m] (unstretched, off the seabed),
// .touchdown_distance [m] (anchor to touchdown point, 0 when none). Summary section "mooring":
// per line max_fairlead_tension_N, max_anchor_tension_N, min_fairlead_tension_N, length_m.

#include <optional>
#include <string>
#include <vector>

#include "engine/forces.hpp"
#include "engine/world.hpp"
#include "station/catenary.hpp"

namespace moonpool::station {

struct MooringLineDef {
  std::string name = "line";
  std::string body;                          // body with the fairlead
  Vec3 p_BF = Vec3::Zero();                  // fairlead in the body frame [m]
  std::string anchor_body;                   // empty: the anchor is fixed in W, on the seabed
  Vec3 p_A = Vec3::Zero();                   // anchor in W, or in the anchor body's frame [m]
  std::optional<double> length;              // unstretched [m]
  std::optional<double> pretension_horizontal;  // or: H at the initial fairlead position [N]
  double w = 1000.0;                         // weight in water per unstretched length [N/m]
  double EA = 1e9;                           // axial stiffness [N]
  double seabed_friction = 0.0;              // Coulomb coefficient on the seabed [-] (anchor in W only)
  // problems, each naming the field first; empty when valid
  std::vector<std::string> validate() const;
};

struct LinearMooringDef {
  std::string body;           // the moored body
  Vec3 p_BR = Vec3::Zero();   // reference point in the body frame [m]
  // stiffness about the reference point's initial position, W axes: rows (F [N], M [N m]),
  // columns (displacement [m], rotation [rad])
  Mat6 K = Mat6::Zero();
  Vec6 F0 = Vec6::Zero();     // force [N] and moment about the reference point [N m] at the initial pose, W
  std::vector<std::string> validate() const;
};

struct MooringDef {
  std::vector<MooringLineDef> lines;
  std::vector<LinearMooringDef> linear;
  std::vector<std::string> validate() const;  // every part's problems, and names used twice
};

class Mooring : public ForceModel {
 public:
  // Reads the initial fairlead positions from the world (to find lengths from pretensions and
  // to check stability at dt [s]). Throws Error when the definition has problems, a body is
  // unknown, a pretension cannot be reached, or dt is too large for a line on a body.
  Mooring(const MooringDef& def, const World& world, double dt);

  std::vector<std::string> sources() const override { return {"mooring"}; }
  void compute(const StepContext& ctx, std::span<ForceAccumulator> out) override;
  void addChannels(ChannelSet& channels) const override;
  void summarize(std::vector<SummaryItem>& out) const override;
  // every catenary line's shape from its anchor to its fairlead
  void lines(const World& world, std::vector<std::vector<Vec3>>& out) const override;

  // last computed solution of a line; throws Error on an unknown name
  const CatenarySolution& solution(const std::string& line) const;
  // a line's unstretched length, given or found from its pretension [m]; throws on an unknown name
  double length(const std::string& line) const;

 private:
  struct Line {
    std::string name;
    BodyId body, anchor;
    Vec3 p_BF = Vec3::Zero(), p_A = Vec3::Zero();
    CatenaryLine cat;
    CatenarySolution sol;
    double max_fairlead = 0.0, max_anchor = 0.0, min_fairlead = 0.0;
    bool started = false;
  };
  struct Linear {
    BodyId body;
    Vec3 p_BR = Vec3::Zero(), p_WR0 = Vec3::Zero();
    Mat3 R_WB0 = Mat3::Identity();
    Mat6 K = Mat6::Zero();
    Vec6 F0 = Vec6::Zero();
  };
  // the line's anchor and fairlead in W now, and the horizontal distance and height between them
  struct Geometry {
    Vec3 p_WA, p_WF, u_W;
    double h = 0.0, v = 0.0;
  };
  Geometry geometry(const World& world, const Line& l) const;
  const Line& find(const std::string& name) const;

  std::vector<Line> lines_;
  std::vector<Linear> linear_;
};

}  // namespace moonpool::station
