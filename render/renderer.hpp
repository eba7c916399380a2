#pragma once
// The off-screen renderer: a RenderScene value (filled by the engine each frame) drawn into a
// framebuffer object and read back as a top-down RGBA image.
//
// Draw order: background (sky above the horizon; below it the flat seabed traced per pixel, or
// deep water) -> opaque meshes -> lines -> sea surface
// (blended, no depth write, so submerged parts stay visible through it) -> translucent meshes
// (blended, no depth write) -> markers -> text. Everything below z = 0 seen from above water
// fades towards the deep-water colour with the length of the eye ray under the surface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/tri_mesh.hpp"
#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"

namespace moonpool::render {

// A mesh given in its body frame B, drawn at pose X_WB with flat face normals.
struct MeshItem {
  const TriMesh* mesh = nullptr;                            // not owned; must outlive render()
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();   // pose of B in W [m, rad]
  Eigen::Vector3d colour = Eigen::Vector3d(0.8, 0.8, 0.8);  // linear rgb in [0, 1]
  double opacity = 1.0;                                     // [0, 1]; below 1 is blended
};

// A polyline in world coordinates (wire, sling, mooring line).
struct Polyline {
  std::vector<Eigen::Vector3d> points_W;                    // [m], at least 2
  Eigen::Vector3d colour = Eigen::Vector3d(0.1, 0.1, 0.1);  // rgb in [0, 1]
  double width = 2.0;                                       // on screen [px]
};

// A highlight sphere (a contact at impact, coloured by force), drawn unlit so its colour reads.
struct Marker {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();            // centre [m]
  double radius = 1.0;                                      // [m]
  Eigen::Vector3d colour = Eigen::Vector3d(1.0, 0.0, 0.0);  // rgb in [0, 1]
};

// The sea: an optional regular grid of surface heights, and the water's look.
struct SeaSurface {
  // grid: heights[iy * nx + ix] is the surface elevation [m] at
  // (min_xy.x + ix (max_xy.x - min_xy.x) / (nx - 1), min_xy.y + iy (...) / (ny - 1)); no grid
  // (empty heights) draws only the far sea below the horizon and the underwater tint
  Eigen::Vector2d min_xy = Eigen::Vector2d(-100.0, -100.0);         // [m]
  Eigen::Vector2d max_xy = Eigen::Vector2d(100.0, 100.0);           // [m]
  int nx = 0;                                                       // grid points along x, >= 2
  int ny = 0;                                                       // grid points along y, >= 2
  std::vector<double> heights;                                      // [m]
  Eigen::Vector3d colour = Eigen::Vector3d(0.05, 0.32, 0.42);       // surface rgb in [0, 1]
  double opacity = 0.55;                                            // looking straight down [0, 1]
  Eigen::Vector3d deep_colour = Eigen::Vector3d(0.02, 0.16, 0.24);  // far sea and deep water rgb
  double visibility = 25.0;  // underwater distance over which colours fade by 1/e [m]
};

// Sample a height function eta(x, y) [m] on an nx x ny grid over [min_xy, max_xy] into `sea`.
void sampleSeaGrid(SeaSurface& sea, const std::function<double(double x, double y)>& eta,
                   const Eigen::Vector2d& min_xy, const Eigen::Vector2d& max_xy, int nx, int ny);

struct Seabed {
  bool enabled = false;
  double depth = 100.0;  // water depth, plane at z = -depth [m]
  Eigen::Vector3d colour = Eigen::Vector3d(0.55, 0.5, 0.38);  // rgb in [0, 1]
};

struct Sky {
  Eigen::Vector3d zenith = Eigen::Vector3d(0.25, 0.45, 0.80);   // rgb straight up
  Eigen::Vector3d horizon = Eigen::Vector3d(0.78, 0.86, 0.93);  // rgb at the horizon
};

struct Lighting {
  Eigen::Vector3d to_sun_W = Eigen::Vector3d(0.4, 0.3, 0.87);      // direction towards the sun [-]
  Eigen::Vector3d sun_colour = Eigen::Vector3d(0.85, 0.83, 0.78);  // rgb
  double ambient = 0.3;                                            // [-]
  double specular = 0.25;                                          // [-]
};

// Overlay text; (x, y) is the top-left corner of the first line [px] (y down).
struct TextLabel {
  std::string text;
  double x = 10.0;                                          // [px]
  double y = 10.0;                                          // [px]
  Eigen::Vector3d colour = Eigen::Vector3d(1.0, 1.0, 1.0);  // rgb in [0, 1]
};

struct RenderScene {
  CameraState camera;
  Sky sky;
  Lighting light;
  SeaSurface sea;
  Seabed seabed;
  std::vector<MeshItem> meshes;
  std::vector<std::shared_ptr<const TriMesh>> frame_meshes;  // meshes made for this frame (a crane at its angles)
  std::vector<Polyline> lines;
  std::vector<Marker> markers;
  std::vector<TextLabel> labels;

  // problems, each naming the item and field; empty when valid
  std::vector<std::string> validate() const;
};

struct RendererDef {
  int width = 1280;  // [px]
  int height = 720;  // [px]
  ContextKind context = ContextKind::osmesa;
  int font_size = 18;     // overlay text em height [px]
  std::string font_path;  // empty: findFontPath()

  std::vector<std::string> validate() const;
};

class Renderer {
 public:
  // creates the GL context, programs, framebuffer and glyph atlas; throws ContextError when no
  // context can be made, FontError without a font, RenderError for an invalid definition or a
  // GL failure
  explicit Renderer(const RendererDef& def);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // draw a scene; throws RenderError listing the problems when scene.validate() is not empty
  Image render(const RenderScene& scene);
  // the same into an existing image (resized when needed), avoiding a new allocation per frame
  void renderInto(const RenderScene& scene, Image& image);

  int width() const;   // [px]
  int height() const;  // [px]
  // "OpenGL 4.5 (Core Profile) Mesa ... / llvmpipe ..." of the context in use
  std::string glDescription() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace moonpool::render
