#pragma once
// Writer of a HydroDatabase as a WAMIT output set that hydro/wamit_reader.hpp and other tools
// read: .1 (added mass and damping), .3 (excitation), .hst (hydrostatics) and a short .out
// summary (gravity, length scale, density, depth, bodies with reference point, volume, centres
// of buoyancy and gravity: the values the reader takes from a .out).
//
// Non-dimensional as WAMIT writes them, with ULEN = db.ulen = L and e(i) = 1 for rotational
// modes (4..6 of a body), else 0:
//   Abar = A / (rho L^(3+e(i)+e(j))),  Bbar = B / (rho omega L^(3+e(i)+e(j))),
//   Xbar = X / (rho g L^(2+e(i))),     Cbar = C / (rho g L^(2+e(i)+e(j))).
// .1 rows "PER I J Abar Bbar", PER = 2 pi / omega; A(0) with PER = -1 and A(inf) with PER = 0
// first, as "PER I J Abar". The (i, j) entries written are those non-zero at any frequency, the
// same set for every period (WAMIT leaves out entries that vanish). .3 rows
// "PER BETA I Mod Pha Re Im", BETA and Pha in degrees. Numbers in WAMIT's E13.6 format, so a
// round trip keeps 7 significant digits.

#include <filesystem>

#include "hydro/database.hpp"
#include "hydro/wamit_reader.hpp"

namespace moonpool::hydro {

// writes stem.1 (when the database has radiation data), stem.3 (excitation), stem.hst
// (stiffness) and stem.out; returns the files written. Throws Error when the database does not
// validate or a file cannot be written.
WamitFiles writeWamit(const HydroDatabase& db, const std::filesystem::path& stem);

}  // namespace moonpool::hydro
