#include "scenes/wind.hpp"

#include <numbers>

namespace moonpool::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// table_deg rows: [angle_deg, Cx, Cy, Cmz] or [angle_deg, Cx, Cy, Cz, Cmx, Cmy, Cmz]
hydro::CoefficientTable readTable(Reader& r) {
  const Node* n = r.node("table_deg");
  if (!n) r.fail("", "a load element needs table_deg: [[angle_deg, Cx, Cy, Cmz], ...] (or 7 columns with Cz, Cmx, Cmy)");
  if (n->kind != Node::Kind::Sequence || n->items.empty() || n->items.front().kind != Node::Kind::Sequence)
    r.fail("table_deg", "expected rows [angle_deg, Cx, Cy, Cmz] or [angle_deg, Cx, Cy, Cz, Cmx, Cmy, Cmz]");
  const std::size_t columns = n->items.front().items.size();
  if (columns != 4 && columns != 7)
    r.fail("table_deg", "rows have 4 columns [angle_deg, Cx, Cy, Cmz] or 7 [angle_deg, Cx, Cy, Cz, Cmx, Cmy, Cmz]");
  hydro::CoefficientTable t;
  for (const std::vector<double>& row : r.rows("table_deg", columns)) {
    t.angle.push_back(row[0] * kDeg);
    if (columns == 4)
      t.c.push_back({row[1], row[2], 0.0, 0.0, 0.0, row[3]});
    else
      t.c.push_back({row[1], row[2], row[3], row[4], row[5], row[6]});
  }
  const std::vector<std::string> problems = t.validate();
  if (!problems.empty()) r.fail("table_deg", problems.front().substr(problems.front().find(':') + 2));
  return t;
}

}  // namespace

hydro::WindDef readWind(Reader& r, std::uint64_t run_seed) {
  hydro::WindDef d;
  d.speed = r.number("speed", d.speed);
  d.direction = r.quantity("heading", "heading_deg", kDeg).value_or(0.0);
  const std::string profile = r.choice("profile", {"power_law", "npd"}, "power_law");
  d.profile = profile == "npd" ? hydro::WindProfile::npd : hydro::WindProfile::power_law;
  d.alpha = r.number("alpha", d.alpha);
  d.air_density = r.number("air_density", d.air_density);
  const std::string gust = r.choice("gust", {"none", "npd", "api"}, "none");
  d.gust = gust == "npd" ? hydro::GustSpectrum::npd : gust == "api" ? hydro::GustSpectrum::api : hydro::GustSpectrum::none;
  d.gust_height = r.number("gust_height", d.gust_height);
  d.api_a = r.number("api_a", d.api_a);
  d.n_components = static_cast<int>(r.integer("components", d.n_components));
  d.f_min = r.number("f_min", d.f_min);
  d.f_max = r.number("f_max", d.f_max);
  d.discretisation = r.choice("discretisation", {"equal_energy", "jittered"}, "equal_energy") == "jittered"
                         ? hydro::Discretisation::jittered
                         : hydro::Discretisation::equal_energy;
  const long seed = r.integer("seed", static_cast<long>(run_seed));
  r.require("seed", seed >= 0, ">= 0");
  d.seed = static_cast<std::uint64_t>(seed);
  r.finish();
  r.failOn(d.validate());
  return d;
}

std::vector<hydro::CoefficientLoadDef> readCoefficientLoads(Reader& body, const std::string& body_name,
                                                            hydro::FlowKind flow, double density) {
  const std::string key = flow == hydro::FlowKind::wind ? "wind_loads" : "current_loads";
  std::vector<hydro::CoefficientLoadDef> out;
  int index = 0;
  for (Reader& e : body.maps(key)) {
    ++index;
    if (e.has("preset")) {
      const std::string preset = e.choice("preset", {"turbine"}, "turbine");
      if (flow != hydro::FlowKind::wind) e.fail("preset", "the turbine preset is a wind load (put it under wind_loads)");
      const Vec3 p_B_base = e.vec3("tower_base", Vec3::Zero());
      e.finish();
      for (hydro::CoefficientLoadDef& d : hydro::turbineWindLoads(body_name, p_B_base)) {
        d.density = density;
        out.push_back(std::move(d));
      }
      continue;
    }
    hydro::CoefficientLoadDef d;
    d.name = e.text("name", key.substr(0, key.find('_')) + "_" + std::to_string(index));
    d.body = body_name;
    d.flow = flow;
    d.density = density;
    d.p_BR = e.vec3("point", d.p_BR);
    d.length = e.number("length", d.length);
    if (e.has("draft") && e.has("area")) e.fail("draft", "give area or draft (area = draft * length), not both");
    if (e.has("draft")) {
      if (!e.has("length")) e.fail("draft", "draft needs length (area = draft * length, seed 001 eq. 12-14)");
      const double draft = e.number("draft", 0.0);
      e.require("draft", draft > 0.0, "> 0 [m]");
      d.area = draft * d.length;
    } else {
      d.area = e.number("area", d.area);
    }
    d.table = readTable(e);
    e.finish();
    e.failOn(d.validate());
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace moonpool::scene
