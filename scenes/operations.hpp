#pragma once
// The lifting and inspection keys of a scene: `lifting:` (cranes, wires with their winches,
// slings, tuggers) and `contacts:` (what the contact monitor watches); `criteria:` is
// scenes/criteria.hpp.

#include <optional>
#include <vector>

#include "crane/lifting_gear.hpp"
#include "crane/operation.hpp"
#include "engine/contact_monitor.hpp"
#include "scenes/reader.hpp"

namespace moonpool::scene {

crane::LiftingGearDef readLifting(Reader& r);
ContactMonitorDef readContacts(Reader& r);
std::vector<crane::ActionDef> readOperation(Reader& parent, const std::string& key);

}  // namespace moonpool::scene
