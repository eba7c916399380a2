#include "hydro/bem/rankine.hpp"

#include <cmath>

namespace moonpool::hydro::bem {

RankineIntegral rankineExact(const Panel& panel, const Vec3& x, bool self) {
  // In the panel's plane, with the projection of x as origin and h its signed height:
  //   int 1/R dS = sum_k d_k L_k - h omega,
  //   grad_x int 1/R dS = -sum_k L_k m_k - omega n,
  // where edge k runs from v_k to v_k+1 with length s_k and outward in-plane normal
  // m_k = t_k x n, d_k = (v_k - x).m_k, L_k = ln((R_k + R_k+1 + s_k) / (R_k + R_k+1 - s_k)) is
  // the integral of 1/R along the edge, and omega the signed solid angle of the panel seen from
  // x (positive on the normal's side). The value follows from the divergence theorem in the plane
  // with the field rho (R - |h|) / rho^2, whose divergence is 1/R.
  const int n = panel.triangle() ? 3 : 4;
  const Vec3& nrm = panel.normal;
  RankineIntegral out;
  double dist[4];
  for (int k = 0; k < n; ++k) dist[k] = (panel.vertices[k] - x).norm();
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    const Vec3 edge = panel.vertices[k1] - panel.vertices[k];
    const double s = edge.norm();
    if (s <= 1e-14 * panel.radius) continue;
    const Vec3 m = (edge / s).cross(nrm);
    const double sum = dist[k] + dist[k1];
    const double den = sum - s;
    // x on the edge itself: the value term vanishes (d_k = 0) and the gradient is singular;
    // collocation points are centroids and never lie on an edge
    if (den <= 1e-14 * sum) continue;
    const double L = std::log((sum + s) / den);
    out.value += (panel.vertices[k] - x).dot(m) * L;
    out.gradient -= L * m;
  }
  if (!self) {
    // solid angle: Van Oosterom & Strackee over the fan of triangles from vertex 0,
    // tan(Omega/2) = a.(b x c) / (abc + (a.b)c + (a.c)b + (b.c)a) with a, b, c from x to the
    // corners; a.(b x c) = -2 area h, hence the sign flip to make omega positive for h > 0
    double omega = 0.0;
    const Vec3 a = panel.vertices[0] - x;
    const double la = dist[0];
    for (int k = 1; k + 1 < n; ++k) {
      const Vec3 b = panel.vertices[k] - x;
      const Vec3 c = panel.vertices[k + 1] - x;
      const double lb = dist[k], lc = dist[k + 1];
      const double num = a.dot(b.cross(c));
      const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
      omega -= 2.0 * std::atan2(num, den);
    }
    const double h = (x - panel.centroid).dot(nrm);
    out.value -= h * omega;
    out.gradient -= omega * nrm;
  }
  return out;
}

RankineIntegral rankineOnePoint(const Panel& panel, const Vec3& x) {
  const Vec3 d = x - panel.centroid;
  const double r = d.norm();
  RankineIntegral out;
  out.value = panel.area / r;
  out.gradient = -panel.area / (r * r * r) * d;
  return out;
}

RankineIntegral rankine(const Panel& panel, const Vec3& x, bool self) {
  const double r = (x - panel.centroid).norm();
  if (!self && r > kFarFieldRadii * panel.radius) return rankineOnePoint(panel, x);
  return rankineExact(panel, x, self);
}

}  // namespace moonpool::hydro::bem
