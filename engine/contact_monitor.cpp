#include "engine/contact_monitor.hpp"

#include <algorithm>
#include <cmath>

#include "engine/error.hpp"

namespace moonpool {
namespace {

std::pair<int, int> keyOf(BodyId a, BodyId b) { return {std::min(a.index, b.index), std::max(a.index, b.index)}; }

// the larger of two values where NaN means "none yet"
double maxOf(double a, double b) { return std::isnan(a) || b > a ? b : a; }

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void pairProblems(const std::vector<BodyPairDef>& pairs, const std::string& field, const World& world,
                  std::vector<std::string>& out) {
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const BodyPairDef& p = pairs[i];
    if (world.find(p.a).index < 0) out.push_back(at + ".a: no body named '" + p.a + "'");
    if (world.find(p.b).index < 0) out.push_back(at + ".b: no body named '" + p.b + "'");
    if (p.a == p.b) out.push_back(at + ": a and b are the same body '" + p.a + "'");
    for (std::size_t j = 0; j < i; ++j)
      if ((pairs[j].a == p.a && pairs[j].b == p.b) || (pairs[j].a == p.b && pairs[j].b == p.a))
        out.push_back(at + ": the pair " + p.a + "/" + p.b + " is declared twice");
  }
}

}  // namespace

std::vector<std::string> ContactMonitorDef::validate(const World& world) const {
  std::vector<std::string> out;
  pairProblems(force_pairs, "force_pairs", world, out);
  pairProblems(clearance_pairs, "clearance_pairs", world, out);
  pairProblems(lift_pairs, "lift_pairs", world, out);
  pairProblems(resting, "resting", world, out);
  for (std::size_t i = 0; i < lift_pairs.size(); ++i) {
    const BodyId p = world.find(lift_pairs[i].a);
    if (p.index >= 0 && world.info(p).kind != BodyKind::Dynamic)
      out.push_back("lift_pairs[" + std::to_string(i) + "].a: the payload '" + lift_pairs[i].a +
                    "' must be a dynamic body");
  }
  if (!(min_force >= 0.0) || !std::isfinite(min_force)) out.push_back("min_force: must be >= 0 [N]");
  if (!(hoist_start >= 0.0) || !std::isfinite(hoist_start)) out.push_back("hoist_start: must be >= 0 [s]");
  return out;
}

ContactMonitor::ContactMonitor(const World& world, ContactMonitorDef def)
    : world_(world), def_(std::move(def)), t_prev_(world.time()) {
  if (const auto p = def_.validate(world_); !p.empty()) {
    std::string msg = "contact monitor: " + p.front();
    for (std::size_t i = 1; i < p.size(); ++i) msg += "; " + p[i];
    throw Error(msg);
  }
  auto declare = [&](const BodyPairDef& d) {
    const BodyId a = world_.find(d.a), b = world_.find(d.b);
    pair(a, b);
    declared_.push_back(keyOf(a, b));
    return keyOf(a, b);
  };
  for (const BodyPairDef& d : def_.force_pairs) force_keys_.push_back(declare(d));
  for (const BodyPairDef& d : def_.clearance_pairs) {
    declare(d);
    clearances_.push_back({world_.find(d.a), world_.find(d.b), d.a + "." + d.b});
  }
  for (const BodyPairDef& d : def_.lift_pairs) {
    Lift l;
    l.key = declare(d);
    l.subject = d.a + "." + d.b;
    lifts_.push_back(l);
  }
  std::sort(declared_.begin(), declared_.end());
  for (const BodyPairDef& d : def_.resting) {
    const BodyId a = world_.find(d.a), b = world_.find(d.b);
    if (!def_.all_pairs && !std::binary_search(declared_.begin(), declared_.end(), keyOf(a, b))) continue;
    Pair& p = pair(a, b);
    p.touching = true;
    p.t_start = p.first_start = t_prev_;
    p.episodes = 1;
  }
  const int n = world_.bodyCount();
  for (int i = 0; i < n; ++i) {
    prev_p_.push_back(world_.p_WCg(BodyId{i}));
    prev_v_.push_back(world_.velocity(BodyId{i}));
    prev_w_.push_back(world_.angularVelocity(BodyId{i}));
  }
}

