#include "engine/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <fstream>

#include "engine/error.hpp"

namespace moonpool {
namespace {

// assimp 5.2 loops without end on some malformed PLY headers (found by fuzzing): a PLY file's
// header is checked here first, line by line, up to its end_header
void checkPlyHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int n = 1; std::getline(in, line) && n <= 10000; ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto fail = [&](const std::string& what) {
      throw Error(path.string() + ":" + std::to_string(n) + ": " + what + ", got '" + printable(line, 80) + "'");
    };
    const std::string word = line.substr(0, line.find(' '));
    if (n == 1) {
      if (line != "ply") fail("expected a PLY file starting with a line 'ply'");
    } else if (n == 2) {
      if (line != "format ascii 1.0" && line != "format binary_little_endian 1.0" && line != "format binary_big_endian 1.0")
        fail("expected 'format ascii 1.0' (or binary_little_endian, binary_big_endian)");
    } else if (line == "end_header") {
      return;
    } else if (word != "element" && word != "property" && word != "comment" && word != "obj_info") {
      fail("expected a PLY header line (element, property, comment, obj_info or end_header)");
    }
  }
  throw Error(path.string() + ": the PLY header has no end_header line");
}

}  // namespace

TriMesh loadMesh(const std::filesystem::path& path, double scale) {
  if (!std::filesystem::exists(path)) throw Error(path.string() + ": mesh file not found");
  if (!std::filesystem::is_regular_file(path)) throw Error(path.string() + ": not a regular file");
  // by extension or by content: assimp takes a file that starts "ply" for PLY whatever its name
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  char head[3] = {};
  std::ifstream(path, std::ios::binary).read(head, 3);
  if (ext == ".ply" || std::string(head, 3) == "ply") checkPlyHeader(path);
  Assimp::Importer importer;
  // joined vertices give the indexed, watertight triangles that clipping needs
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  // the importer's message may quote the file's bytes: a binary file gives them escaped and cut short
  if (!scene) throw Error(path.string() + ": cannot read mesh: " + printable(importer.GetErrorString(), 200));
  TriMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v)
      mesh.vertices.emplace_back(scale * am->mVertices[v].x, scale * am->mVertices[v].y,
                                 scale * am->mVertices[v].z);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw Error(path.string() + ": the file holds no triangles");
  // a vertex at NaN or infinity (or one that the scale sends there) has no place in any cell
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw Error(path.string() + ": vertex " + std::to_string(v + 1) + " is not a finite point (NaN or infinity)");
  weldVertices(mesh, 1e-9 * std::max(1.0, scale));
  return mesh;
}

}  // namespace moonpool
