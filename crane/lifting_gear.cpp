#include "crane/lifting_gear.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "engine/error.hpp"
#include "engine/problems.hpp"

namespace moonpool::crane {

namespace {

// tension of a tension-only spring-damper: zero while the line is not stretched, and never
// pushing when the damper would (d_rate, L_rate: rates of the distance and of the length)
double lineTension(double d, double L, double k, double c, double d_rate, double L_rate) {
  const double e = d - L;
  if (e <= 0.0) return 0.0;
  return std::max(0.0, k * e + c * (d_rate - L_rate));
}

BodyId bodyNamed(const World& world, const std::string& name, const std::string& who) {
  const BodyId id = world.find(name);
  if (id.index < 0) throw Error("lifting gear: " + who + " refers to body '" + name + "', which does not exist");
  return id;
}

bool dynamic(const World& world, BodyId id) {
  return id.index >= 0 && world.info(id).kind == BodyKind::Dynamic;
}

void push(const World& world, ForceAccumulator& acc, BodyId id, const Vec3& F_W, const Vec3& p_W) {
  if (dynamic(world, id)) acc.addAtPoint(id.index, F_W, p_W, world.p_WCg(id));
}

Vec3 pointW(const World& world, BodyId id, const Vec3& p) {
  return id.index >= 0 ? Vec3(world.X_WB(id) * p) : p;
}

Vec3 pointVelocity(const World& world, BodyId id, const Vec3& p_W) {
  return id.index >= 0 ? world.velocityAt(id, p_W) : Vec3::Zero();
}

// slack and snap-load detection of one line
struct SlackWatch {
  bool started = false, slack = false, snapping = false;
  double last = 0.0, peak = 0.0, t_peak = 0.0, max_snap = 0.0;
  int slack_count = 0;

