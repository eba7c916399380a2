#include "station/catenary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace moonpool::station {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// asinh(a / H) for H > 0 without overflow when H is tiny: for |a| > H through
// asinh(y) = ln(y + sqrt(1 + y^2)) = ln(|a| + sqrt(a^2 + H^2)) - ln(H)
double asinhRatio(double a, double H) {
  if (std::abs(a) <= H) return std::asinh(a / H);
  const double r = std::log(std::abs(a) + std::hypot(a, H)) - std::log(H);
  return a < 0.0 ? -r : r;
}

// H asinh(a / H), with its limit 0 at H = 0
double hAsinh(double a, double H) { return H > 0.0 ? H * asinhRatio(a, H) : 0.0; }

// fairlead position (x, z) from the anchor and its partial derivatives for trial (H, V)
struct Eval {
  double x = 0.0, z = 0.0;
  double x_H = 0.0, x_V = 0.0, z_H = 0.0, z_V = 0.0;
};

Eval evaluate(const CatenaryLine& line, double H, double V) {
  const double w = line.w, L = line.length, EA = line.EA;
  Eval e;
  const double S1 = std::hypot(H, V);
  if (line.seabed && V < w * L) {
    // resting on the seabed over L - V/w; sqrt(H^2 + V^2) - H written as V^2 / (S1 + H)
    const double as = asinhRatio(V, H);
    e.x = L - V / w + H / w * as + H * L / EA;
    e.z = V * V / (S1 + H) / w + V * V / (2.0 * EA * w);
    e.x_H = as / w - V / (w * S1) + L / EA;
    e.x_V = (H - S1) / (w * S1);
    e.z_H = e.x_V;
    e.z_V = V / (w * S1) + V / (EA * w);
    if (const double cb = line.seabed_friction; cb > 0.0) {
      // friction shortens the seabed part's stretch; lam: where its tension reaches zero
      const double L_B = L - V / w, lam = L_B - H / (cb * w), lam_p = std::max(lam, 0.0);
      e.x += cb * w / (2.0 * EA) * (lam_p * lam - L_B * L_B);
      e.x_H -= lam_p / EA;
      e.x_V += cb / EA * (L_B - lam_p);
    }
  } else {
    // fully suspended; S1 - S2 written as w L (2 V - w L) / (S1 + S2)
    const double Va = V - w * L;
    const double S2 = std::hypot(H, Va);
    const double A = asinhRatio(V, H) - asinhRatio(Va, H);
    e.x = H / w * A + H * L / EA;
    e.z = L * (2.0 * V - w * L) / (S1 + S2) + (V * L - 0.5 * w * L * L) / EA;
    e.x_H = A / w - (V / S1 - Va / S2) / w + L / EA;
    e.x_V = H / w * (1.0 / S1 - 1.0 / S2);
    e.z_H = e.x_V;
    e.z_V = (V / S1 - Va / S2) / w + L / EA;
  }
  return e;
}

// V with z(H, V) = v at fixed H > 0: z grows with V, its slope below 2/w + L/EA, so the step
// V - f / s_max never overshoots the root; Newton steps are kept inside the bracket
double solveV(const CatenaryLine& line, double H, double v, double V) {
  const double s_max = 2.0 / line.w + line.length / line.EA;
  const double scale = line.w * line.length;
  double lo = line.seabed ? 0.0 : -kInf, hi = kInf;
  if (line.seabed) V = std::max(V, 0.0);
  for (int it = 0; it < 200; ++it) {
    const Eval e = evaluate(line, H, V);
    const double f = e.z - v;
    if (f == 0.0) return V;
    if (f > 0.0) hi = std::min(hi, V);
    else lo = std::max(lo, V);
    double Vn = e.z_V > 0.0 ? V - f / e.z_V : kInf;
    if (!(Vn > lo && Vn < hi)) Vn = (std::isfinite(lo) && std::isfinite(hi)) ? 0.5 * (lo + hi) : V - f / s_max;
    const bool done = std::abs(Vn - V) <= 1e-14 * (std::abs(V) + scale) || hi - lo <= 1e-14 * (std::abs(V) + scale);
    V = Vn;
    if (done) break;
  }
  return V;
}

void fillStiffness(CatenarySolution& s, const Eval& e) {
  // d(h, v) = J d(H, V), J = [[x_H, x_V], [z_H, z_V]]: the stiffness is J^-1
  const double det = e.x_H * e.z_V - e.x_V * e.z_H;
  s.dH_dh = e.z_V / det;
  s.dH_dv = -e.x_V / det;
  s.dV_dh = -e.z_H / det;
  s.dV_dv = e.x_H / det;
}

// unstretched length from the anchor at which the tension of a seabed part of length L_B,
// H at its far end, has fallen to zero through friction C_B (0 when it reaches the anchor)
double zeroTensionPoint(double H, double L_B, double cb, double w) {
  return cb > 0.0 ? std::max(L_B - H / (cb * w), 0.0) : 0.0;
}

