#pragma once
// Names that point at other parts of a scene (a sling's payload, an operation's winch, a
// criterion's channel) checked against what the scene defines, so that an error names the file,
// line and key where the name is written.

#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "scenes/scene_tree.hpp"

namespace moonpool::scene {

// Every output channel a scene asks for by name, where it asks: operation `when:` conditions,
// criteria, the video overlay.
struct ChannelReference {
  std::string channel;
  std::string where;  // "file:line:column: key.path"
  std::string what;   // "the operation's condition", ...
};

// Throws Error at the first name of a body, crane, wire, coupling or DP vessel that the scene
// does not define ("file:line:column: key.path: no body 'x' (did you mean 'y'?)"). Run on a tree
// whose sections have been read (their shapes are valid).
void checkReferences(const Node& root);

std::vector<ChannelReference> channelReferences(const Node& root);

// sim.finalize(), with an unknown channel reported where the scene names it
void finalizeScene(Simulation& sim, const std::vector<ChannelReference>& references);

}  // namespace moonpool::scene
