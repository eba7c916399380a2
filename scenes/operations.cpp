#include "scenes/operations.hpp"

#include "scenes/criteria.hpp"

#include <charconv>
#include <limits>
#include <sstream>
#include <tuple>
#include <numbers>

namespace moonpool::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<BodyPairDef> readPairs(Reader& r, const std::string& key) {
  std::vector<BodyPairDef> out;
  const Node* n = r.node(key);
  if (!n) return out;
  if (n->kind != Node::Kind::Sequence) r.fail(key, "expected a list of pairs [[a, b], ...]");
  for (const Node& item : n->items) {
    if (item.kind != Node::Kind::Sequence || item.items.size() != 2 || item.items[0].kind != Node::Kind::Scalar ||
        item.items[1].kind != Node::Kind::Scalar)
      r.fail(key, "expected a list of pairs [[a, b], ...]");
    out.push_back(BodyPairDef{item.items[0].scalar, item.items[1].scalar});
  }
  return out;
}

crane::WinchDef readWinch(Reader& w) {
  crane::WinchDef d;
  d.mode = w.choice("mode", {"speed", "constant_tension"}, "speed") == "speed" ? crane::WinchMode::Speed
                                                                              : crane::WinchMode::ConstantTension;
  d.length = w.number("length", d.length);
  d.min_length = w.number("min_length", d.min_length);
  d.max_length = w.number("max_length", d.max_length);
  d.max_speed = w.number("max_speed", d.max_speed);
  d.acceleration = w.number("acceleration", d.acceleration);
  for (const auto& row : w.rows("runs", 3)) d.runs.push_back({row[0], row[1], row[2]});
  d.constant_tension = w.number("constant_tension", d.constant_tension);
  d.heave_compensation = w.flag("heave_compensation", d.heave_compensation);
  d.compensation_residual = w.number("compensation_residual", d.compensation_residual);
  w.finish();
  w.failOn(d.validate("winch"));
  return d;
}

}  // namespace

crane::LiftingGearDef readLifting(Reader& r) {
  crane::LiftingGearDef def;
  for (Reader& c : r.maps("cranes")) {
    crane::CraneDef d;
    if (!c.has("name")) c.fail("", "a crane needs a name");
    d.name = c.text("name", d.name);
    d.vessel = c.text("vessel", "");
    d.p_VP = c.vec3("pedestal", d.p_VP);
    d.tower_height = c.number("tower_height", d.tower_height);
    d.boom_length = c.number("boom_length", d.boom_length);
    d.slew = c.quantity("slew", "slew_deg", kDeg).value_or(d.slew);
    d.luff = c.quantity("luff", "luff_deg", kDeg).value_or(d.luff);
    d.min_luff = c.quantity("min_luff", "min_luff_deg", kDeg).value_or(d.min_luff);
    d.max_luff = c.quantity("max_luff", "max_luff_deg", kDeg).value_or(d.max_luff);
    d.max_slew_rate = c.number("max_slew_rate", d.max_slew_rate);
    d.max_slew_acceleration = c.number("max_slew_acceleration", d.max_slew_acceleration);
    d.max_luff_rate = c.number("max_luff_rate", d.max_luff_rate);
    d.max_luff_acceleration = c.number("max_luff_acceleration", d.max_luff_acceleration);
    d.k0 = c.number("k0", std::numeric_limits<double>::infinity());
    c.finish();
    c.failOn(d.validate());
    def.cranes.push_back(d);
  }
  for (Reader& w : r.maps("wires")) {
    crane::WireDef d;
    if (!w.has("name")) w.fail("", "a wire needs a name");
    d.name = w.text("name", d.name);
    d.crane = w.text("crane", "");
    d.end_body = w.text("end_body", "");
    d.p_BE = w.vec3("end_point", d.p_BE);
    d.EA = w.number("EA", d.EA);
    d.damping_fraction = w.number("damping_fraction", d.damping_fraction);
    Reader winch = w.map("winch");
    d.winch = readWinch(winch);
    w.finish();
    w.failOn(d.validate());
    def.wires.push_back(d);
  }
  for (Reader& s : r.maps("slings")) {
    crane::SlingDef d;
    if (!s.has("name")) s.fail("", "a sling needs a name");
    d.name = s.text("name", d.name);
    d.hook = s.text("hook", "");
    d.p_HA = s.vec3("hook_point", d.p_HA);
    d.payload = s.text("payload", "");
    d.p_PL = s.vec3("lift_point", d.p_PL);
    d.EA = s.number("EA", d.EA);
    d.length = s.number("length", d.length);
    d.damping_fraction = s.number("damping_fraction", d.damping_fraction);
    s.finish();
    s.failOn(d.validate());
    def.slings.push_back(d);
  }
  for (Reader& t : r.maps("tuggers")) {
    crane::TuggerDef d;
    if (!t.has("name")) t.fail("", "a tugger needs a name");
    d.name = t.text("name", d.name);
    d.anchor_body = t.text("anchor_body", "");
    d.p_AA = t.vec3("anchor", d.p_AA);
    d.body = t.text("body", "");
    d.p_BT = t.vec3("point", d.p_BT);
    d.mode = t.choice("mode", {"constant_tension", "spring"}, "constant_tension") == "spring"
                 ? crane::TuggerMode::Spring
                 : crane::TuggerMode::ConstantTension;
    d.tension = t.number("tension", d.tension);
    d.stiffness = t.number("stiffness", d.stiffness);
    d.length = t.number("length", d.length);
    d.damping_fraction = t.number("damping_fraction", d.damping_fraction);
    t.finish();
    t.failOn(d.validate());
    def.tuggers.push_back(d);
  }
  r.finish();
  r.failOn(def.validate());
  return def;
}

