#include "scenes/references.hpp"

#include <algorithm>
#include <sstream>

#include "engine/error.hpp"

namespace moonpool::scene {
namespace {

const Node* at(const Node* n, const std::string& key) { return n && n->kind == Node::Kind::Map ? n->find(key) : nullptr; }

// the items of a list (none when n is not a list)
const std::vector<Node>& items(const Node* n) {
  static const std::vector<Node> kNone;
  return n && n->kind == Node::Kind::Sequence ? n->items : kNone;
}

std::string itemPath(const std::string& list, const Node& item, std::size_t i) {
  const Node* name = at(&item, "name");
  return list + "." + (name && name->kind == Node::Kind::Scalar ? name->scalar : std::to_string(i));
}

// the names of a list's items (key "name", or another key such as a DP vessel's "vessel")
void namesOf(const Node* list, const std::string& key, std::vector<std::string>& out) {
  for (const Node& item : items(list))
    if (const Node* n = at(&item, key); n && n->kind == Node::Kind::Scalar) out.push_back(n->scalar);
}

void check(const Node& value, const std::string& path, const std::vector<std::string>& names, const std::string& what) {
  if (value.kind != Node::Kind::Scalar || value.scalar.empty()) return;  // shapes are the readers' business
  // an action on gear the scene lacks altogether gets the reader's "add lifting:" instead
  if (names.empty() && what != "body") return;
  if (std::find(names.begin(), names.end(), value.scalar) != names.end()) return;
  const std::string near = closestMatch(value.scalar, names);
  throw Error(value.origin.str() + ": " + path + ": no " + what + " named '" + value.scalar + "'" +
              (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

// key of every item of section.list must name one of names
void checkList(const Node& root, const std::string& section, const std::string& list,
               const std::vector<std::string>& keys, const std::vector<std::string>& names, const std::string& what) {
  const Node* s = section.empty() ? &root : at(&root, section);
  const std::string prefix = section.empty() ? list : section + "." + list;
  const auto& all = items(at(s, list));
  for (std::size_t i = 0; i < all.size(); ++i)
    for (const std::string& key : keys)
      if (const Node* v = at(&all[i], key)) check(*v, itemPath(prefix, all[i], i) + "." + key, names, what);
}

// a list of body pairs [[a, b], ...] or one pair [a, b]
void checkPairs(const Node* pairs, const std::string& path, const std::vector<std::string>& bodies) {
  for (const Node& p : items(pairs))
    if (p.kind == Node::Kind::Sequence) checkPairs(&p, path, bodies);
    else check(p, path, bodies, "body");
}

}  // namespace

void checkReferences(const Node& root) {
  std::vector<std::string> bodies, cranes, wires, couplings, releasable, vessels;
  namesOf(at(&root, "bodies"), "name", bodies);
  const Node* lifting = at(&root, "lifting");
  namesOf(at(lifting, "cranes"), "name", cranes);
  namesOf(at(lifting, "wires"), "name", wires);
  const Node* coup = at(&root, "couplings");
  for (const char* kind : {"docking_cones", "grippers", "bumpers", "lifting_arms", "springs", "sea_fastenings"})
    namesOf(at(coup, kind), "name", couplings);
  namesOf(at(coup, "grippers"), "name", releasable);
  namesOf(at(coup, "sea_fastenings"), "name", releasable);
  namesOf(at(&root, "dynamic_positioning"), "vessel", vessels);

  checkList(root, "lifting", "cranes", {"vessel"}, bodies, "body");
  checkList(root, "lifting", "wires", {"end_body"}, bodies, "body");
  checkList(root, "lifting", "wires", {"crane"}, cranes, "crane");
  checkList(root, "lifting", "slings", {"hook", "payload"}, bodies, "body");
  checkList(root, "lifting", "tuggers", {"anchor_body", "body"}, bodies, "body");
  checkList(root, "couplings", "docking_cones", {"pin_body", "cone_body"}, bodies, "body");
  for (const char* kind : {"grippers", "bumpers", "springs", "sea_fastenings"})
    checkList(root, "couplings", kind, {"body_a", "body_b"}, bodies, "body");
  checkList(root, "couplings", "lifting_arms", {"support_body", "module_body"}, bodies, "body");
  checkList(root, "mooring", "lines", {"body", "anchor_body"}, bodies, "body");
  checkList(root, "mooring", "linear", {"body"}, bodies, "body");
  checkList(root, "", "dynamic_positioning", {"vessel"}, bodies, "body");
  if (const Node* m = at(&root, "mating"))
    for (const char* key : {"body_a", "body_b"})
      if (const Node* v = at(m, key)) check(*v, std::string("mating.") + key, bodies, "body");
  checkList(root, "", "operation", {"winch", "heave_compensation"}, wires, "wire");
  checkList(root, "", "operation", {"slew", "luff"}, cranes, "crane");
  checkList(root, "", "operation", {"release", "engage"}, releasable, "gripper or sea fastening");
  checkList(root, "", "operation", {"setpoint"}, vessels, "vessel on dynamic positioning");
  if (const Node* c = at(&root, "contacts"))
    for (const char* key : {"force_pairs", "clearance_pairs", "lift_pairs"}) checkPairs(at(c, key), std::string("contacts.") + key, bodies);
  const auto& criteria = items(at(&root, "criteria"));
  for (std::size_t i = 0; i < criteria.size(); ++i) checkPairs(at(&criteria[i], "pair"), itemPath("criteria", criteria[i], i) + ".pair", bodies);
}

std::vector<ChannelReference> channelReferences(const Node& root) {
  std::vector<ChannelReference> out;
  const auto& actions = items(at(&root, "operation"));
  for (std::size_t i = 0; i < actions.size(); ++i)
    if (const Node* w = at(&actions[i], "when"); w && w->kind == Node::Kind::Scalar) {
      std::istringstream is(w->scalar);
      std::string channel;
      is >> channel;
      out.push_back({channel, w->origin.str() + ": " + itemPath("operation", actions[i], i) + ".when",
                     "the action's condition"});
    }
  const auto& criteria = items(at(&root, "criteria"));
  for (std::size_t i = 0; i < criteria.size(); ++i)
    if (const Node* c = at(&criteria[i], "channel"); c && c->kind == Node::Kind::Scalar && !c->scalar.empty())
      out.push_back({c->scalar, c->origin.str() + ": " + itemPath("criteria", criteria[i], i) + ".channel", "the criterion"});
  const auto& overlay = items(at(at(&root, "video"), "overlay"));
  for (std::size_t i = 0; i < overlay.size(); ++i)
    if (overlay[i].kind == Node::Kind::Scalar)
      out.push_back({overlay[i].scalar, overlay[i].origin.str() + ": video.overlay." + std::to_string(i), "the overlay"});
  return out;
}

void finalizeScene(Simulation& sim, const std::vector<ChannelReference>& references) {
  std::string failure;
  try {
    sim.finalize();
  } catch (const Error& e) {
    // a model that failed before every channel was added: its own message says what
    if (std::string(e.what()).find("output channel") == std::string::npos) throw;
    failure = e.what();
  }
  // the channels exist once the models and inspectors have added theirs, even when binding failed
  std::vector<std::string> names;
  for (const Channel& c : sim.channels().all()) names.push_back(c.name);
  for (const ChannelReference& r : references) {
    if (std::find(names.begin(), names.end(), r.channel) != names.end()) continue;
    const std::string near = closestMatch(r.channel, names);
    throw Error(r.where + ": " + r.what + " reads the output channel '" + r.channel + "', which the scene does not have" +
                (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  if (!failure.empty()) throw Error(failure);
}

}  // namespace moonpool::scene