ContactMonitor::Pair& ContactMonitor::pair(BodyId a, BodyId b) {
  auto [it, fresh] = pairs_.try_emplace(keyOf(a, b));
  if (fresh) {
    it->second.first = a;
    it->second.second = b;
    it->second.subject = name(a) + "." + name(b);
  }
  return it->second;
}

double ContactMonitor::approachVelocity(const Pair& p, const Vec3& p_W) const {
  // normal from first towards second, from the geometry after the step; when the query cannot
  // measure the pair (two meshes), the contact force on first points along -n
  Vec3 n_W;
  if (!std::isfinite(world_.distance(p.first, p.second, nullptr, nullptr, &n_W)))
    n_W = -p.F_first_W.normalized();
  // velocities from before the step: the impulse of this step has not yet acted on them
  auto v = [&](BodyId id) {
    const int i = id.index;
    return Vec3(prev_v_[i] + prev_w_[i].cross(p_W - prev_p_[i]));
  };
  return (v(p.first) - v(p.second)).dot(n_W);
}

void ContactMonitor::start(Pair& p, const Vec3& p_W, std::vector<Event>& events) {
  // the episode begins with the step that carries its first impulse: the step from t_prev_
  const double t = t_prev_;
  p.touching = true;
  p.t_start = t;
  p.peak = 0.0;
  p.impulse = 0.0;
  ++p.episodes;
  if (std::isnan(p.first_start)) p.first_start = t;
  const double v = approachVelocity(p, p_W);
  p.max_impact_velocity = maxOf(p.max_impact_velocity, v);
  for (Lift& l : lifts_)
    if (l.key == keyOf(p.first, p.second) && !std::isnan(l.t_lift)) {
      ++l.recontacts;
      l.max_impact_velocity = maxOf(l.max_impact_velocity, v);
    }
  events.push_back(Event{t, "contact_start", p.subject,
                         p.subject + " touch at " + fmt(v) + " m/s",
                         {{"relative_normal_velocity_m_per_s", v},
                          {"x_m", p_W.x()},
                          {"y_m", p_W.y()},
                          {"z_m", p_W.z()}}});
}

void ContactMonitor::end(Pair& p, std::vector<Event>& events) {
  // and ends with the last step that carried force, which ended at t_prev_
  const double t = t_prev_;
  p.touching = false;
  const double duration = t - p.t_start;
  p.last_end = t;
  p.total_duration += duration;
  p.max_impulse = std::max(p.max_impulse, p.impulse);
  events.push_back(Event{t, "contact_end", p.subject,
                         p.subject + " part after " + fmt(duration) + " s, peak " + fmt(p.peak) + " N",
                         {{"peak_force_N", p.peak}, {"impulse_N_s", p.impulse}, {"duration_s", duration}}});
  for (Lift& l : lifts_) {
    if (l.key != keyOf(p.first, p.second)) continue;
    if (!std::isnan(l.t_lift)) {
      l.duration += duration;
    } else if (t >= def_.hoist_start) {
      l.t_lift = t;
      events.push_back(Event{t, "lift_off", l.subject, l.subject + " lift-off", {}});
    }
  }
}

void ContactMonitor::observe(double t, std::vector<Event>& events) {
  const double dt = t - t_prev_;
  for (auto& [key, p] : pairs_) {
    p.force = 0.0;
    p.F_first_W.setZero();
  }
  std::map<std::pair<int, int>, Vec3> points;  // contact points of this step
  for (const ContactReport& r : world_.contacts()) {
    const auto key = keyOf(r.a, r.b);
    if (!def_.all_pairs && !std::binary_search(declared_.begin(), declared_.end(), key)) continue;
    Pair& p = pair(r.a, r.b);
    p.force = r.normal_force;
    p.F_first_W = p.first == r.a ? r.F_a_W : Vec3(-r.F_a_W);
    points[key] = r.p_W;
  }
  // transitions in key order, so that events come in a deterministic order
  for (auto& [key, p] : pairs_) {
    const bool touching = p.force > def_.min_force;
    if (touching && !p.touching) start(p, points.at(key), events);
    if (!touching && p.touching) end(p, events);
    if (!touching) continue;
    p.peak = std::max(p.peak, p.force);
    p.max_peak = std::max(p.max_peak, p.force);
    p.impulse += p.force * dt;
    for (Lift& l : lifts_)
      if (l.key == key && !std::isnan(l.t_lift)) l.max_force = std::max(l.max_force, p.force);
  }
  for (Clearance& c : clearances_) {
    c.now = world_.distance(c.a, c.b);
    if (std::isnan(c.min) || c.now < c.min) {
      c.min = c.now;
      c.t_min = t;
    }
  }
  for (Lift& l : lifts_) {
    if (std::isnan(l.t_lift)) continue;
    const Pair& p = pairs_.at(l.key);
    const double d = world_.distance(p.first, p.second);
    if (std::isnan(l.min_clearance) || d < l.min_clearance) {
      l.min_clearance = d;
      l.t_min_clearance = t;
    }
  }
  for (int i = 0; i < world_.bodyCount(); ++i) {
    prev_p_[i] = world_.p_WCg(BodyId{i});
    prev_v_[i] = world_.velocity(BodyId{i});
    prev_w_[i] = world_.angularVelocity(BodyId{i});
  }
  t_prev_ = t;
}

