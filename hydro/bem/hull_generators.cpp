#include "hydro/bem/hull_generators.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "engine/error.hpp"

namespace moonpool::hydro::bem {

namespace {

using Quad = std::array<Vec3, 4>;
using ProfilePoint = std::array<double, 2>;  // (r, z) [m]

constexpr double kPi = std::numbers::pi;

bool positive(double v) { return v > 0.0 && std::isfinite(v); }

void throwIfInvalid(const std::vector<std::string>& problems, const std::string& what) {
  if (problems.empty()) return;
  std::string msg = what + ":";
  for (const auto& p : problems) msg += " " + p + ";";
  msg.pop_back();
  throw Error(msg);
}

// j-th of n equal steps from a to b, with both ends exact
double lin(double a, double b, int j, int n) {
  if (j == 0) return a;
  if (j == n) return b;
  return a + (b - a) * static_cast<double>(j) / static_cast<double>(n);
}

int divisions(double length, double panel_size) {
  return std::max(1, static_cast<int>(std::ceil(length / panel_size - 1e-9)));
}

// cos and sin of k pi / (2 n), k = 0..n, exact at both ends and mirror-exact about 45 deg
std::vector<std::array<double, 2>> quarterCircle(int n) {
  std::vector<double> c(n + 1);
  for (int k = 0; k < n; ++k) c[k] = std::cos(0.5 * kPi * k / n);
  c[n] = 0.0;
  std::vector<std::array<double, 2>> cs(n + 1);
  for (int k = 0; k <= n; ++k) cs[k] = {c[k], c[n - k]};
  return cs;
}

// a quad whose coincident neighbouring vertices collapse: a triangle repeats its last vertex;
// nothing when fewer than three distinct vertices remain
std::optional<Quad> collapsed(const Quad& q) {
  std::vector<Vec3> v;
  for (int i = 0; i < 4; ++i) {
    if (!v.empty() && v.back() == q[i]) continue;
    v.push_back(q[i]);
  }
  while (v.size() > 1 && v.back() == v.front()) v.pop_back();
  if (v.size() < 3) return std::nullopt;
  if (v.size() == 3) return Quad{v[0], v[1], v[2], v[2]};
  return Quad{v[0], v[1], v[2], v[3]};
}

Quad reversed(const Quad& q) {
  if (q[3] == q[2]) return {q[0], q[2], q[1], q[1]};
  return {q[0], q[3], q[2], q[1]};
}

// mirror image in y = 0 (flip_y) or x = 0, orientation restored
Quad mirrored(const Quad& q, bool flip_y) {
  Quad m = q;
  for (Vec3& v : m) {
    if (flip_y) v.y() = -v.y();
    else v.x() = -v.x();
  }
  return reversed(m);
}

// the whole surface from its quadrant x >= 0, y >= 0
std::vector<Quad> fromQuadrant(const std::vector<Quad>& quadrant) {
  std::vector<Quad> all;
  all.reserve(4 * quadrant.size());
  for (const Quad& q : quadrant) all.push_back(q);
  for (const Quad& q : quadrant) all.push_back(mirrored(q, true));
  const std::size_t half = all.size();
  for (std::size_t i = 0; i < half; ++i) all.push_back(mirrored(all[i], false));
  return all;
}

// quads over a parametric patch point(s, t), s and t in [0, 1]; the outward normal is
// d point / ds x d point / dt
void addPatch(std::vector<Quad>& out, int ns, int nt, const std::function<Vec3(int, int)>& point) {
  for (int i = 0; i < ns; ++i) {
    for (int j = 0; j < nt; ++j) {
      const auto q = collapsed({point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)});
      if (q) out.push_back(*q);
    }
  }
}

// quadrant of the surface of revolution of a profile running from the bottom of the axis to its
// top, stretched by (sx, sy) across
std::vector<Quad> revolvedQuadrant(const std::vector<ProfilePoint>& profile, int n_quarter, double sx, double sy) {
  const auto cs = quarterCircle(n_quarter);
  std::vector<Quad> out;
  // along the circle first, then up the profile: d/dphi x d/dprofile points out of the body
  addPatch(out, n_quarter, static_cast<int>(profile.size()) - 1, [&](int k, int i) {
    const auto& [r, z] = profile[i];
    return Vec3(sx * r * cs[k][0], sy * r * cs[k][1], z);
  });
  return out;
}

// a polyline (r, z) subdivided into pieces of about panel_size, corners kept exactly
std::vector<ProfilePoint> subdivided(const std::vector<ProfilePoint>& corners, double panel_size) {
  std::vector<ProfilePoint> out{corners.front()};
  for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
    const auto& a = corners[c];
    const auto& b = corners[c + 1];
    const int n = divisions(std::hypot(b[0] - a[0], b[1] - a[1]), panel_size);
    for (int j = 1; j <= n; ++j) out.push_back({lin(a[0], b[0], j, n), lin(a[1], b[1], j, n)});
  }
  return out;
}

