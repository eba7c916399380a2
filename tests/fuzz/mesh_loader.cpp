// libFuzzer target: the triangle mesh loader (assimp, then our welding); the first byte picks
// the file type assimp is told (.stl, .obj, .ply).
#include "engine/error.hpp"
#include "engine/mesh_io.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const char* names[] = {"mesh.stl", "mesh.obj", "mesh.ply"};
  const auto file = moonpool::fuzz::writeFile(names[data[0] % 3], {reinterpret_cast<const char*>(data + 1), size - 1});
  try {
    moonpool::loadMesh(file);
  } catch (const moonpool::Error&) {
  }
  return 0;
}
