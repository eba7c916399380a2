#pragma once
// Quasi-static elastic catenary of one mooring line in the vertical plane through its anchor and
// fairlead: line length L (unstretched), weight in water w per unstretched length, axial
// stiffness EA. The line may rest on a flat seabed through the anchor, with Coulomb friction
// C_B (0: frictionless) acting against the line sliding towards the fairlead (the usual
// quasi-static assumption, as in FAST and MAP; no hysteresis). With H the
// horizontal tension (the same all along the line) and V the vertical tension at the fairlead,
// the fairlead sits at (x, z) from the anchor:
//   fully suspended (anchor tension vertical part V_A = V - w L):
//     x = H/w [asinh(V/H) - asinh(V_A/H)] + H L / EA
//     z = [sqrt(H^2 + V^2) - sqrt(H^2 + V_A^2)] / w + (V L - w L^2 / 2) / EA
//   resting on the seabed over L_B = L - V/w (V < w L), where the tension falls from H at the
//   touchdown point by C_B w per metre towards the anchor (never below 0), lam = L_B - H/(C_B w):
//     x = L_B + H/w asinh(V/H) + H L / EA + C_B w / (2 EA) [max(lam, 0) lam - L_B^2]
//     z = [sqrt(H^2 + V^2) - H] / w + V^2 / (2 EA w)
// The two forms meet with equal first derivatives at V = w L. solveCatenary() inverts them for
// (H, V) given (x, z) = (h, v). It is a pure function of the geometry (no history, so no
// dependence on the time step); a warm start only changes the iteration count.
//
// Method: for a trial H the height equation is solved for V (z grows monotonically with V, with
// slope between 0 and 2/w + L/EA, so a bracketed Newton with a never-overshooting fallback step
// always converges); then the horizontal equation g(H) = x(H, V(H)) - h, which grows
// monotonically with H, is solved by a bracketed Newton on H using the total derivative
// dx/dH - dx/dV dz/dH / dz/dV. The first H is the previous solution or the Peyrot & Goulois
// estimate. Limits handled in closed form: a line long enough to hang vertically from the
// fairlead and reach the anchor along the seabed carries no horizontal tension (slack); a
// fairlead at or below the seabed puts the whole line on the seabed; a fairlead (nearly)
// above the anchor (h < 1e-12 L) gives the vertical line.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace moonpool::station {

struct CatenaryLine {
  double length = 100.0;  // unstretched L [m]
  double w = 1000.0;      // weight in water per unstretched length [N/m]
  double EA = 1e9;        // axial stiffness [N]
  bool seabed = true;     // the line may rest on the horizontal plane through the anchor
  double seabed_friction = 0.0;  // Coulomb coefficient C_B of the line on the seabed [-]
  // problems, each naming the field; empty when valid
  std::vector<std::string> validate() const;
};

enum class CatenaryRegime {
  Suspended,  // no seabed contact: the whole line hangs between anchor and fairlead
  Touchdown,  // part of the line rests on the seabed, the rest hangs
  Slack,      // H = 0: the line hangs vertically from the fairlead, the rest lies slack
  Vertical,   // fairlead above the anchor: a vertical, fully suspended line (H = 0)
  OnSeabed,   // fairlead at or below the seabed: the whole line lies on it
};

std::string regimeName(CatenaryRegime r);

struct CatenarySolution {
  double H = 0.0;          // horizontal tension [N], >= 0
  double V = 0.0;          // vertical tension at the fairlead [N], > 0 pulls the fairlead down
  double V_anchor = 0.0;   // vertical tension at the anchor [N], > 0 pulls the anchor up
  double H_anchor = 0.0;   // horizontal tension at the anchor [N] (below H with seabed friction)
  double fairlead_tension = 0.0;  // sqrt(H^2 + V^2) [N]
  double anchor_tension = 0.0;    // sqrt(H_anchor^2 + V_anchor^2) [N]
  double suspended_length = 0.0;  // unstretched length off the seabed [m]
  double touchdown = 0.0;  // horizontal distance from the anchor to the touchdown point [m] (0: none)
  // linearised stiffness of the fairlead tensions against its position: d(H, V)/d(h, v)
  // [N/m]; dH_dh is the in-plane horizontal stiffness of the line
  double dH_dh = 0.0, dH_dv = 0.0, dV_dh = 0.0, dV_dv = 0.0;
  CatenaryRegime regime = CatenaryRegime::Suspended;
  int iterations = 0;  // Newton iterations on H (0 in the closed-form limits)
};

// The line's tensions with the fairlead h >= 0 [m] horizontally from the anchor and v [m]
// above it. line must be valid. warm: a previous solution to start from (optional).
CatenarySolution solveCatenary(const CatenaryLine& line, double h, double v, const CatenarySolution* warm = nullptr);

// points of the stretched line from the anchor (0, 0) to the fairlead (h, v), as (horizontal
// distance from the anchor, height above it) [m]; count >= 2 points evenly along the unstretched
// length, plus the touchdown point when the line rests on the seabed
std::vector<Eigen::Vector2d> catenaryShape(const CatenaryLine& line, const CatenarySolution& s, double h, double v,
                                           int count);

}  // namespace moonpool::station
