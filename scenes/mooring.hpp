#pragma once
// The `mooring:` key of a scene: catenary lines (`lines:`) and linear mooring stiffnesses
// (`linear:`), read into station::MooringDef. A line's weight in water is given directly
// (`weight_in_water` [N/m]) or from its mass in air and volume-equivalent diameter:
// w = (mass_per_length - water_density pi diameter^2 / 4) gravity.

#include "scenes/reader.hpp"
#include "station/mooring.hpp"

namespace moonpool::scene {

// water_density [kg/m^3] and gravity [m/s^2] of the scene's environment, for the weight in water
station::MooringDef readMooring(Reader& r, double water_density, double gravity);

}  // namespace moonpool::scene