// the stretch of the first s of a seabed part of length L_B: (1/EA) int_0^s T, with
// T(sigma) = max(H - C_B w (L_B - sigma), 0), linear beyond the zero-tension point
double seabedStretch(double H, double L_B, double s, double cb, double w, double EA) {
  const double s0 = std::min(zeroTensionPoint(H, L_B, cb, w), s);
  const double T0 = H - cb * w * (L_B - s0), T1 = H - cb * w * (L_B - s);
  return 0.5 * (std::max(T0, 0.0) + T1) * (s - s0) / EA;
}

void finishTensions(CatenarySolution& s) {
  s.fairlead_tension = std::hypot(s.H, s.V);
  s.anchor_tension = std::hypot(s.H_anchor, s.V_anchor);
}

// a vertical, fully suspended line (H = 0): z(V) = (|V| - |V - w L|) / w + (V L - w L^2/2) / EA
// is piecewise linear in V
CatenarySolution verticalLine(const CatenaryLine& line, double v) {
  const double w = line.w, L = line.length, EA = line.EA;
  CatenarySolution s;
  s.regime = CatenaryRegime::Vertical;
  s.suspended_length = L;
  const double stretch_half = 0.5 * w * L * L / EA;
  // middle piece 0 <= V <= w L: the line folds down from both ends
  const double s_mid = 2.0 / w + L / EA;
  double V = (v + L + stretch_half) / s_mid;
  double slope = s_mid;
  if (V > w * L) {
    V = (v - L) * EA / L + 0.5 * w * L;  // taut from the fairlead down to the anchor
    slope = L / EA;
  } else if (V < 0.0) {
    V = (v + L) * EA / L + 0.5 * w * L;  // taut from the anchor down to the fairlead
    slope = L / EA;
  }
  s.V = V;
  s.V_anchor = V - w * L;
  s.dV_dv = 1.0 / slope;
  // horizontal stiffness, the limit H -> 0 of 1 / (dx/dH): x -> H/w ln(V / V_A) + H L / EA when
  // both ends pull the same way, and dx/dH grows without bound when the line folds
  if (V * s.V_anchor > 0.0) s.dH_dh = 1.0 / (std::abs(std::log(V / s.V_anchor)) / w + L / EA);
  finishTensions(s);
  return s;
}

}  // namespace

std::vector<std::string> CatenaryLine::validate() const {
  std::vector<std::string> p;
  if (!(length > 0.0 && std::isfinite(length))) p.push_back("length: must be > 0 m");
  if (!(w > 0.0 && std::isfinite(w))) p.push_back("w: the weight in water must be > 0 N/m");
  if (!(EA > 0.0 && std::isfinite(EA))) p.push_back("EA: must be > 0 N");
  if (!(seabed_friction >= 0.0 && std::isfinite(seabed_friction))) p.push_back("seabed_friction: must be >= 0");
  return p;
}

std::string regimeName(CatenaryRegime r) {
  switch (r) {
    case CatenaryRegime::Suspended: return "suspended";
    case CatenaryRegime::Touchdown: return "touchdown";
    case CatenaryRegime::Slack: return "slack";
    case CatenaryRegime::Vertical: return "vertical";
    case CatenaryRegime::OnSeabed: return "on_seabed";
  }
  return "";
}

