#include "scenes/couplings.hpp"

#include <string>
#include <utility>
#include <vector>

namespace moonpool::scene {
namespace {

std::string needName(Reader& r, const std::string& what) {
  if (!r.has("name")) r.fail("", "a " + what + " needs a name");
  return r.text("name", "");
}

// a force law: stiffness [N/m] or curve [[x, force], ...], not both
void readLaw(Reader& r, double& stiffness, crane::CurveDef& curve) {
  if (r.has("stiffness") && r.has("curve")) r.fail("curve", "give stiffness or curve, not both");
  stiffness = r.number("stiffness", stiffness);
  for (const auto& row : r.rows("curve", 2)) curve.points.push_back({row[0], row[1]});
  if (const auto p = curve.validate("curve"); !p.empty()) r.fail("curve", p.front().substr(7));
}

crane::DockingConeDef readCone(Reader& c) {
  crane::DockingConeDef d;
  d.name = needName(c, "docking cone");
  d.pin_body = c.text("pin_body", "");
  d.p_AP = c.vec3("pin", d.p_AP);
  d.cone_body = c.text("cone_body", "");
  d.p_BC = c.vec3("bottom", d.p_BC);
  d.axis_B = c.vec3("axis", d.axis_B);
  d.capture_length = c.number("capture_length", d.capture_length);
  d.capture_radius = c.number("capture_radius", d.capture_radius);
  d.mouth_radius = c.number("mouth_radius", d.mouth_radius);
  d.bottom_radius = c.number("bottom_radius", d.bottom_radius);
  readLaw(c, d.stiffness, d.curve);
  d.damping = c.number("damping", d.damping);
  return d;
}

crane::GripperDef readGripper(Reader& g) {
  crane::GripperDef d;
  d.name = needName(g, "gripper");
  d.body_a = g.text("body_a", "");
  d.p_AG = g.vec3("point_a", d.p_AG);
  d.body_b = g.text("body_b", "");
  d.p_BG = g.vec3("point_b", d.p_BG);
  readLaw(g, d.stiffness, d.curve);
  d.damping = g.number("damping", d.damping);
  d.engaged = g.flag("engaged", d.engaged);
  return d;
}

crane::BumperDef readBumper(Reader& b) {
  crane::BumperDef d;
  d.name = needName(b, "bumper");
  d.body_a = b.text("body_a", "");
  const int given = int(b.has("points")) + int(b.has("point_a")) + int(b.has("grid"));
  if (given > 1) b.fail("", "give the contact points as one of points, point_a or grid");
  double area_share = 0.0;
  if (b.has("points")) {
    d.points_A.clear();
    for (const auto& row : b.rows("points", 3)) d.points_A.push_back(Vec3(row[0], row[1], row[2]));
  } else if (b.has("grid")) {
    // a rectangle in a's x-y plane split into nx by ny cells, a point at each cell's centre
    Reader g = b.map("grid");
    const Vec3 centre = g.vec3("center", Vec3::Zero());
    const std::vector<double> size = g.numbers("size"), count = g.numbers("count");
    if (size.size() != 2 || !(size[0] > 0.0 && size[1] > 0.0)) g.fail("size", "expected [lx, ly], both > 0 [m]");
    if (count.size() != 2 || !(count[0] >= 1.0 && count[1] >= 1.0) || count[0] != double(long(count[0])) ||
        count[1] != double(long(count[1])))
      g.fail("count", "expected [nx, ny], whole numbers >= 1");
    g.finish();
    const long nx = long(count[0]), ny = long(count[1]);
    d.points_A.clear();
    for (long i = 0; i < nx; ++i)
      for (long j = 0; j < ny; ++j)
        d.points_A.push_back(centre + Vec3((double(i) + 0.5) / double(nx) - 0.5, (double(j) + 0.5) / double(ny) - 0.5, 0.0)
                                          .cwiseProduct(Vec3(size[0], size[1], 0.0)));
    area_share = size[0] * size[1] / double(nx * ny);
  } else {
    d.points_A = {b.vec3("point_a", Vec3::Zero())};
  }
  d.body_b = b.text("body_b", "");
  d.surface = b.choice("surface", {"plane", "point"}, "plane") == "plane" ? crane::BumperSurface::Plane
                                                                        : crane::BumperSurface::Point;
  d.p_BS = b.vec3("surface_point", d.p_BS);
  d.n_B = b.vec3("normal", d.n_B);
  d.u_B = b.vec3("axis", d.u_B);
  if (b.has("half_lengths")) {
    const std::vector<double> h = b.numbers("half_lengths");
    if (h.size() != 2) b.fail("half_lengths", "expected [along axis, along normal x axis] [m]");
    d.half_length_u = h[0];
    d.half_length_v = h[1];
  }
  d.radius = b.number("radius", d.radius);
  // a soil: stiffness and damping per unit area, shared out over the grid's points
  if (b.has("stiffness_per_area") || b.has("damping_per_area")) {
    if (area_share == 0.0) b.fail(b.has("stiffness_per_area") ? "stiffness_per_area" : "damping_per_area", "needs grid");
    if (b.has("stiffness") || b.has("curve")) b.fail("stiffness_per_area", "give stiffness_per_area or stiffness / curve");
    if (b.has("damping_per_area") && b.has("damping")) b.fail("damping_per_area", "give damping_per_area or damping");
    d.stiffness = b.number("stiffness_per_area", d.stiffness / area_share) * area_share;
    d.damping = b.number("damping_per_area", 0.0) * area_share;
  } else {
    readLaw(b, d.stiffness, d.curve);
  }
  d.damping = b.number("damping", d.damping);
  return d;
}

crane::LiftingArmDef readArm(Reader& a) {
  crane::LiftingArmDef d;
  d.name = needName(a, "lifting arm");
  d.support_body = a.text("support_body", "");
  d.p_AS = a.vec3("support_point", d.p_AS);
  d.module_body = a.text("module_body", "");
  d.p_BM = a.vec3("contact_point", d.p_BM);
  readLaw(a, d.stiffness, d.curve);
  d.damping = a.number("damping", d.damping);
  d.lateral_stiffness = a.number("lateral_stiffness", d.lateral_stiffness);
  d.lateral_damping = a.number("lateral_damping", d.lateral_damping);
  return d;
}

crane::SpringDamperDef readSpring(Reader& s) {
  crane::SpringDamperDef d;
  d.name = needName(s, "spring");
  d.body_a = s.text("body_a", "");
  d.p_A = s.vec3("point_a", d.p_A);
  d.body_b = s.text("body_b", "");
  d.p_B = s.vec3("point_b", d.p_B);
  d.rest_length = s.number("rest_length", d.rest_length);
  readLaw(s, d.stiffness, d.curve);
  d.damping = s.number("damping", d.damping);
  const std::string mode = s.choice("mode", {"both", "tension_only", "compression_only"}, "both");
  d.mode = mode == "both"           ? crane::SpringMode::Both
           : mode == "tension_only" ? crane::SpringMode::TensionOnly
                                    : crane::SpringMode::CompressionOnly;
  return d;
}

crane::SeaFasteningDef readFastening(Reader& f) {
  crane::SeaFasteningDef d;
  d.name = needName(f, "sea fastening");
  d.body_a = f.text("body_a", "");
  d.body_b = f.text("body_b", "");
  d.stiffness = f.number("stiffness", d.stiffness);
  d.rotational_stiffness = f.number("rotational_stiffness", d.rotational_stiffness);
  d.damping_ratio = f.number("damping_ratio", d.damping_ratio);
  return d;
}

// read every item of a list with read, check it, and collect it
template <class Def, class Read>
void readList(Reader& r, const std::string& key, std::vector<Def>& out, Read read) {
  for (Reader& item : r.maps(key)) {
    Def d = read(item);
    item.finish();
    item.failOn(d.validate());
    out.push_back(std::move(d));
  }
}

}  // namespace

crane::CouplingsDef readCouplings(Reader& r) {
  crane::CouplingsDef def;
  readList(r, "docking_cones", def.docking_cones, readCone);
  readList(r, "grippers", def.grippers, readGripper);
  readList(r, "bumpers", def.bumpers, readBumper);
  readList(r, "lifting_arms", def.lifting_arms, readArm);
  readList(r, "springs", def.springs, readSpring);
  readList(r, "sea_fastenings", def.sea_fastenings, readFastening);
  r.finish();
  r.failOn(def.validate());
  return def;
}

}  // namespace moonpool::scene
