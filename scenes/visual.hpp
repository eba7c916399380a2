#pragma once
// A body's `visual:` mapping: what the video draws for it instead of its contact shapes.

#include "render/shapes.hpp"
#include "scenes/reader.hpp"

namespace moonpool::scene {

// kind: ship | lattice | mesh, with their keys (render::VisualDef); fails at file:line:column
render::VisualDef readVisual(Reader& r);

}  // namespace moonpool::scene
