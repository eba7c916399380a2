// libFuzzer target: a Capytaine NetCDF database through the Capytaine reader (libnetcdf reads
// the container; what we read from it must be checked by us).
#include "engine/error.hpp"
#include "hydro/capytaine_reader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = moonpool::fuzz::writeFile("db.nc", {reinterpret_cast<const char*>(data), size});
  try {
    moonpool::hydro::readCapytaine(file);
  } catch (const moonpool::Error&) {
  }
  return 0;
}
