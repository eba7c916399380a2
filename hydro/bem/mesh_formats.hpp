#pragma once
// Panel mesh files: WAMIT low-order geometry (.gdf) and Nemoh meshes (.dat, the v2 format), and
// any triangle mesh assimp reads (STL, OBJ, PLY, ...), whose part below z = 0 becomes the panels.
//
// .gdf: a title line; "ULEN GRAV"; "ISX ISY" (1: the file holds one side of the symmetry plane
// x = 0, resp. y = 0); NPAN; then 4 vertices (x y z, free format) per panel, counter-clockwise
// seen from the fluid (a triangle repeats a vertex). .dat: "2 ISYM" (ISYM 1: the file holds the
// half y >= 0), vertex lines "ID x y z" ended by a line starting with 0, panel lines of four
// 1-based vertex ids ended by a line starting with 0. The panels of both are taken as given (the
// immersed hull, in metres, BEM frame); symmetry flags are expanded into the whole mesh.

#include <filesystem>
#include <string>

#include "hydro/bem/panel_mesh.hpp"

namespace moonpool::hydro::bem {

struct GdfHeader {
  double ulen = 1.0;   // WAMIT length scale [m]
  double g = 9.81;     // gravity [m/s^2]
  Symmetry symmetry;   // the planes the file's panels are mirrored in
};

// all readers throw Error naming the file and line ("FILE:LINE: what was expected")
PanelMesh readGdf(const std::filesystem::path& path, GdfHeader* header = nullptr);
PanelMesh readNemohDat(const std::filesystem::path& path);
// by extension: .gdf, .dat, else assimp (loadMesh, scaled by scale [m per file unit]) and the
// part below z = 0 (immersedPanels); the mesh is named after the file's stem
PanelMesh readPanelMesh(const std::filesystem::path& path, double scale = 1.0);

// the hull panels (lid panels are left out); with symmetry planes set, only the fundamental part
// is written and the flags say how to mirror it (the mesh must have those planes); numbers are
// printed in their shortest exact form, so a round trip is exact
void writeGdf(const std::filesystem::path& path, const PanelMesh& mesh, const GdfHeader& header = {});
// vertices shared between panels are written once; symmetry_xz writes the half y >= 0 only
void writeNemohDat(const std::filesystem::path& path, const PanelMesh& mesh, bool symmetry_xz = false);

}  // namespace moonpool::hydro::bem
