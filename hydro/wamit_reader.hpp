#pragma once
// Reader of WAMIT output sets (.1 added mass and damping, .3 or .2 excitation, .hst hydrostatics,
// .out log) into a dimensional HydroDatabase.
//
// rho and g: the database records the density and gravity the run used, because WAMIT's
// non-dimensional numbers must be scaled back with those. They come from the .out when it prints
// them ("Gravity:", "Water density:"), else from WamitReadOptions (defaults rho 1000, g 9.81, as
// for the public test databases). The scene may use other values; rescaling is its business.
//
// Dimensionalisation (WAMIT manual, ULEN = L): with e(i) = 1 for rotational modes (4..6 of a
// body) and 0 for translational and generalized modes,
//   A = Abar rho L^(3+e(i)+e(j)),  B = Bbar rho omega L^(3+e(i)+e(j)),
//   X = Xbar rho g L^(2+e(i)),     C = Cbar rho g L^(2+e(i)+e(j)).
// Periods: PER = -1 is omega = 0, PER = 0 is omega = infinity, else omega = 2 pi / PER.
// Bodies: counted from the .out ("Body number: N="), one body without a .out; the modes (largest
// index in the files) are split evenly between bodies.
// Excitation read from a .out (when no .3/.2 exists) uses the diffraction table if printed, else
// the Haskind one; the .out prints phases in whole degrees, so such phases carry +-0.5 deg.

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/error.hpp"
#include "hydro/database.hpp"

namespace moonpool::hydro {

// malformed input; what() is "FILE:LINE: what was expected". A bad-input Error like any other.
class HydroFileError : public Error {
 public:
  using Error::Error;
};

struct WamitReadOptions {
  double rho = 1000.0;  // density used when the .out does not print it [kg/m^3]
  double g = 9.81;      // gravity used when there is no .out [m/s^2]
  double ulen = 1.0;    // length scale used when there is no .out [m]
  double water_depth = std::numeric_limits<double>::infinity();  // used without a .out [m]
};

// which files of a set were found and read
struct WamitFiles {
  std::filesystem::path out, radiation, excitation, hydrostatics;  // empty when absent
};

// given any one file of a set (or its stem without extension), load every file that exists
// beside it; throws HydroFileError on malformed input and when nothing usable exists
HydroDatabase readWamit(const std::filesystem::path& any_file_or_stem,
                        const WamitReadOptions& options = {}, WamitFiles* found = nullptr);

}  // namespace moonpool::hydro
