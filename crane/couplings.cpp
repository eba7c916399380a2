#include "crane/couplings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "engine/error.hpp"
#include "engine/problems.hpp"

namespace moonpool::crane {

namespace {

bool finite(double x) { return std::isfinite(x); }

bool unit(const Vec3& v) { return v.allFinite() && std::abs(v.norm() - 1.0) < 1e-6; }

// the stiffness and curve of a force law: a curve wins over the stiffness. A spring-damper may
// have no stiffness (a pure dashpot, such as a wave-energy power take-off), when it damps.
void lawProblems(std::vector<std::string>& p, const std::string& who, double stiffness, const CurveDef& curve,
                 double damping, bool dashpot_allowed = false) {
  if (curve.empty() && dashpot_allowed) {
    need(p, stiffness >= 0.0 && finite(stiffness), who + ": stiffness must be >= 0 N/m");
    need(p, stiffness > 0.0 || damping > 0.0, who + ": stiffness and damping are both 0: it would do nothing");
  } else if (curve.empty()) {
    need(p, stiffness > 0.0 && finite(stiffness), who + ": stiffness must be > 0 N/m");
  }
  for (std::string& s : curve.validate(who + ": curve")) p.push_back(std::move(s));
  need(p, damping >= 0.0 && finite(damping), who + ": damping must be >= 0 N s/m");
}

void bodiesProblems(std::vector<std::string>& p, const std::string& who, const std::string& a, const std::string& b,
                    const char* a_key, const char* b_key) {
  need(p, !(a.empty() && b.empty()), who + ": " + a_key + " and " + b_key + " are both empty (fixed in W)");
  need(p, a.empty() || a != b, who + ": " + a_key + " and " + b_key + " are the same body");
}

BodyId bodyNamed(const World& world, const std::string& name, const std::string& who) {
  if (name.empty()) return BodyId{};
  const BodyId id = world.find(name);
  if (id.index < 0) throw Error("couplings: " + who + " refers to body '" + name + "', which does not exist");
  return id;
}

bool dynamic(const World& world, BodyId id) {
  return id.index >= 0 && world.info(id).kind == BodyKind::Dynamic;
}

Pose poseOf(const World& world, BodyId id) { return id.index >= 0 ? world.X_WB(id) : Pose::Identity(); }

Vec3 pointW(const World& world, BodyId id, const Vec3& p) { return id.index >= 0 ? Vec3(world.X_WB(id) * p) : p; }

Vec3 pointVelocity(const World& world, BodyId id, const Vec3& p_W) {
  return id.index >= 0 ? world.velocityAt(id, p_W) : Vec3::Zero();
}

// F_W on b at p_W, -F_W on a at the same point
void pushPair(const World& world, ForceAccumulator& acc, BodyId a, BodyId b, const Vec3& F_W, const Vec3& p_W) {
  if (dynamic(world, b)) acc.addAtPoint(b.index, F_W, p_W, world.p_WCg(b));
  if (dynamic(world, a)) acc.addAtPoint(a.index, -F_W, p_W, world.p_WCg(a));
}

double law(double stiffness, const CurveDef& curve, double x) { return curve.empty() ? stiffness * x : curve(x); }

double lawStiffness(double stiffness, const CurveDef& curve) {
  return curve.empty() ? stiffness : curve.steepestSlope();
}

// a contact that only pushes: force while compressed, never pulling
double pushForce(double stiffness, const CurveDef& curve, double damping, double x, double x_rate) {
  if (x <= 0.0) return 0.0;
  return std::max(0.0, law(stiffness, curve, x) + damping * x_rate);
}

Vec3 horizontal(const Vec3& v) { return {v.x(), v.y(), 0.0}; }

}  // namespace

double CurveDef::operator()(double x) const {
  const auto& p = points;
  // the segment holding x, or the end segment beyond the table
  std::size_t i = 1;
  while (i + 1 < p.size() && x > p[i].first) ++i;
  const double x0 = p[i - 1].first, x1 = p[i].first;
  return p[i - 1].second + (p[i].second - p[i - 1].second) * (x - x0) / (x1 - x0);
}

double CurveDef::steepestSlope() const {
  double s = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
    s = std::max(s, std::abs((points[i].second - points[i - 1].second) / (points[i].first - points[i - 1].first)));
  return s;
}

std::vector<std::string> CurveDef::validate(const std::string& field) const {
  std::vector<std::string> p;
  if (points.empty()) return p;
  need(p, points.size() >= 2, field + ": needs at least two (x, force) points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finite(points[i].first) || !finite(points[i].second)) {
      p.push_back(field + ": point " + std::to_string(i) + " is not finite");
      break;
    }
    if (i > 0 && !(points[i].first > points[i - 1].first)) {
      p.push_back(field + ": x must increase from point to point (point " + std::to_string(i) + ")");
      break;
    }
  }
  return p;
}

