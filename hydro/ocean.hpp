#pragma once
// The sea as every hydrodynamic model sees it: water, the wave field, the current. The wave
// field is evaluated on the CPU, once per step for every point that needs it; the time part
// (one sincos per component) is computed once per time and shared by all callers.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hydro/current.hpp"
#include "hydro/waves.hpp"

namespace moonpool::hydro {

struct WaveProbeDef {
  std::string name;
  Eigen::Vector2d p_xy = Eigen::Vector2d::Zero();  // horizontal position in W [m]
};

struct OceanDef {
  WaterDef water;
  SeaDef sea;                        // no systems = still water
  std::optional<CurrentDef> current;
  std::vector<WaveProbeDef> probes;  // output channels <name>.elevation
  std::vector<std::string> validate() const;
};

// The water at a point: waves plus current.
struct WaterPoint {
  double eta = 0.0;                             // local surface elevation [m]
  Eigen::Vector3d u_W = Eigen::Vector3d::Zero();   // particle velocity, waves + current [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();   // particle acceleration [m/s^2]
  double p_dynamic = 0.0;                       // incident-wave dynamic pressure [Pa]
  bool wet = false;                             // below the local surface, above the seabed
};

class Ocean {
 public:
  Ocean(const OceanDef& def, std::uint64_t seed);

  const OceanDef& def() const { return def_; }
  const WaterDef& water() const { return def_.water; }
  const WaveField& waves() const { return waves_; }
  bool calm() const { return waves_.components().empty(); }

  // set the time of the following queries (the time phasors are computed once per time)
  void setTime(double t);
  double elevation(double x, double y) const;
  WaterPoint at(const Eigen::Vector3d& p_W) const;
  // many points at once; scratch is reused
  void sample(std::span<const Eigen::Vector3d> p_W, std::span<WaterPoint> out) const;
  // the local surface elevation [m] and incident-wave dynamic pressure [Pa] (0 where not wet)
  // alone at many points (WaveField::surfacePressures); the current does not enter either
  void surfacePressures(std::span<const Eigen::Vector3d> p_W, std::span<double> eta_out,
                        std::span<double> p_out) const;

 private:
  OceanDef def_;
  WaveField waves_;
  std::optional<Current> current_;
  WaveTime time_;
  mutable std::vector<WavePoint> scratch_;
};

}  // namespace moonpool::hydro
