#include "hydro/bem/panel_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <tuple>

#include "engine/error.hpp"

namespace moonpool::hydro::bem {

namespace {

// distinct vertices of a panel in order (3 for a triangle, 4 for a quad)
int vertexCount(const Panel& p) { return p.triangle() ? 3 : 4; }

std::string format(const char* fmt, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

// size of the mesh for tolerances [m]
double meshScale(const PanelMesh& mesh) {
  double s = 0.0;
  for (const Panel& p : mesh.panels) s = std::max(s, p.centroid.cwiseAbs().maxCoeff() + p.radius);
  return std::max(s, 1e-12);
}

// quantised position, so that shared vertices of neighbouring panels compare equal
using Key = std::tuple<long long, long long, long long>;
Key keyOf(const Vec3& p, double quantum) {
  return {std::llround(p.x() / quantum), std::llround(p.y() / quantum), std::llround(p.z() / quantum)};
}

// clip a convex polygon (in the xy plane) by the half-plane left of the directed line a -> b
std::vector<Vec3> clipLeft(const std::vector<Vec3>& poly, const Vec3& a, const Vec3& b) {
  std::vector<Vec3> out;
  const auto side = [&](const Vec3& p) {
    return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
  };
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3& p = poly[i];
    const Vec3& q = poly[(i + 1) % poly.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0.0) out.push_back(p);
    if ((sp >= 0.0) != (sq >= 0.0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

double signedAreaXY(const std::vector<Vec3>& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3& p = poly[i];
    const Vec3& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

// the closed waterline loops of the hull, counter-clockwise seen from above
std::vector<std::vector<Vec3>> waterlineLoops(const PanelMesh& mesh) {
  const double scale = meshScale(mesh);
  const double tol = 1e-7 * scale;
  // waterline edges: both ends at z = 0; oriented as in their panel
  std::map<Key, std::pair<Vec3, Key>> next;  // start key -> (start point, end key)
  std::map<Key, int> use;
  for (const Panel& p : mesh.panels) {
    if (p.lid) continue;
    const int n = vertexCount(p);
    for (int k = 0; k < n; ++k) {
      const Vec3& a = p.vertices[k];
      const Vec3& b = p.vertices[(k + 1) % n];
      if (std::abs(a.z()) > tol || std::abs(b.z()) > tol || (a - b).norm() <= tol) continue;
      const Key ka = keyOf(a, tol * 10), kb = keyOf(b, tol * 10);
      next[ka] = {a, kb};
      ++use[ka];
    }
  }
  std::vector<std::vector<Vec3>> loops;
  while (!next.empty()) {
    std::vector<Vec3> loop;
    const Key start = next.begin()->first;
    Key cur = start;
    while (true) {
      const auto it = next.find(cur);
      if (it == next.end()) {
        throw Error("addLid: the waterline is not closed (a hull edge at z = 0 has no continuation)");
      }
      loop.push_back(it->second.first);
      const Key nk = it->second.second;
      next.erase(it);
      if (nk == start) break;
      cur = nk;
    }
    if (loop.size() >= 3) {
      // edges run counter-clockwise seen from the fluid outside the hull; seen from above the
      // loop of a body below z = 0 is then clockwise: make every loop counter-clockwise
      if (signedAreaXY(loop) < 0.0) std::reverse(loop.begin(), loop.end());
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

// every turn of a counter-clockwise loop goes left (collinear points allowed)
bool convex(const std::vector<Vec3>& loop, double tol) {
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3& a = loop[i];
    const Vec3& b = loop[(i + 1) % loop.size()];
    const Vec3& c = loop[(i + 2) % loop.size()];
    const double cross = (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
    if (cross < -tol) return false;
  }
  return true;
}

// 3-point (edge-midpoint) rule per triangle of the fan: exact for quadratics over flat panels
template <class F>
double integrateQuadratic(const Panel& p, F f) {
  double sum = 0.0;
  const int n = vertexCount(p);
  for (int k = 1; k + 1 < n; ++k) {
    const Vec3& a = p.vertices[0];
    const Vec3& b = p.vertices[k];
    const Vec3& c = p.vertices[k + 1];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    sum += area / 3.0 * (f(0.5 * (a + b)) + f(0.5 * (b + c)) + f(0.5 * (c + a)));
  }
  return sum;
}

}  // namespace

int PanelMesh::lidCount() const {
  return static_cast<int>(std::count_if(panels.begin(), panels.end(), [](const Panel& p) { return p.lid; }));
}

Panel makePanel(const std::array<Vec3, 4>& vertices, bool lid) {
  Panel p;
  p.vertices = vertices;
  p.lid = lid;
  // area vector and area-weighted centroid of the fan of triangles from vertex 0
  const int n = p.triangle() ? 3 : 4;
  Vec3 area_vec = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  double tri_area_sum = 0.0;
  for (int k = 1; k + 1 < n; ++k) {
    const Vec3 tri = 0.5 * (vertices[k] - vertices[0]).cross(vertices[k + 1] - vertices[0]);
    area_vec += tri;
    tri_area_sum += tri.norm();
    moment += tri.norm() * (vertices[0] + vertices[k] + vertices[k + 1]) / 3.0;
  }
  p.area = area_vec.norm();
  p.normal = p.area > 0.0 ? Vec3(area_vec / p.area) : Vec3::UnitZ();
  p.centroid = tri_area_sum > 0.0 ? Vec3(moment / tri_area_sum)
                                  : Vec3((vertices[0] + vertices[1] + vertices[2]) / 3.0);
  for (int k = 0; k < n; ++k) p.radius = std::max(p.radius, (vertices[k] - p.centroid).norm());
  return p;
}

PanelMesh immersedPanels(const TriMesh& mesh, const std::string& name) {
  PanelMesh out;
  out.name = name;
  for (const auto& t : mesh.triangles) {
    // clip the triangle by z <= 0 (Sutherland-Hodgman against one plane)
    std::vector<Vec3> poly;
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = mesh.vertices[t[k]];
      const Vec3& b = mesh.vertices[t[(k + 1) % 3]];
      if (a.z() <= 0.0) poly.push_back(a);
      if ((a.z() <= 0.0) != (b.z() <= 0.0)) {
        Vec3 c = a + (b - a) * (a.z() / (a.z() - b.z()));
        c.z() = 0.0;
        poly.push_back(c);
      }
    }
    if (poly.size() < 3) continue;
    std::array<Vec3, 4> v{poly[0], poly[1], poly[2], poly[2]};
    if (poly.size() == 4) v[3] = poly[3];
    const Panel p = makePanel(v);
    if (p.area > 1e-14 * std::max(1.0, p.radius * p.radius)) out.panels.push_back(p);
  }
  return out;
}

PanelMesh panelsFromQuads(const std::vector<std::array<Vec3, 4>>& quads, const std::string& name) {
  PanelMesh out;
  out.name = name;
  for (const auto& q : quads) {
    const Panel p = makePanel(q);
    if (p.area > 0.0) out.panels.push_back(p);
  }
  return out;
}

void addLid(PanelMesh& mesh, double panel_size) {
  if (!(panel_size > 0.0)) throw Error("addLid: panel_size must be > 0");
  if (mesh.lidCount() > 0) throw Error("addLid: " + mesh.name + " already has a lid");
  const double z_lid = -kLidDepthFraction * panel_size;
  const std::vector<std::vector<Vec3>> loops = waterlineLoops(mesh);
  if (loops.empty()) throw Error("addLid: " + mesh.name + " has no waterline (it does not pierce z = 0)");
  // a lid with the hull's symmetry: built on the positive side of each symmetry plane and
  // mirrored, so that the solver can keep exploiting the planes
  PanelMesh hull;
  hull.panels = mesh.panels;
  const Symmetry sym = detectSymmetry(hull, 1e-6 * meshScale(mesh));
  std::vector<Panel> lid;
  for (const std::vector<Vec3>& loop : loops) {
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Vec3& p : loop) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    const double size = (hi - lo).maxCoeff();
    if (!convex(loop, 1e-9 * size * size)) {
      throw Error("addLid: a waterline loop of " + mesh.name +
                  " is not convex; the lid generator handles convex waterlines (one per hull) only");
    }
    // the fundamental part of the plane: the loop clipped by x >= 0 and/or y >= 0
    std::vector<Vec3> region = loop;
    if (sym.yz) {
      region = clipLeft(region, Vec3(0, 1, 0), Vec3(0, 0, 0));
      lo.x() = std::max(lo.x(), 0.0);
    }
    if (sym.xz && region.size() >= 3) {
      region = clipLeft(region, Vec3(0, 0, 0), Vec3(1, 0, 0));
      lo.y() = std::max(lo.y(), 0.0);
    }
    if (region.size() < 3 || signedAreaXY(region) <= 0.0) continue;
    // a grid of cells of about panel_size over the region's bounding box, each cell clipped by
    // the (convex) region
    const int nx = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / panel_size - 1e-9)));
    const int ny = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / panel_size - 1e-9)));
    const double hx = (hi.x() - lo.x()) / nx, hy = (hi.y() - lo.y()) / ny;
    for (int ix = 0; ix < nx; ++ix) {
      for (int iy = 0; iy < ny; ++iy) {
        const double x0 = lo.x() + ix * hx, y0 = lo.y() + iy * hy;
        std::vector<Vec3> cell{Vec3(x0, y0, 0), Vec3(x0 + hx, y0, 0), Vec3(x0 + hx, y0 + hy, 0),
                               Vec3(x0, y0 + hy, 0)};
        for (std::size_t e = 0; e < region.size() && cell.size() >= 3; ++e)
          cell = clipLeft(cell, region[e], region[(e + 1) % region.size()]);
        if (cell.size() < 3 || signedAreaXY(cell) < 1e-6 * hx * hy) continue;
        // split the convex piece into quads and at most one triangle, fanned from vertex 0;
        // lid normals point down: clockwise seen from above
        for (auto& p : cell) p.z() = z_lid;
        std::size_t k = 1;
        while (k + 1 < cell.size()) {
          std::array<Vec3, 4> w;
          if (k + 2 < cell.size()) {
            w = {cell[0], cell[k + 2], cell[k + 1], cell[k]};
            k += 2;
          } else {
            w = {cell[0], cell[k + 1], cell[k], cell[k]};
            k += 1;
          }
          const Panel p = makePanel(w, true);
          if (p.area > 1e-9 * hx * hy) lid.push_back(p);
        }
      }
    }
  }
  // mirror images (a mirror reverses the orientation: reverse the vertex order back)
  const auto mirrored = [](const Panel& p, const Vec3& m) {
    std::array<Vec3, 4> v;
    if (p.triangle()) {
      v = {p.vertices[0].cwiseProduct(m), p.vertices[2].cwiseProduct(m), p.vertices[1].cwiseProduct(m),
           p.vertices[1].cwiseProduct(m)};
    } else {
      v = {p.vertices[0].cwiseProduct(m), p.vertices[3].cwiseProduct(m), p.vertices[2].cwiseProduct(m),
           p.vertices[1].cwiseProduct(m)};
    }
    return makePanel(v, true);
  };
  const std::size_t base = lid.size();
  if (sym.xz)
    for (std::size_t i = 0; i < base; ++i) lid.push_back(mirrored(lid[i], Vec3(1, -1, 1)));
  const std::size_t half = lid.size();
  if (sym.yz)
    for (std::size_t i = 0; i < half; ++i) lid.push_back(mirrored(lid[i], Vec3(-1, 1, 1)));
  mesh.panels.insert(mesh.panels.end(), lid.begin(), lid.end());
}

Symmetry detectSymmetry(const PanelMesh& mesh, double tol) {
  Symmetry s;
  if (mesh.panels.empty()) return s;
  // panels sorted by centroid x, for range look-ups
  std::vector<int> order(mesh.panels.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return mesh.panels[a].centroid.x() < mesh.panels[b].centroid.x(); });
  const auto has = [&](const Vec3& c, double area, bool lid) {
    auto lo = std::lower_bound(order.begin(), order.end(), c.x() - tol,
                               [&](int i, double x) { return mesh.panels[i].centroid.x() < x; });
    for (; lo != order.end() && mesh.panels[*lo].centroid.x() <= c.x() + tol; ++lo) {
      const Panel& q = mesh.panels[*lo];
      if ((q.centroid - c).norm() <= tol && std::abs(q.area - area) <= tol * (1.0 + q.radius) && q.lid == lid)
        return true;
    }
    return false;
  };
  const auto mirrored = [&](const Vec3& m) {
    for (const Panel& p : mesh.panels) {
      if (!has(p.centroid.cwiseProduct(m), p.area, p.lid)) return false;
    }
    return true;
  };
  s.xz = mirrored(Vec3(1, -1, 1));
  s.yz = mirrored(Vec3(-1, 1, 1));
  return s;
}