  void update(double t, double T, const std::string& kind, const std::string& name, std::vector<Event>& events) {
    if (!started) {
      started = true;
      slack = T <= 0.0;
    } else if (!slack && T <= 0.0) {
      slack = true;
      snapping = false;
      ++slack_count;
      events.push_back(Event{t, "slack", name, kind + " '" + name + "' went slack", {{"tension_before_N", last}}});
    } else if (slack && T > 0.0) {
      // tightening again: follow the tension to its peak
      slack = false;
      snapping = true;
      peak = T;
      t_peak = t;
    } else if (snapping) {
      if (T >= peak) {
        peak = T;
        t_peak = t;
      } else {
        snapping = false;
        max_snap = std::max(max_snap, peak);
        events.push_back(Event{t_peak, "snap_load", name, kind + " '" + name + "' tightened after slack",
                               {{"peak_tension_N", peak}}});
      }
    }
    last = T;
  }
};

}  // namespace

std::vector<std::string> WireDef::validate() const {
  std::vector<std::string> p;
  const std::string w = "wire '" + name + "'";
  need(p, !name.empty(), "wire: name is empty");
  need(p, !crane.empty(), w + ": crane is empty");
  need(p, !end_body.empty(), w + ": end_body is empty");
  need(p, p_BE.allFinite(), w + ": p_BE is not finite");
  need(p, EA > 0.0 && std::isfinite(EA), w + ": EA must be > 0 N");
  need(p, damping_fraction >= 0.0 && std::isfinite(damping_fraction), w + ": damping_fraction must be >= 0 s");
  for (std::string& s : winch.validate(w)) p.push_back(std::move(s));
  return p;
}

std::vector<std::string> SlingDef::validate() const {
  std::vector<std::string> p;
  const std::string s = "sling '" + name + "'";
  need(p, !name.empty(), "sling: name is empty");
  need(p, !hook.empty(), s + ": hook is empty");
  need(p, !payload.empty(), s + ": payload is empty");
  need(p, p_HA.allFinite() && p_PL.allFinite(), s + ": p_HA or p_PL is not finite");
  need(p, EA > 0.0 && std::isfinite(EA), s + ": EA must be > 0 N");
  need(p, length > 0.0 && std::isfinite(length), s + ": length must be > 0 m");
  need(p, damping_fraction >= 0.0 && std::isfinite(damping_fraction), s + ": damping_fraction must be >= 0 s");
  return p;
}

std::vector<std::string> TuggerDef::validate() const {
  std::vector<std::string> p;
  const std::string g = "tugger '" + name + "'";
  need(p, !name.empty(), "tugger: name is empty");
  need(p, !body.empty(), g + ": body is empty");
  need(p, p_AA.allFinite() && p_BT.allFinite(), g + ": p_AA or p_BT is not finite");
  if (mode == TuggerMode::ConstantTension) {
    need(p, tension >= 0.0 && std::isfinite(tension), g + ": tension must be >= 0 N");
  } else {
    need(p, stiffness > 0.0 && std::isfinite(stiffness), g + ": stiffness must be > 0 N/m");
    need(p, length > 0.0 && std::isfinite(length), g + ": length must be > 0 m");
    need(p, damping_fraction >= 0.0 && std::isfinite(damping_fraction), g + ": damping_fraction must be >= 0 s");
  }
  return p;
}

std::vector<std::string> LiftingGearDef::validate() const {
  std::vector<std::string> p;
  std::map<std::string, int> names;
  auto add = [&](std::vector<std::string> more, const std::string& name) {
    for (std::string& s : more) p.push_back(std::move(s));
    if (++names[name] == 2) p.push_back("lifting gear: the name '" + name + "' is used twice");
  };
  for (const CraneDef& c : cranes) add(c.validate(), c.name);
  for (const WireDef& w : wires) {
    add(w.validate(), w.name);
    const bool known = std::any_of(cranes.begin(), cranes.end(), [&](const CraneDef& c) { return c.name == w.crane; });
    need(p, known, "wire '" + w.name + "': crane '" + w.crane + "' is not defined");
  }
  for (const SlingDef& s : slings) add(s.validate(), s.name);
  for (const TuggerDef& t : tuggers) add(t.validate(), t.name);
  return p;
}

struct LiftingGear::CraneState {
  Crane crane;
  BodyId vessel;
  Vec3 p_WT = Vec3::Zero(), v_WT = Vec3::Zero();
  double t = 0.0;
  bool started = false;
};

struct LiftingGear::WireState {
  WireDef def;
  int crane = -1;
  Winch winch;
  BodyId end;
  double tension = 0.0, max_tension = 0.0, angle = 0.0;
  SlackWatch watch;
};

// a sling or a tugger: between a point a (on a body, or fixed in W) and a point b on a body
struct LiftingGear::LineState {
  std::string name;
  BodyId a, b;
  Vec3 p_a = Vec3::Zero(), p_b = Vec3::Zero();  // in the frames of a (or W) and b [m]
  bool constant_tension = false;
  double T_set = 0.0;                // constant tension [N]
  double k = 0.0, c = 0.0, L = 0.0;  // spring lines
  double tension = 0.0, max_tension = 0.0;
  SlackWatch watch;
};

LiftingGear::LiftingGear(const LiftingGearDef& def, const World& world, double dt) {
  if (auto p = def.validate(); !p.empty()) {
    std::string msg = "lifting gear definition has problems:";
    for (const std::string& s : p) msg += "\n  " + s;
    throw Error(msg);
  }
  for (const CraneDef& c : def.cranes) {
    const BodyId vessel = c.vessel.empty() ? BodyId{} : bodyNamed(world, c.vessel, "crane '" + c.name + "'");
    cranes_.push_back(std::make_unique<CraneState>(CraneState{Crane(c), vessel, Vec3::Zero(), Vec3::Zero(), 0.0, false}));
  }
  for (const WireDef& w : def.wires) {
    const auto it = std::find_if(def.cranes.begin(), def.cranes.end(), [&](const CraneDef& c) { return c.name == w.crane; });
    const BodyId end = bodyNamed(world, w.end_body, "wire '" + w.name + "'");
    wires_.push_back(std::make_unique<WireState>(
        WireState{w, static_cast<int>(it - def.cranes.begin()), Winch(w.winch), end, 0.0, 0.0, 0.0, SlackWatch{}}));
  }
  for (const SlingDef& s : def.slings) {
    auto line = std::make_unique<LineState>();
    line->name = s.name;
    line->a = bodyNamed(world, s.hook, "sling '" + s.name + "'");
    line->b = bodyNamed(world, s.payload, "sling '" + s.name + "'");
    line->p_a = s.p_HA;
    line->p_b = s.p_PL;
    line->L = s.length;
    line->k = s.EA / s.length;
    line->c = s.damping_fraction * line->k;
    slings_.push_back(std::move(line));
  }
  for (const TuggerDef& g : def.tuggers) {
    auto line = std::make_unique<LineState>();
    line->name = g.name;
    line->a = g.anchor_body.empty() ? BodyId{} : bodyNamed(world, g.anchor_body, "tugger '" + g.name + "'");
    line->b = bodyNamed(world, g.body, "tugger '" + g.name + "'");
    line->p_a = g.p_AA;
    line->p_b = g.p_BT;
    line->constant_tension = g.mode == TuggerMode::ConstantTension;
    line->T_set = g.tension;
    line->k = g.stiffness;
    line->L = g.length;
    line->c = g.damping_fraction * g.stiffness;
    tuggers_.push_back(std::move(line));
  }
  // payloads in slings under a wire's hook
  for (const SlingDef& s : def.slings) {
    if (std::any_of(pendulums_.begin(), pendulums_.end(), [&](const Pendulum& p) { return p.payload == s.payload; }))
      continue;
    for (std::size_t w = 0; w < def.wires.size(); ++w)
      if (def.wires[w].end_body == s.hook) {
        pendulums_.push_back(Pendulum{s.payload, world.find(s.payload), static_cast<int>(w)});
        break;
      }
  }
  stable_step_ = checkStability(world, dt);
}

LiftingGear::~LiftingGear() = default;

double LiftingGear::checkStability(const World& world, double dt) const {
  struct Load {
    double k = 0.0, c = 0.0, k_max = 0.0;
    std::string stiffest;
  };
  std::map<int, Load> loads;
  auto add = [&](BodyId id, double k, double c, const std::string& what) {
    if (!dynamic(world, id)) return;
    Load& l = loads[id.index];
    l.k += k;
    l.c += c;
    if (k > l.k_max) {
      l.k_max = k;
      l.stiffest = what;
    }
  };
  for (const auto& w : wires_) {
    // stiffest at the shortest length the winch allows
    const double k = 1.0 / (w->def.winch.min_length / w->def.EA + 1.0 / cranes_[w->crane]->crane.def().k0);
    const std::string what = "wire '" + w->def.name + "'";
    add(w->end, k, w->def.damping_fraction * k, what);
    add(cranes_[w->crane]->vessel, k, w->def.damping_fraction * k, what);
  }
  for (const auto& s : slings_) {
    add(s->a, s->k, s->c, "sling '" + s->name + "'");
    add(s->b, s->k, s->c, "sling '" + s->name + "'");
  }
  for (const auto& g : tuggers_)
    if (!g->constant_tension) {
      add(g->a, g->k, g->c, "tugger '" + g->name + "'");
      add(g->b, g->k, g->c, "tugger '" + g->name + "'");
    }
  double stable = std::numeric_limits<double>::infinity();
  for (const auto& [index, l] : loads) {
    const BodyInfo& info = world.info(BodyId{index});
    const double m = info.mass.mass;
    const double omega = std::sqrt(l.k / m);
    // explicit springs need omega dt < 1; explicit dampers c dt / m < 1
    const double dt_k = 1.0 / omega, dt_c = m / l.c;
    stable = std::min({stable, dt_k, dt_c});
    if (omega * dt >= 1.0 || l.c * dt >= m)
      throw Error("lifting gear: " + l.stiffest + " on body '" + info.name + "' (m = " + shortNumber(m) +
                  " kg, lines with sum k = " + shortNumber(l.k) + " N/m, sum c = " + shortNumber(l.c) + " N s/m) is too stiff for dt = " +
                  shortNumber(dt) + " s: omega dt = " + shortNumber(omega * dt) + ", c dt / m = " + shortNumber(l.c * dt / m) +
                  "; it needs dt < " + shortNumber(std::min(dt_k, dt_c)) + " s (or a heavier body, a softer line)");
  }
  return stable;
}

std::vector<std::string> LiftingGear::sources() const {
  std::vector<std::string> s;
  if (!wires_.empty()) s.push_back("wire");
  if (!slings_.empty()) s.push_back("slings");
  if (!tuggers_.empty()) s.push_back("tugger");
  return s;
}

void LiftingGear::compute(const StepContext& ctx, std::span<ForceAccumulator> out) {
  const World& world = ctx.world;
  std::size_t slot = 0;
  for (auto& c : cranes_) {
    if (c->started) c->crane.advance(ctx.t - c->t);
    c->started = true;
    c->t = ctx.t;
    const Pose X_WV = c->vessel.index >= 0 ? world.X_WB(c->vessel) : Pose::Identity();
    c->p_WT = X_WV * c->crane.p_VT();
    c->v_WT = X_WV.linear() * c->crane.v_VT() + pointVelocity(world, c->vessel, c->p_WT);
  }
  if (!wires_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& w : wires_) {
      const CraneState& c = *cranes_[w->crane];
      const Vec3 p_WE = pointW(world, w->end, w->def.p_BE);
      const Vec3 r = p_WE - c.p_WT;
      const double d = r.norm();
      if (w->def.winch.mode == WinchMode::ConstantTension)
        w->winch.holdTension(ctx.t, d, w->def.EA, c.crane.def().k0);
      else
        w->winch.update(ctx.t, c.p_WT.z(), c.v_WT.z());
      const Vec3 u = d > 0.0 ? Vec3(r / d) : Vec3(0, 0, -1);  // tip to end
      const double L = w->winch.length();
      const double k = 1.0 / (L / w->def.EA + 1.0 / c.crane.def().k0);
      const double d_rate = u.dot(pointVelocity(world, w->end, p_WE) - c.v_WT);
      w->tension = lineTension(d, L, k, w->def.damping_fraction * k, d_rate, w->winch.lengthRate());
      w->max_tension = std::max(w->max_tension, w->tension);
      w->angle = std::acos(std::clamp(-u.z(), -1.0, 1.0));
      push(world, acc, w->end, -w->tension * u, p_WE);
      push(world, acc, c.vessel, w->tension * u, c.p_WT);
      w->watch.update(ctx.t, w->tension, "wire", w->def.name, ctx.events);
    }
  }
  auto line = [&](LineState& l, ForceAccumulator& acc, const std::string& kind) {
    const Vec3 p_a = pointW(world, l.a, l.p_a), p_b = pointW(world, l.b, l.p_b);
    const Vec3 r = p_b - p_a;
    const double d = r.norm();
    const Vec3 u = d > 0.0 ? Vec3(r / d) : Vec3(0, 0, -1);  // a to b
    if (l.constant_tension) {
      l.tension = l.T_set;
    } else {
      const double d_rate = u.dot(pointVelocity(world, l.b, p_b) - pointVelocity(world, l.a, p_a));
      l.tension = lineTension(d, l.L, l.k, l.c, d_rate, 0.0);
      l.watch.update(ctx.t, l.tension, kind, l.name, ctx.events);
    }
    l.max_tension = std::max(l.max_tension, l.tension);
    push(world, acc, l.a, l.tension * u, p_a);
    push(world, acc, l.b, -l.tension * u, p_b);
  };
  if (!slings_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& s : slings_) line(*s, acc, "sling");
  }
  if (!tuggers_.empty()) {
    ForceAccumulator& acc = out[slot++];
    for (auto& g : tuggers_) line(*g, acc, "tugger");
  }
  for (Pendulum& p : pendulums_) {
    const Vec3 r = world.p_WCg(p.body) - cranes_[wires_[p.wire]->crane]->p_WT;
    p.angle = std::atan2(r.head<2>().norm(), -r.z());
  }
}

