#include "scenes/visual.hpp"

#include "engine/mesh_io.hpp"

namespace moonpool::scene {

render::VisualDef readVisual(Reader& r) {
  render::VisualDef v;
  const std::string kind = r.choice("kind", {"ship", "lattice", "mesh"}, "ship");
  v.kind = kind == "lattice" ? render::VisualDef::Kind::lattice
           : kind == "mesh"  ? render::VisualDef::Kind::mesh
                             : render::VisualDef::Kind::ship;
  if (v.kind == render::VisualDef::Kind::ship) {
    v.draft = r.number("draft", v.draft);
    v.block_coefficient = r.number("block_coefficient", v.block_coefficient);
  }
  if (v.kind == render::VisualDef::Kind::lattice) {
    v.bays = static_cast<int>(r.integer("bays", v.bays));
    v.leg_diameter = r.number("leg_diameter", v.leg_diameter);
    v.brace_diameter = r.number("brace_diameter", v.brace_diameter);
  }
  if (v.kind == render::VisualDef::Kind::mesh) {
    if (!r.has("file")) r.fail("file", "a mesh visual needs a file");
    v.file = r.path("file");
    v.scale = r.number("scale", v.scale);
    r.require("scale", v.scale > 0.0, "> 0");
    try {
      loadMesh(v.file, v.scale);  // a file that cannot be drawn is a scene error, not a video one
    } catch (const std::exception& e) {
      r.fail("file", e.what());
    }
  }
  r.finish();
  r.failOn(v.validate());
  return v;
}

}  // namespace moonpool::scene
