#include "scenes/scene_tree.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <set>

#include "engine/error.hpp"

namespace moonpool::scene {
namespace {

// A few hundred bytes of nested anchors and aliases can stand for billions of values (each alias
// is a copy here), and deep nesting can exhaust the stack: a scene is bounded in both.
constexpr std::size_t kMaxNodes = 200000;
constexpr int kMaxDepth = 64;
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;

struct Budget {
  std::string file;
  std::size_t nodes = 0;
};

Node convert(const YAML::Node& y, Budget& budget, int depth) {
  const std::string& file = budget.file;
  Node n;
  n.origin = {file, y.Mark().line + 1, y.Mark().column + 1};
  if (++budget.nodes > kMaxNodes)
    throw Error(n.origin.str() + ": the YAML expands to more than " + std::to_string(kMaxNodes) +
                " values (aliases of anchors nested in each other?); a scene may hold at most that many");
  if (depth > kMaxDepth)
    throw Error(n.origin.str() + ": the YAML is nested more than " + std::to_string(kMaxDepth) + " levels deep");
  switch (y.Type()) {
    case YAML::NodeType::Scalar:
      n.kind = Node::Kind::Scalar;
      n.scalar = y.Scalar();
      break;
    case YAML::NodeType::Sequence:
      n.kind = Node::Kind::Sequence;
      for (const auto& item : y) n.items.push_back(convert(item, budget, depth + 1));
      break;
    case YAML::NodeType::Map:
      n.kind = Node::Kind::Map;
      for (const auto& kv : y) {
        Node::Entry e;
        e.key_origin = {file, kv.first.Mark().line + 1, kv.first.Mark().column + 1};
        if (!kv.first.IsScalar()) throw Error(e.key_origin.str() + ": a key must be a plain name, not a list or mapping");
        e.key = kv.first.Scalar();
        if (n.find(e.key))
          throw Error(e.key_origin.str() + ": key '" + e.key + "' appears twice in the same mapping");
        e.value = convert(kv.second, budget, depth + 1);
        n.entries.push_back(std::move(e));
      }
      break;
    default: n.kind = Node::Kind::Null; break;
  }
  return n;
}

Node convert(const YAML::Node& y, const std::string& file) {
  Budget budget{file};
  return convert(y, budget, 0);
}

// deep merge: keys of over replace those of base; maps merge recursively
void merge(Node& base, Node over) {
  if (base.kind != Node::Kind::Map || over.kind != Node::Kind::Map) {
    base = std::move(over);
    return;
  }
  for (Node::Entry& e : over.entries) {
    if (Node* existing = base.find(e.key)) merge(*existing, std::move(e.value));
    else base.entries.push_back(std::move(e));
  }
  base.origin = over.origin;
}

void resolveIncludes(Node& n, const std::filesystem::path& dir, std::set<std::filesystem::path>& stack);

Node loadFile(const std::filesystem::path& file, std::set<std::filesystem::path>& stack) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(file.string() + ": not a regular file");
  if (std::filesystem::file_size(file, ec) > kMaxFileBytes)
    throw Error(file.string() + ": larger than " + std::to_string(kMaxFileBytes >> 20) + " MB; a scene file is text of a few kB");
  YAML::Node y;
  try {
    y = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw Error(file.string() + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw Error(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                ": malformed YAML: " + e.msg);
  }
  Node n = convert(y, file.string());
  // an empty file (or one of comments only) is a mistake, not an empty scene
  if (n.kind == Node::Kind::Null)
    throw Error(file.string() + ":1:1: the file holds no keys (it is empty or only comments)");
  resolveIncludes(n, file.parent_path(), stack);
  return n;
}

void resolveIncludes(Node& n, const std::filesystem::path& dir, std::set<std::filesystem::path>& stack) {
  if (n.kind == Node::Kind::Sequence) {
    for (Node& item : n.items) resolveIncludes(item, dir, stack);
    return;
  }
  if (n.kind != Node::Kind::Map) return;
  for (Node::Entry& e : n.entries) resolveIncludes(e.value, dir, stack);
  const auto it = std::find_if(n.entries.begin(), n.entries.end(), [](const Node::Entry& e) { return e.key == "include"; });
  if (it == n.entries.end()) return;
  Node::Entry inc = std::move(*it);
  n.entries.erase(it);
  std::vector<const Node*> files;
  if (inc.value.kind == Node::Kind::Scalar) files.push_back(&inc.value);
  else if (inc.value.kind == Node::Kind::Sequence)
    for (const Node& f : inc.value.items) files.push_back(&f);
  Node merged;
  merged.kind = Node::Kind::Map;
  for (const Node* f : files) {
    if (f->kind != Node::Kind::Scalar)
      throw Error(f->origin.str() + ": include: expected a file name or a list of file names");
    const std::filesystem::path path = std::filesystem::weakly_canonical(dir / f->scalar);
    if (!std::filesystem::exists(path))
      throw Error(f->origin.str() + ": include: file not found: " + path.string());
    if (stack.count(path)) throw Error(f->origin.str() + ": include: " + path.string() + " includes itself");
    stack.insert(path);
    Node sub = loadFile(path, stack);
    stack.erase(path);
    if (sub.kind != Node::Kind::Map) throw Error(f->origin.str() + ": include: " + path.string() + " is not a mapping");
    merge(merged, std::move(sub));
  }
  if (files.empty()) throw Error(inc.value.origin.str() + ": include: expected a file name or a list of file names");
  // the including mapping's own keys win over what it includes
  Node local = std::move(n);
  n = std::move(merged);
  merge(n, std::move(local));
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string Origin::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  return s;
}

const Node* Node::find(const std::string& key) const {
  for (const Entry& e : entries)
    if (e.key == key) return &e.value;
  return nullptr;
}

Node* Node::find(const std::string& key) {
  for (Entry& e : entries)
    if (e.key == key) return &e.value;
  return nullptr;
}

Node loadTree(const std::filesystem::path& file) {
  std::set<std::filesystem::path> stack{std::filesystem::weakly_canonical(file)};
  return loadFile(file, stack);
}

Node parseText(const std::string& text, const Origin& origin) {
  YAML::Node y;
  try {
    y = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(origin.str() + ": malformed YAML: " + e.msg);
  }
  Node n = convert(y, origin.file);
  // every node of a --set value points at the override itself
  auto stamp = [&](auto& self, Node& x) -> void {
    x.origin = origin;
    for (Node& i : x.items) self(self, i);
    for (Node::Entry& e : x.entries) {
      e.key_origin = origin;
      self(self, e.value);
    }
  };
  stamp(stamp, n);
  return n;
}

void applyOverride(Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const Origin origin{"--set " + assignment, 0, 0};
  if (eq == std::string::npos || eq == 0)
    throw Error("--set " + assignment + ": expected KEY=VALUE with a dotted key path");
  const std::string path = assignment.substr(0, eq);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  Node* n = &root;
  std::string walked;
  for (const std::string& part : parts) {
    if (part.empty()) throw Error(origin.str() + ": empty segment in the key path");
    const std::string here = walked.empty() ? part : walked + "." + part;
    if (n->kind == Node::Kind::Sequence) {
      Node* next = nullptr;
      std::size_t index = 0;
      const auto parsed = std::from_chars(part.data(), part.data() + part.size(), index);
      if (parsed.ec == std::errc() && parsed.ptr == part.data() + part.size() && index < n->items.size())
        next = &n->items[index];
      for (Node& item : n->items) {
        const Node* name = item.find("name");
        if (!next && name && name->scalar == part) next = &item;
      }
      if (!next) {
        std::vector<std::string> names;
        for (const Node& item : n->items)
          if (const Node* name = item.find("name")) names.push_back(name->scalar);
        const std::string near = closestMatch(part, names);
        throw Error(origin.str() + ": " + walked + " has no item '" + part + "'" +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      n = next;
    } else {
      if (n->kind == Node::Kind::Null) {
        n->kind = Node::Kind::Map;
        n->origin = origin;
      }
      if (n->kind != Node::Kind::Map)
        throw Error(origin.str() + ": " + walked + " is a value, not a mapping, so it has no key '" + part + "'");
      Node* next = n->find(part);
      if (!next) {
        n->entries.push_back(Node::Entry{part, origin, Node{Node::Kind::Null, origin, {}, {}, {}}});
        next = &n->entries.back().value;
      }
      n = next;
    }
    walked = here;
  }
  *n = parseText(assignment.substr(eq + 1), origin);
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace moonpool::scene