std::vector<std::string> DockingConeDef::validate() const {
  std::vector<std::string> p;
  const std::string w = "docking cone '" + name + "'";
  need(p, !name.empty(), "docking cone: name is empty");
  bodiesProblems(p, w, pin_body, cone_body, "pin_body", "cone_body");
  need(p, p_AP.allFinite() && p_BC.allFinite(), w + ": pin or bottom point is not finite");
  need(p, unit(axis_B), w + ": axis must be a unit vector");
  need(p, capture_length > 0.0 && finite(capture_length), w + ": capture_length must be > 0 m");
  need(p, capture_radius > 0.0, w + ": capture_radius must be > 0 m");
  need(p, bottom_radius >= 0.0 && finite(bottom_radius), w + ": bottom_radius must be >= 0 m");
  need(p, mouth_radius >= bottom_radius && finite(mouth_radius), w + ": mouth_radius must be >= bottom_radius");
  lawProblems(p, w, stiffness, curve, damping);
  return p;
}

std::vector<std::string> GripperDef::validate() const {
  std::vector<std::string> p;
  const std::string w = "gripper '" + name + "'";
  need(p, !name.empty(), "gripper: name is empty");
  bodiesProblems(p, w, body_a, body_b, "body_a", "body_b");
  need(p, p_AG.allFinite() && p_BG.allFinite(), w + ": a point is not finite");
  lawProblems(p, w, stiffness, curve, damping);
  return p;
}

std::vector<std::string> BumperDef::validate() const {
  std::vector<std::string> p;
  const std::string w = "bumper '" + name + "'";
  need(p, !name.empty(), "bumper: name is empty");
  bodiesProblems(p, w, body_a, body_b, "body_a", "body_b");
  need(p, !points_A.empty(), w + ": points: at least one point");
  for (const Vec3& q : points_A) need(p, q.allFinite(), w + ": points: a point is not finite");
  need(p, p_BS.allFinite(), w + ": surface point is not finite");
  if (surface == BumperSurface::Plane) {
    need(p, unit(n_B), w + ": normal must be a unit vector");
    need(p, unit(u_B) && std::abs(u_B.dot(n_B)) < 1e-6, w + ": axis must be a unit vector in the plane");
    need(p, half_length_u > 0.0 && half_length_v > 0.0, w + ": half_lengths must be > 0 m");
  } else {
    need(p, radius > 0.0 && finite(radius), w + ": radius must be > 0 m against a point");
  }
  need(p, radius >= 0.0 && finite(radius), w + ": radius must be >= 0 m");
  lawProblems(p, w, stiffness, curve, damping);
  return p;
}

std::vector<std::string> LiftingArmDef::validate() const {
  std::vector<std::string> p;
  const std::string w = "lifting arm '" + name + "'";
  need(p, !name.empty(), "lifting arm: name is empty");
  bodiesProblems(p, w, support_body, module_body, "support_body", "module_body");
  need(p, p_AS.allFinite() && p_BM.allFinite(), w + ": a point is not finite");
  lawProblems(p, w, stiffness, curve, damping);
  need(p, lateral_stiffness >= 0.0 && finite(lateral_stiffness), w + ": lateral_stiffness must be >= 0 N/m");
  need(p, lateral_damping >= 0.0 && finite(lateral_damping), w + ": lateral_damping must be >= 0 N s/m");
  return p;
}

std::vector<std::string> SpringDamperDef::validate() const {
  std::vector<std::string> p;
  const std::string w = "spring '" + name + "'";
  need(p, !name.empty(), "spring: name is empty");
  bodiesProblems(p, w, body_a, body_b, "body_a", "body_b");
  need(p, p_A.allFinite() && p_B.allFinite(), w + ": a point is not finite");
  need(p, rest_length >= 0.0 && finite(rest_length), w + ": rest_length must be >= 0 m");
  lawProblems(p, w, stiffness, curve, damping, true);
  return p;
}

