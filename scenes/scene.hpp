#pragma once
// A scene: the file format's meaning. loadScene() reads and validates a scene file (with
// includes and --set overrides) into definition structs; buildSimulation() turns those into a
// ready Simulation. Code-built and file-built scenes go through the same structs.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/body_def.hpp"
#include "engine/simulation.hpp"
#include "engine/statics.hpp"
#include "engine/world.hpp"
#include "crane/couplings.hpp"
#include "crane/mating.hpp"
#include "hydro/coefficient_loads.hpp"
#include "hydro/hydro_forces.hpp"
#include "hydro/ocean.hpp"
#include "render/run_video.hpp"
#include "scenes/environment.hpp"
#include "scenes/criteria.hpp"
#include "scenes/operations.hpp"
#include "scenes/references.hpp"
#include "station/dynamic_positioning.hpp"
#include "station/mooring.hpp"

namespace moonpool::scene {

struct SceneDef {
  std::string name;         // from `name:`, else the file stem
  std::string description;  // one line
  std::filesystem::path file;
  std::string sha256;       // of the scene file's bytes
  unsigned long long seed = 1;
  SimulationSettings simulation;
  WorldSettings world;
  // simulation.statics: start from the static equilibrium (default on when a body floats or
  // the scene has lines or mooring); simulation.statistics_from: statistics and criteria leave
  // out what comes before this time [s]
  bool statics = false;
  double statistics_from = 0.0;
  std::vector<BodyDef> bodies;
  std::optional<hydro::OceanDef> ocean;                // when the scene has water
  std::vector<std::optional<hydro::HydroBodyDef>> hydro;  // per body, parallel to bodies
  std::vector<std::optional<DatabaseLink>> databases;    // per body
  std::vector<Vec3> colours;                              // per body, for rendering
  std::vector<std::optional<render::VisualDef>> visuals;  // per body: what the video draws instead of its shapes
  render::VideoDef video;
  std::optional<crane::LiftingGearDef> lifting;
  std::optional<crane::CouplingsDef> couplings;  // cones, grippers, bumpers, arms, springs, fastenings
  ContactMonitorDef contacts;  // all pairs by default
  std::vector<CriterionDef> criteria;
  std::vector<crane::ActionDef> operation;  // the operation script
  std::optional<station::MooringDef> mooring;           // mooring lines and stiffnesses
  std::vector<station::DynamicPositioningDef> positioning;  // vessels on DP
  std::optional<crane::MatingDef> mating;               // a lowered body landing on another
  std::optional<hydro::WindDef> wind;                    // environment.wind
  std::vector<hydro::CoefficientLoadDef> flow_loads;     // every body's wind_loads and current_loads
  std::vector<ChannelReference> channel_references;     // output channels the scene reads, and where
};

// What the renderer draws of a scene: its bodies' meshes and colours, and its sea.
render::RunLook runLook(const SceneDef& def);

// Read, resolve includes, apply overrides ("key.path=value"), validate; throws Error with
// file:line:column and key path on the first problem. seed, when given, replaces the scene's.
SceneDef loadScene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {},
                   std::optional<unsigned long long> seed = std::nullopt);

// A simulation with the scene's bodies and force models, not yet finalized (tests may add
// models before finalize()). With def.statics the bodies start at the static equilibrium
// (engine/statics.hpp), reported in the summary section "statics"; throws Error naming the
// body when there is none.
std::unique_ptr<Simulation> buildSimulation(const SceneDef& def);

// The static equilibrium of the scene (waves and gusts off, at rest), solved on a scratch copy
// of its simulation; buildSimulation() starts from it.
StaticsResult solveSceneStatics(const SceneDef& def);

}  // namespace moonpool::scene
