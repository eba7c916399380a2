#include "render/shapes.hpp"

#include <algorithm>
#include <cmath>

#include "engine/error.hpp"
#include "engine/mesh_io.hpp"
#include "hydro/bem/hull_generators.hpp"

namespace moonpool::render {

namespace {

// a rotation taking the local z axis to the unit vector d
Mat3 zTo(const Vec3& d) { return Quat::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix(); }

// a closed cylinder from a to b
TriMesh cylinderMesh(const Vec3& a, const Vec3& b, double radius, int sides) {
  const Vec3 d = b - a;
  const double length = d.norm();
  if (!(length > 0.0)) return {};
  return transformed(makeCylinder(radius, length, sides, 1), makePose(0.5 * (a + b), zTo(d / length)));
}

}  // namespace

Vec3 craneTip(const CraneLook& c, double slew, double luff) {
  const double b = c.boom_length;
  return c.p_VP + Vec3(b * std::cos(luff) * std::cos(slew), b * std::cos(luff) * std::sin(slew),
                       c.tower_height + b * std::sin(luff));
}

TriMesh beamMesh(const Vec3& a, const Vec3& b, double width) {
  const Vec3 d = b - a;
  const double length = d.norm();
  if (!(length > 0.0)) return {};
  return transformed(makeBox(Vec3(width, width, length)), makePose(0.5 * (a + b), zTo(d / length)));
}

TriMesh craneMesh(const CraneLook& c, double slew, double luff) {
  // proportions of offshore cranes: boom width 4 % of its length, the column wider
  const double boom_w = std::clamp(0.04 * c.boom_length, 0.6, 4.0);
  const double column_r = std::clamp(0.03 * std::max(c.boom_length, c.tower_height), 0.8, 6.0);
  const Vec3 foot = c.p_VP + Vec3(0.0, 0.0, c.tower_height);
  const Vec3 tip = craneTip(c, slew, luff);
  const Mat3 R_slew = Eigen::AngleAxisd(slew, Vec3::UnitZ()).toRotationMatrix();
  const double sheave_r = 0.6 * boom_w;

  TriMesh mesh;
  // pedestal column up to the house (at least a stub when the boom foot is on the deck)
  const double column_top = std::max(c.tower_height, 2.0 * column_r);
  append(mesh, cylinderMesh(c.p_VP, c.p_VP + Vec3(0.0, 0.0, column_top), column_r, 16));
  // the slewing house: a box on the column top, turned with the slew, behind the boom foot
  const Vec3 house_size(3.0 * column_r, 2.2 * column_r, 1.6 * column_r);
  append(mesh, transformed(makeBox(house_size),
                           makePose(c.p_VP + Vec3(0.0, 0.0, column_top) + R_slew * Vec3(-0.6 * column_r, 0.0, 0.5 * house_size.z()),
                                    R_slew)));
  // the boom, stopping short of the sheave's centre by its radius
  const Vec3 along = (tip - foot).normalized();
  append(mesh, beamMesh(foot, tip - sheave_r * along, boom_w));
  // the sheave at the tip: a disk whose axis is the vessel-frame horizontal across the boom
  const Vec3 across = R_slew * Vec3::UnitY();
  append(mesh, cylinderMesh(tip - 0.3 * boom_w * across, tip + 0.3 * boom_w * across, sheave_r, 20));
  return mesh;
}

std::vector<std::string> VisualDef::validate() const {
  std::vector<std::string> out;
  if (!(draft >= 0.0)) out.push_back("draft: must be >= 0 [m]");
  if (!(block_coefficient >= 0.35 && block_coefficient <= 0.95)) out.push_back("block_coefficient: must be in [0.35, 0.95]");
  if (bays < 0 || bays > 100) out.push_back("bays: must be in 0..100 (0: automatic)");
  if (!(leg_diameter >= 0.0)) out.push_back("leg_diameter: must be >= 0 [m]");
  if (!(brace_diameter >= 0.0)) out.push_back("brace_diameter: must be >= 0 [m]");
  if (kind == Kind::mesh && file.empty()) out.push_back("file: a mesh visual needs a file");
  if (!(scale > 0.0)) out.push_back("scale: must be > 0");
  return out;
}

namespace {

// a jacket filling the box [lo, hi]: legs along the longest axis
TriMesh latticeMesh(const VisualDef& def, const Vec3& lo, const Vec3& hi) {
  const Vec3 size = hi - lo;
  int axis = 0;
  size.maxCoeff(&axis);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // the cross-section's axes
  const double narrow = std::min(size[u], size[v]);
  const double leg_d = def.leg_diameter > 0.0 ? def.leg_diameter : 0.08 * narrow;
  const double brace_d = def.brace_diameter > 0.0 ? def.brace_diameter : 0.5 * leg_d;
  const int bays = def.bays > 0 ? def.bays : std::max(1, static_cast<int>(std::lround(size[axis] / narrow)));
  // corner k of the cross-section at station s (0..1 along the axis), the legs inset by their
  // radius; braces (inset > 0) stop short of the ends by their radius so nothing leaves the box
  const auto corner = [&](int k, double s, double inset = 0.0) {
    Vec3 p = lo;
    p[axis] = lo[axis] + inset + s * (size[axis] - 2.0 * inset);
    p[u] = (k == 1 || k == 2) ? hi[u] - 0.5 * leg_d : lo[u] + 0.5 * leg_d;
    p[v] = (k >= 2) ? hi[v] - 0.5 * leg_d : lo[v] + 0.5 * leg_d;
    return p;
  };
  TriMesh mesh;
  for (int k = 0; k < 4; ++k) append(mesh, cylinderMesh(corner(k, 0.0), corner(k, 1.0), 0.5 * leg_d, 12));
  for (int b = 0; b <= bays; ++b) {
    const double s = static_cast<double>(b) / bays;
    for (int k = 0; k < 4; ++k)
      append(mesh, cylinderMesh(corner(k, s, 0.5 * brace_d), corner((k + 1) % 4, s, 0.5 * brace_d), 0.5 * brace_d, 8));
  }
  for (int b = 0; b < bays; ++b) {
    const double s0 = static_cast<double>(b) / bays, s1 = static_cast<double>(b + 1) / bays;
    for (int k = 0; k < 4; ++k) {
      const int n = (k + 1) % 4;
      const double r = 0.5 * brace_d;
      append(mesh, cylinderMesh(corner(k, s0, r), corner(n, s1, r), r, 8));
      append(mesh, cylinderMesh(corner(n, s0, r), corner(k, s1, r), r, 8));
    }
  }
  return mesh;
}

}  // namespace

TriMesh visualMesh(const VisualDef& def, const TriMesh& shapes_B) {
  if (def.kind == VisualDef::Kind::mesh) return loadMesh(def.file, def.scale);
  if (shapes_B.vertices.empty()) throw Error("visual: the body has no shapes to fit a generated visual to");
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& p : shapes_B.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (def.kind == VisualDef::Kind::lattice) return latticeMesh(def, lo, hi);
  // ship: the generator's hull has its waterline at z = 0 and its keel at -draft; moved so the
  // keel is on the box bottom, centred on the box
  const Vec3 size = hi - lo;
  hydro::bem::MonohullDef m;
  m.length = size.x();
  m.beam = size.y();
  m.depth = size.z();
  m.draft = def.draft > 0.0 ? std::min(def.draft, 0.95 * size.z()) : 0.6 * size.z();
  m.block_coefficient = def.block_coefficient;
  m.panel_size = std::max(size.x(), size.y()) / 24.0;
  const TriMesh hull = hydro::bem::makeMonohullHull(m, "visual").surface;
  const Vec3 centre = 0.5 * (lo + hi);
  return transformed(hull, makePose(Vec3(centre.x(), centre.y(), lo.z() + m.draft), Mat3::Identity()));
}

}  // namespace moonpool::render
