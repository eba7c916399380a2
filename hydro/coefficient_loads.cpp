#include "hydro/coefficient_loads.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "engine/error.hpp"

namespace moonpool::hydro {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

const char* flowName(FlowKind flow) { return flow == FlowKind::wind ? "wind" : "current"; }

// R4 turbine dimensions and estimates (see the header)
constexpr double kHubHeight = 119.0;          // above the tower base [m]
constexpr double kRotorOverhang = 7.1;        // hub upwind of the tower axis [m]
constexpr double kBladeSpan = 86.35;          // [m]
constexpr double kBladeMeanChord = 3.8;       // [m]
constexpr double kBladeMeanThickness = 1.1;   // [m]
constexpr double kBladeCdNormal = 1.2;        // flat blade section normal to the flow [-]
constexpr double kBladeCdEdgewise = 0.5;      // thick sections edgewise [-]
constexpr double kHubDiameter = 5.6;          // [m]
constexpr double kHubCd = 0.5;                // sphere [-]
constexpr double kNacelleLength = 20.0, kNacelleWidth = 8.0, kNacelleHeight = 8.0;  // [m]
constexpr double kNacelleCd = 1.0;            // box [-]
constexpr double kTowerHeight = 115.63;       // [m]
constexpr double kTowerBaseDiameter = 8.3, kTowerTopDiameter = 5.5;  // [m]
constexpr double kTowerCd = 0.65;             // supercritical smooth cylinder [-]
constexpr int kTowerSegments = 4;

}  // namespace

std::vector<std::string> CoefficientTable::validate() const {
  std::vector<std::string> out;
  if (angle.empty()) out.push_back("table: needs at least 1 row");
  if (angle.size() != c.size()) out.push_back("table: one row of coefficients per angle");
  for (std::size_t i = 0; i < angle.size(); ++i) {
    const std::string where = "table[" + std::to_string(i) + "]";
    if (!std::isfinite(angle[i])) out.push_back(where + ": angle must be finite");
    if (i > 0 && !(angle[i] > angle[i - 1])) out.push_back(where + ": angle must be greater than the previous row's");
    if (i < c.size() && !std::all_of(c[i].begin(), c[i].end(), [](double v) { return std::isfinite(v); }))
      out.push_back(where + ": coefficients must be finite");
  }
  if (angle.size() > 1 && !(angle.back() - angle.front() < kTwoPi))
    out.push_back("table: angles must span less than 360 deg (the table is periodic)");
  return out;
}

std::array<double, 6> CoefficientTable::at(double beta) const {
  if (angle.size() == 1) return c.front();
  // wrap beta into [angle0, angle0 + 2 pi); the last interval runs from the last row to the
  // first row plus 2 pi
  const double a0 = angle.front();
  double b = std::fmod(beta - a0, kTwoPi);
  if (b < 0.0) b += kTwoPi;
  b += a0;
  std::size_t hi = std::upper_bound(angle.begin(), angle.end(), b) - angle.begin();
  const std::size_t lo = hi - 1;
  const double a_lo = angle[lo];
  const double a_hi = hi < angle.size() ? angle[hi] : a0 + kTwoPi;
  if (hi == angle.size()) hi = 0;
  const double f = (b - a_lo) / (a_hi - a_lo);
  std::array<double, 6> out{};
  for (int k = 0; k < 6; ++k) out[k] = c[lo][k] + f * (c[hi][k] - c[lo][k]);
  return out;
}

std::vector<std::string> CoefficientLoadDef::validate() const {
  std::vector<std::string> out;
  if (name.empty()) out.push_back("name: is empty");
  if (body.empty()) out.push_back("body: is empty");
  if (!p_BR.allFinite()) out.push_back("point: must be finite [m]");
  if (!positiveFinite(area)) out.push_back("area: must be > 0 [m^2]");
  if (!positiveFinite(length)) out.push_back("length: must be > 0 [m]");
  if (!positiveFinite(density)) out.push_back("density: must be > 0 [kg/m^3]");
  for (std::string& s : table.validate()) out.push_back(std::move(s));
  return out;
}

