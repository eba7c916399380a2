#pragma once
// `moonpool bench`: the benchmark scenes (steps per second, real-time factor, peak memory) and
// the kernels the step is made of, with figures on stdout.

#include <filesystem>
#include <string>

namespace moonpool::cli {

// database: a WAMIT set for the radiation benchmark ("" skips it); only: "study" runs only the
// study engine's section, "" everything
int bench(const std::filesystem::path& database, const std::string& only = "");

}  // namespace moonpool::cli