std::vector<std::string> SeaFasteningDef::validate() const {
  std::vector<std::string> p;
  const std::string w = "sea fastening '" + name + "'";
  need(p, !name.empty(), "sea fastening: name is empty");
  need(p, !body_b.empty(), w + ": body_b (the fastened body) is empty");
  need(p, body_a != body_b, w + ": body_a and body_b are the same body");
  need(p, stiffness >= 0.0 && finite(stiffness), w + ": stiffness must be >= 0 N/m (0: automatic)");
  need(p, rotational_stiffness >= 0.0 && finite(rotational_stiffness),
       w + ": rotational_stiffness must be >= 0 N m/rad (0: automatic)");
  need(p, damping_ratio >= 0.0 && damping_ratio < 1.0, w + ": damping_ratio must lie in [0, 1)");
  return p;
}

bool CouplingsDef::empty() const {
  return docking_cones.empty() && grippers.empty() && bumpers.empty() && lifting_arms.empty() && springs.empty() &&
         sea_fastenings.empty();
}

std::vector<std::string> CouplingsDef::validate() const {
  std::vector<std::string> p;
  std::map<std::string, int> names;
  auto add = [&](const auto& list) {
    for (const auto& d : list) {
      for (std::string& s : d.validate()) p.push_back(std::move(s));
      if (++names[d.name] == 2) p.push_back("couplings: the name '" + d.name + "' is used twice");
    }
  };
  add(docking_cones);
  add(grippers);
  add(bumpers);
  add(lifting_arms);
  add(springs);
  add(sea_fastenings);
  return p;
}

// what every element has: its bodies, its force and the summary's maximum
struct Couplings::Element {
  CouplingKind kind;
  std::string name;
  BodyId a, b;
  double force = 0.0, max_force = 0.0, t_max = 0.0;
  void record(double t, double f) {
    force = f;
    if (f > max_force) {
      max_force = f;
      t_max = t;
    }
  }
};

struct Couplings::Cone : Element {
  DockingConeDef def;
  Vec3 p_WP = Vec3::Zero(), p_WAxis = Vec3::Zero();  // pin and its foot on the axis
  double offset = 0.0, axial = 0.0;
  bool inside = false, above = true;
  int entries = 0;
};

struct Couplings::Gripper : Element {
  GripperDef def;
  bool engaged = true;
  Vec3 F_W = Vec3::Zero();
  double offset = 0.0;
};

struct Couplings::Bumper : Element {
  BumperDef def;
  std::vector<std::pair<Vec3, Vec3>> touching;  // compressed points and their surface points
  double compression = 0.0;
  bool contact = false;
  double t_start = 0.0, peak = 0.0, impact_speed = 0.0;
  int impacts = 0;
};

struct Couplings::Arm : Element {
  LiftingArmDef def;
  double vertical = 0.0, lateral = 0.0, compression = 0.0;
};

struct Couplings::Spring : Element {
  SpringDamperDef def;
  double tension = 0.0, extension = 0.0;
};

struct Couplings::Fastening : Element {
  SeaFasteningDef def;
  double k = 0.0, c = 0.0, k_rot = 0.0, c_rot = 0.0;
  Pose X_AB0 = Pose::Identity();  // fastened pose of b relative to a (or W)
  bool engaged = true;
  Vec3 F_W = Vec3::Zero();
  double moment = 0.0;
};

