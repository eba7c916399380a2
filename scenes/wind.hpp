#pragma once
// The wind keys of a scene: `environment.wind:` and a body's `wind_loads:` / `current_loads:`
// lists of coefficient-load elements.

#include <cstdint>
#include <string>
#include <vector>

#include "hydro/coefficient_loads.hpp"
#include "hydro/wind.hpp"
#include "scenes/reader.hpp"

namespace moonpool::scene {

// environment.wind (r is that mapping); run_seed is the simulation's seed, which wind.seed
// replaces when given
hydro::WindDef readWind(Reader& r, std::uint64_t run_seed);

// The list at body's key `wind_loads` (flow wind) or `current_loads` (flow current); empty when
// absent. density: the air's (environment.wind.air_density) or the water's [kg/m^3]. An
// element `{preset: turbine, tower_base: [x, y, z]}` gives hydro::turbineWindLoads().
std::vector<hydro::CoefficientLoadDef> readCoefficientLoads(Reader& body, const std::string& body_name,
                                                            hydro::FlowKind flow, double density);

}  // namespace moonpool::scene
