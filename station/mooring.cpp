#include "station/mooring.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/error.hpp"
#include "engine/problems.hpp"

namespace moonpool::station {

namespace {

bool positive(double x) { return x > 0.0 && std::isfinite(x); }

BodyId bodyNamed(const World& world, const std::string& name, const std::string& who) {
  const BodyId id = world.find(name);
  if (id.index < 0) throw Error("mooring: " + who + " refers to body '" + name + "', which does not exist");
  return id;
}

bool dynamic(const World& world, BodyId id) {
  return id.index >= 0 && world.info(id).kind == BodyKind::Dynamic;
}

// the unstretched length whose horizontal tension at (h, v) is H_target: H falls as the line
// gets longer, so bisect on the length between a bracket found by doubling and halving
double lengthForPretension(CatenaryLine cat, double h, double v, double H_target, const std::string& who) {
  auto H = [&](double L) {
    cat.length = L;
    return solveCatenary(cat, h, v).H;
  };
  const double chord = std::hypot(h, v);
  double lo = chord, hi = chord;
  int n = 0;
  while (H(lo) < H_target && n++ < 60) lo *= 0.5;
  n = 0;
  while (H(hi) > H_target && n++ < 60) hi *= 2.0;
  if (H(lo) < H_target || H(hi) > H_target)
    throw Error("mooring: " + who + ": no length gives pretension_horizontal = " + shortNumber(H_target) + " N");
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (H(mid) > H_target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::vector<std::string> MooringLineDef::validate() const {
  std::vector<std::string> p;
  const std::string of = " (mooring line '" + name + "')";
  need(p, !name.empty(), "name: is empty");
  need(p, !body.empty(), "body: is empty" + of);
  need(p, p_BF.allFinite(), "fairlead: is not finite" + of);
  need(p, p_A.allFinite(), "anchor: is not finite" + of);
  need(p, length.has_value() != pretension_horizontal.has_value(),
       "length: give either length or pretension_horizontal" + of);
  if (length) need(p, positive(*length), "length: must be > 0 m" + of);
  if (pretension_horizontal) need(p, positive(*pretension_horizontal), "pretension_horizontal: must be > 0 N" + of);
  need(p, positive(w), "w: the weight in water must be > 0 N/m" + of);
  need(p, positive(EA), "EA: must be > 0 N" + of);
  need(p, seabed_friction >= 0.0 && std::isfinite(seabed_friction), "seabed_friction: must be >= 0" + of);
  need(p, seabed_friction == 0.0 || anchor_body.empty(),
       "seabed_friction: a line to an anchor on a body has no seabed" + of);
  return p;
}

std::vector<std::string> LinearMooringDef::validate() const {
  std::vector<std::string> p;
  need(p, !body.empty(), "body: is empty (linear mooring)");
  need(p, p_BR.allFinite(), "reference: is not finite (linear mooring of '" + body + "')");
  need(p, K.allFinite(), "stiffness: is not finite (linear mooring of '" + body + "')");
  need(p, F0.allFinite(), "pretension: is not finite (linear mooring of '" + body + "')");
  return p;
}

std::vector<std::string> MooringDef::validate() const {
  std::vector<std::string> p;
  std::map<std::string, int> names;
  for (const MooringLineDef& l : lines) {
    for (std::string& s : l.validate()) p.push_back(std::move(s));
    if (++names[l.name] == 2) p.push_back("lines: the mooring line name '" + l.name + "' is used twice");
  }
  for (const LinearMooringDef& m : linear)
    for (std::string& s : m.validate()) p.push_back(std::move(s));
  return p;
}

Mooring::Mooring(const MooringDef& def, const World& world, double dt) {
  if (auto p = def.validate(); !p.empty()) {
    std::string msg = "mooring definition has problems:";
    for (const std::string& s : p) msg += "\n  " + s;
    throw Error(msg);
  }
  for (const MooringLineDef& d : def.lines) {
    const std::string who = "line '" + d.name + "'";
    Line l;
    l.name = d.name;
    l.body = bodyNamed(world, d.body, who);
    l.anchor = d.anchor_body.empty() ? BodyId{} : bodyNamed(world, d.anchor_body, who);
    l.p_BF = d.p_BF;
    l.p_A = d.p_A;
    l.cat.w = d.w;
    l.cat.EA = d.EA;
    l.cat.seabed = d.anchor_body.empty();
    l.cat.seabed_friction = d.seabed_friction;
    const Geometry g = geometry(world, l);
    l.cat.length = d.length ? *d.length : lengthForPretension(l.cat, g.h, g.v, *d.pretension_horizontal, who);
    l.sol = solveCatenary(l.cat, g.h, g.v);
    lines_.push_back(l);
  }
  for (const LinearMooringDef& d : def.linear) {
    Linear m;
    m.body = bodyNamed(world, d.body, "linear mooring");
    m.p_BR = d.p_BR;
    const Pose X_WB = world.X_WB(m.body);
    m.p_WR0 = X_WB * d.p_BR;
    m.R_WB0 = X_WB.linear();
    m.K = d.K;
    m.F0 = d.F0;
    linear_.push_back(m);
  }
  // explicit forces: sqrt(k / m) dt < 1 on every body, k the summed line stiffness at the start
  std::map<int, std::pair<double, std::string>> k_body;
  auto add = [&](BodyId id, double k, const std::string& what) {
    if (!dynamic(world, id)) return;
    auto& [k_sum, name] = k_body[id.index];
    k_sum += k;
    name = what;
  };
  for (const Line& l : lines_) {
    const double k = std::max({l.sol.dH_dh, l.sol.dV_dv, l.sol.dH_dv, l.sol.dV_dh});
    add(l.body, k, "line '" + l.name + "'");
    add(l.anchor, k, "line '" + l.name + "'");
  }
  for (const Linear& m : linear_) add(m.body, m.K.topLeftCorner<3, 3>().cwiseAbs().maxCoeff(), "the linear mooring");
  for (const auto& [index, ks] : k_body) {
    const BodyInfo& info = world.info(BodyId{index});
    const double omega = std::sqrt(ks.first / info.mass.mass);
    if (omega * dt >= 1.0)
      throw Error("mooring: " + ks.second + " on body '" + info.name + "' (m = " + shortNumber(info.mass.mass) +
                  " kg, mooring stiffness " + shortNumber(ks.first) + " N/m) is too stiff for dt = " + shortNumber(dt) +
                  " s; it needs dt < " + shortNumber(1.0 / omega) + " s");
  }
}

Mooring::Geometry Mooring::geometry(const World& world, const Line& l) const {
  Geometry g;
  g.p_WF = world.X_WB(l.body) * l.p_BF;
  g.p_WA = l.anchor.index >= 0 ? Vec3(world.X_WB(l.anchor) * l.p_A) : l.p_A;
  const Vec3 d = g.p_WF - g.p_WA;
  g.h = std::hypot(d.x(), d.y());
  g.v = d.z();
  // straight above the anchor the line carries no horizontal tension: any direction will do
  g.u_W = g.h > 0.0 ? Vec3(d.x() / g.h, d.y() / g.h, 0.0) : Vec3::UnitX();
  return g;
}

void Mooring::compute(const StepContext& ctx, std::span<ForceAccumulator> out) {
  const World& world = ctx.world;
  ForceAccumulator& acc = out[0];
  for (Line& l : lines_) {
    const Geometry g = geometry(world, l);
    l.sol = solveCatenary(l.cat, g.h, g.v, &l.sol);
    const CatenarySolution& s = l.sol;
    if (dynamic(world, l.body)) acc.addAtPoint(l.body.index, -s.H * g.u_W - s.V * Vec3::UnitZ(), g.p_WF, world.p_WCg(l.body));
    if (dynamic(world, l.anchor))
      acc.addAtPoint(l.anchor.index, s.H_anchor * g.u_W + s.V_anchor * Vec3::UnitZ(), g.p_WA, world.p_WCg(l.anchor));
    l.max_fairlead = std::max(l.max_fairlead, s.fairlead_tension);
    l.max_anchor = std::max(l.max_anchor, s.anchor_tension);
    l.min_fairlead = l.started ? std::min(l.min_fairlead, s.fairlead_tension) : s.fairlead_tension;
    l.started = true;
  }
  for (const Linear& m : linear_) {
    if (!dynamic(world, m.body)) continue;
    const Pose X_WB = world.X_WB(m.body);
    const Vec3 p_WR = X_WB * m.p_BR;
    const Eigen::AngleAxisd rotation(X_WB.linear() * m.R_WB0.transpose());
    Vec6 q;
    q << p_WR - m.p_WR0, rotation.angle() * rotation.axis();
    const Vec6 F = m.F0 - m.K * q;
    const Vec3 p_WCg = world.p_WCg(m.body);
    acc.addAtPoint(m.body.index, F.head<3>(), p_WR, p_WCg);
    acc.add(m.body.index, Wrench{Vec3::Zero(), F.tail<3>()});
  }
}

void Mooring::addChannels(ChannelSet& channels) const {
  for (const Line& line : lines_) {
    const Line* l = &line;
    const std::string n = l->name, of = " of mooring line '" + n + "'";
    channels.add(n + ".fairlead_tension", "N", "tension at the fairlead" + of, [l] { return l->sol.fairlead_tension; });
    channels.add(n + ".anchor_tension", "N", "tension at the anchor" + of, [l] { return l->sol.anchor_tension; });
    channels.add(n + ".horizontal_tension", "N", "horizontal tension" + of, [l] { return l->sol.H; });
    channels.add(n + ".vertical_tension", "N", "vertical tension at the fairlead (downwards on it)" + of,
                 [l] { return l->sol.V; });
    channels.add(n + ".suspended_length", "m", "unstretched length off the seabed" + of,
                 [l] { return l->sol.suspended_length; });
    channels.add(n + ".touchdown_distance", "m", "horizontal distance from the anchor to the touchdown point (0: none)" + of,
                 [l] { return l->sol.touchdown; });
  }
}

void Mooring::summarize(std::vector<SummaryItem>& out) const {
  for (const Line& l : lines_) {
    out.push_back(SummaryItem{"mooring", l.name, "max_fairlead_tension_N", l.max_fairlead, {}});
    out.push_back(SummaryItem{"mooring", l.name, "max_anchor_tension_N", l.max_anchor, {}});
    out.push_back(SummaryItem{"mooring", l.name, "min_fairlead_tension_N", l.min_fairlead, {}});
    out.push_back(SummaryItem{"mooring", l.name, "length_m", l.cat.length, {}});
  }
}

void Mooring::lines(const World& world, std::vector<std::vector<Vec3>>& out) const {
  for (const Line& l : lines_) {
    const Geometry g = geometry(world, l);
    const CatenarySolution s = solveCatenary(l.cat, g.h, g.v, &l.sol);
    std::vector<Vec3> points;
    for (const Eigen::Vector2d& q : catenaryShape(l.cat, s, g.h, g.v, 24))
      points.push_back(g.p_WA + q.x() * g.u_W + q.y() * Vec3::UnitZ());
    out.push_back(std::move(points));
  }
}

const Mooring::Line& Mooring::find(const std::string& name) const {
  for (const Line& l : lines_)
    if (l.name == name) return l;
  throw Error("mooring: no line named '" + name + "'");
}

const CatenarySolution& Mooring::solution(const std::string& line) const { return find(line).sol; }

double Mooring::length(const std::string& line) const { return find(line).cat.length; }

}  // namespace moonpool::station
