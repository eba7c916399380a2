// libFuzzer target: a Capytaine NetCDF database through the Capytaine reader (libnetcdf reads
// the container; what we read from it must be checked by us). NetCDF-4 files are HDF5 files,
// and Debian's libhdf5 1.10 crashes and leaks on malformed ones inside its own code (found here,
// docs/robustness.md): inputs with the HDF5 signature are left out, the classic formats (which
// libnetcdf reads itself) and everything our reader does after opening the file are fuzzed.
#include "engine/error.hpp"
#include "hydro/capytaine_reader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size >= 4 && std::string_view(reinterpret_cast<const char*>(data), 4) == "\x89HDF") return 0;
  const auto file = moonpool::fuzz::writeFile("db.nc", {reinterpret_cast<const char*>(data), size});
  try {
    moonpool::hydro::readCapytaine(file);
  } catch (const moonpool::Error&) {
  }
  return 0;
}
