#pragma once
// Shared by the fuzz targets: the readers take files, so each input is written to a file of this
// process in a scratch folder first. An input may hold several files, separated by a line
// "%%%%" (a WAMIT set: .1, .3, .hst, .out).

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace moonpool::fuzz {

inline std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    const char* shm = "/dev/shm";
    const std::filesystem::path base = std::filesystem::exists(shm) ? shm : std::filesystem::temp_directory_path();
    auto d = base / ("moonpool-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path writeFile(const std::string& name, std::string_view bytes) {
  const auto path = scratch() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

inline std::vector<std::string_view> split(const std::uint8_t* data, std::size_t size, std::size_t parts) {
  std::string_view all(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> out;
  while (out.size() + 1 < parts) {
    const auto at = all.find("\n%%%%\n");
    if (at == std::string_view::npos) break;
    out.push_back(all.substr(0, at + 1));
    all.remove_prefix(at + 6);
  }
  out.push_back(all);
  return out;
}

}  // namespace moonpool::fuzz
