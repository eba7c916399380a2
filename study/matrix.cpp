#include "study/matrix.hpp"

#include "engine/error.hpp"
#include "engine/results.hpp"
#include "engine/sha256.hpp"
#include "scenes/scene_tree.hpp"

namespace moonpool::study {
namespace {

using scene::Node;

// keys and values only, with lengths so that no two trees write the same text
void canonical(const Node& n, std::string& out) {
  switch (n.kind) {
    case Node::Kind::Null: out += "~"; break;
    case Node::Kind::Scalar:
      out += 's';
      out += std::to_string(n.scalar.size());
      out += ':';
      out += n.scalar;
      break;
    case Node::Kind::Sequence:
      out += "[";
      for (const Node& i : n.items) canonical(i, out);
      out += "]";
      break;
    case Node::Kind::Map:
      out += "{";
      for (const Node::Entry& e : n.entries) {
        out += 'k';
        out += std::to_string(e.key.size());
        out += ':';
        out += e.key;
        canonical(e.value, out);
      }
      out += "}";
      break;
  }
}

}  // namespace

std::string caseId(const std::filesystem::path& scene, const std::vector<std::string>& overrides,
                   std::optional<unsigned long long> seed) {
  Node tree = scene::loadTree(scene);
  for (const std::string& o : overrides) scene::applyOverride(tree, o);
  std::string text;
  canonical(tree, text);
  text += seed ? "seed=" + std::to_string(*seed) : std::string("seed=scene");
  return sha256Hex(text).substr(0, 16);
}

std::vector<CaseDef> expandCases(const StudyDef& def) {
  std::vector<CaseDef> cases;
  std::vector<std::size_t> index(def.axes.size(), 0);
  for (;;) {
    CaseDef c;
    c.scene = def.scene;
    c.overrides = def.overrides;
    std::map<std::string, double> numbers;
    for (std::size_t a = 0; a < def.axes.size(); ++a) {
      const AxisPoint& p = def.axes[a].points[index[a]];
      for (const auto& [key, value] : p.sets) c.overrides.push_back(key + "=" + value);
      c.params.insert(c.params.end(), p.params.begin(), p.params.end());
      numbers.insert(p.numbers.begin(), p.numbers.end());
    }
    for (const DerivedDef& d : def.derived) {
      const double v = d.expression.evaluate(numbers);
      const std::string text = formatNumber(v);
      if (!d.key.empty()) c.overrides.push_back(d.key + "=" + text);
      if (!d.name.empty()) {
        numbers[d.name] = v;
        c.params.emplace_back(d.name, text);
      }
    }
    for (const auto& [name, value] : c.params) c.cell += (c.cell.empty() ? "" : " ") + name + "=" + value;
    const std::vector<std::optional<unsigned long long>> seeds =
        def.seeds ? std::vector<std::optional<unsigned long long>>(def.seeds->begin(), def.seeds->end())
                  : std::vector<std::optional<unsigned long long>>{std::nullopt};
    for (const auto& seed : seeds) {
      CaseDef s = c;
      s.seed = seed;
      s.id = caseId(s.scene, s.overrides, seed);
      for (const CaseDef& other : cases)
        if (other.id == s.id)
          throw Error(def.file.string() + ": the cells '" + other.cell + "' and '" + s.cell +
                      "' give the same scene and seed: an axis sets no scene key");
      cases.push_back(std::move(s));
    }
    // odometer: the last axis fastest
    std::size_t a = def.axes.size();
    while (a > 0) {
      --a;
      if (++index[a] < def.axes[a].points.size()) break;
      index[a] = 0;
      if (a == 0) return cases;
    }
    if (def.axes.empty()) return cases;
  }
}

}  // namespace moonpool::study