namespace {

// smallest dynamic mass and principal inertia of the two bodies (0 when neither is dynamic)
std::pair<double, double> lighterBody(const World& world, BodyId a, BodyId b) {
  double m = 0.0, I = 0.0;
  for (BodyId id : {a, b}) {
    if (!dynamic(world, id)) continue;
    const MassProperties& mp = world.info(id).mass;
    const double I_min = Eigen::SelfAdjointEigenSolver<Mat3>(mp.I_Cg_B, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
    if (m == 0.0 || mp.mass < m) m = mp.mass;
    if (I_min > 0.0 && (I == 0.0 || I_min < I)) I = I_min;
  }
  return {m, I};
}

}  // namespace

Couplings::Couplings(const CouplingsDef& def, const World& world, double dt) {
  if (auto p = def.validate(); !p.empty()) {
    std::string msg = "couplings definition has problems:";
    for (const std::string& s : p) msg += "\n  " + s;
    throw Error(msg);
  }
  auto base = [&](Element& e, CouplingKind kind, const std::string& what, const std::string& name,
                  const std::string& a, const std::string& b) {
    e.kind = kind;
    e.name = name;
    e.a = bodyNamed(world, a, what + " '" + name + "'");
    e.b = bodyNamed(world, b, what + " '" + name + "'");
  };
  for (const DockingConeDef& d : def.docking_cones) {
    auto e = std::make_unique<Cone>();
    base(*e, CouplingKind::DockingCone, "docking cone", d.name, d.pin_body, d.cone_body);
    e->def = d;
    cones_.push_back(std::move(e));
  }
  for (const GripperDef& d : def.grippers) {
    auto e = std::make_unique<Gripper>();
    base(*e, CouplingKind::Gripper, "gripper", d.name, d.body_a, d.body_b);
    e->def = d;
    e->engaged = d.engaged;
    grippers_.push_back(std::move(e));
  }
  for (const BumperDef& d : def.bumpers) {
    auto e = std::make_unique<Bumper>();
    base(*e, CouplingKind::Bumper, "bumper", d.name, d.body_a, d.body_b);
    e->def = d;
    bumpers_.push_back(std::move(e));
  }
  for (const LiftingArmDef& d : def.lifting_arms) {
    auto e = std::make_unique<Arm>();
    base(*e, CouplingKind::LiftingArm, "lifting arm", d.name, d.support_body, d.module_body);
    e->def = d;
    arms_.push_back(std::move(e));
  }
  for (const SpringDamperDef& d : def.springs) {
    auto e = std::make_unique<Spring>();
    base(*e, CouplingKind::Spring, "spring", d.name, d.body_a, d.body_b);
    e->def = d;
    springs_.push_back(std::move(e));
  }
  for (const SeaFasteningDef& d : def.sea_fastenings) {
    auto e = std::make_unique<Fastening>();
    base(*e, CouplingKind::SeaFastening, "sea fastening", d.name, d.body_a, d.body_b);
    e->def = d;
    e->X_AB0 = poseOf(world, e->a).inverse() * poseOf(world, e->b);
    // automatic stiffness: omega dt = 0.5 for the lighter body; damping a fraction of critical
    const auto [m, I] = lighterBody(world, e->a, e->b);
    const double omega = 0.5 / dt;
    e->k = d.stiffness > 0.0 ? d.stiffness : m * omega * omega;
    e->k_rot = d.rotational_stiffness > 0.0 ? d.rotational_stiffness : I * omega * omega;
    e->c = 2.0 * d.damping_ratio * std::sqrt(e->k * m);
    e->c_rot = 2.0 * d.damping_ratio * std::sqrt(e->k_rot * I);
    fastenings_.push_back(std::move(e));
  }
  checkStability(world, dt);
}

Couplings::~Couplings() = default;

void Couplings::checkStability(const World& world, double dt) const {
  struct Load {
    double k = 0.0, c = 0.0, k_max = 0.0;
    std::string stiffest;
  };
  std::map<int, Load> loads;
  auto add = [&](const Element& e, double k, double c, const std::string& what) {
    for (BodyId id : {e.a, e.b}) {
      if (!dynamic(world, id)) continue;
      Load& l = loads[id.index];
      l.k += k;
      l.c += c;
      if (k > l.k_max || l.stiffest.empty()) {
        l.k_max = k;
        l.stiffest = what + " '" + e.name + "'";
      }
    }
  };
  for (const auto& e : cones_)
    add(*e, lawStiffness(e->def.stiffness, e->def.curve), e->def.damping, "docking cone");
  for (const auto& e : grippers_)
    add(*e, lawStiffness(e->def.stiffness, e->def.curve), e->def.damping, "gripper");
  for (const auto& e : bumpers_) {
    // every point may touch at once
    const double n = static_cast<double>(e->def.points_A.size());
    add(*e, n * lawStiffness(e->def.stiffness, e->def.curve), n * e->def.damping, "bumper");
  }
  for (const auto& e : arms_)
    add(*e, std::max(lawStiffness(e->def.stiffness, e->def.curve), e->def.lateral_stiffness),
        std::max(e->def.damping, e->def.lateral_damping), "lifting arm");
  for (const auto& e : springs_)
    add(*e, lawStiffness(e->def.stiffness, e->def.curve), e->def.damping, "spring");
  for (const auto& e : fastenings_) add(*e, e->k, e->c, "sea fastening");
  for (const auto& [index, l] : loads) {
    const BodyInfo& info = world.info(BodyId{index});
    const double m = info.mass.mass;
    const double omega = std::sqrt(l.k / m);
    // explicit springs need omega dt < 1, explicit dampers c dt / m < 1
    if (omega * dt >= 1.0 || l.c * dt >= m)
      throw Error("couplings: " + l.stiffest + " on body '" + info.name + "' (m = " + shortNumber(m) +
                  " kg, couplings with sum k = " + shortNumber(l.k) + " N/m, sum c = " + shortNumber(l.c) +
                  " N s/m) is too stiff for dt = " + shortNumber(dt) + " s: omega dt = " + shortNumber(omega * dt) +
                  ", c dt / m = " + shortNumber(l.c * dt / m) + "; it needs dt < " + shortNumber(std::min(1.0 / omega, m / l.c)) +
                  " s (or a heavier body, a softer coupling)");
  }
  // the rotational springs of the sea fastenings, against the body's smallest inertia
  for (const auto& e : fastenings_) {
    const auto [m, I] = lighterBody(world, e->a, e->b);
    if (I > 0.0 && (std::sqrt(e->k_rot / I) * dt >= 1.0 || e->c_rot * dt >= I))
      throw Error("couplings: sea fastening '" + e->name + "': rotational_stiffness " + shortNumber(e->k_rot) +
                  " N m/rad is too stiff for dt = " + shortNumber(dt) + " s; it needs dt < " +
                  shortNumber(std::min(std::sqrt(I / e->k_rot), I / std::max(e->c_rot, 1e-300))) + " s");
  }
}

std::vector<std::string> Couplings::sources() const {
  std::vector<std::string> s;
  if (!cones_.empty()) s.push_back("docking_cone");
  if (!grippers_.empty()) s.push_back("gripper");
  if (!bumpers_.empty()) s.push_back("bumper");
  if (!arms_.empty()) s.push_back("lifting_arm");
  if (!springs_.empty()) s.push_back("spring");
  if (!fastenings_.empty()) s.push_back("sea_fastening");
  return s;
}

void Couplings::compute(const StepContext& ctx, std::span<ForceAccumulator> out) {
  const World& world = ctx.world;
  const double t = ctx.t;
  std::size_t slot = 0;
  if (!cones_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& e : cones_) {
      const DockingConeDef& d = e->def;
      const Pose X_WB = poseOf(world, e->b);
      const Vec3 axis = X_WB.linear() * d.axis_B;
      const Vec3 p_WC = X_WB * d.p_BC;
      e->p_WP = pointW(world, e->a, d.p_AP);
      const Vec3 r = e->p_WP - p_WC;
      e->axial = axis.dot(r);
      const Vec3 r_perp = r - e->axial * axis;
      e->p_WAxis = e->p_WP - r_perp;
      e->offset = r_perp.norm();
      const Vec3 v_rel = pointVelocity(world, e->a, e->p_WP) - pointVelocity(world, e->b, e->p_WP);
      const bool below_mouth = e->axial <= d.capture_length;
      // entering through the mouth within the capture radius (a pin starting below the mouth
      // counts as entering)
      if (!e->inside && below_mouth && e->offset <= d.capture_radius && e->above) {
        e->inside = true;
        ++e->entries;
        ctx.events.push_back(Event{t, "docking_entry", d.name, "pin entered docking cone '" + d.name + "'",
                                   {{"radial_offset_m", e->offset}, {"axial_speed_m_s", axis.dot(v_rel)}}});
      }
      e->above = !below_mouth;
      if (!below_mouth) e->inside = false;
      double F = 0.0;
      if (e->inside && e->offset > 0.0) {
        const Vec3 e_r = r_perp / e->offset;
        const double wall = d.bottom_radius + (d.mouth_radius - d.bottom_radius) *
                                                  std::clamp(e->axial / d.capture_length, 0.0, 1.0);
        F = pushForce(d.stiffness, d.curve, d.damping, e->offset - wall, e_r.dot(v_rel));
        // on the pin towards the axis, the reaction on the cone
        pushPair(world, acc, e->b, e->a, -F * e_r, e->p_WP);
      }
      e->record(t, F);
    }
  }
  if (!grippers_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& e : grippers_) {
      const GripperDef& d = e->def;
      const Vec3 p_a = pointW(world, e->a, d.p_AG), p_b = pointW(world, e->b, d.p_BG);
      const Vec3 r = horizontal(p_b - p_a);
      e->offset = r.norm();
      e->F_W = Vec3::Zero();
      if (e->engaged) {
        const Vec3 v_rel = horizontal(pointVelocity(world, e->b, p_b) - pointVelocity(world, e->a, p_a));
        const Vec3 spring = d.curve.empty() ? Vec3(d.stiffness * r)
                                            : (e->offset > 0.0 ? Vec3(d.curve(e->offset) * r / e->offset) : Vec3::Zero());
        e->F_W = -spring - d.damping * v_rel;
        pushPair(world, acc, e->a, e->b, e->F_W, p_b);
      }
      e->record(t, e->F_W.norm());
    }
  }
  if (!bumpers_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& e : bumpers_) {
      const BumperDef& d = e->def;
      const Pose X_WA = poseOf(world, e->a), X_WB = poseOf(world, e->b);
      const Vec3 p_WS = X_WB * d.p_BS;
      const Vec3 n_plane = X_WB.linear() * d.n_B, u = X_WB.linear() * d.u_B, v = n_plane.cross(u);
      double total = 0.0, first_speed = 0.0;
      e->compression = -std::numeric_limits<double>::infinity();
      e->touching.clear();
      for (const Vec3& q : d.points_A) {
        const Vec3 p = X_WA * q;
        const Vec3 r = p - p_WS;
        Vec3 n = n_plane;
        double dist = 0.0;
        if (d.surface == BumperSurface::Plane) {
          if (std::abs(u.dot(r)) > d.half_length_u || std::abs(v.dot(r)) > d.half_length_v) continue;
          dist = n.dot(r);
        } else {
          dist = r.norm();
          n = dist > 0.0 ? Vec3(r / dist) : Vec3::UnitZ();
        }
        const double x = d.radius - dist;
        e->compression = std::max(e->compression, x);
        if (x <= 0.0) continue;
        // compression rate: the point approaching the surface
        const double x_rate = -n.dot(pointVelocity(world, e->a, p) - pointVelocity(world, e->b, p));
        const double F = pushForce(d.stiffness, d.curve, d.damping, x, x_rate);
        first_speed = std::max(first_speed, x_rate);
        total += F;
        e->touching.push_back({p, p - (dist - d.radius) * n});
        pushPair(world, acc, e->b, e->a, F * n, p);
      }
      if (!std::isfinite(e->compression)) e->compression = 0.0;
      const bool contact = !e->touching.empty();
      if (contact && !e->contact) {
        e->t_start = t;
        e->peak = 0.0;
        e->impact_speed = first_speed;
        ctx.events.push_back(Event{t, "bumper_contact_start", d.name, "bumper '" + d.name + "' touched",
                                   {{"impact_speed_m_s", first_speed}}});
      }
      if (contact) e->peak = std::max(e->peak, total);
      if (!contact && e->contact) {
        ++e->impacts;
        ctx.events.push_back(Event{e->t_start, "bumper_impact", d.name, "impact on bumper '" + d.name + "'",
                                   {{"peak_force_N", e->peak},
                                    {"impact_speed_m_s", e->impact_speed},
                                    {"duration_s", t - e->t_start}}});
      }
      e->contact = contact;
      e->record(t, total);
    }
  }
  if (!arms_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& e : arms_) {
      const LiftingArmDef& d = e->def;
      const Vec3 p_s = pointW(world, e->a, d.p_AS), p_m = pointW(world, e->b, d.p_BM);
      const Vec3 v_rel = pointVelocity(world, e->b, p_m) - pointVelocity(world, e->a, p_s);
      e->compression = p_s.z() - p_m.z();
      e->vertical = pushForce(d.stiffness, d.curve, d.damping, e->compression, -v_rel.z());
      Vec3 lateral = Vec3::Zero();
      if (e->compression > 0.0)
        lateral = -d.lateral_stiffness * horizontal(p_m - p_s) - d.lateral_damping * horizontal(v_rel);
      e->lateral = lateral.norm();
      const Vec3 F_W = lateral + Vec3(0, 0, e->vertical);
      // both at the module's contact point: no moment there
      pushPair(world, acc, e->a, e->b, F_W, p_m);
      e->record(t, F_W.norm());
    }
  }
  if (!springs_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& e : springs_) {
      const SpringDamperDef& d = e->def;
      const Vec3 p_a = pointW(world, e->a, d.p_A), p_b = pointW(world, e->b, d.p_B);
      const Vec3 r = p_b - p_a;
      const double dist = r.norm();
      const Vec3 u = dist > 0.0 ? Vec3(r / dist) : Vec3::UnitZ();  // a to b
      e->extension = dist - d.rest_length;
      const double rate = u.dot(pointVelocity(world, e->b, p_b) - pointVelocity(world, e->a, p_a));
      double T = law(d.stiffness, d.curve, e->extension) + d.damping * rate;
      if (d.mode == SpringMode::TensionOnly) T = e->extension > 0.0 ? std::max(0.0, T) : 0.0;
      if (d.mode == SpringMode::CompressionOnly) T = e->extension < 0.0 ? std::min(0.0, T) : 0.0;
      e->tension = T;
      if (dynamic(world, e->a)) acc.addAtPoint(e->a.index, T * u, p_a, world.p_WCg(e->a));
      if (dynamic(world, e->b)) acc.addAtPoint(e->b.index, -T * u, p_b, world.p_WCg(e->b));
      e->record(t, std::abs(T));
    }
  }
  if (!fastenings_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& e : fastenings_) {
      e->F_W = Vec3::Zero();
      e->moment = 0.0;
      if (e->engaged) {
        const Pose X_WA = poseOf(world, e->a), X_WB = world.X_WB(e->b);
        const Pose X_WB0 = X_WA * e->X_AB0;  // where b is held
        const Vec3 p_Cg = world.p_WCg(e->b);
        const Vec3 p_held = X_WB0 * world.info(e->b).mass.p_BCg;
        const Vec3 v_rel = pointVelocity(world, e->b, p_Cg) - pointVelocity(world, e->a, p_Cg);
        e->F_W = -e->k * (p_Cg - p_held) - e->c * v_rel;
        // rotation of b away from its held orientation, as a rotation vector in W
        const Eigen::AngleAxisd turn(X_WB.linear() * X_WB0.linear().transpose());
        const Vec3 w_a = e->a.index >= 0 ? world.angularVelocity(e->a) : Vec3::Zero();
        const Vec3 w_b = world.angularVelocity(e->b);
        const Vec3 M_W = -e->k_rot * turn.angle() * turn.axis() - e->c_rot * (w_b - w_a);
        e->moment = M_W.norm();
        pushPair(world, acc, e->a, e->b, e->F_W, p_Cg);
        if (dynamic(world, e->b)) acc.add(e->b.index, Wrench{Vec3::Zero(), M_W});
        if (dynamic(world, e->a)) acc.add(e->a.index, Wrench{Vec3::Zero(), -M_W});
      }
      e->record(t, e->F_W.norm());
    }
  }
}