PanelMesh fundamentalPart(const PanelMesh& mesh, Symmetry symmetry) {
  PanelMesh out;
  out.name = mesh.name;
  for (const Panel& p : mesh.panels) {
    if (symmetry.xz && p.centroid.y() < 0.0) continue;
    if (symmetry.yz && p.centroid.x() < 0.0) continue;
    out.panels.push_back(p);
  }
  return out;
}

MeshReport checkMesh(const PanelMesh& mesh, double omega_max, double g) {
  MeshReport r;
  if (mesh.hullCount() == 0) {
    r.errors.push_back(mesh.name + ": the mesh has no hull panels");
    return r;
  }
  const double scale = meshScale(mesh);
  const double tol = 1e-7 * scale;
  // edges used once are open, except along the waterline (closed by the free surface)
  std::map<std::pair<Key, Key>, int> edges;
  int above = 0;
  for (const Panel& p : mesh.panels) {
    if (p.lid) continue;
    r.volume += p.centroid.z() * p.normal.z() * p.area;
    r.max_panel_radius = std::max(r.max_panel_radius, p.radius);
    if (p.centroid.z() > tol) ++above;
    const int n = vertexCount(p);
    for (int k = 0; k < n; ++k) {
      const Vec3& a = p.vertices[k];
      const Vec3& b = p.vertices[(k + 1) % n];
      if ((a - b).norm() <= tol) continue;
      if (std::abs(a.z()) <= tol && std::abs(b.z()) <= tol) continue;
      Key ka = keyOf(a, tol * 10), kb = keyOf(b, tol * 10);
      if (kb < ka) std::swap(ka, kb);
      ++edges[{ka, kb}];
    }
  }
  int open = 0, non_manifold = 0;
  for (const auto& [e, count] : edges) {
    if (count == 1) ++open;
    if (count > 2) ++non_manifold;
  }
  // the waterline edges must form closed loops (the free surface closes them)
  try {
    waterlineLoops(mesh);
  } catch (const Error& e) {
    r.errors.push_back(mesh.name + ": " + std::string(e.what()).substr(std::string("addLid: ").size()));
  }
  if (above > 0) r.errors.push_back(mesh.name + ": " + std::to_string(above) + " hull panels lie above z = 0 (clip the mesh at the waterline)");
  if (open > 0) r.errors.push_back(mesh.name + ": not watertight below the waterline (" + std::to_string(open) + " open edges)");
  if (non_manifold > 0) r.errors.push_back(mesh.name + ": " + std::to_string(non_manifold) + " edges shared by more than two panels");
  if (r.volume <= 0.0) r.errors.push_back(mesh.name + ": normals point into the body (displaced volume " + format("%.6g", r.volume) + " m^3 <= 0)");
  if (omega_max > 0.0) {
    const double lambda = 2.0 * M_PI * g / (omega_max * omega_max);
    if (r.max_panel_radius > lambda / 8.0) {
      r.warnings.push_back(mesh.name + ": largest panel radius " + format("%.3g", r.max_panel_radius) +
                           " m exceeds an eighth of the shortest wavelength (" + format("%.3g", lambda) +
                           " m): results at the highest frequencies will be inaccurate");
    }
  }
  return r;
}

