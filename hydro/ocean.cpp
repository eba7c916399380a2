#include "hydro/ocean.hpp"

#include <algorithm>

namespace moonpool::hydro {

std::vector<std::string> OceanDef::validate() const {
  std::vector<std::string> out;
  for (const auto& p : water.validate()) out.push_back("water." + p);
  for (const auto& p : sea.validate()) out.push_back("waves." + p);
  if (current)
    for (const auto& p : current->validate(water.depth)) out.push_back("current." + p);
  for (std::size_t i = 0; i < probes.size(); ++i)
    if (probes[i].name.empty()) out.push_back("wave_probes." + std::to_string(i) + ".name: a probe needs a name");
  return out;
}

Ocean::Ocean(const OceanDef& def, std::uint64_t seed) : def_(def), waves_(def.sea, def.water, seed) {
  if (def.current) current_.emplace(*def.current, def.water.depth);
  setTime(0.0);
}

void Ocean::setTime(double t) {
  if (t == time_.t && !time_.cos_tau.empty()) return;
  time_ = waves_.at(t);
}

double Ocean::elevation(double x, double y) const { return calm() ? 0.0 : waves_.elevation(time_, x, y); }

WaterPoint Ocean::at(const Eigen::Vector3d& p_W) const {
  WaterPoint w;
  sample(std::span<const Eigen::Vector3d>(&p_W, 1), std::span<WaterPoint>(&w, 1));
  return w;
}

void Ocean::sample(std::span<const Eigen::Vector3d> p_W, std::span<WaterPoint> out) const {
  scratch_.resize(p_W.size());
  if (calm()) {
    for (std::size_t i = 0; i < p_W.size(); ++i) {
      const double z = p_W[i].z();
      scratch_[i] = WavePoint{0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0,
                              z < 0.0 && (def_.water.deep() || z > -def_.water.depth)};
    }
  } else {
    waves_.points(time_, p_W, scratch_);
  }
  for (std::size_t i = 0; i < p_W.size(); ++i) {
    const WavePoint& w = scratch_[i];
    out[i] = WaterPoint{w.eta, w.u_W, w.a_W, w.p_dynamic, w.wet};
    // the current flows below the local surface only
    if (current_ && w.wet) out[i].u_W += current_->velocity(p_W[i]);
  }
}

void Ocean::surfacePressures(std::span<const Eigen::Vector3d> p_W, std::span<double> eta_out,
                             std::span<double> p_out) const {
  if (calm()) {
    std::fill(eta_out.begin(), eta_out.end(), 0.0);
    std::fill(p_out.begin(), p_out.end(), 0.0);
    return;
  }
  waves_.surfacePressures(time_, p_W, eta_out, p_out);
}

}  // namespace moonpool::hydro
