#include "scenes/mating.hpp"

namespace moonpool::scene {

crane::MatingDef readMating(Reader& r) {
  crane::MatingDef d;
  d.name = r.text("name", d.name);
  d.body_a = r.text("body_a", "");
  d.p_AM = r.vec3("point_a", d.p_AM);
  d.body_b = r.text("body_b", "");
  d.p_BM = r.vec3("point_b", d.p_BM);
  d.contact_channels = r.texts("contact_channels");
  d.contact_force = r.number("contact_force", d.contact_force);
  d.paid_out_channel = r.text("paid_out_channel", "");
  d.from_time = r.number("from", d.from_time);
  r.finish();
  r.failOn(d.validate());
  return d;
}

}  // namespace moonpool::scene