PanelHydrostatics panelHydrostatics(const PanelMesh& mesh) {
  PanelHydrostatics h;
  Vec3 moment = Vec3::Zero();
  for (const Panel& p : mesh.panels) {
    if (p.lid) continue;
    const Vec3& n = p.normal;
    // divergence theorem with outward normals; the waterplane closes the surface at z = 0,
    // where every integrand below vanishes (z = 0 or n_x = n_y = 0)
    h.volume += p.centroid.z() * n.z() * p.area;
    moment.x() += integrateQuadratic(p, [](const Vec3& x) { return 0.5 * x.x() * x.x(); }) * n.x();
    moment.y() += integrateQuadratic(p, [](const Vec3& x) { return 0.5 * x.y() * x.y(); }) * n.y();
    moment.z() += integrateQuadratic(p, [](const Vec3& x) { return 0.5 * x.z() * x.z(); }) * n.z();
    // waterplane integrals: int_W f dA = -int_S f n_z dS
    h.waterplane_area -= n.z() * p.area;
    h.waterplane_x -= n.z() * p.area * p.centroid.x();
    h.waterplane_y -= n.z() * p.area * p.centroid.y();
    h.waterplane_xx -= n.z() * integrateQuadratic(p, [](const Vec3& x) { return x.x() * x.x(); });
    h.waterplane_yy -= n.z() * integrateQuadratic(p, [](const Vec3& x) { return x.y() * x.y(); });
    h.waterplane_xy -= n.z() * integrateQuadratic(p, [](const Vec3& x) { return x.x() * x.y(); });
  }
  if (h.volume > 0.0) h.p_B = moment / h.volume;
  return h;
}

