#include "hydro/netcdf_header.hpp"

#include <cstdint>
#include <fstream>
#include <string>

#include "hydro/wamit_reader.hpp"

namespace moonpool::hydro {
namespace {

// The classic format (NetCDF's "file format specification"): magic "CDF" + version, numrecs,
// then the dimension, global attribute and variable lists, each ABSENT (two zeros) or a tag and
// a count of items. Integers are big-endian; counts and lengths are 4 bytes (8 in CDF-5), names
// and attribute values padded to 4 bytes.
class Header {
 public:
  explicit Header(const std::filesystem::path& file) : file_(file), in_(file, std::ios::binary) {
    std::error_code ec;
    size_ = std::filesystem::file_size(file, ec);
    if (ec) size_ = 0;
  }

  bool classic() {
    char magic[4] = {};
    if (!in_.read(magic, 4) || magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F') return false;
    if (magic[3] != 1 && magic[3] != 2 && magic[3] != 5) return false;
    pos_ = 4;
    wide_ = magic[3] == 5;
    wide_offsets_ = magic[3] != 1;
    return true;
  }

  void walk() {
    skip(countSize(), "numrecs");
    // a dimension: name, length
    const std::uint64_t dims = list(0x0A, "dimensions", countSize() + countSize());
    for (std::uint64_t i = 0; i < dims; ++i) {
      name("a dimension's name");
      skip(countSize(), "a dimension's length");
    }
    attributes("global attributes");
    // a variable: name, dimension count, attribute list (at least ABSENT), type, vsize, begin
    const std::uint64_t vars =
        list(0x0B, "variables", countSize() + countSize() + 4 + countSize() + 4 + countSize() + offsetSize());
    for (std::uint64_t i = 0; i < vars; ++i) {
      name("a variable's name");
      const std::uint64_t n = count("a variable's dimension count");
      need(n, countSize(), "a variable's dimension ids");
      skip(n * countSize(), "a variable's dimension ids");
      attributes("a variable's attributes");
      typeSize(u32("a variable's type"), "a variable's type");
      skip(countSize() + offsetSize(), "a variable's size and offset");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw HydroFileError(file_.string() + ": expected a NetCDF file, but its classic header is corrupt: " + what +
                         " (the file has " + std::to_string(size_) + " bytes)");
  }
  std::uint64_t left() const { return size_ > pos_ ? size_ - pos_ : 0; }
  std::size_t countSize() const { return wide_ ? 8 : 4; }
  std::size_t offsetSize() const { return wide_offsets_ ? 8 : 4; }
  // n items of at least `each` bytes must fit in what is left
  void need(std::uint64_t n, std::uint64_t each, const std::string& what) const {
    if (each > 0 && n > left() / each) fail(what + ": " + std::to_string(n) + " declared, more than the file holds");
  }
  void skip(std::uint64_t n, const std::string& what) {
    if (n > left()) fail(what + " is cut short");
    pos_ += n;
    in_.seekg(static_cast<std::streamoff>(pos_));
  }
  std::uint64_t read(std::size_t bytes, const std::string& what) {
    if (bytes > left()) fail(what + " is cut short");
    unsigned char b[8] = {};
    if (!in_.read(reinterpret_cast<char*>(b), static_cast<std::streamsize>(bytes))) fail(what + " cannot be read");
    pos_ += bytes;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v = (v << 8) | b[i];
    return v;
  }
  std::uint64_t u32(const std::string& what) { return read(4, what); }
  std::uint64_t count(const std::string& what) { return read(countSize(), what); }
  static std::uint64_t pad4(std::uint64_t n) { return (n + 3) / 4 * 4; }
  void name(const std::string& what) {
    const std::uint64_t n = count(what);
    need(n, 1, what);
    skip(pad4(n), what);
  }
  std::uint64_t typeSize(std::uint64_t type, const std::string& what) {
    switch (type) {
      case 1: case 2: case 7: return 1;   // byte, char, ubyte
      case 3: case 8: return 2;           // short, ushort
      case 4: case 5: case 9: return 4;   // int, float, uint
      case 6: case 10: case 11: return 8; // double, int64, uint64
      default: fail(what + ": unknown type " + std::to_string(type));
    }
  }
  // ABSENT (0, 0) or the tag and a count of items of at least `each` bytes
  std::uint64_t list(std::uint64_t tag, const std::string& what, std::uint64_t each) {
    const std::uint64_t t = u32(what);
    const std::uint64_t n = count(what);
    if (t == 0 && n == 0) return 0;
    if (t != tag) fail(what + ": expected the list's tag " + std::to_string(tag) + ", got " + std::to_string(t));
    need(n, each, what);
    return n;
  }
  void attributes(const std::string& what) {
    // an attribute: name, type, value count, values
    const std::uint64_t n = list(0x0C, what, countSize() + 4 + countSize());
    for (std::uint64_t i = 0; i < n; ++i) {
      name("an attribute's name");
      const std::uint64_t size = typeSize(u32("an attribute's type"), "an attribute's type");
      const std::uint64_t values = count("an attribute's value count");
      need(values, size, "an attribute's values");
      skip(pad4(values * size), "an attribute's values");
    }
  }

  std::filesystem::path file_;
  std::ifstream in_;
  std::uint64_t size_ = 0, pos_ = 0;
  bool wide_ = false, wide_offsets_ = false;
};

}  // namespace

void checkClassicHeader(const std::filesystem::path& file) {
  Header h(file);
  if (h.classic()) h.walk();
}

}  // namespace moonpool::hydro
