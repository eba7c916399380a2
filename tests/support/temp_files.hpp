#pragma once
// Files a test writes for itself: one folder per test program (named by a tag and the process id),
// removed when the program ends.

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace moonpool::test {

class TempFiles {
 public:
  explicit TempFiles(const std::string& tag)
      : dir_(std::filesystem::temp_directory_path() / ("moonpool_" + tag + "_" + std::to_string(getpid()))) {}
  ~TempFiles() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  // write text to a file of this folder and return its path
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace moonpool::test
