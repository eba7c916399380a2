#include "render/run_video.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "engine/error.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/video_writer.hpp"

namespace moonpool::render {
namespace {

// contact markers: size and colour grow with the logarithm of the force
Marker contactMarker(const Vec3& p, double force) {
  const double level = std::clamp(std::log10(std::max(force, 1.0)) / 8.0, 0.0, 1.0);  // 1 N .. 100 MN
  return Marker{p, 0.4 + 1.6 * level, Vec3(1.0, 1.0 - level, 0.1)};
}

// cranes in the usual safety orange
const Vec3 kCraneColour(0.93, 0.45, 0.08);

std::string stillName(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "still_%08.2f.png", t);
  return buf;
}

}  // namespace

std::vector<std::string> VideoDef::problems() const {
  std::vector<std::string> out;
  if (width < 16 || height < 16 || width % 2 || height % 2) out.push_back("width: width and height must be even and >= 16 [px]");
  if (!(frame_rate > 0.0)) out.push_back("frame_rate: must be > 0 [1/s]");
  if (!(speed > 0.0)) out.push_back("speed: must be > 0");
  for (const NamedCamera& c : cameras)
    for (const auto& p : c.def.validate()) out.push_back("cameras." + c.name + "." + p);
  if (!camera.empty() && std::none_of(cameras.begin(), cameras.end(), [&](const NamedCamera& c) { return c.name == camera; }))
    out.push_back("camera: no camera named '" + camera + "' in cameras");
  return out;
}

RunVideo::RunVideo(const VideoDef& def, RunLook look, double dt, std::filesystem::path out_dir, bool record,
                   std::string video_name)
    : def_(def), look_(std::move(look)), dir_(std::move(out_dir)),
      every_(std::max(1L, std::lround(def.speed / def.frame_rate / dt))) {
  std::filesystem::create_directories(dir_);
  for (const NamedCamera& c : def_.cameras)
    if (def_.camera.empty() ? &c == &def_.cameras.front() : c.name == def_.camera) camera_ = c;
  if (!camera_.follow_body.empty())
    for (std::size_t i = 0; i < look_.bodies.size(); ++i)
      if (look_.bodies[i].name == camera_.follow_body) follow_index_ = static_cast<int>(i);
  if (record) {
    std::filesystem::create_directories(dir_ / "replay");
    record_.open(dir_ / "replay" / "frames.jsonl");
  }
  try {
    RendererDef rd;
    rd.width = def_.width;
    rd.height = def_.height;
    rd.font_path = def_.font;
    renderer_ = std::make_unique<Renderer>(rd);
  } catch (const std::exception& e) {
    fail(std::string("no frames rendered: ") + e.what());
    return;
  }
  try {
    VideoWriterDef vd;
    vd.path = (dir_ / video_name).string();
    vd.width = def_.width;
    vd.height = def_.height;
    vd.program = def_.ffmpeg;
    // whole steps between frames: encode at the rate that keeps the asked playback speed
    vd.frame_rate = def_.speed / (static_cast<double>(every_) * dt);
    writer_ = std::make_unique<VideoWriter>(vd);
  } catch (const std::exception& e) {
    fail(std::string("no video written (stills only): ") + e.what());
  }
}

RunVideo::~RunVideo() = default;

void RunVideo::fail(const std::string& what) {
  if (problem_.empty()) problem_ = what;
}

RenderScene RunVideo::buildScene(const FrameRecord& f) const {
  RenderScene scene;
  // the camera: the chosen preset, or an overview of where the bodies are in this frame
  CameraDef cam = camera_.def;
  if (camera_.name.empty()) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (std::size_t i = 0; i < f.X_WB.size(); ++i)
      for (const Vec3& v : look_.bodies[i].mesh_B.vertices) {
        const Vec3 p = f.X_WB[i] * v;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    const Vec3 centre = 0.5 * (lo + hi);
    const double e = std::max(20.0, (hi - lo).norm());
    cam.p_WT = centre;
    cam.p_WC = centre + e * Vec3(-0.9, -1.2, 0.55);
  }
  const Pose X_WF = follow_index_ >= 0 ? f.X_WB[follow_index_] : Pose::Identity();
  scene.camera = resolveCamera(cam, f.t, X_WF);

  // the sea from the same wave field the physics used, on a grid around where the camera looks
  const Vec3 target = scene.camera.p_WT;
  const double half = std::clamp(1.5 * (scene.camera.p_WC - target).norm(), 100.0, 1500.0);
  const Eigen::Vector2d lo(target.x() - half, target.y() - half), hi(target.x() + half, target.y() + half);
  if (look_.waves) {
    const hydro::WaveTime time = look_.waves->at(f.t);
    // 100 x 100 points: every frame evaluates the whole wave field at each of them
    sampleSeaGrid(scene.sea, [&](double x, double y) { return look_.waves->elevation(time, x, y); }, lo, hi, 100, 100);
  } else {
    sampleSeaGrid(scene.sea, [](double, double) { return 0.0; }, lo, hi, 2, 2);
  }
  if (std::isfinite(look_.water_depth)) {
    scene.seabed.enabled = true;
    scene.seabed.depth = look_.water_depth;
  }
  for (std::size_t i = 0; i < f.X_WB.size(); ++i)
    scene.meshes.push_back(MeshItem{&look_.bodies[i].mesh_B, f.X_WB[i], look_.bodies[i].colour, 1.0});
  // cranes from their kinematics at this frame's slew and luff, on their vessels
  for (std::size_t i = 0; i < look_.cranes.size() && i < f.cranes.size(); ++i) {
    const CraneLook& c = look_.cranes[i];
    const Pose X_WV = c.vessel >= 0 && c.vessel < static_cast<int>(f.X_WB.size()) ? f.X_WB[c.vessel] : Pose::Identity();
    auto mesh = std::make_shared<const TriMesh>(craneMesh(c, f.cranes[i][0], f.cranes[i][1]));
    scene.meshes.push_back(MeshItem{mesh.get(), X_WV, kCraneColour, 1.0});
    scene.frame_meshes.push_back(std::move(mesh));
  }
  for (const auto& [p, force] : f.contacts) scene.markers.push_back(contactMarker(p, force));
  for (const auto& line : f.lines)
    if (line.size() >= 2) scene.lines.push_back(Polyline{line, Vec3(0.12, 0.12, 0.12), 2.0});
  double y = 12.0;
  for (const std::string& line : f.labels) {
    scene.labels.push_back(TextLabel{line, 12.0, y, Vec3(1, 1, 1)});
    y += 24.0;
  }
  return scene;
}

