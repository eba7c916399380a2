#include "scenes/criteria.hpp"

#include <tuple>

namespace moonpool::scene {

std::pair<std::string, std::string> readPair(Reader& r, const std::string& key) {
  const std::vector<std::string> names = r.texts(key);
  if (names.size() != 2) r.fail(key, "expected a pair of body names [a, b]");
  return {names[0], names[1]};
}

std::vector<CriterionDef> readCriteria(Reader& parent, const std::string& key) {
  std::vector<CriterionDef> out;
  for (Reader& c : parent.maps(key)) {
    CriterionDef d;
    if (!c.has("name")) c.fail("", "a criterion needs a name");
    d.name = c.text("name", "");
    const std::string kind = c.choice("kind", {"min_clearance", "max_channel", "min_channel", "no_event"}, "max_channel");
    d.kind = criterionKindFromName(kind).value();
    d.channel = c.text("channel", "");
    if (c.has("pair")) std::tie(d.a, d.b) = readPair(c, "pair");
    d.event_type = c.text("event", "");
    d.event_subject = c.text("subject", "");
    d.limit = c.number("limit", 0.0);
    d.from_time = c.number("from", 0.0);
    c.finish();
    c.failOn(d.validate());
    out.push_back(d);
  }
  return out;
}

}  // namespace moonpool::scene