TriMesh surfaceOf(const std::vector<Quad>& quads, double weld_tol) {
  TriMesh mesh;
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const int i = static_cast<int>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), {a, b, c});
    mesh.triangles.push_back({i, i + 1, i + 2});
  };
  for (const Quad& q : quads) {
    add(q[0], q[1], q[2]);
    if (q[3] != q[2]) add(q[0], q[2], q[3]);
  }
  weldVertices(mesh, weld_tol);
  return mesh;
}

// the panels of the quads below the waterline (the waterline is a grid line of every hull)
PanelMesh immersedOf(const std::vector<Quad>& quads, const std::string& name) {
  std::vector<Quad> wet;
  for (const Quad& q : quads) {
    if (std::max({q[0].z(), q[1].z(), q[2].z(), q[3].z()}) <= 0.0) wet.push_back(q);
  }
  return panelsFromQuads(wet, name);
}

Hull hullOf(const std::vector<Quad>& quadrant, const std::string& name, double size) {
  const auto all = fromQuadrant(quadrant);
  return {surfaceOf(all, 1e-9 * size), immersedOf(all, name)};
}

// displaced volume of quads (their triangles) closed by z = 0 and the symmetry planes:
// V = sum over triangles of z_mean (A n)_z, the divergence theorem with the field (0, 0, z)
double wetVolume(const std::vector<Quad>& quads) {
  double v = 0.0;
  auto tri = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    v += 0.5 * (b - a).cross(c - a).z() * (a.z() + b.z() + c.z()) / 3.0;
  };
  for (const Quad& q : quads) {
    if (std::max({q[0].z(), q[1].z(), q[2].z(), q[3].z()}) > 0.0) continue;
    tri(q[0], q[1], q[2]);
    if (q[3] != q[2]) tri(q[0], q[2], q[3]);
  }
  return v;
}

// quadrant of an ellipsoid (a sphere when the semi-axes are equal): latitude-longitude grid
// about z with a latitude line on the waterline
std::vector<Quad> ellipsoidQuadrant(const Vec3& s, double zc, double h) {
  const double c = s.z();
  std::vector<ProfilePoint> profile;
  const double meridian = std::max({s.x(), s.y(), c});
  auto arc = [&](double t0, double t1, bool last_on_waterline) {
    const int n = divisions(meridian * (t1 - t0), h);
    for (int j = profile.empty() ? 0 : 1; j <= n; ++j) {
      const double t = lin(t0, t1, j, n);
      profile.push_back({std::sin(t), zc - c * std::cos(t)});
    }
    // unit radius sqrt(1 - (zc/c)^2) and z exactly 0 on the waterline
    if (last_on_waterline) profile.back() = {std::sqrt(1.0 - (zc / c) * (zc / c)), 0.0};
  };
  if (zc > -c) {
    const double tw = std::acos(zc / c);
    arc(0.0, tw, true);
    arc(tw, kPi, false);
  } else {
    arc(0.0, kPi, false);
  }
  profile.front() = {0.0, zc - c};
  profile.back() = {0.0, zc + c};
  return revolvedQuadrant(profile, divisions(0.5 * kPi * std::max(s.x(), s.y()), h), s.x(), s.y());
}

struct Monohull {
  double half_length, half_beam, draft, top, p, q;
  double halfBreadth(double x, double z) const {
    const double wl = 1.0 - std::pow(std::abs(x / half_length), p);
    const double sec = z >= 0.0 ? 1.0 : 1.0 - std::pow(std::abs(z / draft), q);
    return half_beam * wl * sec;
  }
};

