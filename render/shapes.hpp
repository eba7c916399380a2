#pragma once
// Shapes the video draws that are not a body's contact shapes: the crane from its kinematics, and
// a body's `visual` (a generated ship hull, a jacket lattice or a mesh file).

#include <filesystem>
#include <string>
#include <vector>

#include "engine/math.hpp"
#include "engine/tri_mesh.hpp"

namespace moonpool::render {

// A slewing, luffing boom crane as crane::CraneDef states it.
struct CraneLook {
  std::string name;
  int vessel = -1;             // index of the carrying body in RunLook::bodies; -1: fixed in W
  Vec3 p_VP = Vec3::Zero();    // pedestal on the deck, in the vessel frame (or W) [m]
  double tower_height = 0.0;   // boom foot above the pedestal [m]
  double boom_length = 30.0;   // [m]
};

// The boom tip in the vessel frame, as crane::Crane::p_VT gives it:
// p_VP + Rz(slew) [boom cos(luff), 0, tower + boom sin(luff)]
Vec3 craneTip(const CraneLook& c, double slew, double luff);

// The crane in the vessel frame: the pedestal column up to the boom foot, the slewing house on it,
// the boom from the foot to the tip at its slew and luff, the sheave at the tip (its axis across
// the boom), so the wire leaves the sheave where the physics hangs it.
TriMesh craneMesh(const CraneLook& c, double slew, double luff);

// A square beam of the given width [m] from a to b (closed box), empty when a == b.
TriMesh beamMesh(const Vec3& a, const Vec3& b, double width);

// A body's look (scene key bodies.<name>.visual), drawn instead of its contact shapes. The
// generated kinds fill the bounding box of those shapes, so that what is drawn is where the body
// collides.
struct VisualDef {
  enum class Kind { ship, lattice, mesh };
  Kind kind = Kind::ship;
  // ship: the monohull of the panel method's generator (hydro/bem/hull_generators.hpp), length,
  // beam and keel-to-deck depth of the box, its sections tapering below `draft` from the deck
  double draft = 0.0;               // [m] from the keel; 0: 60 % of the depth
  double block_coefficient = 0.75;  // [-]
  // lattice: a jacket as legs along the box's longest axis at the corners of its cross-section,
  // a frame of horizontals at every bay end and X braces on the four faces of every bay
  int bays = 0;                 // 0: about as long as the cross-section is wide
  double leg_diameter = 0.0;    // [m]; 0: 8 % of the narrower side of the cross-section
  double brace_diameter = 0.0;  // [m]; 0: half the leg diameter
  // mesh: a mesh file in the body frame (STL, OBJ, ... as for shapes), scaled
  std::filesystem::path file;
  double scale = 1.0;
  // problems, each naming the field; empty when valid
  std::vector<std::string> validate() const;
};

// The mesh to draw for a visual, in the body frame; shapes_B is the body's contact geometry.
// Throws moonpool::Error when a mesh file cannot be read or a hull cannot be generated.
TriMesh visualMesh(const VisualDef& def, const TriMesh& shapes_B);

}  // namespace moonpool::render
