#pragma once
// Parametric hulls for the panel method and the built-in scenes. Every generator gives both the
// closed hull as a triangle mesh (rendering, collision, wetted-surface hydrostatics) and its
// immersed part (z <= 0) as panels for the BEM, at a target panel size [m].
//
// Frame (the BEM frame): origin on the still waterline, x forward, y to port, z up; all lengths
// in metres. The still waterline is a grid line of every mesh, so the immersed panels are whole
// panels of the closed hull (nothing is clipped). Normals point out of the body. Each mesh is
// built on the quadrant x >= 0, y >= 0 and mirrored, so mirror images are exact (bit for bit)
// and detectSymmetry finds both vertical planes. Quads where the surface allows it, triangles
// (last vertex repeated) at poles and axes.

#include <string>
#include <vector>

#include "engine/math.hpp"
#include "engine/tri_mesh.hpp"
#include "hydro/bem/panel_mesh.hpp"

namespace moonpool::hydro::bem {

struct Hull {
  TriMesh surface;     // the whole closed hull, outward triangles [m]
  PanelMesh immersed;  // its part below z = 0 as panels (no lid) [m]
};

// Sphere of radius `radius` with its centre at z = centre_z (<= -radius: fully submerged).
struct SphereDef {
  double radius = 5.0;      // [m], > 0
  double centre_z = 0.0;    // [m], < radius (some of it under water)
  double panel_size = 1.0;  // target panel edge [m], > 0
  std::vector<std::string> validate() const;
};

// Ellipsoid with semi-axes along x, y, z and its centre at z = centre_z.
struct EllipsoidDef {
  Vec3 semi_axes{10.0, 2.5, 2.5};  // [m], each > 0
  double centre_z = 0.0;           // [m], < semi_axes.z()
  double panel_size = 1.0;         // [m], > 0
  std::vector<std::string> validate() const;
};

// Rectangular box barge, length along x, beam along y, keel at z = -draft, deck at depth - draft.
struct BoxBargeDef {
  double length = 80.0;     // [m], > 0
  double beam = 10.0;       // [m], > 0
  double draft = 5.0;       // [m], > 0
  double depth = 8.0;       // keel to deck [m], > draft
  double panel_size = 2.0;  // [m], > 0
  std::vector<std::string> validate() const;
};

// Ship-like monohull, fore-aft symmetric, wall-sided above the waterline, flat deck. Half-breadth
//   y(x, z) = B/2 (1 - |2x/L|^p) (1 - |z/T|^q),  -T <= z <= 0,  y(x, z > 0) = y(x, 0),
// so the block coefficient is the product of the waterline and section fullnesses,
//   Cb = p/(p+1) q/(q+1).
// with the nominal fullnesses p/(p+1) = Cb^0.6 and q/(q+1) = Cb^0.4; both exponents are then
// scaled by one factor so that the displaced volume of the discretised (triangulated) immersed
// surface is exactly Cb L B T: the mesh, not only the formula, has the block coefficient asked
// for. Rows below water are spaced by equal girth of the midship section (keel to waterline),
// columns by equal length. The sections close to a keel line (zero breadth at z = -T) and the
// waterlines to a stem, so a very full hull needs small panels; the generator says so when Cb
// cannot be met.
struct MonohullDef {
  double length = 160.5;            // L at the waterline [m], > 0
  double beam = 27.5;               // B at the waterline [m], > 0
  double draft = 9.0;               // T [m], > 0
  double depth = 14.0;              // keel to deck [m], > draft
  double block_coefficient = 0.58;  // Cb = V / (L B T), in [0.35, 0.95]
  double panel_size = 4.0;          // [m], > 0
  std::vector<std::string> validate() const;
};

// Two identical monohull demihulls with their centrelines at y = +-spacing / 2 and a box deck on
// top of both (from the demihulls' deck up by deck_thickness, over the demihulls' length, across
// both outer sides). The deck only exists in `surface`; it is above water.
struct CatamaranDef {
  MonohullDef demihull{40.0, 6.0, 2.5, 5.0, 0.55, 1.5};
  double spacing = 20.0;        // between demihull centrelines [m], > demihull.beam
  double deck_thickness = 2.0;  // [m], > 0
  std::vector<std::string> validate() const;
};

// Vertical cylinder: diameter below water, keel at z = -draft, top at z = freeboard; above water
// it may taper linearly to top_diameter; an optional heave plate (a disc of plate_diameter and
// plate_thickness) forms the keel.
struct SparDef {
  double diameter = 10.0;        // [m], > 0
  double draft = 20.0;           // [m], > 0
  double freeboard = 10.0;       // [m], > 0
  double top_diameter = 0.0;     // at the top [m]; 0: = diameter (no taper)
  double plate_diameter = 0.0;   // heave plate [m]; 0: none, else > diameter
  double plate_thickness = 0.5;  // [m], > 0 and < draft when there is a plate
  double panel_size = 1.0;       // [m], > 0
  std::vector<std::string> validate() const;
};

// the generators throw Error when the definition is invalid (its validate() messages)
Hull makeSphereHull(const SphereDef& def, const std::string& name = "sphere");
Hull makeEllipsoidHull(const EllipsoidDef& def, const std::string& name = "ellipsoid");
Hull makeBoxBargeHull(const BoxBargeDef& def, const std::string& name = "barge");
Hull makeMonohullHull(const MonohullDef& def, const std::string& name = "ship");
Hull makeCatamaranHull(const CatamaranDef& def, const std::string& name = "catamaran");
Hull makeSparHull(const SparDef& def, const std::string& name = "spar");

}  // namespace moonpool::hydro::bem
