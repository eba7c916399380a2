#include "hydro/bem/green_function.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace moonpool::hydro::bem {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kEuler = std::numbers::egamma;
constexpr Complex kI{0.0, 1.0};

// table domain (the brief's): r in [0, 100], depth a = -z in [0, 251]
constexpr double kRMax = 100.0;
constexpr double kDepthMax = 251.0;
// below this distance from the origin the two-term expansion about the singularity is used;
// its error is O(R^2 ln R) < 1e-7 there
constexpr double kCorner = 1e-4;
// grid coordinates are ln(x + kScale) / step (+ a linear part): steps of about kScale step
// near 0, geometric steps beyond (log-spaced), so that the r^2 ln r and R - r terms near the
// origin are smooth in the grid coordinates down to R = kCorner
constexpr double kScale = 1e-5;
// T(r, z) (see the constructor) is smooth on the scale of R away from the origin, and on the
// scale 1 in z through e^z: geometric steps of 4 % in r; in depth 5 % plus a part tending to
// steps of 0.06 down to a depth of about 15 (below which e^z stops mattering), geometric again
// beyond. About 420 x 590 nodes, 4 MB; measured error a few 1e-8 (see the test)
constexpr double kStepR = 0.04;
constexpr double kStepZ = 0.05;
constexpr double kSpacingZ = 0.06;
constexpr double kDecayZ = 15.0;
// S(r) oscillates with period 2 pi: uniform steps of 0.0125 (cubic error ~ 2e-10) on top of
// 3 % geometric steps near 0
constexpr double kStepS = 0.03;
constexpr double kSpacingS = 0.0125;
// the far-field expansion in 1/R stops when n! / R^n < 1e-15 (by n = 10 at R = 100)
constexpr int kFarTerms = 12;

constexpr double kLogScale = -11.512925464970229;  // ln(kScale), so that every map is 0 at 0
double mapR(double r) { return (std::log(r + kScale) - kLogScale) * (1.0 / kStepR); }
double mapZ(double a) {
  return (std::log(a + kScale) - kLogScale) * (1.0 / kStepZ) + (a * (1.0 / kSpacingZ)) / (1.0 + a * (1.0 / kDecayZ));
}
double mapS(double r) { return (std::log(r + kScale) - kLogScale) * (1.0 / kStepS) + r * (1.0 / kSpacingS); }

// nodes x_i with map(x_i) = i, i = 0 .. n - 1, covering [0, x_max] with two nodes to spare
template <class Map>
std::vector<double> gridNodes(Map map, double x_max) {
  const int n = static_cast<int>(std::ceil(map(x_max))) + 3;
  std::vector<double> nodes(n, 0.0);
  for (int i = 1; i < n; ++i) {
    // bisection of the increasing map between the previous node and a doubled bracket
    double lo = nodes[i - 1], hi = std::max(2.0 * lo, kScale);
    while (map(hi) < i) hi *= 2.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (map(mid) < i ? lo : hi) = mid;
    }
    nodes[i] = 0.5 * (lo + hi);
  }
  return nodes;
}

// cubic Lagrange weights on the nodes i - 1 .. i + 2 for the grid coordinate u
struct Stencil {
  int i;
  std::array<double, 4> w;
};
Stencil stencil(double u, int n) {
  const int i = std::clamp(static_cast<int>(u), 1, n - 3);
  const double t = u - i;
  const double tm = t - 1.0, tmm = t - 2.0, tp = t + 1.0;
  return {i, {-t * tm * tmm / 6.0, tp * tm * tmm / 2.0, -tp * t * tmm / 2.0, tp * t * tm / 6.0}};
}

