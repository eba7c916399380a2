#include "hydro/bem/mesh_formats.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "engine/error.hpp"
#include "engine/mesh_io.hpp"

namespace moonpool::hydro::bem {

namespace {

namespace fs = std::filesystem;
using Quad = std::array<Vec3, 4>;

// whitespace-separated tokens of a text file with the line each came from
class TokenReader {
 public:
  explicit TokenReader(const fs::path& path) : path_(path), in_(path) {
    if (!in_) throw Error(path.string() + ": cannot open");
  }
  // the next line's tokens; false at the end of the file
  bool nextLine(std::vector<std::string>& t) {
    std::string line;
    if (!std::getline(in_, line)) return false;
    ++line_;
    t.clear();
    std::istringstream is(line);
    for (std::string s; is >> s;) t.push_back(s);
    return true;
  }
  // the next token, reading on across lines; false at the end of the file
  bool nextToken(std::string& s) {
    while (pos_ >= tokens_.size()) {
      if (!nextLine(tokens_)) return false;
      pos_ = 0;
    }
    s = tokens_[pos_++];
    return true;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path_.string() + ":" + std::to_string(line_) + ": " + what);
  }
  double number(const std::string& s, const std::string& what) const {
    double v = 0.0;
    const char* b = s.data();
    const char* e = b + s.size();
    if (b != e && *b == '+') ++b;
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) fail("expected a number for " + what + ", got '" + s + "'");
    return v;
  }
  int integer(const std::string& s, const std::string& what) const {
    const double v = number(s, what);
    if (v != std::floor(v) || std::abs(v) > 1e9) fail("expected an integer for " + what + ", got '" + s + "'");
    return static_cast<int>(v);
  }
  double nextNumber(const std::string& what) {
    std::string s;
    if (!nextToken(s)) fail("unexpected end of file, expected " + what);
    return number(s, what);
  }

 private:
  fs::path path_;
  std::ifstream in_;
  int line_ = 0;
  std::vector<std::string> tokens_;
  std::size_t pos_ = 0;
};

// a triangle given with a repeated vertex anywhere becomes (a, b, c, c); nothing when fewer than
// three distinct vertices remain
std::optional<Quad> normalised(const Quad& q) {
  std::vector<Vec3> v;
  for (const Vec3& p : q)
    if (v.empty() || v.back() != p) v.push_back(p);
  while (v.size() > 1 && v.back() == v.front()) v.pop_back();
  if (v.size() < 3) return std::nullopt;
  return Quad{v[0], v[1], v[2], v.size() == 4 ? v[3] : v[2]};
}

// the mirror image in y = 0 (flip_y) or x = 0, counter-clockwise again
Quad mirrored(const Quad& q, bool flip_y) {
  Quad m = q;
  for (Vec3& v : m) {
    if (flip_y) v.y() = -v.y();
    else v.x() = -v.x();
  }
  if (m[3] == m[2]) return {m[0], m[2], m[1], m[1]};
  return {m[0], m[3], m[2], m[1]};
}

std::vector<Quad> expanded(std::vector<Quad> quads, Symmetry s) {
  if (s.xz) {
    const std::size_t n = quads.size();
    for (std::size_t i = 0; i < n; ++i) quads.push_back(mirrored(quads[i], true));
  }
  if (s.yz) {
    const std::size_t n = quads.size();
    for (std::size_t i = 0; i < n; ++i) quads.push_back(mirrored(quads[i], false));
  }
  return quads;
}

std::string stemOf(const fs::path& p) { return p.stem().string(); }

// the shortest text that reads back as the same double
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::FILE* openForWriting(const fs::path& path) {
  std::FILE* f = std::fopen(path.string().c_str(), "w");
  if (!f) throw Error(path.string() + ": cannot write");
  return f;
}

void closeWritten(std::FILE* f, const fs::path& path) {
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw Error(path.string() + ": write failed");
}

}  // namespace

PanelMesh readGdf(const fs::path& path, GdfHeader* header) {
  TokenReader r(path);
  std::vector<std::string> t;
  if (!r.nextLine(t)) r.fail("expected a title line, the file is empty");
  GdfHeader h;
  if (!r.nextLine(t) || t.size() < 2) r.fail("expected 'ULEN GRAV'");
  h.ulen = r.number(t[0], "ULEN");
  h.g = r.number(t[1], "GRAV");
  if (!r.nextLine(t) || t.size() < 2) r.fail("expected 'ISX ISY'");
  const int isx = r.integer(t[0], "ISX"), isy = r.integer(t[1], "ISY");
  if ((isx != 0 && isx != 1) || (isy != 0 && isy != 1)) r.fail("expected ISX and ISY to be 0 or 1");
  h.symmetry.yz = isx == 1;
  h.symmetry.xz = isy == 1;
  if (!r.nextLine(t) || t.empty()) r.fail("expected NPAN");
  const int npan = r.integer(t[0], "NPAN");
  if (npan < 1) r.fail("expected NPAN >= 1, got " + t[0]);
  std::vector<Quad> quads;
  for (int i = 0; i < npan; ++i) {
    Quad q;
    for (int k = 0; k < 4; ++k) {
      const std::string what = "vertex " + std::to_string(k + 1) + " of panel " + std::to_string(i + 1) + " of " + std::to_string(npan);
      for (int c = 0; c < 3; ++c) q[k][c] = r.nextNumber(what);
    }
    const auto n = normalised(q);
    if (!n) r.fail("panel " + std::to_string(i + 1) + " has fewer than three distinct vertices");
    quads.push_back(*n);
  }
  std::string extra;
  if (r.nextToken(extra)) r.fail("expected the end of the file after " + std::to_string(npan) + " panels, got '" + extra + "'");
  if (header) *header = h;
  return panelsFromQuads(expanded(quads, h.symmetry), stemOf(path));
}