void Couplings::addChannels(ChannelSet& channels) const {
  auto force = [&](const Element* e, const std::string& what) {
    channels.add(e->name + ".force", "N", "force magnitude of " + what + " '" + e->name + "'",
                 [e] { return e->force; });
  };
  for (const auto& c : cones_) {
    const Cone* e = c.get();
    force(e, "docking cone");
    channels.add(e->name + ".radial_offset", "m", "pin distance from the axis of docking cone '" + e->name + "'",
                 [e] { return e->offset; });
    channels.add(e->name + ".axial_position", "m", "pin height above the bottom of docking cone '" + e->name + "'",
                 [e] { return e->axial; });
    channels.add(e->name + ".engaged", "-", "1 while the pin is inside docking cone '" + e->name + "'",
                 [e] { return e->inside ? 1.0 : 0.0; });
  }
  for (const auto& g : grippers_) {
    const Gripper* e = g.get();
    force(e, "gripper");
    channels.add(e->name + ".fx", "N", "force of gripper '" + e->name + "' on body_b, x in W", [e] { return e->F_W.x(); });
    channels.add(e->name + ".fy", "N", "force of gripper '" + e->name + "' on body_b, y in W", [e] { return e->F_W.y(); });
    channels.add(e->name + ".offset", "m", "horizontal offset between the points of gripper '" + e->name + "'",
                 [e] { return e->offset; });
    channels.add(e->name + ".engaged", "-", "1 while gripper '" + e->name + "' is engaged",
                 [e] { return e->engaged ? 1.0 : 0.0; });
  }
  for (const auto& b : bumpers_) {
    const Bumper* e = b.get();
    force(e, "bumper (sum of its points' normal forces)");
    channels.add(e->name + ".compression", "m",
                 "largest compression of the points of bumper '" + e->name + "' (negative: clearance)",
                 [e] { return e->compression; });
  }
  for (const auto& a : arms_) {
    const Arm* e = a.get();
    force(e, "lifting arm");
    channels.add(e->name + ".vertical_force", "N", "upward force of lifting arm '" + e->name + "' on the module",
                 [e] { return e->vertical; });
    channels.add(e->name + ".lateral_force", "N", "horizontal force of lifting arm '" + e->name + "'",
                 [e] { return e->lateral; });
    channels.add(e->name + ".compression", "m", "vertical compression of lifting arm '" + e->name + "'",
                 [e] { return e->compression; });
  }
  for (const auto& s : springs_) {
    const Spring* e = s.get();
    force(e, "spring");
    channels.add(e->name + ".tension", "N", "tension of spring '" + e->name + "' (negative: compression)",
                 [e] { return e->tension; });
    channels.add(e->name + ".extension", "m", "length minus rest length of spring '" + e->name + "'",
                 [e] { return e->extension; });
  }
  for (const auto& f : fastenings_) {
    const Fastening* e = f.get();
    force(e, "sea fastening");
    channels.add(e->name + ".fx", "N", "force of sea fastening '" + e->name + "' on body_b, x in W",
                 [e] { return e->F_W.x(); });
    channels.add(e->name + ".fy", "N", "force of sea fastening '" + e->name + "' on body_b, y in W",
                 [e] { return e->F_W.y(); });
    channels.add(e->name + ".fz", "N", "force of sea fastening '" + e->name + "' on body_b, z in W",
                 [e] { return e->F_W.z(); });
    channels.add(e->name + ".moment", "N m", "moment magnitude of sea fastening '" + e->name + "'",
                 [e] { return e->moment; });
    channels.add(e->name + ".engaged", "-", "1 until sea fastening '" + e->name + "' is released",
                 [e] { return e->engaged ? 1.0 : 0.0; });
  }
}

