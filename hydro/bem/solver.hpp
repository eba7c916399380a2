#pragma once
// Linear potential-flow panel method in infinite depth (first order, constant panels,
// centroid collocation, source formulation) for one or several bodies solved together.
// Per frequency: one dense complex matrix (the free-surface Green function), one LU, and one
// solve per radiation mode and per heading (diffraction); A and B from the radiation
// potentials, the excitation as Froude-Krylov plus diffraction, and Haskind's relation as a
// cross-check. A(0) and A(inf) come from the zero- and infinite-frequency Green functions.
// Conventions of the result: those of hydro::HydroDatabase (WAMIT's exp(+i omega t), headings
// the direction the waves travel towards, measured from +x towards +y).

#include <complex>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydro/bem/panel_mesh.hpp"
#include "hydro/database.hpp"

namespace moonpool::hydro::bem {

struct BemBody {
  // immersed hull panels (plus lid panels, if any: addLid), BEM frame; the lid enters the
  // finite-frequency solves only (no irregular frequencies at omega = 0 or infinity)
  PanelMesh mesh;
  Vec3 p_ref = Vec3::Zero();        // motion reference point of the 6 rigid modes, BEM frame [m]
  Vec3 p_cog = Vec3::Zero();        // centre of gravity, for the hydrostatic stiffness [m]
  double mass = 0.0;                // [kg]; 0: rho times the displaced volume (free floating)
};

struct SolveSettings {
  double rho = 1025.0;              // [kg/m^3]
  double g = 9.81;                  // [m/s^2]
  double depth = std::numeric_limits<double>::infinity();  // only infinity for now [m]
  bool use_symmetry = true;         // exploit the symmetry planes all bodies share together
  int threads = 1;                  // threads building the matrices (results do not depend on it)
  std::vector<std::string> validate() const;  // finite depth is rejected: not implemented
};

// one frequency, all bodies: (6 n) x (6 n) matrices, excitation per heading
struct FrequencyResult {
  double omega = 0.0;                       // [rad/s]
  Eigen::MatrixXd added_mass;               // A [kg, kg m, kg m^2]
  Eigen::MatrixXd damping;                  // B [kg/s, ...]
  Eigen::MatrixXcd excitation;              // (6 n) x headings, FK + diffraction [N/m, N m/m]
  Eigen::MatrixXcd froude_krylov;           // the Froude-Krylov part
  Eigen::MatrixXcd haskind;                 // the same excitation from Haskind's relation
  // wall-clock time of the parts of this solve [s] (not part of the physics)
  double assembly_seconds = 0.0;            // building the influence matrices
  double lu_seconds = 0.0;                  // LU factorisation
  double solve_seconds = 0.0;               // right-hand sides, back-substitution, forces
};

// The sizes of the linear systems a solver builds.
struct SystemInfo {
  int panels = 0;          // all panels of all bodies (hull and lid)
  int lid_panels = 0;      // of which lid panels
  int symmetry_planes = 0; // 0, 1 or 2 used
  int unknowns = 0;        // size of each decoupled system at finite frequency
  int systems = 1;         // decoupled systems (2^planes)
};

class Solver {
 public:
  // throws Error on an empty mesh or invalid settings
  Solver(std::vector<BemBody> bodies, const SolveSettings& settings);
  ~Solver();

  // radiation and diffraction at omega [rad/s] (> 0, else throws Error) for the headings [rad]
  FrequencyResult solve(double omega, const std::vector<double>& headings) const;
  // A(0) and A(inf), (6 n) x (6 n)
  Eigen::MatrixXd addedMassZero() const;
  Eigen::MatrixXd addedMassInfinite() const;
  // hydrostatic stiffness of all bodies, block diagonal (6 n) x (6 n) about each p_ref, with
  // the weight terms of each body's mass at p_cog [N/m, N, N m]
  Eigen::MatrixXd hydrostaticStiffness() const;
  // the same without the weight terms: buoyancy and waterplane only, as in a WAMIT .hst file
  Eigen::MatrixXd buoyancyStiffness() const;
  SystemInfo systemInfo() const;
  const std::vector<BemBody>& bodies() const;
  const SolveSettings& settings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// a database from the solver's bodies (names, reference points, volumes, stiffness without the
// weight terms, A(0), A(inf)) and per-frequency results in ascending omega; excitation phases
// refer to the incident wave's crest at the BEM frame origin (as WAMIT's)
HydroDatabase makeDatabase(const Solver& solver, const std::vector<FrequencyResult>& results,
                           const std::vector<double>& headings);

}  // namespace moonpool::hydro::bem