// z of the rows below water, keel to waterline: equal steps of girth along the midship section,
// so that the flat of the bottom and the bilge get as many rows as their length needs (the
// sections are scaled copies of the midship one, so the rows suit every station)
std::vector<double> wetRows(const Monohull& m, double h) {
  constexpr int kSamples = 4000;
  std::vector<double> girth(kSamples + 1, 0.0);
  auto z = [&](int i) { return lin(-m.draft, 0.0, i, kSamples); };
  for (int i = 1; i <= kSamples; ++i)
    girth[i] = girth[i - 1] + std::hypot(m.halfBreadth(0.0, z(i)) - m.halfBreadth(0.0, z(i - 1)), z(i) - z(i - 1));
  const int n = divisions(girth.back(), h);
  std::vector<double> rows{-m.draft};
  for (int j = 1; j < n; ++j) {
    const double target = girth.back() * j / n;
    const auto i = std::lower_bound(girth.begin(), girth.end(), target) - girth.begin();
    const double f = (target - girth[i - 1]) / (girth[i] - girth[i - 1]);
    rows.push_back(z(static_cast<int>(i) - 1) + f * (z(static_cast<int>(i)) - z(static_cast<int>(i) - 1)));
  }
  rows.push_back(0.0);
  return rows;
}

// quadrant x >= 0 of one side y >= 0 of a monohull: side surface and deck
std::vector<Quad> monohullQuadrant(const Monohull& m, double h) {
  const int nx = divisions(m.half_length, h);
  const std::vector<double> wet = wetRows(m, h);
  const int nz_wet = static_cast<int>(wet.size()) - 1;
  const int nz_dry = divisions(m.top, h);
  const int ny = divisions(m.half_beam, h);
  auto zAt = [&](int j) { return j <= nz_wet ? wet[j] : lin(0.0, m.top, j - nz_wet, nz_dry); };
  std::vector<Quad> out;
  // side: d/dz x d/dx points to +y
  addPatch(out, nz_wet + nz_dry, nx, [&](int j, int i) {
    const double x = lin(0.0, m.half_length, i, nx);
    const double z = zAt(j);
    return Vec3(x, m.halfBreadth(x, z), z);
  });
  // a side quad pinched at the keel-stem corner has three vertices on the centreline: two
  // triangles split through the fourth, or a triangle would lie flat on its mirror image
  std::vector<Quad> side;
  for (const Quad& q : out) {
    int on = 0, off = 0;
    for (int k = 0; k < 4; ++k) {
      if (q[k].y() == 0.0) ++on;
      else off = k;
    }
    if (q[3] == q[2] || on != 3) {
      side.push_back(q);
      continue;
    }
    side.push_back({q[off], q[(off + 1) % 4], q[(off + 2) % 4], q[(off + 2) % 4]});
    side.push_back({q[(off + 2) % 4], q[(off + 3) % 4], q[off], q[off]});
  }
  out = side;
  // deck: d/dx x d/dy points to +z
  addPatch(out, nx, ny, [&](int i, int k) {
    const double x = lin(0.0, m.half_length, i, nx);
    return Vec3(x, lin(0.0, m.halfBreadth(x, 0.0), k, ny), m.top);
  });
  return out;
}

// the monohull with both exponents scaled by one factor t so that the discretised hull
// displaces Cb L B T exactly; the nominal split gives the fullnesses Cb^0.6 (waterline) and
// Cb^0.4 (sections)
Monohull tunedMonohull(const MonohullDef& d) {
  const double xm = std::pow(d.block_coefficient, 0.6), zm = std::pow(d.block_coefficient, 0.4);
  const double p0 = xm / (1.0 - xm), q0 = zm / (1.0 - zm);
  Monohull m{0.5 * d.length, 0.5 * d.beam, d.draft, d.depth - d.draft, p0, q0};
  const double target = d.block_coefficient * d.length * d.beam * d.draft;
  // the volume grows with t (fuller waterlines and sections); bisection on log t
  double lo = std::log(0.2), hi = std::log(100.0);
  auto volume = [&](double log_t) {
    m.p = p0 * std::exp(log_t);
    m.q = q0 * std::exp(log_t);
    return 4.0 * wetVolume(monohullQuadrant(m, d.panel_size));
  };
  if (volume(hi) < target || volume(lo) > target)
    throw Error("monohull: block_coefficient " + std::to_string(d.block_coefficient) +
                " cannot be met at panel_size " + std::to_string(d.panel_size) + " m; use smaller panels");
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (volume(mid) < target ? lo : hi) = mid;
  }
  volume(0.5 * (lo + hi));
  return m;
}

