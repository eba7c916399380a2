#include "hydro/bem/mesh_formats.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "engine/error.hpp"
#include "hydro/bem/hull_generators.hpp"

namespace moonpool::hydro::bem {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "moonpool_mesh_formats_test";
  fs::create_directories(dir);
  return dir / name;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// the panels as a set of vertex lists rotated to start at their smallest vertex: equal sets
// mean the same panels with the same orientation, in any order
std::set<std::vector<double>> panelSet(const PanelMesh& mesh) {
  std::set<std::vector<double>> out;
  for (const Panel& p : mesh.panels) {
    const int n = p.triangle() ? 3 : 4;
    std::vector<std::array<double, 3>> v;
    for (int k = 0; k < n; ++k) {
      const Vec3 x = p.vertices[k] + Vec3::Zero();  // -0 as +0
      v.push_back({x.x(), x.y(), x.z()});
    }
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
    std::vector<double> flat;
    for (const auto& x : v) flat.insert(flat.end(), x.begin(), x.end());
    out.insert(flat);
  }
  return out;
}

double volume(const PanelMesh& mesh) {
  double v = 0.0;
  for (const Panel& p : mesh.panels) v += p.centroid.z() * p.normal.z() * p.area;
  return v;
}

TEST(MeshFormats, GdfRoundTripIsExact) {
  SphereDef d;
  d.radius = 5.0;
  d.centre_z = -1.0;
  d.panel_size = 1.0;
  const PanelMesh mesh = makeSphereHull(d).immersed;
  const fs::path path = scratch("sphere.gdf");
  GdfHeader h;
  h.ulen = 5.0;
  h.g = 9.80665;
  writeGdf(path, mesh, h);
  GdfHeader back;
  const PanelMesh read = readGdf(path, &back);
  EXPECT_EQ(read.name, "sphere");
  EXPECT_EQ(back.ulen, 5.0);
  EXPECT_EQ(back.g, 9.80665);
  ASSERT_EQ(read.panels.size(), mesh.panels.size());
  // shortest exact numbers: the same doubles, in the same order
  for (std::size_t i = 0; i < mesh.panels.size(); ++i)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(read.panels[i].vertices[k], mesh.panels[i].vertices[k]);
}

TEST(MeshFormats, GdfSymmetryFlagsExpandTheMesh) {
  BoxBargeDef d;
  d.panel_size = 2.5;
  const PanelMesh mesh = makeBoxBargeHull(d).immersed;
  const fs::path path = scratch("barge.gdf");
  GdfHeader h;
  h.symmetry = {true, true};
  writeGdf(path, mesh, h);
  std::ifstream in(path);
  std::string title, line2, line3;
  int npan = 0;
  std::getline(in, title);
  std::getline(in, line2);
  std::getline(in, line3);
  in >> npan;
  EXPECT_EQ(4 * npan, static_cast<int>(mesh.panels.size()));  // a quarter of the panels in the file
  GdfHeader back;
  const PanelMesh read = readGdf(path, &back);
  EXPECT_TRUE(back.symmetry.xz && back.symmetry.yz);
  EXPECT_EQ(panelSet(read), panelSet(mesh));
  EXPECT_NEAR(volume(read), 80.0 * 10.0 * 5.0, 1e-9);  // box: exact
}

TEST(MeshFormats, NemohDatRoundTrip) {
  MonohullDef d;
  d.panel_size = 8.0;
  const PanelMesh mesh = makeMonohullHull(d).immersed;
  for (bool sym : {false, true}) {
    const fs::path path = scratch(sym ? "ship_half.dat" : "ship.dat");
    writeNemohDat(path, mesh, sym);
    const PanelMesh read = readNemohDat(path);
    EXPECT_EQ(panelSet(read), panelSet(mesh)) << "symmetry " << sym;
    EXPECT_EQ(read.panels.size(), mesh.panels.size());
  }
}

TEST(MeshFormats, HandWrittenFilesAndTriangles) {
  // one quad and one triangle (repeated first vertex, as some writers do) in y >= 0, mirrored
  const fs::path gdf = scratch("hand.gdf");
  writeText(gdf,
            "hand made\n 1.0 9.81\n 0 1\n 2\n"
            " 0 0 -1  0 1 -1  1 1 -1  1 0 -1\n"  // 12 numbers on a line: free format
            " 1 0 -1\n 1 0 0\n 1 1 0\n 1 0 -1\n");
  const PanelMesh m = readGdf(gdf);
  ASSERT_EQ(m.panels.size(), 4u);
  EXPECT_FALSE(m.panels[0].triangle());
  EXPECT_TRUE(m.panels[1].triangle());
  EXPECT_NEAR(m.panels[0].normal.z(), -1.0, 1e-15);  // bottom, counter-clockwise from below
  EXPECT_NEAR(m.panels[2].normal.z(), -1.0, 1e-15);  // its mirror image keeps pointing down
  EXPECT_NEAR(m.panels[2].centroid.y(), -0.5, 1e-15);

  const fs::path dat = scratch("hand.dat");
  writeText(dat, "2 0\n1 0 0 -1\n2 1 0 -1\n3 1 1 -1\n4 0 1 -1\n0 0. 0. 0.\n1 2 3 4\n1 2 3 3\n0 0 0 0\n");
  const PanelMesh n = readNemohDat(dat);
  ASSERT_EQ(n.panels.size(), 2u);
  EXPECT_TRUE(n.panels[1].triangle());
  EXPECT_NEAR(n.panels[1].area, 0.5, 1e-15);
}

// the message of the Error a call throws, or "" when it throws none
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFormats, ErrorsNameFileAndLine) {
  const fs::path short_gdf = scratch("short.gdf");
  writeText(short_gdf, "t\n1 9.81\n0 0\n2\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n0 0 -2\n");
  const std::string e1 = errorOf([&] { readGdf(short_gdf); });
  EXPECT_NE(e1.find("short.gdf:9: unexpected end of file"), std::string::npos) << e1;

  const fs::path bad_gdf = scratch("bad.gdf");
  writeText(bad_gdf, "t\n1 9.81\n0 2\n1\n");
  EXPECT_NE(errorOf([&] { readGdf(bad_gdf); }).find("bad.gdf:3: expected ISX and ISY to be 0 or 1"), std::string::npos);

  const fs::path bad_dat = scratch("bad.dat");
  writeText(bad_dat, "2 0\n1 0 0 -1\n2 1 0 x\n0 0. 0. 0.\n");
  EXPECT_NE(errorOf([&] { readNemohDat(bad_dat); }).find("bad.dat:3: expected a number for z, got 'x'"), std::string::npos);

  const fs::path missing = scratch("missing.dat");
  writeText(missing, "2 0\n1 0 0 -1\n2 1 0 -1\n3 1 1 -1\n0 0. 0. 0.\n1 2 3 7\n0 0 0 0\n");
  EXPECT_NE(errorOf([&] { readNemohDat(missing); }).find("missing.dat:6: vertex id 7 is not in the vertex list"), std::string::npos);

  EXPECT_NE(errorOf([&] { readPanelMesh(scratch("nothing.gdf")); }).find("cannot open"), std::string::npos);
}