void addDampingLid(PanelMesh& mesh, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double panel_size,
                   double epsilon) {
  if (!(panel_size > 0.0)) throw Error("addDampingLid: panel_size must be > 0");
  if (!(hi.x() > lo.x() && hi.y() > lo.y())) throw Error("addDampingLid: the rectangle is empty (need max > min)");
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon)) throw Error("addDampingLid: epsilon must be >= 0");
  const double z = -kLidDepthFraction * panel_size;
  // an even number of cells each way: a rectangle centred on a symmetry plane then has no
  // panel on it, so the solver keeps the plane
  const auto cells = [&](double length) { return 2 * std::max(1, static_cast<int>(std::ceil(length / (2 * panel_size) - 1e-9))); };
  const int nx = cells(hi.x() - lo.x()), ny = cells(hi.y() - lo.y());
  const double hx = (hi.x() - lo.x()) / nx, hy = (hi.y() - lo.y()) / ny;
  for (int ix = 0; ix < nx; ++ix) {
    for (int iy = 0; iy < ny; ++iy) {
      const double x0 = lo.x() + ix * hx, y0 = lo.y() + iy * hy;
      // normals down: clockwise seen from above
      Panel p = makePanel({Vec3(x0, y0, z), Vec3(x0, y0 + hy, z), Vec3(x0 + hx, y0 + hy, z), Vec3(x0 + hx, y0, z)}, true);
      p.free_surface = true;
      p.epsilon = epsilon;
      mesh.panels.push_back(p);
    }
  }
}

double resolvedOmega(double max_panel_radius, double g) {
  return std::sqrt(2.0 * M_PI * g / (8.0 * max_panel_radius));
}

double meanPanelSize(const PanelMesh& mesh) {
  double area = 0.0;
  for (const Panel& p : mesh.panels) area += p.area;
  return std::sqrt(area / static_cast<double>(mesh.panels.size()));
}

}  // namespace moonpool::hydro::bem
