#pragma once
// Typed, validating access to one mapping of a scene tree. Every key a reader is asked for is
// remembered, so finish() can reject the keys nobody asked for with a "did you mean". Every
// error names the origin (file:line:column) and the key path (`bodies.box1.mass`), which is
// also the path `--set` takes.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/math.hpp"
#include "scenes/scene_tree.hpp"

namespace moonpool::scene {

class Reader {
 public:
  // node must be a map (or null, read as an empty map); path is its key path ("" for the root)
  Reader(const Node& node, std::string path);

  const std::string& path() const { return path_; }
  std::string keyPath(const std::string& key) const;
  bool has(const std::string& key) const;
  const Node* node(const std::string& key);  // marks the key as known

  // scalars; def is used when the key is absent
  double number(const std::string& key, double def);
  std::optional<double> optNumber(const std::string& key);
  long integer(const std::string& key, long def);
  bool flag(const std::string& key, bool def);
  std::string text(const std::string& key, const std::string& def);
  // a file path, relative to the file the key was written in (to the working folder for
  // --set); empty when absent
  std::filesystem::path path(const std::string& key);
  // one of choices
  std::string choice(const std::string& key, const std::vector<std::string>& choices, const std::string& def);
  Vec3 vec3(const std::string& key, const Vec3& def);
  std::optional<Vec3> optVec3(const std::string& key);
  std::vector<double> numbers(const std::string& key);
  // a list of rows of `columns` numbers each: [[a, b], [c, d], ...]
  std::vector<std::vector<double>> rows(const std::string& key, std::size_t columns);
  std::vector<std::string> texts(const std::string& key);
  // a quantity that may be given in SI (key_si) or in another unit (key_alt = value * factor);
  // both at once is an error
  std::optional<double> quantity(const std::string& key_si, const std::string& key_alt, double factor);
  std::optional<Vec3> quantity3(const std::string& key_si, const std::string& key_alt, double factor);

  // sub-mappings and lists of mappings
  Reader map(const std::string& key);
  std::vector<Reader> maps(const std::string& key);

  // "file:line:column: key.path" of a key (of the mapping when key is empty or absent), for errors
  // found later, when the scene is built
  std::string where(const std::string& key) const;
  // errors at a key (or at the mapping itself when key is empty)
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // the value at key must satisfy ok, else "key: must be <what> (got v)"
  void require(const std::string& key, bool ok, const std::string& what) const;

  // a definition's validate() problems name their field first ("mass: must be > 0"): fail on
  // the first one, at that key when this mapping has it; nothing when there are none
  void failOn(const std::vector<std::string>& problems) const;

  // reject keys that were never asked for
  void finish() const;

 private:
  const Node* get(const std::string& key);
  double toNumber(const Node& n, const std::string& key) const;

  const Node& node_;
  std::string path_;
  std::vector<std::string> known_;
};

}  // namespace moonpool::scene