CatenarySolution solveCatenary(const CatenaryLine& line, double h, double v, const CatenarySolution* warm) {
  const double w = line.w, L = line.length, EA = line.EA;
  CatenarySolution s;
  if (line.seabed && v <= 0.0) {
    // the fairlead at the seabed: the line lies on it, slack or stretched straight
    s.regime = CatenaryRegime::OnSeabed;
    s.touchdown = h;
    if (h > L) {
      // stretch e = (1/EA) int T: H = EA e / L + C_B w L / 2 while the tension reaches the
      // anchor, else e = H^2 / (2 C_B w EA)
      const double e = h - L, cb = line.seabed_friction;
      s.H = EA * e / L + 0.5 * cb * w * L;
      s.dH_dh = EA / L;
      if (s.H < cb * w * L) {
        s.H = std::sqrt(2.0 * cb * w * EA * e);
        s.dH_dh = cb * w * EA / s.H;
      }
      s.H_anchor = std::max(s.H - cb * w * L, 0.0);
    }
    finishTensions(s);
    return s;
  }
  if (line.seabed) {
    // hanging vertically from the fairlead over s0 (stretched length s0 + w s0^2 / (2 EA) = v)
    const double s0 = 2.0 * v / (1.0 + std::sqrt(1.0 + 2.0 * w * v / EA));
    if (s0 <= L && h <= L - s0) {
      // the rest reaches the anchor along the seabed without tension
      s.regime = CatenaryRegime::Slack;
      s.V = w * s0;
      s.suspended_length = s0;
      s.touchdown = h;
      s.dV_dv = w / (1.0 + w * s0 / EA);
      finishTensions(s);
      return s;
    }
  }
  if (h < 1e-12 * L) return verticalLine(line, v);

  // first H and V: the previous solution, else Peyrot & Goulois (or the straight bar when taut)
  double H = 0.0, V = 0.0;
  if (warm && warm->H > 0.0 && std::isfinite(warm->H) && std::isfinite(warm->V)) {
    H = warm->H;
    V = warm->V;
  } else {
    const double chord = std::hypot(h, v);
    const double lambda = L <= chord ? 0.2 : std::max(0.2, std::sqrt(3.0 * ((L * L - v * v) / (h * h) - 1.0)));
    H = std::max(w * h / (2.0 * lambda), 1e-300);
    V = 0.5 * w * (v / std::tanh(lambda) + L);
    if (L < chord) {
      // stretched beyond its length: a straight elastic bar carrying half its weight at the top
      const double T = EA * (chord / L - 1.0);
      H = std::max(H, T * h / chord);
      V = T * v / chord + 0.5 * w * L;
    }
  }
  // bracketed Newton on g(H) = x(H, V(H)) - h, increasing in H
  double lo = 0.0, hi = kInf;
  Eval e;
  int it = 0;
  for (; it < 200; ++it) {
    V = solveV(line, H, v, V);
    e = evaluate(line, H, V);
    const double g = e.x - h;
    if (g == 0.0) break;
    if (g > 0.0) hi = std::min(hi, H);
    else lo = std::max(lo, H);
    const double dg = e.x_H - e.x_V * e.z_H / e.z_V;
    double Hn = H - g / dg;
    if (!(dg > 0.0) || !(Hn > lo && Hn < hi)) Hn = std::isfinite(hi) ? (lo > 0.0 ? 0.5 * (lo + hi) : 0.1 * hi) : 2.0 * H;
    const bool done = std::abs(Hn - H) <= 1e-12 * H || hi - lo <= 1e-14 * H;
    H = Hn;
    if (done) break;
  }
  // the tensions and derivatives at the last H
  V = solveV(line, H, v, V);
  e = evaluate(line, H, V);
  s.H = H;
  s.V = V;
  s.iterations = it;
  if (line.seabed && V < w * L) {
    const double L_B = L - V / w;
    s.regime = CatenaryRegime::Touchdown;
    s.suspended_length = V / w;
    s.touchdown = L_B + seabedStretch(H, L_B, L_B, line.seabed_friction, w, EA);
    s.H_anchor = std::max(H - line.seabed_friction * w * L_B, 0.0);
  } else {
    s.regime = CatenaryRegime::Suspended;
    s.V_anchor = V - w * L;
    s.H_anchor = H;
    s.suspended_length = L;
  }
  fillStiffness(s, e);
  finishTensions(s);
  return s;
}

std::vector<Eigen::Vector2d> catenaryShape(const CatenaryLine& line, const CatenarySolution& s, double h, double v,
                                           int count) {
  const double w = line.w, L = line.length, EA = line.EA, H = s.H;
  count = std::max(count, 2);
  std::vector<Eigen::Vector2d> out;
  out.reserve(count + 1);
  // a hanging piece of unstretched length sigma above its lowest end, where the vertical
  // tension is V0: the elastic catenary x(sigma), z(sigma)
  auto hanging = [&](double V0, double sigma) {
    const double Vs = V0 + w * sigma;
    const double x = (hAsinh(Vs, H) - hAsinh(V0, H)) / w + H * sigma / EA;
    const double z = (std::hypot(H, Vs) - std::hypot(H, V0)) / w + (V0 * sigma + 0.5 * w * sigma * sigma) / EA;
    return Eigen::Vector2d(x, z);
  };
  // the unstretched length resting on the seabed (0 when none)
  double L_B = 0.0;
  if (s.regime == CatenaryRegime::Touchdown || s.regime == CatenaryRegime::Slack) L_B = L - s.suspended_length;
  for (int i = 0; i < count; ++i) {
    const double sa = L * i / (count - 1);
    if (L_B > 0.0 && i > 0 && L * (i - 1) / (count - 1) < L_B && sa > L_B) out.push_back({s.touchdown, 0.0});
    switch (s.regime) {
      case CatenaryRegime::OnSeabed:
        out.push_back({h * sa / L, v * sa / L});
        break;
      case CatenaryRegime::Slack:
        // drawn straight along the seabed to below the fairlead, then hanging vertically
        if (sa <= L_B) out.push_back({L_B > 0.0 ? h * sa / L_B : 0.0, 0.0});
        else out.push_back({h, hanging(0.0, sa - L_B).y()});
        break;
      case CatenaryRegime::Touchdown:
        if (sa <= L_B) out.push_back({sa + seabedStretch(H, L_B, sa, line.seabed_friction, w, EA), 0.0});
        else out.push_back(Eigen::Vector2d(s.touchdown, 0.0) + hanging(0.0, sa - L_B));
        break;
      case CatenaryRegime::Vertical:
        out.push_back({h * sa / L, hanging(s.V_anchor, sa).y()});
        break;
      case CatenaryRegime::Suspended:
        out.push_back(hanging(s.V_anchor, sa));
        break;
    }
  }
  return out;
}

}  // namespace moonpool::station
