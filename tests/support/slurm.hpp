#pragma once
// Whether a Slurm controller answers (the one-node cluster of study/slurm/node.sh in CI), for the
// tests that submit job arrays; they skip, with the reason, when none does.

#include <exception>
#include <string>

#include "render/video_writer.hpp"

namespace moonpool::test {

// "" when a controller answers, else why not
inline std::string noSlurmController() {
  try {
    const auto r = render::runProgram({"scontrol", "ping"});
    if (r.exit_code == 0 && r.stdout_text.find("is UP") != std::string::npos) return "";
    return "no Slurm controller answers (scontrol ping: " + r.stdout_text + r.stderr_text + ")";
  } catch (const std::exception& e) {
    return std::string("Slurm is not installed (") + e.what() + ")";
  }
}

}  // namespace moonpool::test

#define SKIP_WITHOUT_SLURM()                                                                                  \
  if (const std::string why = moonpool::test::noSlurmController(); !why.empty())                             \
  GTEST_SKIP() << why << ": start a one-node Slurm with study/slurm/node.sh start and set SLURM_CONF as "   \
                  "study/slurm/node.sh env prints"