ContactMonitorDef readContacts(Reader& r) {
  ContactMonitorDef d;
  d.all_pairs = r.flag("all_pairs", d.all_pairs);
  d.force_pairs = readPairs(r, "force_pairs");
  d.clearance_pairs = readPairs(r, "clearance_pairs");
  d.lift_pairs = readPairs(r, "lift_pairs");
  d.min_force = r.number("min_force", d.min_force);
  d.hoist_start = r.number("hoist_start", d.hoist_start);
  r.finish();
  return d;
}

std::vector<crane::ActionDef> readOperation(Reader& parent, const std::string& key) {
  std::vector<crane::ActionDef> out;
  for (Reader& a : parent.maps(key)) {
    crane::ActionDef d;
    d.name = a.text("name", "");
    d.at = a.optNumber("at");
    if (a.has("when")) {
      // "channel < value" or "channel > value"
      std::istringstream is(a.text("when", ""));
      std::string channel, op, value, rest;
      is >> channel >> op >> value;
      double v = 0.0;
      const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
      if (channel.empty() || (op != "<" && op != ">") || r.ec != std::errc() || r.ptr != value.data() + value.size() ||
          (is >> rest))
        a.fail("when", "expected 'channel < value' or 'channel > value', e.g. 'payload.z < -5'");
      d.channel = channel;
      d.above = op == ">";
      d.value = v;
    }
    const bool winch = a.has("winch"), slew = a.has("slew"), luff = a.has("luff");
    const bool heave = a.has("heave_compensation"), release = a.has("release"), engage = a.has("engage");
    const bool setpoint = a.has("setpoint");
    if (int(winch) + int(slew) + int(luff) + int(heave) + int(release) + int(engage) + int(setpoint) != 1)
      a.fail("", "an action does one thing: winch, slew, luff, heave_compensation, release, engage or setpoint");
    if (winch) {
      d.kind = crane::ActionKind::WinchSpeed;
      d.target = a.text("winch", "");
      if (!a.has("speed")) a.fail("", "a winch action needs speed [m/s] (> 0 pays out)");
      d.amount = a.number("speed", 0.0);
    } else if (slew || luff) {
      d.kind = slew ? crane::ActionKind::Slew : crane::ActionKind::Luff;
      d.target = a.text(slew ? "slew" : "luff", "");
      const auto to = a.quantity("to", "to_deg", kDeg);
      if (!to) a.fail("", "a slew or luff action needs to / to_deg, the angle to go to");
      d.amount = *to;
      d.rate = a.quantity("rate", "rate_deg", kDeg).value_or(0.0);
    } else if (heave) {
      d.kind = crane::ActionKind::HeaveCompensation;
      d.target = a.text("heave_compensation", "");
      if (!a.has("on")) a.fail("", "a heave_compensation action needs on: true or false");
      d.on = a.flag("on", true);
    } else if (setpoint) {
      // a vessel's DP setpoint: where B's origin goes and the heading it takes
      d.kind = crane::ActionKind::Setpoint;
      d.target = a.text("setpoint", "");
      const std::vector<double> xy = a.numbers("position");
      if (xy.size() != 2) a.fail(a.has("position") ? "position" : "", "a setpoint action needs position: [x, y] [m]");
      const auto heading = a.quantity("heading", "heading_deg", kDeg);
      if (!heading) a.fail("", "a setpoint action needs heading / heading_deg");
      d.setpoint = Vec3(xy[0], xy[1], *heading);
    } else {
      d.kind = release ? crane::ActionKind::Release : crane::ActionKind::Engage;
      d.target = a.text(release ? "release" : "engage", "");
    }
    a.finish();
    a.failOn(d.validate());
    out.push_back(d);
  }
  return out;
}

}  // namespace moonpool::scene
