#pragma once
// The `dynamic_positioning:` key of a scene: a list, one entry per vessel on DP, with its
// setpoint, wave filter, PID gains, control interval, wind feed-forward source and thrusters.

#include <vector>

#include "scenes/reader.hpp"
#include "station/dynamic_positioning.hpp"

namespace moonpool::scene {

// parent: the mapping that holds `dynamic_positioning:` (the scene's root); empty when absent
std::vector<station::DynamicPositioningDef> readPositioning(Reader& parent);

}  // namespace moonpool::scene
