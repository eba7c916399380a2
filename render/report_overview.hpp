#pragma once
// The report's first screen, read by a planner in ten seconds: the operation, the sea state, the
// criteria (met or not, with the governing value and its time), the key events (lift-off, first
// impact, first slack) and the event count; everything from summary.json. Used by report.cpp.

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace moonpool::render {

// a criterion's verdict: 1 met, 0 not met, -1 none; a boolean, the engine's "yes"/"no" text, or
// such a value under "met" (or "passed", "pass", "ok", "satisfied") of an object
int criterionVerdict(const nlohmann::ordered_json& criterion);

// a value for people: 4 significant digits with its unit; forces in kN or MN, angles (rad) in deg
std::string quantityText(double value, const std::string& unit);

// the first screen as an HTML <header id="overview">
void writeOverview(std::ostringstream& html, const nlohmann::ordered_json& summary);

}  // namespace moonpool::render
