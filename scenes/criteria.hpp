#pragma once
// The `criteria:` of a scene (and of a study's operability block): what a run must meet, each a
// named limit on a channel, a clearance or an event count.

#include <string>
#include <utility>
#include <vector>

#include "engine/criteria.hpp"
#include "scenes/reader.hpp"

namespace moonpool::scene {

// a pair of body names: [a, b]
std::pair<std::string, std::string> readPair(Reader& r, const std::string& key);

std::vector<CriterionDef> readCriteria(Reader& parent, const std::string& key);

}  // namespace moonpool::scene
