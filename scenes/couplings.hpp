#pragma once
// The `couplings:` key group of a scene: docking cones, grippers, bumpers (fenders, soil),
// lifting arms, spring-dampers and sea fastenings (crane/couplings.hpp).

#include "crane/couplings.hpp"
#include "scenes/reader.hpp"

namespace moonpool::scene {

// reads the mapping under `couplings:`; throws Error at the offending key (file:line, key path)
crane::CouplingsDef readCouplings(Reader& r);

}  // namespace moonpool::scene
