// libFuzzer target: a scene file through the whole scene reader (YAML, includes, every
// section's validation: loadScene). Bad input must be an Error; any other exception, a crash or
// a hang is a finding.
#include "engine/error.hpp"
#include "scenes/scene.hpp"
#include "tests/fuzz/fuzz_input.hpp"

#include <cstdlib>

// a database.solve the fuzzer writes goes into a scratch cache, not the user's
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("MOONPOOL_CACHE", moonpool::fuzz::scratch().c_str(), 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = moonpool::fuzz::writeFile("scene.yaml", {reinterpret_cast<const char*>(data), size});
  try {
    moonpool::scene::loadScene(file);
  } catch (const moonpool::Error&) {
  }
  return 0;
}