TEST(MeshFormats, StlThroughAssimpIsClippedAtTheWaterline) {
  // a 4 x 2 x 3 m box from z = -2 to 1 as ASCII STL
  TriMesh box = makeBox(Vec3(4.0, 2.0, 3.0));
  for (Vec3& v : box.vertices) v.z() -= 0.5;
  const fs::path stl = scratch("box.stl");
  {
    std::ofstream out(stl);
    out << "solid box\n";
    for (const auto& t : box.triangles) {
      out << "facet normal 0 0 0\nouter loop\n";
      for (int k : t) out << "vertex " << box.vertices[k].x() << " " << box.vertices[k].y() << " " << box.vertices[k].z() << "\n";
      out << "endloop\nendfacet\n";
    }
    out << "endsolid box\n";
  }
  const PanelMesh m = readPanelMesh(stl);
  EXPECT_EQ(m.name, "box");
  EXPECT_NEAR(volume(m), 4.0 * 2.0 * 2.0, 1e-12);  // clipped flat faces: exact
  for (const Panel& p : m.panels) EXPECT_LE(p.centroid.z(), 0.0);
  // the same mesh scaled to millimetres and back
  const PanelMesh half = readPanelMesh(stl, 0.5);
  EXPECT_NEAR(volume(half), 2.0 * 1.0 * 1.0, 1e-12);
}

}  // namespace
}  // namespace moonpool::hydro::bem