CoefficientTable dragTable(double cda_x, double cda_y, bool along_flow, double step_deg) {
  CoefficientTable t;
  const int rows = static_cast<int>(std::lround(360.0 / step_deg));
  for (int i = 0; i < rows; ++i) {
    const double b = -kPi + kTwoPi * i / rows;
    const double cb = std::cos(b), sb = std::sin(b);
    t.angle.push_back(b);
    if (along_flow)
      t.c.push_back({cda_x * cb, cda_x * sb, 0.0, 0.0, 0.0, 0.0});
    else
      t.c.push_back({cda_x * cb * std::abs(cb), cda_y * sb * std::abs(sb), 0.0, 0.0, 0.0, 0.0});
  }
  return t;
}

std::vector<CoefficientLoadDef> turbineWindLoads(const std::string& body, const Eigen::Vector3d& p_B_base) {
  std::vector<CoefficientLoadDef> out;
  auto element = [&](const std::string& name, const Eigen::Vector3d& offset, CoefficientTable table) {
    CoefficientLoadDef d;
    d.name = name;
    d.body = body;
    d.flow = FlowKind::wind;
    d.p_BR = p_B_base + offset;
    d.area = 1.0;
    d.length = 1.0;
    d.density = kAirDensity;
    d.table = std::move(table);
    out.push_back(std::move(d));
  };
  const double hub_cda = kHubCd * kPi * kHubDiameter * kHubDiameter / 4.0;
  const double rotor_axial = kBladeCdNormal * 3.0 * kBladeSpan * kBladeMeanChord + hub_cda;
  const double rotor_in_plane = kBladeCdEdgewise * 3.0 * kBladeSpan * kBladeMeanThickness + hub_cda;
  element("turbine_rotor", {-kRotorOverhang, 0.0, kHubHeight}, dragTable(rotor_axial, rotor_in_plane, false));
  element("turbine_nacelle", {0.0, 0.0, kHubHeight},
          dragTable(kNacelleCd * kNacelleWidth * kNacelleHeight, kNacelleCd * kNacelleLength * kNacelleHeight, false));
  // tower segments: mean diameter of each, at its mid height
  const double dh = kTowerHeight / kTowerSegments;
  for (int i = 0; i < kTowerSegments; ++i) {
    const double h = (i + 0.5) * dh;
    const double d = kTowerBaseDiameter + (kTowerTopDiameter - kTowerBaseDiameter) * h / kTowerHeight;
    element("turbine_tower_" + std::to_string(i + 1), {0.0, 0.0, h}, dragTable(kTowerCd * d * dh, 0.0, true));
  }
  return out;
}

struct CoefficientLoads::Element {
  CoefficientLoadDef def;
  BodyId body;
  double speed = 0.0;  // last |v_rel| [m/s]
  bool first = false;  // the body's first element of its flow (its speed channel)
};

CoefficientLoads::CoefficientLoads(const std::vector<CoefficientLoadDef>& elements, const World& world,
                                   std::shared_ptr<const WindField> wind, std::shared_ptr<const Current> current)
    : wind_(std::move(wind)), current_(std::move(current)), max_force_(world.bodyCount(), {0.0, 0.0}) {
  std::set<std::pair<std::string, int>> seen;
  for (const CoefficientLoadDef& d : elements) {
    const std::string who = std::string(flowName(d.flow)) + " load '" + d.name + "' on '" + d.body + "'";
    if (auto p = d.validate(); !p.empty()) {
      std::string msg = who + " has problems:";
      for (const std::string& s : p) msg += "\n  " + s;
      throw Error(msg);
    }
    const BodyId id = world.find(d.body);
    if (id.index < 0) throw Error(who + ": the body does not exist");
    if (world.info(id).kind != BodyKind::Dynamic) throw Error(who + ": the body is static");
    if (d.flow == FlowKind::wind && !wind_) throw Error(who + ": the scene has no wind (environment.wind)");
    if (d.flow == FlowKind::current && !current_) throw Error(who + ": the scene has no current (environment.current)");
    auto e = std::make_unique<Element>();
    e->def = d;
    e->body = id;
    e->first = seen.insert({d.body, static_cast<int>(d.flow)}).second;
    (d.flow == FlowKind::wind ? has_wind_ : has_current_) = true;
    elements_.push_back(std::move(e));
  }
}

