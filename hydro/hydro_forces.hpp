#pragma once
// Everything a body feels from the water without a frequency-domain database, as one force
// model over all hydro bodies. Each physical source is its own accumulator (and channel):
//   hydrostatic    buoyancy: pressure -rho g z on the instantaneous wetted surface (mesh), or
//                  the linear stiffness about the initial pose (linear)
//   froude_krylov  incident-wave dynamic pressure on the same wetted surface
//   morison        Morison drag on strips and panels (relative velocity, current included)
//                  plus their fluid-acceleration force (the diffraction part rho Ca A du/dt when
//                  the mesh gives Froude-Krylov, the full (1 + Ca) term otherwise)
//   diffraction    the body's own added mass times the water acceleration at its centre of
//                  gravity (with froude_krylov: the Morison inertia force (rho V + A) du/dt of a
//                  compact body)
//   damping        linear and quadratic damping matrices
//   slamming       DNV-RP-H103 slamming during water entry (and exit)
// Added mass (shape-based or per DOF, plus the Morison elements') is scaled with the
// submerged volume fraction and put into the body's effective inertia, never applied as a force.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/forces.hpp"
#include "engine/tri_mesh.hpp"
#include "engine/world.hpp"
#include "hydro/added_mass.hpp"
#include "hydro/damping.hpp"
#include "hydro/morison.hpp"
#include "hydro/ocean.hpp"
#include "hydro/slamming.hpp"

namespace moonpool::hydro {

enum class Buoyancy { Mesh, Linear, None };

// The `hydro:` section of a body.
struct HydroBodyDef {
  Buoyancy buoyancy = Buoyancy::Mesh;
  bool froude_krylov = true;        // incident-wave pressure on the mesh (mesh buoyancy only)
  TriMesh mesh_B;                   // closed, outward mesh in B: from the shapes or a file
  // added mass about the centre of gravity, axes of B, fully submerged [kg, kg m, kg m^2]
  Mat6 added_mass_Cg_B = Mat6::Zero();
  bool scale_added_mass = true;     // with the submerged volume fraction
  DampingDef damping;               // about the body origin Bo, axes of B
  MorisonDef morison;               // elements in B, about Bo
  std::optional<SlammingDef> slamming;
  // slack-sling check of the splash zone: hydrodynamic force against this fraction of the
  // submerged weight (DNV-RP-H103 simplified method)
  double slack_fraction = 0.9;
};

class HydroForces : public ForceModel {
 public:
  HydroForces(std::shared_ptr<Ocean> ocean, double gravity);
  // throws Error naming the body when its mesh is not watertight or a definition has problems
  void addBody(const World& world, BodyId id, HydroBodyDef def);

  std::vector<std::string> sources() const override;
  void compute(const StepContext& ctx, std::span<ForceAccumulator> out) override;
  void addChannels(ChannelSet& channels) const override;
  void summarize(std::vector<SummaryItem>& out) const override;

 private:
  struct Body {
    BodyId id;
    std::string name;
    HydroBodyDef def;
    double volume = 0.0;           // of the closed mesh [m^3]
    double mass = 0.0;             // dry [kg]
    // linear hydrostatics: stiffness about the initial origin, the initial pose and force
    Mat6 C = Mat6::Zero();
    Pose X_WB0 = Pose::Identity();
    Vec3 F0_W = Vec3::Zero(), p_WCb0 = Vec3::Zero();
    // per-step state, also the channels
    double submerged_volume = 0.0, wetted_area = 0.0, waterplane_area = 0.0;
    double buoyancy_rate = 0.0, last_buoyancy = 0.0;
    bool started = false;
    // splash-zone figures over the run
    double max_slam = 0.0, max_buoyancy_rate = 0.0, max_hydrodynamic = 0.0;
    // buffers
    std::vector<Vec3> p_W;
    std::vector<double> eta, p_d;
  };
  void computeBody(Body& b, const StepContext& ctx, std::span<ForceAccumulator> out);

  std::shared_ptr<Ocean> ocean_;
  double g_;
  std::vector<Body> bodies_;
};

// Shape-based added mass of a body from its first shape (box, cylinder, sphere), about the
// shape centre in B, DNV-RP-H103 Appendix A.
Mat6 shapeAddedMass(const ShapeDef& shape, double rho);

}  // namespace moonpool::hydro
