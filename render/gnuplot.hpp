#pragma once
// gnuplot, run as a program for every plot Moonpool draws (a run's plots, a study's, the weather
// windows', the operability table's): the quoting of text in its scripts, the scratch files of a
// plot, and the run itself.

#include <filesystem>
#include <string>
#include <vector>

namespace moonpool::render {

// a gnuplot single-quoted string: '' stands for ', control characters become spaces
std::string gnuplotQuoted(const std::string& text);

// files removed when it goes out of scope, also on errors (a plot's data and script)
struct ScratchFiles {
  std::vector<std::filesystem::path> paths;
  ScratchFiles() = default;
  ScratchFiles(const ScratchFiles&) = delete;
  ScratchFiles& operator=(const ScratchFiles&) = delete;
  ~ScratchFiles();
};

// Run `program script`: "" when it ran and exited 0, else what went wrong (it cannot be started,
// with the Debian package to install, or its exit status and the end of its error output).
std::string runGnuplot(const std::filesystem::path& script, const std::string& program = "gnuplot");

}  // namespace moonpool::render
