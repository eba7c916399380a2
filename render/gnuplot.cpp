#include "render/gnuplot.hpp"

#include "render/video_writer.hpp"

namespace moonpool::render {

std::string gnuplotQuoted(const std::string& text) {
  std::string q = "'";
  for (const char c : text) {
    if (c == '\'') {
      q += "''";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      q += ' ';
    } else {
      q += c;
    }
  }
  return q + "'";
}

ScratchFiles::~ScratchFiles() {
  for (const std::filesystem::path& p : paths) {
    std::error_code ec;
    std::filesystem::remove(p, ec);
  }
}

std::string runGnuplot(const std::filesystem::path& script, const std::string& program) {
  ProgramResult result;
  try {
    result = runProgram({program, script.string()});
  } catch (const VideoError& e) {
    return std::string(e.what()) + " (Debian package gnuplot-nox)";
  }
  if (result.exit_code == 0) return "";
  std::string tail = result.stderr_text;
  if (tail.size() > 2000) tail = "..." + tail.substr(tail.size() - 2000);
  return "gnuplot failed with exit status " + std::to_string(result.exit_code) + ": " + tail;
}

}  // namespace moonpool::render
