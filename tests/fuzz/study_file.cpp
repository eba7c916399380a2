// libFuzzer target: a study file through the study reader (loadStudy: the axes, derived
// expressions, seeds, collected metrics, tables, plots and published figures). Its base scene is
// a built-in scene's name or a file beside it; the scene itself is the scene loader's target.
#include "engine/error.hpp"
#include "study/study_def.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = moonpool::fuzz::writeFile("study.yaml", {reinterpret_cast<const char*>(data), size});
  try {
    moonpool::study::loadStudy(file);
  } catch (const moonpool::Error&) {
  }
  return 0;
}
