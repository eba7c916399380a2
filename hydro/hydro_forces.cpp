#include "hydro/hydro_forces.hpp"

#include <cmath>

#include "engine/channels.hpp"
#include "engine/error.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/wetted_surface.hpp"

namespace moonpool::hydro {
namespace {

enum Source { kHydrostatic = 0, kFroudeKrylov, kMorison, kDiffraction, kDamping, kSlamming };

// the moment about the centre of gravity of a wrench given about another point
Vec3 momentAboutCg(const Vec3& M_P, const Vec3& F, const Vec3& p_P, const Vec3& p_Cg) {
  return M_P + (p_P - p_Cg).cross(F);
}

}  // namespace

Mat6 shapeAddedMass(const ShapeDef& shape, double rho) {
  AddedMassShapeDef a;
  switch (shape.kind) {
    case ShapeKind::Box:
      a.shape = AddedMassShape::kBox;
      a.size = shape.size;
      break;
    case ShapeKind::Cylinder:
      a.shape = AddedMassShape::kCylinder;
      a.radius = shape.radius;
      a.length = shape.length;
      a.axis = 2;
      a.cylinder_end_correction = true;
      break;
    case ShapeKind::Sphere:
      a.shape = AddedMassShape::kSphere;
      a.radius = shape.radius;
      break;
    case ShapeKind::Mesh: throw Error("added_mass: shape-based values need a box, cylinder or sphere shape");
  }
  // the table is in the shape's axes: rotate into B
  const Mat3& R = shape.X_BS.linear();
  Mat6 T = Mat6::Zero();
  T.topLeftCorner<3, 3>() = R;
  T.bottomRightCorner<3, 3>() = R;
  return T * addedMassMatrix(a, rho) * T.transpose();
}

HydroForces::HydroForces(std::shared_ptr<Ocean> ocean, double gravity) : ocean_(std::move(ocean)), g_(gravity) {}

std::vector<std::string> HydroForces::sources() const {
  return {"hydrostatic", "froude_krylov", "morison", "diffraction", "damping", "slamming"};
}

void HydroForces::addBody(const World& world, BodyId id, HydroBodyDef def) {
  const BodyInfo& info = world.info(id);
  const std::string who = "body '" + info.name + "': hydro: ";
  Body b;
  b.id = id;
  b.name = info.name;
  b.mass = info.mass.mass;
  if (def.buoyancy != Buoyancy::None || def.slamming) {
    const WatertightReport wt = checkWatertight(def.mesh_B);
    if (!wt.ok()) throw Error(who + "the mesh is not watertight: " + wt.describe());
    b.volume = meshVolume(def.mesh_B).volume;
  }
  for (const auto& p : def.damping.validate()) throw Error(who + "damping: " + p);
  def.morison.rho = ocean_->water().density;
  // Froude-Krylov from the mesh pressure leaves Morison the diffraction part only
  def.morison.fluid_inertia = def.buoyancy == Buoyancy::Mesh && def.froude_krylov ? FluidInertia::kDiffractionOnly
                                                                                 : FluidInertia::kFull;
  for (const auto& p : def.morison.validate()) throw Error(who + "morison: " + p);
  if (def.slamming) {
    def.slamming->rho = ocean_->water().density;
    for (const auto& p : def.slamming->validate()) throw Error(who + "slamming: " + p);
  }
  b.X_WB0 = world.X_WB(id);
  if (def.buoyancy == Buoyancy::Linear) {
    const TriMesh mesh_W = transformed(def.mesh_B, b.X_WB0);
    HydrostaticsDef hd;
    hd.rho = ocean_->water().density;
    hd.g = g_;
    const Hydrostatics h = computeHydrostatics(mesh_W, b.X_WB0.translation(), hd);
    b.C = h.C;
    b.F0_W = Vec3(0, 0, hd.rho * g_ * h.volume);
    b.p_WCb0 = h.p_WCb;
  }
  b.p_W.resize(def.mesh_B.vertices.size());
  b.eta.resize(def.mesh_B.vertices.size());
  b.p_d.resize(def.mesh_B.vertices.size());
  b.def = std::move(def);
  bodies_.push_back(std::move(b));
}

void HydroForces::compute(const StepContext& ctx, std::span<ForceAccumulator> out) {
  ocean_->setTime(ctx.t);
  for (Body& b : bodies_) computeBody(b, ctx, out);
}

void HydroForces::computeBody(Body& b, const StepContext& ctx, std::span<ForceAccumulator> out) {
  const World& world = ctx.world;
  const int i = b.id.index;
  const Pose X_WB = world.X_WB(b.id);
  const Vec3 p_Cg = world.p_WCg(b.id), v_Cg = world.velocity(b.id), w = world.angularVelocity(b.id);
  const Vec3 p_Bo = X_WB.translation();
  const BodyKinematics kin{p_Bo, X_WB.linear(), v_Cg + w.cross(p_Bo - p_Cg), w};
  const double rho = ocean_->water().density;
  double fraction = 1.0;  // submerged volume fraction
  double z_min = 0.0, z_max = 0.0;
  std::optional<Vec3> p_waterplane;

  if (b.def.buoyancy == Buoyancy::Mesh) {
    transformVertices(b.def.mesh_B, X_WB, b.p_W);
    const bool waves = !ocean_->calm();
    if (waves) ocean_->surfacePressures(b.p_W, b.eta, b.p_d);
    WettedSurfaceInput in;
    in.p_W = b.p_W;
    in.triangles = b.def.mesh_B.triangles;
    if (waves) in.eta = b.eta;
    if (waves && b.def.froude_krylov) in.p_d = b.p_d;
    in.p_Wref_W = p_Cg;
    in.rho = rho;
    in.g = g_;
    const WettedSurface ws = computeWettedSurface(in);
    out[kHydrostatic].add(i, Wrench{ws.F_hs_W, ws.M_hs_W});
    out[kFroudeKrylov].add(i, Wrench{ws.F_fk_W, ws.M_fk_W});
    b.submerged_volume = ws.volume;
    b.wetted_area = ws.wetted_area;
    b.waterplane_area = ws.waterplane_area;
    fraction = b.volume > 0.0 ? std::clamp(ws.volume / b.volume, 0.0, 1.0) : 0.0;
    z_min = ws.mesh_z_min;
    z_max = ws.mesh_z_max;
    if (ws.cut_triangles > 0) p_waterplane = ws.p_W_waterplane_centroid;
  } else if (b.def.buoyancy == Buoyancy::Linear) {
    // -C dq about the initial origin, dq = (displacement, small rotation), plus the buoyancy
    // at equilibrium acting at the initial centre of buoyancy
    const Vec3 dp = p_Bo - b.X_WB0.translation();
    const Eigen::AngleAxisd rot(X_WB.linear() * b.X_WB0.linear().transpose());
    Vec6 dq;
    dq << dp, rot.angle() * rot.axis();
    const Vec6 f = -b.C * dq;
    const Vec3 F = b.F0_W + f.head<3>();
    const Vec3 M_ref = (b.p_WCb0 - b.X_WB0.translation()).cross(b.F0_W) + f.tail<3>();
    out[kHydrostatic].add(i, Wrench{F, momentAboutCg(M_ref, F, p_Bo, p_Cg)});
  }
  if (b.def.buoyancy != Buoyancy::Mesh && b.def.slamming) {
    transformVertices(b.def.mesh_B, X_WB, b.p_W);
    z_min = z_max = b.p_W.front().z();
    for (const Vec3& p : b.p_W) {
      z_min = std::min(z_min, p.z());
      z_max = std::max(z_max, p.z());
    }
  }

  // added mass: the shape's, scaled by the submerged fraction, and the wet Morison elements'
  Mat6& A = ctx.added_mass_Cg_B[i];
  const Mat6 A_body = (b.def.scale_added_mass ? fraction : 1.0) * b.def.added_mass_Cg_B;
  A += A_body;
  if (!ocean_->calm() && !A_body.isZero()) {
    // the added mass's share of the fluid-acceleration force, A a_water, at the centre of gravity
    const WaterPoint water = ocean_->at(p_Cg);
    if (water.wet) {
      const Mat3 R = X_WB.linear();
      const Vec6 f_B = A_body.leftCols<3>() * (R.transpose() * water.a_W);
      out[kDiffraction].add(i, Wrench{R * f_B.head<3>(), R * f_B.tail<3>()});
    }
  }

  const DampingLoad d = dampingLoad(b.def.damping, kin);
  out[kDamping].add(i, Wrench{d.F_W, momentAboutCg(d.M_Bo_W, d.F_W, p_Bo, p_Cg)});

  if (!b.def.morison.strips.empty() || !b.def.morison.panels.empty()) {
    const FluidSampler sampler = [this](const Eigen::Vector3d& p) {
      const WaterPoint wp = ocean_->at(p);
      return FluidPoint{wp.u_W, wp.a_W, wp.eta};
    };
    const MorisonLoads m = evaluateMorison(b.def.morison, kin, sampler);
    out[kMorison].add(i, Wrench{m.F_W, momentAboutCg(m.M_Bo_W, m.F_W, p_Bo, p_Cg)});
    const Vec3 p_BCg = X_WB.inverse() * p_Cg;
    A += shiftAddedMass(m.A_Bo_B, -p_BCg);
  }

  if (b.def.slamming && z_max > z_min) {
    const double eta = ocean_->elevation(p_Cg.x(), p_Cg.y());
    const WaterPoint surface = ocean_->at(Vec3(p_Cg.x(), p_Cg.y(), std::min(z_min, eta)));
    SlammingInput in;
    in.z_lowest = z_min;
    in.z_highest = z_max;
    in.eta = eta;
    in.v_rel_z = v_Cg.z() - surface.u_W.z();
    in.p_WBo = p_Bo;
    in.p_W_waterplane = p_waterplane;
    const SlammingLoad s = slammingForce(*b.def.slamming, in);
    out[kSlamming].addAtPoint(i, s.F_W, s.p_W, p_Cg);
    b.max_slam = std::max(b.max_slam, s.F_W.norm());
  }

  // splash-zone figures: rate of change of buoyancy, the dynamic hydrodynamic force
  const double buoyancy = out[kHydrostatic][i].F_W.z();
  b.buoyancy_rate = b.started ? (buoyancy - b.last_buoyancy) / ctx.dt : 0.0;
  b.last_buoyancy = buoyancy;
  b.started = true;
  b.max_buoyancy_rate = std::max(b.max_buoyancy_rate, std::abs(b.buoyancy_rate));
  const double hydrodynamic = out[kFroudeKrylov][i].F_W.z() + out[kMorison][i].F_W.z() +
                              out[kDiffraction][i].F_W.z() + out[kDamping][i].F_W.z() + out[kSlamming][i].F_W.z();
  b.max_hydrodynamic = std::max(b.max_hydrodynamic, hydrodynamic);
}

void HydroForces::addChannels(ChannelSet& channels) const {
  for (const Body& b : bodies_) {
    if (b.def.buoyancy == Buoyancy::Mesh) {
      channels.add(b.name + ".submerged_volume", "m^3", "volume below the instantaneous free surface",
                   [&b] { return b.submerged_volume; });
      channels.add(b.name + ".wetted_area", "m^2", "area of the wetted surface", [&b] { return b.wetted_area; });
      channels.add(b.name + ".waterplane_area", "m^2", "horizontal area of the free-surface cut",
                   [&b] { return b.waterplane_area; });
    }
    channels.add(b.name + ".buoyancy_rate", "N/s", "rate of change of the vertical hydrostatic force",
                 [&b] { return b.buoyancy_rate; });
  }
  for (const WaveProbeDef& p : ocean_->def().probes)
    channels.add(p.name + ".elevation", "m", "wave elevation at the probe (x, y) above z = 0",
                 [this, p] { return ocean_->elevation(p.p_xy.x(), p.p_xy.y()); });
}

void HydroForces::summarize(std::vector<SummaryItem>& out) const {
  for (const Body& b : bodies_) {
    if (!b.def.slamming) continue;
    const double rho = ocean_->water().density;
    const double submerged_weight = (b.mass - rho * b.volume) * g_;
    const double limit = b.def.slack_fraction * submerged_weight;
    out.push_back({"splash_zone", b.name, "max_slamming_force_N", b.max_slam, ""});
    out.push_back({"splash_zone", b.name, "max_buoyancy_rate_N_per_s", b.max_buoyancy_rate, ""});
    out.push_back({"splash_zone", b.name, "max_upward_hydrodynamic_force_N", b.max_hydrodynamic, ""});
    out.push_back({"splash_zone", b.name, "submerged_weight_N", submerged_weight, ""});
    out.push_back({"splash_zone", b.name, "slack_limit_N", limit, ""});
    out.push_back({"splash_zone", b.name, "slack_sling_criterion", 0.0,
                   b.max_hydrodynamic <= limit ? "met" : "not met"});
  }
}

}  // namespace moonpool::hydro
