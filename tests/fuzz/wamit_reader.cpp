// libFuzzer target: a WAMIT set (.1, .3, .hst, .out; "%%%%" lines between them) through the
// WAMIT reader. An empty part leaves its file out.
#include "engine/error.hpp"
#include "hydro/wamit_reader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const auto parts = moonpool::fuzz::split(data, size, 4);
  const char* ext[] = {".1", ".3", ".hst", ".out"};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto path = moonpool::fuzz::scratch() / (std::string("set") + ext[i]);
    if (i < parts.size() && !parts[i].empty()) moonpool::fuzz::writeFile(path.filename().string(), parts[i]);
    else fs::remove(path);
  }
  try {
    moonpool::hydro::readWamit(moonpool::fuzz::scratch() / "set");
  } catch (const moonpool::Error&) {
  }
  return 0;
}
