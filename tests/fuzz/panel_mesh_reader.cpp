// libFuzzer target: the panel mesh readers, WAMIT .gdf and Nemoh .dat; the first byte picks
// the format.
#include "engine/error.hpp"
#include "hydro/bem/mesh_formats.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool gdf = data[0] % 2 == 0;
  const auto file = moonpool::fuzz::writeFile(gdf ? "mesh.gdf" : "mesh.dat", {reinterpret_cast<const char*>(data + 1), size - 1});
  try {
    if (gdf) moonpool::hydro::bem::readGdf(file);
    else moonpool::hydro::bem::readNemohDat(file);
  } catch (const moonpool::Error&) {
  }
  return 0;
}