void ContactMonitor::addChannels(ChannelSet& channels) const {
  for (std::size_t i = 0; i < def_.force_pairs.size(); ++i) {
    const BodyPairDef& d = def_.force_pairs[i];
    const Pair* p = &pairs_.at(force_keys_[i]);
    // the force on the declared a from b
    const double sign = name(p->first) == d.a ? 1.0 : -1.0;
    const std::string base = "contact." + d.a + "." + d.b;
    channels.add(base + ".force", "N", "normal contact force between " + d.a + " and " + d.b + " in the last step",
                 [p] { return p->force; });
    const char* xyz[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
      channels.add(base + ".f" + xyz[k], "N",
                   "contact force on " + d.a + " from " + d.b + " in the last step, " + xyz[k] + " in W",
                   [p, sign, k] { return sign * p->F_first_W[k]; });
  }
  for (const Clearance& c : clearances_) {
    const Clearance* cp = &c;
    channels.add("clearance." + c.subject, "m",
                 "signed minimum distance between " + name(c.a) + " and " + name(c.b) + " (negative: penetration)",
                 [cp] { return cp->now; });
  }
}

void ContactMonitor::summarize(std::vector<SummaryItem>& out, std::span<const Event>) const {
  auto num = [&](const std::string& section, const std::string& subject, const std::string& key, double v) {
    out.push_back(SummaryItem{section, subject, key, v, {}});
  };
  for (const auto& [key, p] : pairs_) {
    if (p.episodes == 0) continue;
    // an episode still running at the end counts up to the last step
    const double ongoing = p.touching ? t_prev_ - p.t_start : 0.0;
    num("contacts", p.subject, "count", p.episodes);
    num("contacts", p.subject, "first_contact_s", p.first_start);
    num("contacts", p.subject, "last_contact_end_s", p.last_end);
    num("contacts", p.subject, "total_duration_s", p.total_duration + ongoing);
    num("contacts", p.subject, "max_peak_force_N", p.max_peak);
    num("contacts", p.subject, "max_impulse_N_s", std::max(p.max_impulse, p.touching ? p.impulse : 0.0));
    num("contacts", p.subject, "max_impact_velocity_m_per_s", p.max_impact_velocity);
    if (p.touching) out.push_back(SummaryItem{"contacts", p.subject, "in_contact_at_end", 0.0, "yes"});
  }
  for (const Lift& l : lifts_) {
    const Pair& p = pairs_.at(l.key);
    if (std::isnan(l.t_lift)) {
      out.push_back(SummaryItem{"contacts", l.subject, "lift_off_s", 0.0, "none"});
      continue;
    }
    const double ongoing = p.touching ? t_prev_ - p.t_start : 0.0;
    num("contacts", l.subject, "lift_off_s", l.t_lift);
    num("contacts", l.subject, "recontacts", l.recontacts);
    num("contacts", l.subject, "recontact_duration_s", l.duration + ongoing);
    num("contacts", l.subject, "recontact_max_force_N", l.max_force);
    num("contacts", l.subject, "recontact_max_impact_velocity_m_per_s", l.max_impact_velocity);
    num("contacts", l.subject, "min_clearance_after_lift_off_m", l.min_clearance);
    num("contacts", l.subject, "t_min_clearance_after_lift_off_s", l.t_min_clearance);
  }
  for (const Clearance& c : clearances_) {
    num("clearance", c.subject, "min_m", c.min);
    num("clearance", c.subject, "t_min_s", c.t_min);
  }
}

}  // namespace moonpool
