#include "scenes/mooring.hpp"

#include <cmath>
#include <numbers>

namespace moonpool::scene {

namespace {

station::MooringLineDef readLine(Reader& l, double water_density, double gravity) {
  station::MooringLineDef d;
  if (!l.has("name")) l.fail("", "a mooring line needs a name");
  d.name = l.text("name", d.name);
  d.body = l.text("body", "");
  d.p_BF = l.vec3("fairlead", d.p_BF);
  d.anchor_body = l.text("anchor_body", "");
  if (!l.has("anchor")) l.fail("", "a mooring line needs its anchor [x, y, z] (in W, or in anchor_body's frame)");
  d.p_A = l.vec3("anchor", d.p_A);
  d.length = l.optNumber("length");
  d.pretension_horizontal = l.optNumber("pretension_horizontal");
  if (d.length && d.pretension_horizontal) l.fail("pretension_horizontal", "give length or pretension_horizontal, not both");
  if (!d.length && !d.pretension_horizontal)
    l.fail("", "a mooring line needs its length [m] or pretension_horizontal [N] (which finds the length)");
  const auto w = l.optNumber("weight_in_water");
  const auto m = l.optNumber("mass_per_length");
  const auto diameter = l.optNumber("diameter");
  if (w && (m || diameter)) l.fail("weight_in_water", "give weight_in_water, or mass_per_length with diameter, not both");
  if (w) {
    l.require("weight_in_water", *w > 0.0, "> 0 N/m (a line that sinks)");
    d.w = *w;
  } else {
    if (!m || !diameter)
      l.fail("", "a mooring line needs weight_in_water [N/m], or mass_per_length [kg/m] with diameter [m]");
    l.require("mass_per_length", *m > 0.0, "> 0 kg/m");
    l.require("diameter", *diameter >= 0.0, ">= 0 m");
    // the water displaced per metre of line buoys it up
    d.w = (*m - water_density * std::numbers::pi * *diameter * *diameter / 4.0) * gravity;
    l.require("diameter", d.w > 0.0, "small enough for the line to sink (mass_per_length above the displaced mass)");
  }
  d.EA = l.number("EA", d.EA);
  d.seabed_friction = l.number("seabed_friction", d.seabed_friction);
  l.finish();
  l.failOn(d.validate());
  return d;
}

station::LinearMooringDef readLinear(Reader& r) {
  station::LinearMooringDef d;
  d.body = r.text("body", "");
  d.p_BR = r.vec3("reference", d.p_BR);
  if (r.has("stiffness")) {
    const auto rows = r.rows("stiffness", 6);
    if (rows.size() != 6) r.fail("stiffness", "expected 6 rows of 6 numbers");
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) d.K(i, j) = rows[i][j];
  }
  if (r.has("pretension")) {
    const std::vector<double> f = r.numbers("pretension");
    if (f.size() != 6) r.fail("pretension", "expected 6 numbers [Fx, Fy, Fz, Mx, My, Mz]");
    for (int i = 0; i < 6; ++i) d.F0(i) = f[i];
  }
  r.finish();
  r.failOn(d.validate());
  return d;
}

}  // namespace

station::MooringDef readMooring(Reader& r, double water_density, double gravity) {
  station::MooringDef def;
  for (Reader& l : r.maps("lines")) def.lines.push_back(readLine(l, water_density, gravity));
  for (Reader& m : r.maps("linear")) def.linear.push_back(readLinear(m));
  r.finish();
  r.failOn(def.validate());
  return def;
}

}  // namespace moonpool::scene