void checkMonohull(const MonohullDef& d, std::vector<std::string>& p, const std::string& prefix) {
  if (!positive(d.length)) p.push_back(prefix + "length: must be > 0 m");
  if (!positive(d.beam)) p.push_back(prefix + "beam: must be > 0 m");
  if (!positive(d.draft)) p.push_back(prefix + "draft: must be > 0 m");
  if (!(std::isfinite(d.depth) && d.depth > d.draft)) p.push_back(prefix + "depth: must be > draft");
  if (!(d.block_coefficient >= 0.35 && d.block_coefficient <= 0.95))
    p.push_back(prefix + "block_coefficient: must lie in [0.35, 0.95]");
  if (!positive(d.panel_size)) p.push_back(prefix + "panel_size: must be > 0 m");
}

}  // namespace

std::vector<std::string> SphereDef::validate() const {
  std::vector<std::string> p;
  if (!positive(radius)) p.push_back("radius: must be > 0 m");
  if (!(std::isfinite(centre_z) && centre_z < radius)) p.push_back("centre_z: must be < radius (the sphere must be wet)");
  if (!positive(panel_size)) p.push_back("panel_size: must be > 0 m");
  return p;
}

std::vector<std::string> EllipsoidDef::validate() const {
  std::vector<std::string> p;
  if (!(positive(semi_axes.x()) && positive(semi_axes.y()) && positive(semi_axes.z())))
    p.push_back("semi_axes: each must be > 0 m");
  if (!(std::isfinite(centre_z) && centre_z < semi_axes.z()))
    p.push_back("centre_z: must be < semi_axes z (the ellipsoid must be wet)");
  if (!positive(panel_size)) p.push_back("panel_size: must be > 0 m");
  return p;
}

std::vector<std::string> BoxBargeDef::validate() const {
  std::vector<std::string> p;
  if (!positive(length)) p.push_back("length: must be > 0 m");
  if (!positive(beam)) p.push_back("beam: must be > 0 m");
  if (!positive(draft)) p.push_back("draft: must be > 0 m");
  if (!(std::isfinite(depth) && depth > draft)) p.push_back("depth: must be > draft");
  if (!positive(panel_size)) p.push_back("panel_size: must be > 0 m");
  return p;
}

std::vector<std::string> MonohullDef::validate() const {
  std::vector<std::string> p;
  checkMonohull(*this, p, "");
  return p;
}

std::vector<std::string> CatamaranDef::validate() const {
  std::vector<std::string> p;
  checkMonohull(demihull, p, "demihull.");
  if (!(std::isfinite(spacing) && spacing > demihull.beam)) p.push_back("spacing: must be > demihull.beam");
  if (!positive(deck_thickness)) p.push_back("deck_thickness: must be > 0 m");
  return p;
}

std::vector<std::string> SparDef::validate() const {
  std::vector<std::string> p;
  if (!positive(diameter)) p.push_back("diameter: must be > 0 m");
  if (!positive(draft)) p.push_back("draft: must be > 0 m");
  if (!positive(freeboard)) p.push_back("freeboard: must be > 0 m");
  if (!(std::isfinite(top_diameter) && top_diameter >= 0.0)) p.push_back("top_diameter: must be >= 0 m");
  if (!(std::isfinite(plate_diameter) && (plate_diameter == 0.0 || plate_diameter > diameter)))
    p.push_back("plate_diameter: must be 0 (none) or > diameter");
  if (plate_diameter > 0.0 && !(plate_thickness > 0.0 && plate_thickness < draft))
    p.push_back("plate_thickness: must be > 0 m and < draft");
  if (!positive(panel_size)) p.push_back("panel_size: must be > 0 m");
  return p;
}

Hull makeSphereHull(const SphereDef& def, const std::string& name) {
  throwIfInvalid(def.validate(), "sphere");
  const Vec3 s = Vec3::Constant(def.radius);
  return hullOf(ellipsoidQuadrant(s, def.centre_z, def.panel_size), name, def.radius);
}

Hull makeEllipsoidHull(const EllipsoidDef& def, const std::string& name) {
  throwIfInvalid(def.validate(), "ellipsoid");
  return hullOf(ellipsoidQuadrant(def.semi_axes, def.centre_z, def.panel_size), name, def.semi_axes.maxCoeff());
}