void LiftingGear::addChannels(ChannelSet& channels) const {
  for (const auto& c : cranes_) {
    const CraneState* s = c.get();
    const std::string n = s->crane.def().name;
    const std::string frame = " of crane '" + n + "', W";
    channels.add(n + ".tip_x", "m", "crane tip x" + frame, [s] { return s->p_WT.x(); });
    channels.add(n + ".tip_y", "m", "crane tip y" + frame, [s] { return s->p_WT.y(); });
    channels.add(n + ".tip_z", "m", "crane tip z" + frame, [s] { return s->p_WT.z(); });
    channels.add(n + ".slew", "rad", "slew angle about the vessel z axis", [s] { return s->crane.slew(); });
    channels.add(n + ".luff", "rad", "boom elevation above the vessel's horizontal", [s] { return s->crane.luff(); });
  }
  for (const auto& w : wires_) {
    const WireState* s = w.get();
    const std::string n = s->def.name;
    channels.add(n + ".tension", "N", "tension of wire '" + n + "'", [s] { return s->tension; });
    channels.add(n + ".length", "m", "unstretched length of wire '" + n + "' as the winch sets it",
                 [s] { return s->winch.length(); });
    channels.add(n + ".paid_out", "m", "wire '" + n + "' paid out since the start", [s] { return s->winch.paidOut(); });
    channels.add(n + ".angle", "rad", "angle of wire '" + n + "' from the vertical below the crane tip",
                 [s] { return s->angle; });
  }
  for (const auto& l : slings_) {
    const LineState* s = l.get();
    channels.add(s->name + ".tension", "N", "tension of sling '" + s->name + "'", [s] { return s->tension; });
  }
  for (const auto& l : tuggers_) {
    const LineState* s = l.get();
    channels.add(s->name + ".tension", "N", "tension of tugger '" + s->name + "'", [s] { return s->tension; });
  }
  for (const Pendulum& p : pendulums_) {
    const Pendulum* s = &p;
    channels.add(p.payload + ".pendulum_angle", "rad",
                 "angle from the vertical through the crane tip to the centre of gravity of '" + p.payload + "'",
                 [s] { return s->angle; });
  }
}

