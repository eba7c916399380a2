#pragma once
// Video, stills and the replay record of a run. During a run, RunVideo takes a FrameRecord at
// every frame time, appends it to replay/frames.jsonl, renders it and pipes it to ffmpeg. After
// the run, `moonpool render RUN_DIR` reads the same records and renders the same frames, so a
// frame rendered afterwards equals the one rendered during the run.
//
// Rendering is optional: without an OpenGL context, a font or ffmpeg the run goes on, and
// problem() says what could not be rendered.

#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/math.hpp"
#include "engine/tri_mesh.hpp"
#include "hydro/waves.hpp"
#include "render/camera.hpp"
#include "render/shapes.hpp"

namespace moonpool::render {

class Renderer;
class VideoWriter;
struct RenderScene;

struct NamedCamera {
  std::string name;
  CameraDef def;
  std::string follow_body;  // follow cameras: the body they follow
};

// The scene's `video:` section.
struct VideoDef {
  bool enabled = false;
  int width = 1280, height = 720;  // [px], even
  double frame_rate = 30.0;        // frames per second of video [1/s]
  double speed = 1.0;              // simulated seconds per second of video [-]
  std::vector<NamedCamera> cameras;  // presets; empty: an automatic overview
  std::string camera;                // the preset to use (default: the first)
  std::vector<std::string> overlay;  // channels shown as text
  std::vector<double> stills;        // times of PNG stills [s]
  bool still_at_first_contact = false;
  std::string ffmpeg = "ffmpeg";  // the encoder program, by name or path
  std::string font;               // overlay font file; "" = DejaVu Sans Mono from Debian
  std::vector<std::string> problems() const;
};

// What the renderer needs of each body.
struct BodyLook {
  std::string name;
  TriMesh mesh_B;
  Vec3 colour = Vec3(0.8, 0.8, 0.8);
  bool is_static = false;
};

// One frame's state: the replay record.
struct FrameRecord {
  double t = 0.0;
  std::vector<Pose> X_WB;                     // per body
  std::vector<std::string> labels;            // overlay lines
  std::vector<std::pair<Vec3, double>> contacts;  // contact points [m] and normal force [N]
  std::vector<std::vector<Vec3>> lines;       // wires, slings, mooring lines in W [m]
  std::vector<std::array<double, 2>> cranes;  // per RunLook crane: slew, luff [rad]
  bool still = false;                         // write a PNG of this frame
};

// The geometry and sea a run's frames are drawn from.
struct RunLook {
  std::vector<BodyLook> bodies;
  std::vector<CraneLook> cranes;                  // drawn at each frame's slew and luff
  std::shared_ptr<const hydro::WaveField> waves;  // null: no water
  double water_depth = std::numeric_limits<double>::infinity();
  std::string scene_name;
};

class RunVideo {
 public:
  // out_dir gets video.mp4 (named video_name), still_<t>.png and, when record is set,
  // replay/frames.jsonl
  // dt: the run's internal step [s]; frames fall on whole steps
  RunVideo(const VideoDef& def, RunLook look, double dt, std::filesystem::path out_dir, bool record,
           std::string video_name = "video.mp4");
  ~RunVideo();

  // steps between frames
  long frameEvery() const { return every_; }
  void frame(const FrameRecord& f);
  // close the video; returns what could not be rendered ("" when all went well)
  std::string finish();
  const std::string& problem() const { return problem_; }
  int framesWritten() const { return frames_; }
  // the scene of one frame (also used by tests)
  RenderScene buildScene(const FrameRecord& f) const;

 private:
  void fail(const std::string& what);

  VideoDef def_;
  RunLook look_;
  std::filesystem::path dir_;
  NamedCamera camera_;
  int follow_index_ = -1;
  long every_ = 1;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<VideoWriter> writer_;
  std::ofstream record_;
  std::string problem_;
  int frames_ = 0;
};

// A pose as the replay record stores it (rotation through a quaternion), so that live frames
// are drawn from exactly what a replay reads back.
Pose recordedPose(const Pose& X);

// Frames recorded by a run, with the index of the bodies in RunLook order.
std::vector<FrameRecord> readFrames(const std::filesystem::path& run_dir);
void writeFrameRecord(std::ostream& out, const FrameRecord& f);

}  // namespace moonpool::render