CoefficientLoads::~CoefficientLoads() = default;

std::vector<std::string> CoefficientLoads::sources() const {
  std::vector<std::string> out;
  if (has_wind_) out.push_back("wind");
  if (has_current_) out.push_back("current");
  return out;
}

void CoefficientLoads::compute(const StepContext& ctx, std::span<ForceAccumulator> out) {
  const World& world = ctx.world;
  ForceAccumulator* acc_wind = has_wind_ ? &out[0] : nullptr;
  ForceAccumulator* acc_current = has_current_ ? &out[has_wind_ ? 1 : 0] : nullptr;
  if (wind_) speed_10m_ = wind_->speed(10.0, ctx.t);
  std::vector<std::array<Eigen::Vector3d, 2>> F_sum(world.bodyCount(), {Vec3::Zero(), Vec3::Zero()});
  for (const auto& e : elements_) {
    const CoefficientLoadDef& d = e->def;
    const Pose X_WB = world.X_WB(e->body);
    const Vec3 p_WR = X_WB * d.p_BR;
    const Vec3 u_W = d.flow == FlowKind::wind ? wind_->velocity(p_WR.z(), ctx.t) : current_->velocity(p_WR);
    const Vec3 v_rel_W = u_W - world.velocityAt(e->body, p_WR);
    // heading frame H: the body's yaw only
    const double yaw = rpyFromRotation(X_WB.linear()).z();
    const Mat3 R_WH = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    const Vec3 v_H = R_WH.transpose() * v_rel_W;
    const double v2 = v_H.x() * v_H.x() + v_H.y() * v_H.y();
    e->speed = std::sqrt(v2);
    if (v2 == 0.0) continue;
    const std::array<double, 6> c = d.table.at(std::atan2(v_H.y(), v_H.x()));
    const double qa = 0.5 * d.density * v2 * d.area;
    const Vec3 F_W = R_WH * Vec3(c[0], c[1], c[2]) * qa;
    const Vec3 M_W = R_WH * Vec3(c[3], c[4], c[5]) * (qa * d.length);
    ForceAccumulator& acc = d.flow == FlowKind::wind ? *acc_wind : *acc_current;
    acc.addAtPoint(e->body.index, F_W, p_WR, world.p_WCg(e->body));
    acc.add(e->body.index, Wrench{Vec3::Zero(), M_W});
    F_sum[e->body.index][static_cast<int>(d.flow)] += F_W;
  }
  for (int b = 0; b < world.bodyCount(); ++b)
    for (int k = 0; k < 2; ++k)
      max_force_[b][k] = std::max(max_force_[b][k], std::hypot(F_sum[b][k].x(), F_sum[b][k].y()));
}

void CoefficientLoads::addChannels(ChannelSet& channels) const {
  if (wind_) channels.add("wind.speed_10m", "m/s", "wind speed at 10 m above still water, along its direction", [this] {
    return speed_10m_;
  });
  for (const auto& e : elements_) {
    if (!e->first) continue;
    const Element* p = e.get();
    const std::string flow = flowName(e->def.flow);
    channels.add(e->def.body + "." + flow + "_speed", "m/s",
                 "horizontal " + flow + " speed relative to the body at its load element '" + e->def.name + "'",
                 [p] { return p->speed; });
  }
}

void CoefficientLoads::summarize(std::vector<SummaryItem>& out) const {
  std::set<std::pair<int, int>> done;
  for (const auto& e : elements_) {
    const int b = e->body.index, k = static_cast<int>(e->def.flow);
    if (!done.insert({b, k}).second) continue;
    out.push_back({"wind_current", e->def.body, std::string("max_") + flowName(e->def.flow) + "_force_N",
                   max_force_[b][k], ""});
  }
}

double CoefficientLoads::relativeSpeed(const std::string& body, const std::string& element) const {
  for (const auto& e : elements_)
    if (e->def.body == body && e->def.name == element) return e->speed;
  throw Error("coefficient loads: no element '" + element + "' on body '" + body + "'");
}

}  // namespace moonpool::hydro
