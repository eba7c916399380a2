#pragma once
// Integrals of the Rankine kernel 1/|x - xi| and of its gradient with respect to the field point
// x over one flat panel (Hess & Smith 1964; Newman 1986): exact edge-by-edge formulas near the
// panel, the one-point rule (centroid times area) beyond kFarFieldRadii panel radii.

#include "engine/math.hpp"
#include "hydro/bem/panel_mesh.hpp"

namespace moonpool::hydro::bem {

struct RankineIntegral {
  double value = 0.0;              // int_panel 1/|x - xi| dS [m]
  Vec3 gradient = Vec3::Zero();    // grad_x of the same [-]
};

// beyond this many panel radii from the centroid the one-point rule is used
inline constexpr double kFarFieldRadii = 7.0;

// exact: for x on the panel's own centroid (self = true) the normal part of the gradient is the
// principal value (0); the jump of 1/2 is the caller's
RankineIntegral rankineExact(const Panel& panel, const Vec3& x, bool self = false);
// one-point: area / |x - c| and its gradient
RankineIntegral rankineOnePoint(const Panel& panel, const Vec3& x);
// exact within kFarFieldRadii panel radii of the centroid, one-point beyond
RankineIntegral rankine(const Panel& panel, const Vec3& x, bool self = false);

}  // namespace moonpool::hydro::bem