// Gauss-Legendre nodes and weights on [-1, 1] by Newton iteration on P_n
struct GaussRule {
  std::vector<double> x, w;
};
GaussRule gaussLegendre(int n) {
  GaussRule g{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    g.x[i] = x;
    g.w[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return g;
}

// Struve H0(x) = (2/pi) int_0^{pi/2} sin(x cos t) dt and H1(x) = (2x/pi) int sin(x cos t)
// sin^2 t dt by composite Gauss-Legendre: the integrands are entire, one panel per 3 rad of
// phase keeps the 16-point rule at round-off
void struve01(double x, const GaussRule& g, double& h0, double& h1) {
  const int panels = 1 + static_cast<int>(x / 3.0);
  const double width = 0.5 * kPi / panels;
  double s0 = 0.0, s1 = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * width;
    for (std::size_t k = 0; k < g.x.size(); ++k) {
      const double t = mid + 0.5 * width * g.x[k];
      const double s = std::sin(x * std::cos(t)) * g.w[k];
      const double st = std::sin(t);
      s0 += s;
      s1 += s * st * st;
    }
  }
  h0 = (2.0 / kPi) * 0.5 * width * s0;
  h1 = (2.0 * x / kPi) * 0.5 * width * s1;
}

// S(r) = Gw(r, 0) + 2 ln r with Gw(r, 0) = -pi (H0 + Y0) + 2 pi i J0 (the principal value
// 2 PV int_0^inf J0(t r) / (t - 1) dt plus the pole's residue), and dS/dr from
// H0' = 2/pi - H1, Y0' = -Y1, J0' = -J1; S(0) = 2 ln 2 - 2 gamma + 2 pi i, S'(0) = -2
void surfaceTerm(double r, const GaussRule& g, Complex& s, Complex& ds) {
  if (r == 0.0) {
    s = Complex(2.0 * std::numbers::ln2 - 2.0 * kEuler, 2.0 * kPi);
    ds = Complex(-2.0, 0.0);
    return;
  }
  double h0 = 0.0, h1 = 0.0;
  struve01(r, g, h0, h1);
  const double y0 = std::cyl_neumann(0.0, r), y1 = std::cyl_neumann(1.0, r);
  const double j0 = std::cyl_bessel_j(0.0, r), j1 = std::cyl_bessel_j(1.0, r);
  s = Complex(-kPi * (h0 + y0) + 2.0 * std::log(r), 2.0 * kPi * j0);
  ds = Complex(-2.0 + kPi * (h1 + y1) + 2.0 / r, -2.0 * kPi * j1);
}

// r / sqrt(r^2 + a^2) with its limit 1 at r = a = 0 (r -> 0+ first)
double ratio(double r, double a) { return (r == 0.0 && a == 0.0) ? 1.0 : r / std::sqrt(r * r + a * a); }

// Hankel's coefficients a_k(nu) = prod_{j <= k} (4 nu^2 - (2j - 1)^2) / (k! 8^k), with the
// signs of P = sum (-1)^k a_2k / x^2k and Q = sum (-1)^k a_2k+1 / x^2k+1 folded in
constexpr std::array<double, 8> hankelCoefficients(double mu) {
  std::array<double, 8> c{};
  double a = 1.0;
  for (int k = 0; k < 8; ++k) {
    if (k > 0) a *= (mu - (2.0 * k - 1.0) * (2.0 * k - 1.0)) / (8.0 * k);
    c[k] = (k / 2) % 2 == 0 ? a : -a;
  }
  return c;
}
constexpr std::array<std::array<double, 8>, 2> kHankel = {hankelCoefficients(0.0), hankelCoefficients(4.0)};

// Bessel J0, Y0, J1, Y1 for x >= 100 by Hankel's expansion (8 terms: error < 1e-15)
void besselLarge(double x, double& j0, double& y0, double& j1, double& y1) {
  const double c = std::cos(x - 0.25 * kPi), s = std::sin(x - 0.25 * kPi);
  const double inv = 1.0 / x;
  double p[2], q[2];
  for (int nu = 0; nu < 2; ++nu) {
    double pw = 1.0, ps = 0.0, qs = 0.0;
    for (int k = 0; k < 8; ++k) {
      (k % 2 == 0 ? ps : qs) += kHankel[nu][k] * pw;
      pw *= inv;
    }
    p[nu] = ps;
    q[nu] = qs;
  }
  const double amp = std::sqrt(2.0 / (kPi * x));
  // chi_0 = x - pi/4; chi_1 = chi_0 - pi/2, so cos chi_1 = s, sin chi_1 = -c
  j0 = amp * (p[0] * c - q[0] * s);
  y0 = amp * (p[0] * s + q[0] * c);
  j1 = amp * (p[1] * s + q[1] * c);
  y1 = amp * (-p[1] * c + q[1] * s);
}

// Far field (R >= 100): Gw = 2 pi e^z (-Y0(r) + i J0(r)) + F(r, z) with the non-oscillating
// F ~ -2 sum_n n! P_n(|z|/R) / R^(n+1): Watson's lemma on 2 PV int e^{tz} J0(tr) / (t - 1) dt
// with 1 / (t - 1) = -sum t^n and int t^n e^{-t|z|} J0(tr) dt = n! P_n(|z|/R) / R^(n+1).
// dF/dr from d/dr [P_n(c) / R^(n+1)] = -r P'_{n+1}(c) / R^(n+3).
WaveTerm farField(double r, double a, double rho) {
  const double c = a / rho, inv = 1.0 / rho;
  double pn = 1.0, pn_prev = 0.0, dpn = 0.0, fact = 1.0, pw = inv;
  double f = 0.0, fr = 0.0;
  for (int n = 0; n <= kFarTerms && fact * pw * rho > 1e-15; ++n) {
    f += fact * pn * pw;
    const double dpn1 = c * dpn + (n + 1) * pn;
    fr += fact * dpn1 * pw * inv * inv;
    const double pn1 = ((2 * n + 1) * c * pn - n * pn_prev) / (n + 1);
    pn_prev = pn;
    pn = pn1;
    dpn = dpn1;
    fact *= n + 1;
    pw *= inv;
  }
  WaveTerm w;
  w.value = -2.0 * f;
  w.d_dr = 2.0 * r * fr;
  if (r > kRMax) {
    double j0, y0, j1, y1;
    besselLarge(r, j0, y0, j1, y1);
    const double ez = 2.0 * kPi * std::exp(-a);
    w.value += ez * Complex(-y0, j0);
    w.d_dr += ez * Complex(y1, -j1);
  }
  // else the depth exceeds 251: the wave part is below e^-251 |S| and is left out
  return w;
}

// Near the origin (R < 1e-4): Gw = -2 ln(R - z) + C (1 + z) - 2 R - 2 z ln(R - z)
// + 2 pi i (1 + z) + O(R^2 ln R), C = 2 ln 2 - 2 gamma. The terms satisfy dGw/dz - Gw = 2/R to
// first order and reduce to the exact expansions on z = 0 (-pi (H0 + Y0)) and on r = 0
// (-2 e^z Ei(-z)).
WaveTerm nearOrigin(double r, double a, double rho) {
  const double c = 2.0 * std::numbers::ln2 - 2.0 * kEuler;
  const double l = std::log(rho + a);
  WaveTerm w;
  w.value = Complex(-2.0 * l + c * (1.0 - a) - 2.0 * rho + 2.0 * a * l, 2.0 * kPi * (1.0 - a));
  w.d_dr = Complex(-2.0 * r * (1.0 - a) / (rho * (rho + a)) - 2.0 * r / rho, -kPi * r);
  return w;
}

// adaptive Gauss-Kronrod (7, 15) of four integrands over theta
constexpr std::array<double, 8> kKronrodX = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrodW = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kGaussW = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

using Quad4 = std::array<double, 4>;

// integrands at theta = pi/2 - phi: Re e^zeta (E1 + i pi), Re e^zeta, and the same times
// i cos(theta) with -1/zeta subtracted in the E1 term (d/dzeta (e^zeta E1) = e^zeta E1 - 1/zeta).
// The variable phi keeps cos(theta) = sin(phi) accurate near the logarithmic singularity at
// theta = pi/2 (z = 0).
Quad4 integrands(double r, double z, double phi) {
  const double ct = std::sin(phi);
  const Complex zeta(z, r * ct);
  const Complex ez = std::exp(zeta);
  const Complex f = scaledExpIntegralE1(zeta) + kI * kPi * ez;
  const Complex ic(0.0, ct);
  return {f.real(), ez.real(), (ic * (f - 1.0 / zeta)).real(), (ic * ez).real()};
}

// accepts a piece when the Kronrod-Gauss difference is below tol per unit of theta and unit
// of integrand size (the integrands carry a relative round-off ~1e-15)
Quad4 adaptive(double r, double z, double lo, double hi, double tol, int depth) {
  const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  Quad4 k{}, g{};
  double size = 0.0;
  for (int j = 0; j < 8; ++j) {
    const int copies = j == 7 ? 1 : 2;
    for (int s = 0; s < copies; ++s) {
      const double x = (s == 0 ? 1.0 : -1.0) * kKronrodX[j];
      const Quad4 f = integrands(r, z, mid + half * x);
      for (int q = 0; q < 4; ++q) {
        size = std::max(size, std::abs(f[q]));
        k[q] += kKronrodW[j] * f[q];
        if (j % 2 == 1) g[q] += kGaussW[j / 2] * f[q];
      }
    }
  }
  double err = 0.0;
  for (int q = 0; q < 4; ++q) {
    k[q] *= half;
    g[q] *= half;
    err = std::max(err, std::abs(k[q] - g[q]));
  }
  if (err <= tol * (hi - lo) * (1.0 + size) || depth >= 60) return k;
  const Quad4 left = adaptive(r, z, lo, mid, tol, depth + 1);
  const Quad4 right = adaptive(r, z, mid, hi, tol, depth + 1);
  return {left[0] + right[0], left[1] + right[1], left[2] + right[2], left[3] + right[3]};
}

}  // namespace