void LiftingGear::summarize(std::vector<SummaryItem>& out) const {
  auto lineItems = [&](const std::string& name, double max_tension, const SlackWatch& w) {
    out.push_back(SummaryItem{"lifting_gear", name, "max_tension_N", max_tension, {}});
    out.push_back(SummaryItem{"lifting_gear", name, "slack_events", static_cast<double>(w.slack_count), {}});
    out.push_back(SummaryItem{"lifting_gear", name, "max_snap_load_N", w.max_snap, {}});
  };
  for (const auto& w : wires_) lineItems(w->def.name, w->max_tension, w->watch);
  for (const auto& s : slings_) lineItems(s->name, s->max_tension, s->watch);
  for (const auto& g : tuggers_)
    out.push_back(SummaryItem{"lifting_gear", g->name, "max_tension_N", g->max_tension, {}});
}

void LiftingGear::lines(const World& world, std::vector<std::vector<Vec3>>& out) const {
  for (const auto& w : wires_) out.push_back({cranes_[w->crane]->p_WT, pointW(world, w->end, w->def.p_BE)});
  for (const auto* lines : {&slings_, &tuggers_})
    for (const auto& l : *lines) out.push_back({pointW(world, l->a, l->p_a), pointW(world, l->b, l->p_b)});
}

Crane& LiftingGear::crane(const std::string& name) {
  for (auto& c : cranes_)
    if (c->crane.def().name == name) return c->crane;
  throw Error("lifting gear: no crane named '" + name + "'");
}

Winch& LiftingGear::winch(const std::string& wire) {
  for (auto& w : wires_)
    if (w->def.name == wire) return w->winch;
  throw Error("lifting gear: no wire named '" + wire + "'");
}

const LiftingGear::LineState* LiftingGear::findLine(const std::string& name) const {
  for (const auto& s : slings_)
    if (s->name == name) return s.get();
  for (const auto& g : tuggers_)
    if (g->name == name) return g.get();
  return nullptr;
}

double LiftingGear::tension(const std::string& line) const {
  for (const auto& w : wires_)
    if (w->def.name == line) return w->tension;
  if (const LineState* l = findLine(line)) return l->tension;
  throw Error("lifting gear: no wire, sling or tugger named '" + line + "'");
}

Vec3 LiftingGear::tipPosition(const std::string& name) const {
  for (const auto& c : cranes_)
    if (c->crane.def().name == name) return c->p_WT;
  throw Error("lifting gear: no crane named '" + name + "'");
}

}  // namespace moonpool::crane