Hull makeBoxBargeHull(const BoxBargeDef& d, const std::string& name) {
  throwIfInvalid(d.validate(), "box barge");
  const double hl = 0.5 * d.length, hb = 0.5 * d.beam, top = d.depth - d.draft, h = d.panel_size;
  const int nx = divisions(hl, h), ny = divisions(hb, h), nw = divisions(d.draft, h), nd = divisions(top, h);
  auto zAt = [&](int j) { return j <= nw ? lin(-d.draft, 0.0, j, nw) : lin(0.0, top, j - nw, nd); };
  auto x = [&](int i) { return lin(0.0, hl, i, nx); };
  auto y = [&](int k) { return lin(0.0, hb, k, ny); };
  std::vector<Quad> q;
  addPatch(q, ny, nx, [&](int k, int i) { return Vec3(x(i), y(k), -d.draft); });  // bottom, -z
  addPatch(q, nw + nd, nx, [&](int j, int i) { return Vec3(x(i), hb, zAt(j)); });  // side, +y
  addPatch(q, ny, nw + nd, [&](int k, int j) { return Vec3(hl, y(k), zAt(j)); });  // end, +x
  addPatch(q, nx, ny, [&](int i, int k) { return Vec3(x(i), y(k), top); });        // deck, +z
  return hullOf(q, name, std::max(d.length, d.depth));
}

Hull makeMonohullHull(const MonohullDef& def, const std::string& name) {
  throwIfInvalid(def.validate(), "monohull");
  return hullOf(monohullQuadrant(tunedMonohull(def), def.panel_size), name, std::max(def.length, def.depth));
}

Hull makeCatamaranHull(const CatamaranDef& def, const std::string& name) {
  throwIfInvalid(def.validate(), "catamaran");
  const MonohullDef& d = def.demihull;
  const double size = std::max({d.length, def.spacing + d.beam, d.depth});
  // the demihull at y = +spacing/2: both of its sides, x >= 0
  std::vector<Quad> quadrant;
  for (const Quad& q : monohullQuadrant(tunedMonohull(d), d.panel_size)) {
    for (const Quad& side : {q, mirrored(q, true)}) {
      Quad moved = side;
      for (Vec3& v : moved) v.y() += 0.5 * def.spacing;
      quadrant.push_back(moved);
    }
  }
  Hull hull = hullOf(quadrant, name, size);
  // the deck: a closed box resting on the demihulls' decks, its own component of the surface
  const double hl = 0.5 * d.length, hw = 0.5 * (def.spacing + d.beam), z0 = d.depth - d.draft;
  const double z1 = z0 + def.deck_thickness, h = d.panel_size;
  const int nx = divisions(hl, h), ny = divisions(hw, h), nz = divisions(def.deck_thickness, h);
  auto x = [&](int i) { return lin(0.0, hl, i, nx); };
  auto y = [&](int k) { return lin(0.0, hw, k, ny); };
  auto z = [&](int j) { return lin(z0, z1, j, nz); };
  std::vector<Quad> deck;
  addPatch(deck, ny, nx, [&](int k, int i) { return Vec3(x(i), y(k), z0); });
  addPatch(deck, nz, nx, [&](int j, int i) { return Vec3(x(i), hw, z(j)); });
  addPatch(deck, ny, nz, [&](int k, int j) { return Vec3(hl, y(k), z(j)); });
  addPatch(deck, nx, ny, [&](int i, int k) { return Vec3(x(i), y(k), z1); });
  append(hull.surface, surfaceOf(fromQuadrant(deck), 1e-9 * size));
  return hull;
}

Hull makeSparHull(const SparDef& d, const std::string& name) {
  throwIfInvalid(d.validate(), "spar");
  const double r = 0.5 * d.diameter;
  const double r_top = d.top_diameter > 0.0 ? 0.5 * d.top_diameter : r;
  const double r_plate = 0.5 * d.plate_diameter;
  std::vector<ProfilePoint> corners{{0.0, -d.draft}};
  if (d.plate_diameter > 0.0) {
    corners.push_back({r_plate, -d.draft});
    corners.push_back({r_plate, -d.draft + d.plate_thickness});
    corners.push_back({r, -d.draft + d.plate_thickness});
  } else {
    corners.push_back({r, -d.draft});
  }
  corners.insert(corners.end(), {{r, 0.0}, {r_top, d.freeboard}, {0.0, d.freeboard}});
  const double r_max = std::max({r, r_top, r_plate});
  const auto quadrant =
      revolvedQuadrant(subdivided(corners, d.panel_size), divisions(0.5 * kPi * r_max, d.panel_size), 1.0, 1.0);
  return hullOf(quadrant, name, std::max(d.draft + d.freeboard, 2.0 * r_max));
}

}  // namespace moonpool::hydro::bem
