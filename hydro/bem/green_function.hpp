#pragma once
// The wave part of the infinite-depth free-surface Green function, in the non-dimensional form
// of Delhommeau (time factor exp(-i omega t), the convention of Nemoh and Capytaine; the solver
// conjugates to WAMIT's at its output):
//   -4 pi G(x, xi) = 1/|x - xi| + 1/|x - xi'| + k Gw(r, z),
//   r = k sqrt((x1 - xi1)^2 + (x2 - xi2)^2) >= 0,  z = k (x3 + xi3) <= 0,
// with xi' the mirror image of xi in z = 0 and k = omega^2 / g. Gw and its derivatives are
// tabulated once on (r, z) and interpolated; far-field asymptotics are used outside the table.
// The z-derivative follows from the free-surface condition: dGw/dz = Gw + 2 / sqrt(r^2 + z^2).
//
// Gw is the "low-frequency" variant of the notes (Gw -> Gw+ of Capytaine >= 2.2):
//   Gw = (4/pi) Re int_0^{pi/2} e^zeta [E1(zeta) + i pi] dtheta + 2 pi i e^z J0(r),
//   zeta = z + i r cos(theta),
// with Im Gw = 2 pi e^z J0(r) exactly. Near the origin Gw = -2 ln(R - z) + O(1), R = |(r, z)|:
// a logarithmic singularity at r = z = 0 only; on z = 0 with r > 0 the function is finite.
// Accuracy of operator() against the reference quadrature: see green_function_test.cpp
// (about 1e-8 relative over the whole domain).

#include <complex>
#include <vector>

namespace moonpool::hydro::bem {

struct WaveTerm {
  std::complex<double> value;  // Gw(r, z)
  std::complex<double> d_dr;   // dGw/dr
  std::complex<double> d_dz;   // dGw/dz
};

class WaveGreenFunction {
 public:
  // builds the table (a fraction of a second; deterministic)
  WaveGreenFunction();
  // r >= 0, z <= 0 (z < 0 strictly when r = 0: the function is singular at the origin);
  // a z > 0 from round-off is taken as z = 0
  WaveTerm operator()(double r, double z) const;

 private:
  // Gw = e^z [S(r) - 2 ln(R - z)] - 2 T(r, z), R = sqrt(r^2 + z^2):
  // S(r) = -pi (H0(r) + Y0(r)) + 2 ln r + 2 pi i J0(r) on a fine one-dimensional grid, T the
  // real, non-oscillating rest on a two-dimensional grid (see the .cpp)
  std::vector<double> r_grid_, z_grid_;         // nodes of T: r, and the depth -z [-]
  std::vector<double> surface_r_grid_;          // nodes of S [-]
  std::vector<std::complex<double>> surface_;   // (S, dS/dr) per node of surface_r_grid_
  std::vector<double> rest_;                    // (T, dT/dr) per node, r index fastest
};

// The same by direct numerical integration (slow, accurate): the reference for tests.
WaveTerm waveTermByQuadrature(double r, double z);

// e^zeta E1(zeta), E1 the exponential integral on its principal branch (cut along the negative
// real axis; a zeta on the cut with Im zeta = +0 gives the value from above); about 1e-14
// relative; zeta != 0
std::complex<double> scaledExpIntegralE1(std::complex<double> zeta);

}  // namespace moonpool::hydro::bem
