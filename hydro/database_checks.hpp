#pragma once
// Physical checks of a frequency-domain database, per frequency:
// * reciprocity: A(w) and B(w) symmetric (Green's second identity);
// * passivity: B(w) positive semi-definite, of the whole coupled matrix (the power a body set
//   radiates, v^T B v, is >= 0 for every velocity v).
// Both are tested on the matrices scaled to be dimensionless, S X S with S = diag(1/sqrt(peak_i)),
// peak_i the largest |X_ii(w)| over the band (so surge, roll, ... of every body weigh alike);
// dofs whose peak is below 1e-6 of the largest of their kind (translation or rotation) carry
// round-off only (yaw of a body of revolution) and are left out; peaks below 1e-3 of it count
// as 1e-3 of it (a weakly damped dof's noise is measured against its kind's scale).
// The valid band runs from the first frequency to the last one before the first failure; the
// radiation kernels use only that band (hydro/retardation.hpp gives the tail above it).

#include <string>
#include <vector>

#include "hydro/database.hpp"

namespace moonpool::hydro {

struct DatabaseCheckDef {
  double asymmetry_tolerance = 0.05;  // largest |S (X - X^T) S| / 2 allowed: 5 % of the largest
                                      // diagonal term over the band; the panel method's own
                                      // asymmetry within its resolved band is ~1e-3 [-]
  double negative_tolerance = 0.01;   // smallest eigenvalue of S sym(B) S allowed: -1 % [-]
};

struct FrequencyCheck {
  double omega = 0.0;         // [rad/s]
  double asymmetry_a = 0.0;   // max |S (A - A^T) S| / 2 [-]
  double asymmetry_b = 0.0;   // max |S (B - B^T) S| / 2 [-]
  double min_eigen_b = 0.0;   // smallest eigenvalue of S sym(B) S [-]
  double max_eigen_b = 0.0;   // largest [-]
  bool symmetric = true;
  bool passive = true;
  bool ok() const { return symmetric && passive; }
};

struct DatabaseCheck {
  std::vector<FrequencyCheck> frequencies;
  int valid_count = 0;        // frequencies from the first up to the first failure
  double valid_omega_max = 0; // last valid frequency, 0 when the first fails [rad/s]
  bool ok() const { return valid_count == static_cast<int>(frequencies.size()); }
  // one line per kind of failure with its band ("B not positive semi-definite at 1.44..3 rad/s
  // (smallest eigenvalue -12.3 of the largest diagonal term)"), empty when all pass
  std::vector<std::string> failures() const;
};

DatabaseCheck checkDatabase(const HydroDatabase& db, const DatabaseCheckDef& def = {});

// the database with the frequencies above omega_max [rad/s] left out (A(0), A(inf), excitation
// and stiffness kept)
HydroDatabase bandLimited(const HydroDatabase& db, double omega_max);

}  // namespace moonpool::hydro