void Couplings::summarize(std::vector<SummaryItem>& out) const {
  auto items = [&](const Element& e) {
    out.push_back(SummaryItem{"couplings", e.name, "max_force_N", e.max_force, {}});
    out.push_back(SummaryItem{"couplings", e.name, "max_force_time_s", e.t_max, {}});
  };
  for (const auto& e : cones_) {
    items(*e);
    out.push_back(SummaryItem{"couplings", e->name, "entries", static_cast<double>(e->entries), {}});
  }
  for (const auto& e : grippers_) items(*e);
  for (const auto& e : bumpers_) {
    items(*e);
    out.push_back(SummaryItem{"couplings", e->name, "impacts", static_cast<double>(e->impacts), {}});
  }
  for (const auto& e : arms_) items(*e);
  for (const auto& e : springs_) items(*e);
  for (const auto& e : fastenings_) items(*e);
}

void Couplings::lines(const World& world, std::vector<std::vector<Vec3>>& out) const {
  for (const auto& e : cones_)
    if (e->inside) out.push_back({e->p_WP, e->p_WAxis});
  for (const auto& e : grippers_)
    if (e->engaged) out.push_back({pointW(world, e->a, e->def.p_AG), pointW(world, e->b, e->def.p_BG)});
  for (const auto& e : bumpers_)
    for (const auto& [p, s] : e->touching) out.push_back({p, s});
  for (const auto& e : arms_) out.push_back({pointW(world, e->a, e->def.p_AS), pointW(world, e->b, e->def.p_BM)});
  for (const auto& e : springs_) out.push_back({pointW(world, e->a, e->def.p_A), pointW(world, e->b, e->def.p_B)});
}

