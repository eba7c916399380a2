// libFuzzer target: the scene reader's first layer, every scene's path: YAML to a tree with
// origins (anchors, aliases, includes), then a typed walk through every mapping with the Reader
// (numbers, vectors, flags, unknown keys). The input's first line, when it starts with
// "#set ", is a --set override applied to the tree.
#include <functional>

#include "engine/error.hpp"
#include "scenes/reader.hpp"
#include "scenes/scene_tree.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

using moonpool::scene::Node;
using moonpool::scene::Reader;

// reads every value as every type a section might ask for
void walk(const Node& n, const std::string& path, int depth) {
  if (n.kind != Node::Kind::Map || depth > 100) return;
  Reader r(n, path);
  for (const Node::Entry& e : n.entries) {
    const auto attempt = [&](const std::function<void()>& f) {
      try {
        f();
      } catch (const moonpool::Error&) {
      }
    };
    attempt([&] { r.number(e.key, 0.0); });
    attempt([&] { r.integer(e.key, 0); });
    attempt([&] { r.flag(e.key, false); });
    attempt([&] { r.vec3(e.key, moonpool::Vec3::Zero()); });
    attempt([&] { r.rows(e.key, 2); });
    attempt([&] { r.texts(e.key); });
    attempt([&] { r.path(e.key); });
    attempt([&] { r.quantity(e.key, e.key + "_deg", 0.01745); });
    attempt([&] {
      for (Reader& item : r.maps(e.key)) item.finish();
    });
    for (const Node& item : e.value.items) walk(item, r.keyPath(e.key), depth + 1);
    walk(e.value, r.keyPath(e.key), depth + 1);
  }
  try {
    r.finish();
  } catch (const moonpool::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto file = moonpool::fuzz::writeFile("scene.yaml", text);
  try {
    Node root = moonpool::scene::loadTree(file);
    if (text.rfind("#set ", 0) == 0) moonpool::scene::applyOverride(root, std::string(text.substr(5, text.find('\n') - 5)));
    walk(root, "", 0);
  } catch (const moonpool::Error&) {
  }
  return 0;
}