Complex scaledExpIntegralE1(Complex zeta) {
  const double m = std::abs(zeta);
  if (m >= 40.0) {
    // asymptotic series e^zeta E1 ~ sum (-1)^n n! / zeta^(n+1), cut at its smallest term
    // (~ e^-40); near the negative real axis the Stokes term i pi e^zeta is below 1e-16
    Complex term = 1.0 / zeta, sum = term;
    for (int n = 1; n < 200; ++n) {
      const Complex next = -term * static_cast<double>(n) / zeta;
      if (std::abs(next) >= std::abs(term)) break;
      term = next;
      sum += term;
      if (std::abs(term) < 1e-17 * std::abs(sum)) break;
    }
    return sum;
  }
  if ((zeta.real() <= 0.0 && m <= 5.0) || m <= 1.0 || zeta.real() < -2.0 * std::abs(zeta.imag())) {
    // power series E1 = -gamma - ln zeta - sum_{n>=1} (-zeta)^n / (n n!): its terms reach
    // e^|zeta| against a result of size e^-Re(zeta) / |zeta|, so it serves the left half plane
    // up to |zeta| = 5 (at most 3 digits lost) and the wedge around the negative real axis up
    // to |zeta| = 40 (2 digits); the continued fraction takes the rest
    Complex term = 1.0, sum = 0.0;
    for (int n = 1; n < 500; ++n) {
      term *= -zeta / static_cast<double>(n);
      const Complex add = term / static_cast<double>(n);
      sum += add;
      if (std::abs(add) < 1e-17 * std::abs(sum)) break;
    }
    return std::exp(zeta) * (-kEuler - std::log(zeta) - sum);
  }
  // continued fraction e^zeta E1 = 1 / (zeta + 1 - 1 / (zeta + 3 - 4 / (zeta + 5 - ...))),
  // modified Lentz
  constexpr double kTiny = 1e-300;
  Complex f = zeta + 1.0, c = f, d = 0.0;
  for (int j = 1; j < 5000; ++j) {
    const double aj = -static_cast<double>(j) * j;
    const Complex bj = zeta + (2.0 * j + 1.0);
    d = bj + aj * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = bj + aj / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const Complex delta = c * d;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return 1.0 / f;
}

WaveTerm waveTermByQuadrature(double r, double z) {
  // Gw = I1 + i I3, dGw/dr = I4 + i I5 (notes sec. 2.1), prefactors 4/pi and 4
  const Quad4 q = adaptive(r, z, 0.0, 0.5 * kPi, 1e-13, 0);
  WaveTerm w;
  w.value = Complex(4.0 / kPi * q[0], 4.0 * q[1]);
  w.d_dr = Complex(4.0 / kPi * q[2], 4.0 * q[3]);
  w.d_dz = w.value + 2.0 / std::sqrt(r * r + z * z);
  return w;
}

WaveGreenFunction::WaveGreenFunction() {
  const GaussRule g16 = gaussLegendre(16), g8 = gaussLegendre(8);

  // one-dimensional S(r) and dS/dr
  surface_r_grid_ = gridNodes(mapS, kRMax);
  surface_.resize(2 * surface_r_grid_.size());
  for (std::size_t i = 0; i < surface_r_grid_.size(); ++i)
    surfaceTerm(surface_r_grid_[i], g16, surface_[2 * i], surface_[2 * i + 1]);

  // two-dimensional N = N0 + e^z ln r with N0 = int_z^0 e^{z-s} / sqrt(r^2 + s^2) ds (so that
  // dGw/dz - Gw = 2/R holds with Gw(r, 0) given). Writing t = -s, a = -z:
  //   N = e^-a [ln(a + R) + J],   J = int_0^a (e^t - 1) / sqrt(r^2 + t^2) dt,
  //   dN/dr = e^-a [r / (R (a + R)) - Jr],   Jr = int_0^a (e^t - 1) r / (r^2 + t^2)^1.5 dt,
  // finite as r -> 0 for a > 0. The table holds T = e^-a J and dT/dr = -e^-a Jr (smooth: J is
  // about R - r near the origin); the logarithm is evaluated exactly at each call.
  // e^-a J and e^-a Jr are marched in depth, interval by interval;
  // the part t of e^t - 1 is integrated exactly (it carries the peak at t ~ r), the rest
  // e^t - 1 - t by 8-point Gauss on sub-intervals no longer than 1.
  r_grid_ = gridNodes(mapR, kRMax);
  z_grid_ = gridNodes(mapZ, kDepthMax);
  const std::size_t nr = r_grid_.size(), nz = z_grid_.size();
  rest_.assign(2 * nr * nz, 0.0);

  struct Interval {
    double decay;                  // e^-(a_{j+1} - a_j)
    double scale;                  // e^-a_{j+1}
    std::vector<double> t, q;      // Gauss nodes and weights times e^-a_{j+1} (e^t - 1 - t)
  };
  std::vector<Interval> intervals(nz - 1);
  for (std::size_t j = 0; j + 1 < nz; ++j) {
    const double lo = z_grid_[j], hi = z_grid_[j + 1];
    Interval& iv = intervals[j];
    iv.decay = std::exp(lo - hi);
    iv.scale = std::exp(-hi);
    const int pieces = static_cast<int>(std::ceil(hi - lo));
    const double width = (hi - lo) / pieces;
    for (int p = 0; p < pieces; ++p) {
      for (std::size_t k = 0; k < g8.x.size(); ++k) {
        const double t = lo + width * (p + 0.5 + 0.5 * g8.x[k]);
        const double rest = t < 1.0 ? iv.scale * (std::expm1(t) - t) : std::exp(t - hi) - iv.scale * (1.0 + t);
        iv.t.push_back(t);
        iv.q.push_back(0.5 * width * g8.w[k] * rest);
      }
    }
  }

  for (std::size_t i = 0; i < nr; ++i) {
    const double r = r_grid_[i], r2 = r * r;
    // the surface row is zero: J = Jr = 0 at a = 0
    double k = 0.0, kd = 0.0;
    for (std::size_t j = 0; j + 1 < nz; ++j) {
      const Interval& iv = intervals[j];
      const double lo = z_grid_[j], hi = z_grid_[j + 1];
      const double rlo = std::sqrt(r2 + lo * lo), rhi = std::sqrt(r2 + hi * hi);
      double sk = 0.0, skd = 0.0;
      for (std::size_t m = 0; m < iv.t.size(); ++m) {
        const double d2 = r2 + iv.t[m] * iv.t[m];
        const double inv = 1.0 / std::sqrt(d2);
        sk += iv.q[m] * inv;
        skd += iv.q[m] * inv / d2;
      }
      k = iv.decay * k + iv.scale * (rhi - rlo) + sk;
      kd = iv.decay * kd + iv.scale * (ratio(r, lo) - ratio(r, hi)) + r * skd;
      const std::size_t node = 2 * ((j + 1) * nr + i);
      rest_[node] = k;
      rest_[node + 1] = -kd;
    }
  }
}

WaveTerm WaveGreenFunction::operator()(double r, double z) const {
  const double a = std::max(-z, 0.0);
  const double rho = std::sqrt(r * r + a * a);
  WaveTerm w;
  if (rho < kCorner) {
    w = nearOrigin(r, a, rho);
  } else if (r > kRMax || a > kDepthMax) {
    w = farField(r, a, rho);
  } else {
    const double lr = std::log(r + kScale) - kLogScale;
    // S(r) on its own grid
    const Stencil ss = stencil(lr * (1.0 / kStepS) + r * (1.0 / kSpacingS), static_cast<int>(surface_r_grid_.size()));
    Complex s = 0.0, ds = 0.0;
    for (int k = 0; k < 4; ++k) {
      const std::size_t n = 2 * (ss.i - 1 + k);
      s += ss.w[k] * surface_[n];
      ds += ss.w[k] * surface_[n + 1];
    }
    // N(r, z) = e^z ln(a + R) + T(r, z), T bicubic
    const int nr = static_cast<int>(r_grid_.size());
    const Stencil sx = stencil(lr * (1.0 / kStepR), nr);
    const Stencil sz = stencil(mapZ(a), static_cast<int>(z_grid_.size()));
    double n0 = 0.0, n1 = 0.0;
    for (int l = 0; l < 4; ++l) {
      const double* row = &rest_[2 * ((sz.i - 1 + l) * nr + sx.i - 1)];
      double m0 = 0.0, m1 = 0.0;
      for (int k = 0; k < 4; ++k) {
        m0 += sx.w[k] * row[2 * k];
        m1 += sx.w[k] * row[2 * k + 1];
      }
      n0 += sz.w[l] * m0;
      n1 += sz.w[l] * m1;
    }
    const double ez = std::exp(-a);
    w.value = ez * (s - 2.0 * std::log(a + rho)) - 2.0 * n0;
    w.d_dr = ez * (ds - 2.0 * r / (rho * (a + rho))) - 2.0 * n1;
  }
  w.d_dz = w.value + 2.0 / rho;
  return w;
}

}  // namespace moonpool::hydro::bem