Couplings::Element& Couplings::find(const std::string& name) const {
  for (const auto& e : cones_) if (e->name == name) return *e;
  for (const auto& e : grippers_) if (e->name == name) return *e;
  for (const auto& e : bumpers_) if (e->name == name) return *e;
  for (const auto& e : arms_) if (e->name == name) return *e;
  for (const auto& e : springs_) if (e->name == name) return *e;
  for (const auto& e : fastenings_) if (e->name == name) return *e;
  throw Error("couplings: no coupling named '" + name + "'");
}

CouplingKind Couplings::kind(const std::string& name) const { return find(name).kind; }

void Couplings::release(const std::string& name) {
  Element& e = find(name);
  if (e.kind == CouplingKind::Gripper) static_cast<Gripper&>(e).engaged = false;
  else if (e.kind == CouplingKind::SeaFastening) static_cast<Fastening&>(e).engaged = false;
  else throw Error("couplings: '" + name + "' is neither a sea fastening nor a gripper: it cannot be released");
}

void Couplings::engage(const std::string& name) {
  Element& e = find(name);
  if (e.kind != CouplingKind::Gripper) throw Error("couplings: '" + name + "' is not a gripper: only grippers engage");
  static_cast<Gripper&>(e).engaged = true;
}

double Couplings::force(const std::string& name) const { return find(name).force; }

}  // namespace moonpool::crane
