#pragma once
// The panel mesh of the boundary-element method: flat quadrilateral or triangular panels (a
// triangle repeats its last vertex), normals pointing out of the body into the fluid, in the
// BEM frame (x forward, z up, still water at z = 0). The hull part lies at z <= 0; lid panels
// close the interior waterplane just below z = 0 (see addLid) with normals pointing down (into
// the body), and only serve to remove irregular frequencies.

#include <array>
#include <string>
#include <vector>

#include "engine/math.hpp"
#include "engine/tri_mesh.hpp"

namespace moonpool::hydro::bem {

struct Panel {
  std::array<Vec3, 4> vertices;  // counter-clockwise seen from the fluid; a triangle repeats v[2]
  Vec3 centroid = Vec3::Zero();  // area centroid [m]
  Vec3 normal = Vec3::UnitZ();   // unit, out of the body into the fluid
  double area = 0.0;             // [m^2]
  double radius = 0.0;           // largest centroid-to-vertex distance [m]
  bool lid = false;              // interior waterplane panel, or a free-surface (damping lid) one
  // a damping lid panel (lid too): exterior free surface, e.g. the gap between two hulls, where
  // the solver imposes the dissipative condition d phi/dz = (omega^2/g)(1 + i epsilon) phi
  bool free_surface = false;
  double epsilon = 0.0;          // damping coefficient of that condition [-]
  bool triangle() const { return vertices[3] == vertices[2]; }
};

// Vertical symmetry planes of a mesh: y = 0 (xz plane) and x = 0 (yz plane).
struct Symmetry {
  bool xz = false;  // mirror y -> -y
  bool yz = false;  // mirror x -> -x
};

struct PanelMesh {
  std::string name;           // body name, for messages
  std::vector<Panel> panels;  // hull panels first, then lid panels
  int lidCount() const;
  int hullCount() const { return static_cast<int>(panels.size()) - lidCount(); }
};

// centroid, normal, area and radius of a panel from its vertices
Panel makePanel(const std::array<Vec3, 4>& vertices, bool lid = false);

// the immersed part (z <= 0) of a closed triangle mesh, in its own frame, as panels; hull
// triangles are clipped at z = 0
PanelMesh immersedPanels(const TriMesh& mesh, const std::string& name);

// the panels of a whole mesh as given (already immersed), e.g. from a .gdf file
PanelMesh panelsFromQuads(const std::vector<std::array<Vec3, 4>>& quads, const std::string& name);

// depth of the lid below z = 0 as a fraction of its panel size: the wave term of the Green
// function is singular on z = 0, so the lid sits just under it (the solver integrates the
// lid's image exactly, so the small gap costs no accuracy)
inline constexpr double kLidDepthFraction = 1e-3;

// append a damping lid: the free surface over the rectangle [lo, hi] (x, y in the mesh frame)
// as free-surface panels of about panel_size [m] just below z = 0, normals down, with the
// damping coefficient epsilon (>= 0). The free-surface condition there becomes dissipative,
// d phi/dz = (omega^2/g)(1 + i epsilon) phi (a Rayleigh damping mu = epsilon omega of the free
// surface, Chen 2005), which damps the resonance of the water trapped between two hulls; with
// epsilon = 0 the panels change nothing. The rectangle must lie outside every hull. Throws Error
// on an empty rectangle or a negative epsilon.
void addDampingLid(PanelMesh& mesh, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double panel_size,
                   double epsilon);

// the side of a square of the mean panel area [m]: the default lid panel size
double meanPanelSize(const PanelMesh& mesh);

// append lid panels covering the interior waterplane (z = 0) of the hull, of size about
// panel_size [m], at z = -kLidDepthFraction panel_size; the lid follows the waterline polygon(s)
// of the hull: a grid of cells clipped by each waterline loop. Throws Error when the waterline
// is open, absent or a loop is not convex (one convex loop per hull: catamarans are fine).
void addLid(PanelMesh& mesh, double panel_size);

// the symmetry planes the mesh has (every panel has its mirror image within tol [m])
Symmetry detectSymmetry(const PanelMesh& mesh, double tol = 1e-6);

// the half (one plane) or quarter (two planes) of the mesh that generates the rest by mirror
// images: the panels with centroid y >= 0 (xz) and/or x >= 0 (yz)
PanelMesh fundamentalPart(const PanelMesh& mesh, Symmetry symmetry);

// checks a user needs before a solve, as readable messages: not closed at the waterline,
// normals pointing inwards (negative enclosed volume), panels larger than an eighth of the
// shortest wavelength 2 pi g / omega_max^2 (a warning)
struct MeshReport {
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  double volume = 0.0;           // displaced volume from the hull panels [m^3]
  double max_panel_radius = 0.0; // [m]
};
MeshReport checkMesh(const PanelMesh& mesh, double omega_max, double g);

// The highest frequency a mesh resolves: a hull panel's radius (centroid to farthest vertex) at
// most an eighth of the wavelength 2 pi g / omega^2 (Capytaine's rule), so
// omega_res = sqrt(2 pi g / (8 r_max)) [rad/s]. The panel method solves no frequency above it:
// the command and the scene solve leave those out with a warning.
double resolvedOmega(double max_panel_radius, double g);

// volume and waterplane properties from the hull panels alone (lid panels ignored), by the
// divergence theorem with the waterplane closing the surface; exact for flat panels
struct PanelHydrostatics {
  double volume = 0.0;           // displaced volume [m^3]
  Vec3 p_B = Vec3::Zero();       // centre of buoyancy [m]
  double waterplane_area = 0.0;  // [m^2]
  double waterplane_x = 0.0;     // int_W x dA [m^3]
  double waterplane_y = 0.0;     // int_W y dA [m^3]
  double waterplane_xx = 0.0;    // int_W x^2 dA [m^4]
  double waterplane_yy = 0.0;    // int_W y^2 dA [m^4]
  double waterplane_xy = 0.0;    // int_W x y dA [m^4]
};
PanelHydrostatics panelHydrostatics(const PanelMesh& mesh);

}  // namespace moonpool::hydro::bem
