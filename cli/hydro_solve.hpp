#pragma once
// `moonpool hydro solve` (the built-in panel method, cached) and `moonpool hydro generate` (the
// parametric hulls as mesh files).

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace moonpool::cli {

struct HydroSolveRequest {
  std::vector<std::filesystem::path> meshes;  // one body each: .gdf, .dat, or any assimp mesh
  std::string omega = "0.1:3.0:40";  // [rad/s]: a list "a,b,c" or "min:max:count"
  std::string headings_deg = "0";    // [deg], the same forms
  std::string symmetry = "auto";     // auto (use the planes found) or none
  bool lid = true;                   // remove irregular frequencies with a waterplane lid
  double lid_size = 0.0;             // lid panel size [m]; 0: the hull's mean panel size
  std::vector<double> gap_lid;       // damping lid rectangle xmin,xmax,ymin,ymax [m] (empty: none)
  double gap_epsilon = 0.0;          // its damping coefficient epsilon [-]
  double scale = 1.0;                // mesh file units per metre for STL/OBJ/... [m per unit]
  std::vector<double> ref;           // reference point x,y,z of every body [m]; default origin
  std::vector<double> cog;           // centre of gravity x,y,z [m]; default the reference point
  std::filesystem::path out = ".";   // where NAME.1 .3 .hst .out are written
  std::string name;                  // NAME; default the first mesh's stem
  std::filesystem::path cache;       // default hydro::bem::defaultCacheDir()
  double rho = 1025.0;               // [kg/m^3]
  double g = 9.81;                   // [m/s^2]
};

struct HydroGenerateRequest {
  std::string kind;                  // sphere, ellipsoid, box, ship, catamaran, spar
  std::filesystem::path out;         // .gdf or .dat: the immersed panels; .stl: the closed hull
  // NaN: the kind's default (see hydro/bem/hull_generators.hpp)
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double panel_size = kUnset, radius = kUnset, centre_z = kUnset, length = kUnset, beam = kUnset;
  double draft = kUnset, depth = kUnset, cb = kUnset, spacing = kUnset, deck_thickness = kUnset;
  double diameter = kUnset, freeboard = kUnset, top_diameter = kUnset, plate_diameter = kUnset;
  double plate_thickness = kUnset;
  std::vector<double> semi_axes;     // a,b,c [m]
};

struct HydroSolveCommands {
  CLI::App* solve = nullptr;
  CLI::App* generate = nullptr;
};

// adds `solve` and `generate` under `hydro`, their options bound to the requests
HydroSolveCommands addHydroSolveCommands(CLI::App& hydro, HydroSolveRequest& solve, HydroGenerateRequest& generate);

// exit codes: 0 done, 1 bad input (throws Error), 130 interrupted (finished frequencies cached)
int hydroSolve(const HydroSolveRequest& req);
int hydroGenerate(const HydroGenerateRequest& req);


// "a,b,c" or "min:max:count" (count >= 2 equal steps, min and max included); throws Error
// naming `what` on anything else
std::vector<double> parseValues(const std::string& spec, const std::string& what);

}  // namespace moonpool::cli