PanelMesh readNemohDat(const fs::path& path) {
  TokenReader r(path);
  std::vector<std::string> t;
  if (!r.nextLine(t) || t.size() < 2) r.fail("expected the header '2 ISYM'");
  if (r.integer(t[0], "the first header number") != 2) r.fail("expected the header '2 0' or '2 1', got '" + t[0] + "'");
  const int isym = r.integer(t[1], "ISYM");
  if (isym != 0 && isym != 1) r.fail("expected ISYM 0 or 1, got '" + t[1] + "'");
  std::map<int, Vec3> vertices;
  for (;;) {
    if (!r.nextLine(t)) r.fail("unexpected end of file in the vertex list (it ends with a line '0 0. 0. 0.')");
    if (t.empty()) continue;
    const int id = r.integer(t[0], "a vertex id");
    if (id == 0) break;
    if (t.size() != 4) r.fail("expected 'ID x y z', got " + std::to_string(t.size()) + " columns");
    if (!vertices.emplace(id, Vec3(r.number(t[1], "x"), r.number(t[2], "y"), r.number(t[3], "z"))).second)
      r.fail("vertex id " + t[0] + " given twice");
  }
  std::vector<Quad> quads;
  for (;;) {
    if (!r.nextLine(t)) r.fail("unexpected end of file in the panel list (it ends with a line '0 0 0 0')");
    if (t.empty()) continue;
    if (r.integer(t[0], "a vertex id") == 0) break;
    if (t.size() != 4) r.fail("expected four vertex ids, got " + std::to_string(t.size()));
    Quad q;
    for (int k = 0; k < 4; ++k) {
      const auto it = vertices.find(r.integer(t[k], "a vertex id"));
      if (it == vertices.end()) r.fail("vertex id " + t[k] + " is not in the vertex list");
      q[k] = it->second;
    }
    const auto n = normalised(q);
    if (!n) r.fail("the panel has fewer than three distinct vertices");
    quads.push_back(*n);
  }
  if (quads.empty()) r.fail("expected at least one panel");
  Symmetry s;
  s.xz = isym == 1;
  return panelsFromQuads(expanded(quads, s), stemOf(path));
}

PanelMesh readPanelMesh(const fs::path& path, double scale) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  PanelMesh mesh;
  if (ext == ".gdf" || ext == ".dat") {
    mesh = ext == ".gdf" ? readGdf(path) : readNemohDat(path);
    if (scale != 1.0) {
      std::vector<Quad> quads;
      for (const Panel& p : mesh.panels) {
        Quad q = p.vertices;
        for (Vec3& v : q) v *= scale;
        quads.push_back(q);
      }
      mesh = panelsFromQuads(quads, mesh.name);
    }
  } else {
    mesh = immersedPanels(loadMesh(path, scale), stemOf(path));
  }
  if (mesh.panels.empty()) throw Error(path.string() + ": no panels below the waterline z = 0");
  return mesh;
}

void writeGdf(const fs::path& path, const PanelMesh& mesh, const GdfHeader& header) {
  PanelMesh hull;
  for (const Panel& p : mesh.panels)
    if (!p.lid) hull.panels.push_back(p);
  const PanelMesh part = fundamentalPart(hull, header.symmetry);
  std::FILE* f = openForWriting(path);
  std::fprintf(f, "%s: panels of the immersed hull [m], written by moonpool\n", mesh.name.c_str());
  std::fprintf(f, " %s %s   ULEN GRAV\n", exact(header.ulen).c_str(), exact(header.g).c_str());
  std::fprintf(f, " %d %d   ISX ISY\n", header.symmetry.yz ? 1 : 0, header.symmetry.xz ? 1 : 0);
  std::fprintf(f, " %zu\n", part.panels.size());
  for (const Panel& p : part.panels)
    for (const Vec3& v : p.vertices) std::fprintf(f, " %s %s %s\n", exact(v.x()).c_str(), exact(v.y()).c_str(), exact(v.z()).c_str());
  closeWritten(f, path);
}

void writeNemohDat(const fs::path& path, const PanelMesh& mesh, bool symmetry_xz) {
  PanelMesh hull;
  for (const Panel& p : mesh.panels)
    if (!p.lid) hull.panels.push_back(p);
  Symmetry s;
  s.xz = symmetry_xz;
  const PanelMesh part = fundamentalPart(hull, s);
  // vertex ids in order of first use; equal coordinates share an id
  std::map<std::array<double, 3>, int> ids;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 4>> panels;
  for (const Panel& p : part.panels) {
    std::array<int, 4> idx{};
    for (int k = 0; k < 4; ++k) {
      const Vec3 v = p.vertices[k] + Vec3::Zero();  // -0 and +0 share an id
      const auto [it, added] = ids.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(vertices.size()) + 1);
      if (added) vertices.push_back(v);
      idx[k] = it->second;
    }
    panels.push_back(idx);
  }
  std::FILE* f = openForWriting(path);
  std::fprintf(f, "2 %d\n", symmetry_xz ? 1 : 0);
  for (std::size_t i = 0; i < vertices.size(); ++i)
    std::fprintf(f, "%zu %s %s %s\n", i + 1, exact(vertices[i].x()).c_str(), exact(vertices[i].y()).c_str(),
                 exact(vertices[i].z()).c_str());
  std::fprintf(f, "0 0. 0. 0.\n");
  for (const auto& q : panels) std::fprintf(f, "%d %d %d %d\n", q[0], q[1], q[2], q[3]);
  std::fprintf(f, "0 0 0 0\n");
  closeWritten(f, path);
}

}  // namespace moonpool::hydro::bem
