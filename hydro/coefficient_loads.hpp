#pragma once
// Wind and current loads from coefficient tables against the relative flow direction, as one
// force model over every body that has them.
//
// Each load element sits on a body at a reference point R (in B). Every step:
//   v_rel = u(p_WR, t) - v_body(p_WR)  (the wind at R's height, or the current at R, less the
//           body's own velocity at R: the instantaneous relative velocity),
//   taken horizontally in the body's heading frame H = Rz(yaw of B) (x forward, z up),
//   beta = atan2(v_rel_Hy, v_rel_Hx): the direction the relative flow goes TOWARDS, measured in
//          H from its x axis (0: the flow runs along +x, from astern for a bow at +x; pi: head-on),
//   q = 0.5 rho |v_rel|^2,
//   F_H = q A [Cx, Cy, Cz](beta) at R,  M_H = q A L [Cmx, Cmy, Cmz](beta) about R,
// with the table linear in beta and periodic over 2 pi. For a hull's current load (seed 001
// eq. 12-14) A = T Lpp and L = Lpp: F = 0.5 rho C v^2 T Lpp, Mz = 0.5 rho C v^2 T Lpp^2.
//
// Sources (accumulators): "wind", "current" (only those present). Channels:
// <body>.wind_speed / <body>.current_speed [m/s]: |v_rel| at the body's first element of that
// flow; wind.speed_10m [m/s]: the wind field's speed at 10 m (when there is wind). Summary
// section wind_current: per body max_wind_force_N, max_current_force_N (horizontal).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/forces.hpp"
#include "engine/world.hpp"
#include "hydro/current.hpp"
#include "hydro/wind.hpp"

namespace moonpool::hydro {

enum class FlowKind { wind, current };

// coefficients [Cx, Cy, Cz, Cmx, Cmy, Cmz] [-] against the relative flow direction
struct CoefficientTable {
  std::vector<double> angle;                 // [rad], strictly increasing, last - first < 2 pi
  std::vector<std::array<double, 6>> c;      // one row per angle
  // problems, each naming the field; empty when valid
  std::vector<std::string> validate() const;
  // linear between rows, periodic over 2 pi (one row: constant); beta [rad]
  std::array<double, 6> at(double beta) const;
};

struct CoefficientLoadDef {
  std::string name = "element";  // for channels of its own and messages
  std::string body;
  FlowKind flow = FlowKind::wind;
  Eigen::Vector3d p_BR = Eigen::Vector3d::Zero();  // reference point in B [m]
  double area = 1.0;              // reference area A [m^2]
  double length = 1.0;            // reference length L of the moments [m]
  double density = kAirDensity;   // of the flow [kg/m^3]
  CoefficientTable table;
  std::vector<std::string> validate() const;
};

// A table from a drag area CdA [m^2] along body x and one along y (the cross-flow principle,
// F_x = q CdA_x cos b |cos b|, F_y = q CdA_y sin b |sin b|), or, when along_flow is set, the
// force of a round section, along the flow: F = q CdA_x (cos b, sin b). Coefficients are on a
// reference area of 1 m^2, so the element's area is 1; rows every step_deg [deg] (at 5 deg the
// linear interpolation is within 1 - cos(2.5 deg) = 0.1 % of the curve).
CoefficientTable dragTable(double cda_x, double cda_y, bool along_flow, double step_deg = 5.0);

// Documented estimates for the R4 turbine assembly (DTU 10 MW dimensions, seed 002 Table 1:
// rotor diameter 178.3 m, hub height 119 m above the tower base; the study's HAWC2
// coefficients are not published). p_B_base: the tower base on its axis, in B [m]; the rotor
// faces the wind blowing towards +x of B (upwind of the tower, at -x). Elements:
//  rotor: parked, blades at zero pitch (the largest area to an axial flow, conservative),
//    three blades of 86.35 m span and 3.8 m mean chord (984 m^2 planform) with Cd 1.2 normal
//    to the blade, and the hub (5.6 m sphere, Cd 0.5); in-plane flow: the blades edgewise, a
//    mean thickness 1.1 m with Cd 0.5, plus the hub; at the hub, 7.1 m upwind of the axis;
//  nacelle: a box 20 m (along x) x 8 m x 8 m, Cd 1.0 both ways, centre at hub height on the
//    axis;
//  tower: a cone 115.63 m tall, diameter 8.3 m at the base to 5.5 m at the top, Cd 0.65
//    (supercritical smooth cylinder), in four segments at their own heights (along the flow).
// All names are "turbine_<part>", densities air.
std::vector<CoefficientLoadDef> turbineWindLoads(const std::string& body, const Eigen::Vector3d& p_B_base);

class CoefficientLoads : public ForceModel {
 public:
  // Throws Error when an element has problems, names an unknown or static body, or needs a
  // flow that is missing (wind or current null).
  CoefficientLoads(const std::vector<CoefficientLoadDef>& elements, const World& world,
                   std::shared_ptr<const WindField> wind, std::shared_ptr<const Current> current);
  ~CoefficientLoads() override;

  std::vector<std::string> sources() const override;
  void compute(const StepContext& ctx, std::span<ForceAccumulator> out) override;
  void addChannels(ChannelSet& channels) const override;
  void summarize(std::vector<SummaryItem>& out) const override;

  // last computed |v_rel| of an element [m/s]; throws Error on an unknown name
  double relativeSpeed(const std::string& body, const std::string& element) const;

 private:
  struct Element;
  std::vector<std::unique_ptr<Element>> elements_;
  std::shared_ptr<const WindField> wind_;
  std::shared_ptr<const Current> current_;
  bool has_wind_ = false, has_current_ = false;
  double speed_10m_ = 0.0;
  // per body: max horizontal force of each flow [N]
  std::vector<std::array<double, 2>> max_force_;
};

}  // namespace moonpool::hydro
