#pragma once
// Typed, validating access to one mapping of a scene tree. Every key a reader is asked for is
// remembered, so finish() can reject the keys nobody asked for with a "did you mean". Every
// error names the origin (file:line:column) and the key path (`bodies.box1.mass`), which is
// also the path `--set` takes.

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/math.hpp"
#include "scenes/scene_tree.hpp"

namespace moonpool::scene {

// What the readers ask for, recorded while a KeyLog is open on the thread (the scene key
// reference in docs/ is made from it): every key by its path with list items generalised
// (`bodies.<name>.mass_t`), the types it was asked as and its defaults. Closed, readers record
// nothing.
class KeyLog {
 public:
  struct Key {
    std::set<std::string> types, defaults;  // a default "" stands for none
  };
  KeyLog();   // readers on this thread record here until it is destroyed
  ~KeyLog();
  KeyLog(const KeyLog&) = delete;
  KeyLog& operator=(const KeyLog&) = delete;

  // an item of a list is `<name>` when its items take a name:, else `<i>` (its index)
  std::map<std::string, Key> keys() const;
  void add(const std::string& pattern, const std::string& type, const std::string& def);

 private:
  std::map<std::string, Key> raw_;  // items as `<*>`
  KeyLog* previous_;
};

class Reader {
 public:
  // node must be a map (or null, read as an empty map); path is its key path ("" for the root)
  Reader(const Node& node, std::string path);
  // pattern: path as the KeyLog records it, with names the user chose as `<...>`
  // (`collect.<metric>` for `collect.max_tension`)
  Reader(const Node& node, std::string path, std::string pattern);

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
  // into the open KeyLog, if any, when not called from another accessor; type (a text, or a
  // function giving it) and def() are made only then
  template <class Type, class Def>
  void note(const std::string& key, Type type, Def def) const;

  const Node& node_;
  std::string path_;
  std::string pattern_;  // path_ with list items as `<*>`
  std::vector<std::string> known_;
};

}  // namespace moonpool::scene
