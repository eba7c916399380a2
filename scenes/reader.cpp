#include "scenes/reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <type_traits>

#include "engine/error.hpp"

namespace moonpool::scene {
namespace {

thread_local KeyLog* t_log = nullptr;
thread_local int t_depth = 0;  // accessors running on this thread: only the outermost records

struct Inner {
  Inner() { ++t_depth; }
  ~Inner() { --t_depth; }
  Inner(const Inner&) = delete;
  Inner& operator=(const Inner&) = delete;
};

std::string numberText(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string vec3Text(const Vec3& v) {
  std::string out = "[";
  out += numberText(v.x()) + ", " + numberText(v.y()) + ", " + numberText(v.z());
  return out + "]";
}

std::string none() { return ""; }

std::string kindName(Node::Kind k) {
  switch (k) {
    case Node::Kind::Null: return "nothing";
    case Node::Kind::Scalar: return "a value";
    case Node::Kind::Sequence: return "a list";
    case Node::Kind::Map: return "a mapping";
  }
  return "?";
}

}  // namespace

KeyLog::KeyLog() : previous_(t_log) { t_log = this; }
KeyLog::~KeyLog() { t_log = previous_; }

void KeyLog::add(const std::string& pattern, const std::string& type, const std::string& def) {
  Key& k = raw_[pattern];
  k.types.insert(type);
  k.defaults.insert(def);
}

std::map<std::string, KeyLog::Key> KeyLog::keys() const {
  std::map<std::string, Key> out;
  for (const auto& [raw, key] : raw_) {
    std::string p = raw;
    for (std::size_t at = p.find("<*>"); at != std::string::npos; at = p.find("<*>", at)) {
      // the raw prefix up to this item, with the resolved part before it
      const std::string raw_prefix = raw.substr(0, raw.size() - (p.size() - at)) + "<*>";
      const bool named = raw_.count(raw_prefix + ".name") > 0;
      p.replace(at, 3, named ? "<name>" : "<i>");
    }
    Key& k = out[p];
    k.types.insert(key.types.begin(), key.types.end());
    k.defaults.insert(key.defaults.begin(), key.defaults.end());
  }
  return out;
}

template <class Type, class Def>
void Reader::note(const std::string& key, Type type, Def def) const {
  if (!t_log || t_depth > 0) return;
  const std::string pattern = pattern_.empty() ? key : pattern_ + "." + key;
  if constexpr (std::is_invocable_v<Type>) t_log->add(pattern, type(), def());
  else t_log->add(pattern, type, def());
}

Reader::Reader(const Node& node, std::string path) : Reader(node, path, path) {}

Reader::Reader(const Node& node, std::string path, std::string pattern)
    : node_(node), path_(std::move(path)), pattern_(std::move(pattern)) {
  if (node.kind != Node::Kind::Map && node.kind != Node::Kind::Null)
    throw Error(node.origin.str() + ": " + (path_.empty() ? "scene" : path_) + ": expected a mapping of keys, got " +
                kindName(node.kind));
}

std::string Reader::keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

bool Reader::has(const std::string& key) const {
  const Node* n = node_.find(key);
  return n && n->kind != Node::Kind::Null;
}

const Node* Reader::get(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  const Node* n = node_.find(key);
  return n && n->kind != Node::Kind::Null ? n : nullptr;
}

const Node* Reader::node(const std::string& key) {
  note(key, "any", none);
  return get(key);
}

std::string Reader::where(const std::string& key) const {
  const Node* n = key.empty() ? &node_ : node_.find(key);
  const Origin& o = n ? n->origin : node_.origin;
  return o.str() + ": " + (key.empty() || !n ? (path_.empty() ? "scene" : path_) : keyPath(key));
}

void Reader::fail(const std::string& key, const std::string& message) const {
  throw Error(where(key) + ": " + message);
}

double Reader::toNumber(const Node& n, const std::string& key) const {
  if (n.kind != Node::Kind::Scalar) fail(key, "expected a number, got " + kindName(n.kind));
  const std::string& s = n.scalar;
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
    fail(key, "expected a number, got '" + s + "'");
  return v;
}

double Reader::number(const std::string& key, double def) {
  note(key, "number", [&] { return numberText(def); });
  const Inner inner;
  const Node* n = get(key);
  return n ? toNumber(*n, key) : def;
}

std::optional<double> Reader::optNumber(const std::string& key) {
  note(key, "number", none);
  const Inner inner;
  const Node* n = get(key);
  if (!n) return std::nullopt;
  return toNumber(*n, key);
}

long Reader::integer(const std::string& key, long def) {
  note(key, "integer", [&] { return std::to_string(def); });
  const Inner inner;
  const Node* n = get(key);
  if (!n) return def;
  const double v = toNumber(*n, key);
  if (v != std::floor(v) || std::abs(v) > 9e15) fail(key, "expected a whole number, got '" + n->scalar + "'");
  return static_cast<long>(v);
}

bool Reader::flag(const std::string& key, bool def) {
  note(key, "true/false", [&] { return std::string(def ? "true" : "false"); });
  const Inner inner;
  const Node* n = get(key);
  if (!n) return def;
  if (n->kind == Node::Kind::Scalar) {
    if (n->scalar == "true" || n->scalar == "yes" || n->scalar == "on") return true;
    if (n->scalar == "false" || n->scalar == "no" || n->scalar == "off") return false;
  }
  fail(key, "expected true or false, got '" + n->scalar + "'");
}

std::string Reader::text(const std::string& key, const std::string& def) {
  note(key, "text", [&] { return def; });
  const Inner inner;
  const Node* n = get(key);
  if (!n) return def;
  if (n->kind != Node::Kind::Scalar) fail(key, "expected a text value, got " + kindName(n->kind));
  return n->scalar;
}

std::filesystem::path Reader::path(const std::string& key) {
  note(key, "file path", none);
  const Inner inner;
  const Node* n = get(key);
  if (!n) return {};
  const std::filesystem::path p = text(key, "");
  if (p.is_absolute() || n->origin.file.rfind("--set", 0) == 0) return p;
  return std::filesystem::path(n->origin.file).parent_path() / p;
}

std::string Reader::choice(const std::string& key, const std::vector<std::string>& choices, const std::string& def) {
  note(key, [&] {
    std::string t = "one of";
    for (std::size_t i = 0; i < choices.size(); ++i) t += (i ? ", " : " ") + choices[i];
    return t;
  }, [&] { return def; });
  const Inner inner;
  const std::string v = text(key, def);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  const std::string near = closestMatch(v, choices);
  fail(key, "expected one of " + list + ", got '" + v + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

std::vector<double> Reader::numbers(const std::string& key) {
  note(key, "list of numbers", none);
  const Inner inner;
  const Node* n = get(key);
  if (!n) return {};
  if (n->kind != Node::Kind::Sequence) fail(key, "expected a list of numbers, got " + kindName(n->kind));
  std::vector<double> out;
  for (const Node& item : n->items) out.push_back(toNumber(item, key));
  return out;
}

std::vector<std::vector<double>> Reader::rows(const std::string& key, std::size_t columns) {
  note(key, [&] { return "rows of " + std::to_string(columns) + " numbers"; }, none);
  const Inner inner;
  const Node* n = get(key);
  if (!n) return {};
  const std::string shape = "a list of [" + std::to_string(columns) + " numbers] rows";
  if (n->kind != Node::Kind::Sequence) fail(key, "expected " + shape + ", got " + kindName(n->kind));
  std::vector<std::vector<double>> out;
  for (const Node& row : n->items) {
    if (row.kind != Node::Kind::Sequence || row.items.size() != columns)
      throw Error(row.origin.str() + ": " + keyPath(key) + ": expected " + shape);
    std::vector<double> values;
    for (const Node& v : row.items) values.push_back(toNumber(v, key));
    out.push_back(std::move(values));
  }
  return out;
}

std::vector<std::string> Reader::texts(const std::string& key) {
  note(key, "list of names", none);
  const Inner inner;
  const Node* n = get(key);
  if (!n) return {};
  if (n->kind == Node::Kind::Scalar) return {n->scalar};
  if (n->kind != Node::Kind::Sequence) fail(key, "expected a list of names, got " + kindName(n->kind));
  std::vector<std::string> out;
  for (const Node& item : n->items) {
    if (item.kind != Node::Kind::Scalar) fail(key, "expected a list of names");
    out.push_back(item.scalar);
  }
  return out;
}

std::optional<Vec3> Reader::optVec3(const std::string& key) {
  note(key, "[x, y, z]", none);
  const Inner inner;
  if (!get(key)) return std::nullopt;
  const std::vector<double> v = numbers(key);
  if (v.size() != 3) fail(key, "expected a list of 3 numbers [x, y, z], got " + std::to_string(v.size()));
  return Vec3(v[0], v[1], v[2]);
}

Vec3 Reader::vec3(const std::string& key, const Vec3& def) {
  note(key, "[x, y, z]", [&] { return vec3Text(def); });
  const Inner inner;
  return optVec3(key).value_or(def);
}

std::optional<double> Reader::quantity(const std::string& key_si, const std::string& key_alt, double factor) {
  note(key_si, "number", none);
  note(key_alt, "number", none);
  const Inner inner;
  const auto a = optNumber(key_si);
  const auto b = optNumber(key_alt);
  if (a && b) fail(key_alt, "give " + key_si + " or " + key_alt + ", not both");
  if (b) return *b * factor;
  return a;
}

std::optional<Vec3> Reader::quantity3(const std::string& key_si, const std::string& key_alt, double factor) {
  note(key_si, "[x, y, z]", none);
  note(key_alt, "[x, y, z]", none);
  const Inner inner;
  const auto a = optVec3(key_si);
  const auto b = optVec3(key_alt);
  if (a && b) fail(key_alt, "give " + key_si + " or " + key_alt + ", not both");
  if (b) return Vec3(*b * factor);
  return a;
}

Reader Reader::map(const std::string& key) {
  note(key, "mapping", none);
  static const Node kEmpty{};
  const Node* n = get(key);
  return Reader(n ? *n : kEmpty, keyPath(key), pattern_.empty() ? key : pattern_ + "." + key);
}

std::vector<Reader> Reader::maps(const std::string& key) {
  note(key, "list of mappings", none);
  const Node* n = get(key);
  if (!n) return {};
  if (n->kind != Node::Kind::Sequence) fail(key, "expected a list, got " + kindName(n->kind));
  std::vector<Reader> out;
  for (std::size_t i = 0; i < n->items.size(); ++i) {
    const Node& item = n->items[i];
    // items are named in key paths by their name, as --set addresses them
    const Node* name = item.kind == Node::Kind::Map ? item.find("name") : nullptr;
    const std::string label = name && name->kind == Node::Kind::Scalar ? name->scalar : std::to_string(i);
    out.push_back(Reader(item, keyPath(key) + "." + label, (pattern_.empty() ? key : pattern_ + "." + key) + ".<*>"));
  }
  return out;
}

void Reader::require(const std::string& key, bool ok, const std::string& what) const {
  if (ok) return;
  const Node* n = node_.find(key);
  fail(key, "must be " + what + (n && n->kind == Node::Kind::Scalar ? " (got " + n->scalar + ")" : ""));
}

void Reader::failOn(const std::vector<std::string>& problems) const {
  if (problems.empty()) return;
  const std::string& p = problems.front();
  const auto colon = p.find(':');
  const std::string key = p.substr(0, colon);
  if (colon != std::string::npos && has(key)) fail(key, p.substr(colon + 2));
  fail("", p);
}

void Reader::finish() const {
  for (const Node::Entry& e : node_.entries) {
    if (std::find(known_.begin(), known_.end(), e.key) != known_.end()) continue;
    const std::string near = closestMatch(e.key, known_);
    std::string msg = e.key_origin.str() + ": " + keyPath(e.key) + ": unknown key";
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    else {
      std::string list;
      for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
      msg += "; known keys here: " + list;
    }
    throw Error(msg);
  }
}

}  // namespace moonpool::scene