void RunVideo::frame(const FrameRecord& f) {
  if (record_.is_open()) writeFrameRecord(record_, f);
  if (!renderer_) return;
  try {
    const Image image = renderer_->render(buildScene(f));
    if (writer_) writer_->writeFrame(image);
    if (f.still) writePng((dir_ / stillName(f.t)).string(), image);
    ++frames_;
  } catch (const std::exception& e) {
    fail(std::string("rendering stopped at t = ") + std::to_string(f.t) + " s: " + e.what());
    renderer_.reset();
    writer_.reset();
  }
}

std::string RunVideo::finish() {
  if (record_.is_open()) record_.close();
  if (writer_) {
    try {
      writer_->close();
    } catch (const std::exception& e) {
      fail(std::string("the video could not be finished: ") + e.what());
    }
    writer_.reset();
  }
  return problem_;
}

Pose recordedPose(const Pose& X) { return makePose(X.translation(), Quat(X.linear()).toRotationMatrix()); }

void writeFrameRecord(std::ostream& out, const FrameRecord& f) {
  nlohmann::json j;
  j["t"] = f.t;
  nlohmann::json poses = nlohmann::json::array();
  for (const Pose& X : f.X_WB) {
    const Quat q(X.linear());
    poses.push_back({X.translation().x(), X.translation().y(), X.translation().z(), q.w(), q.x(), q.y(), q.z()});
  }
  j["poses"] = std::move(poses);
  j["labels"] = f.labels;
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& [p, force] : f.contacts) contacts.push_back({p.x(), p.y(), p.z(), force});
  j["contacts"] = std::move(contacts);
  nlohmann::json lines = nlohmann::json::array();
  for (const auto& line : f.lines) {
    nlohmann::json pts = nlohmann::json::array();
    for (const Vec3& p : line) pts.push_back({p.x(), p.y(), p.z()});
    lines.push_back(std::move(pts));
  }
  j["lines"] = std::move(lines);
  if (!f.cranes.empty()) j["cranes"] = f.cranes;
  j["still"] = f.still;
  out << j.dump() << '\n';
  out.flush();
}

std::vector<FrameRecord> readFrames(const std::filesystem::path& run_dir) {
  const auto path = run_dir / "replay" / "frames.jsonl";
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": no recorded frames (was the run made with video on?)");
  std::vector<FrameRecord> frames;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      FrameRecord f;
      f.t = j.at("t").get<double>();
      for (const auto& p : j.at("poses")) {
        const Quat q(p[3].get<double>(), p[4].get<double>(), p[5].get<double>(), p[6].get<double>());
        f.X_WB.push_back(makePose(Vec3(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()), q.toRotationMatrix()));
      }
      f.labels = j.at("labels").get<std::vector<std::string>>();
      for (const auto& c : j.at("contacts"))
        f.contacts.emplace_back(Vec3(c[0].get<double>(), c[1].get<double>(), c[2].get<double>()), c[3].get<double>());
      for (const auto& polyline : j.at("lines")) {
        std::vector<Vec3> pts;
        for (const auto& p : polyline) pts.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
        f.lines.push_back(std::move(pts));
      }
      // recordings made before cranes were drawn have none
      if (j.contains("cranes")) f.cranes = j.at("cranes").get<std::vector<std::array<double, 2>>>();
      f.still = j.at("still").get<bool>();
      frames.push_back(std::move(f));
    } catch (const std::exception& e) {
      // a run killed mid-line leaves a partial last line: keep what came before it
      if (in.peek() == EOF) break;
      throw Error(path.string() + ":" + std::to_string(n) + ": unreadable frame record: " + e.what());
    }
  }
  return frames;
}

}  // namespace moonpool::render
