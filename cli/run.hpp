#pragma once
// Running a scene from the command line: output folder, progress, interruption, messages.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace moonpool::cli {

struct RunRequest {
  std::string scene;                      // path or built-in name
  std::optional<std::filesystem::path> out;  // default runs/<scene>-<timestamp>/
  std::vector<std::string> overrides;     // --set KEY=VALUE
  std::optional<unsigned long long> seed;
  bool video = false;                     // --video: render even if the scene does not ask
  std::string timeseries = "csv";         // --timeseries: csv | hdf5
};

struct RenderRequest {
  std::filesystem::path run_dir;
  std::string camera;  // a preset of the scene, "" = the scene's choice
  std::optional<double> from, to;  // [s]
};

// Returns the process exit code: 0 completed, 2 stopped by the health check, 130 interrupted.
int runScene(const RunRequest& req);
// Validate only; prints what the scene holds. Returns 0 when valid.
int checkScene(const std::string& scene, const std::vector<std::string>& overrides);
int listScenes();
// Render a finished run's recorded frames again, without simulating.
int renderRun(const RenderRequest& req);

}  // namespace moonpool::cli
