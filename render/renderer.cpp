#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include "render/gl_functions.hpp"
#include "render/shaders.hpp"
#include "render/text.hpp"

namespace moonpool::render {

namespace {

// interleaved vertex of the surface program: eye-relative position, normal, rgba
struct SurfaceVertex {
  float p[3];
  float n[3];
  float c[4];
};

// vertex of the line program: this end, the other end, rgba, (side, width)
struct LineVertex {
  float p[3];
  float other[3];
  float c[4];
  float side_width[2];
};

// vertex of the text program: pixel position and atlas coordinates
struct TextVertex {
  float px[2];
  float uv[2];
};

bool isUnitColour(const Eigen::Vector3d& c) {
  return (c.array() >= 0.0).all() && (c.array() <= 1.0).all();
}

bool isFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

// the unit sphere as a latitude-longitude triangle list (markers scale and move it)
std::vector<Eigen::Vector3d> unitSphereTriangles(int n_lat) {
  std::vector<Eigen::Vector3d> out;
  const int n_lon = 2 * n_lat;
  auto at = [&](int i, int j) {
    const double theta = std::numbers::pi * i / n_lat;
    const double phi = 2.0 * std::numbers::pi * j / n_lon;
    return Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                           std::cos(theta));
  };
  for (int i = 0; i < n_lat; ++i) {
    for (int j = 0; j < n_lon; ++j) {
      const Eigen::Vector3d a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (i > 0) out.insert(out.end(), {a, b, d});
      if (i < n_lat - 1) out.insert(out.end(), {d, b, c});
    }
  }
  return out;
}

void pushSurface(std::vector<SurfaceVertex>& out, const Eigen::Vector3d& p_rel,
                 const Eigen::Vector3d& n, const Eigen::Vector3d& colour, double alpha) {
  out.push_back({{static_cast<float>(p_rel.x()), static_cast<float>(p_rel.y()),
                  static_cast<float>(p_rel.z())},
                 {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
                 {static_cast<float>(colour.x()), static_cast<float>(colour.y()),
                  static_cast<float>(colour.z()), static_cast<float>(alpha)}});
}

// flat-shaded triangles of a mesh at its pose, relative to the eye
void appendMesh(std::vector<SurfaceVertex>& out, const MeshItem& item, const Eigen::Vector3d& eye) {
  const TriMesh& mesh = *item.mesh;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = item.X_WB * mesh.vertices[t[0]];
    const Eigen::Vector3d b = item.X_WB * mesh.vertices[t[1]];
    const Eigen::Vector3d c = item.X_WB * mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double area2 = n.norm();
    if (!(area2 > 0.0)) continue;  // degenerate: nothing to draw
    const Eigen::Vector3d n_unit = n / area2;
    for (const Eigen::Vector3d* p : {&a, &b, &c}) {
      pushSurface(out, *p - eye, n_unit, item.colour, item.opacity);
    }
  }
}

// the sea grid points with normals from central differences (indexed: shared by 6 triangles)
void appendSeaPoints(std::vector<SurfaceVertex>& out, const SeaSurface& sea,
                     const Eigen::Vector3d& eye) {
  const int nx = sea.nx;
  const int ny = sea.ny;
  const double dx = (sea.max_xy.x() - sea.min_xy.x()) / (nx - 1);
  const double dy = (sea.max_xy.y() - sea.min_xy.y()) / (ny - 1);
  auto h = [&](int ix, int iy) { return sea.heights[static_cast<std::size_t>(iy) * nx + ix]; };
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      // surface normal of z = eta(x, y) is (-d eta/dx, -d eta/dy, 1), one-sided at the borders
      const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, nx - 1);
      const int y0 = std::max(iy - 1, 0), y1 = std::min(iy + 1, ny - 1);
      const double deta_dx = (h(x1, iy) - h(x0, iy)) / ((x1 - x0) * dx);
      const double deta_dy = (h(ix, y1) - h(ix, y0)) / ((y1 - y0) * dy);
      const Eigen::Vector3d p(sea.min_xy.x() + ix * dx, sea.min_xy.y() + iy * dy, h(ix, iy));
      pushSurface(out, p - eye, Eigen::Vector3d(-deta_dx, -deta_dy, 1.0).normalized(), sea.colour,
                  sea.opacity);
    }
  }
}

// two triangles per grid cell
void seaIndices(std::vector<std::uint32_t>& out, int nx, int ny) {
  out.clear();
  for (int iy = 0; iy + 1 < ny; ++iy) {
    for (int ix = 0; ix + 1 < nx; ++ix) {
      const auto i = static_cast<std::uint32_t>(iy * nx + ix);
      const auto n = static_cast<std::uint32_t>(nx);
      out.insert(out.end(), {i, i + 1, i + n + 1, i, i + n + 1, i + n});
    }
  }
}

void pushLine(std::vector<LineVertex>& out, const Eigen::Vector3d& p, const Eigen::Vector3d& other,
              const Eigen::Vector3d& colour, float side, float width) {
  out.push_back({{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
                 {static_cast<float>(other.x()), static_cast<float>(other.y()),
                  static_cast<float>(other.z())},
                 {static_cast<float>(colour.x()), static_cast<float>(colour.y()),
                  static_cast<float>(colour.z()), 1.0f},
                 {side, width}});
}

// each segment as a ribbon quad; the part behind the near plane is clipped away here because
// the screen-space offset needs both ends in front of the eye
void appendPolyline(std::vector<LineVertex>& out, const Polyline& line, const Eigen::Vector3d& eye,
                    const Eigen::Matrix3d& R_CW, double near) {
  const double min_depth = 1.001 * near;
  const float width = static_cast<float>(line.width);
  for (std::size_t i = 0; i + 1 < line.points_W.size(); ++i) {
    Eigen::Vector3d a = line.points_W[i] - eye;
    Eigen::Vector3d b = line.points_W[i + 1] - eye;
    const double da = -(R_CW * a).z();
    const double db = -(R_CW * b).z();
    if (da < min_depth && db < min_depth) continue;
    if (da < min_depth) a = a + (b - a) * ((min_depth - da) / (db - da));
    if (db < min_depth) b = b + (a - b) * ((min_depth - db) / (da - db));
    // the b end sees the segment reversed, so its side sign flips to stay on the same edge
    pushLine(out, a, b, line.colour, 1.0f, width);
    pushLine(out, a, b, line.colour, -1.0f, width);
    pushLine(out, b, a, line.colour, -1.0f, width);
    pushLine(out, a, b, line.colour, -1.0f, width);
    pushLine(out, b, a, line.colour, 1.0f, width);
    pushLine(out, b, a, line.colour, -1.0f, width);
  }
}

std::string joinProblems(const std::string& what, const std::vector<std::string>& problems) {
  std::string text = what;
  for (const std::string& p : problems) text += "\n  " + p;
  return text;
}

}  // namespace

void sampleSeaGrid(SeaSurface& sea, const std::function<double(double x, double y)>& eta,
                   const Eigen::Vector2d& min_xy, const Eigen::Vector2d& max_xy, int nx, int ny) {
  sea.min_xy = min_xy;
  sea.max_xy = max_xy;
  sea.nx = nx;
  sea.ny = ny;
  sea.heights.assign(static_cast<std::size_t>(std::max(nx, 0)) * std::max(ny, 0), 0.0);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const double x = min_xy.x() + ix * (max_xy.x() - min_xy.x()) / std::max(nx - 1, 1);
      const double y = min_xy.y() + iy * (max_xy.y() - min_xy.y()) / std::max(ny - 1, 1);
      sea.heights[static_cast<std::size_t>(iy) * nx + ix] = eta(x, y);
    }
  }
}

std::vector<std::string> RenderScene::validate() const {
  std::vector<std::string> problems;
  const CameraState& c = camera;
  if (!(c.fov_y > 0.0 && c.fov_y < std::numbers::pi))
    problems.push_back("camera.fov_y must be in (0, pi) rad");
  if (!(c.near > 0.0)) problems.push_back("camera.near must be > 0 m");
  if (!(c.far > c.near)) problems.push_back("camera.far must be > camera.near");
  if (!isFinite(c.p_WC) || !isFinite(c.p_WT) || !((c.p_WT - c.p_WC).norm() > 0.0)) {
    problems.push_back("camera.p_WT must be finite and differ from camera.p_WC");
  } else if (!((c.p_WT - c.p_WC).normalized().cross(c.up_W).norm() > 1e-9)) {
    problems.push_back("camera.up_W must be non-zero and not parallel to the view direction");
  }
  if (!isUnitColour(sky.zenith) || !isUnitColour(sky.horizon)) {
    problems.push_back("sky colours must be in [0, 1]");
  }
  if (!(light.to_sun_W.norm() > 0.0) || !isFinite(light.to_sun_W)) {
    problems.push_back("light.to_sun_W must be finite and non-zero");
  }
  if (!isUnitColour(light.sun_colour)) problems.push_back("light.sun_colour must be in [0, 1]");
  if (!(light.ambient >= 0.0 && light.specular >= 0.0)) {
    problems.push_back("light.ambient and light.specular must be >= 0");
  }
  if (!sea.heights.empty()) {
    if (sea.nx < 2 || sea.ny < 2) problems.push_back("sea.nx and sea.ny must be >= 2");
    if (sea.heights.size() != static_cast<std::size_t>(std::max(sea.nx, 0)) * std::max(sea.ny, 0)) {
      problems.push_back("sea.heights must hold sea.nx * sea.ny values");
    }
    if (!(sea.max_xy.x() > sea.min_xy.x() && sea.max_xy.y() > sea.min_xy.y())) {
      problems.push_back("sea.max_xy must exceed sea.min_xy in x and y");
    }
    if (!std::all_of(sea.heights.begin(), sea.heights.end(),
                     [](double h) { return std::isfinite(h); })) {
      problems.push_back("sea.heights must be finite");
    }
  }
  if (!isUnitColour(sea.colour) || !isUnitColour(sea.deep_colour)) {
    problems.push_back("sea.colour and sea.deep_colour must be in [0, 1]");
  }
  if (!(sea.opacity >= 0.0 && sea.opacity <= 1.0))
    problems.push_back("sea.opacity must be in [0, 1]");
  if (!(sea.visibility > 0.0)) problems.push_back("sea.visibility must be > 0 m");
  if (seabed.enabled && !(seabed.depth > 0.0)) problems.push_back("seabed.depth must be > 0 m");
  if (!isUnitColour(seabed.colour)) problems.push_back("seabed.colour must be in [0, 1]");
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const MeshItem& m = meshes[i];
    const std::string name = "meshes[" + std::to_string(i) + "]";
    if (m.mesh == nullptr) {
      problems.push_back(name + ".mesh must not be null");
      continue;
    }
    const int n = static_cast<int>(m.mesh->vertices.size());
    for (const auto& t : m.mesh->triangles) {
      if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n) {
        problems.push_back(name + ".mesh has a triangle index outside its vertices");
        break;
      }
    }
    if (!m.X_WB.matrix().allFinite()) problems.push_back(name + ".X_WB must be finite");
    if (!isUnitColour(m.colour)) problems.push_back(name + ".colour must be in [0, 1]");
    if (!(m.opacity >= 0.0 && m.opacity <= 1.0))
      problems.push_back(name + ".opacity must be in [0, 1]");
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Polyline& l = lines[i];
    const std::string name = "lines[" + std::to_string(i) + "]";
    if (l.points_W.size() < 2) problems.push_back(name + ".points_W needs at least 2 points");
    if (!std::all_of(l.points_W.begin(), l.points_W.end(), isFinite)) {
      problems.push_back(name + ".points_W must be finite");
    }
    if (!(l.width > 0.0)) problems.push_back(name + ".width must be > 0 px");
    if (!isUnitColour(l.colour)) problems.push_back(name + ".colour must be in [0, 1]");
  }
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const Marker& m = markers[i];
    const std::string name = "markers[" + std::to_string(i) + "]";
    if (!isFinite(m.p_W)) problems.push_back(name + ".p_W must be finite");
    if (!(m.radius > 0.0)) problems.push_back(name + ".radius must be > 0 m");
    if (!isUnitColour(m.colour)) problems.push_back(name + ".colour must be in [0, 1]");
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!isUnitColour(labels[i].colour)) {
      problems.push_back("labels[" + std::to_string(i) + "].colour must be in [0, 1]");
    }
  }
  return problems;
}

std::vector<std::string> RendererDef::validate() const {
  std::vector<std::string> problems;
  if (width < 1 || width > 8192) problems.push_back("renderer.width must be in 1..8192 px");
  if (height < 1 || height > 8192) problems.push_back("renderer.height must be in 1..8192 px");
  if (font_size < 4 || font_size > 256)
    problems.push_back("renderer.font_size must be in 4..256 px");
  return problems;
}

struct Renderer::Impl {
  RendererDef def;
  std::unique_ptr<GlContext> context;
  GlFunctions gl;
  std::unique_ptr<GlyphAtlas> atlas;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0;
  GLuint sky_program = 0, surface_program = 0, line_program = 0, text_program = 0;
  GLuint empty_vao = 0, surface_vao = 0, surface_vbo = 0, line_vao = 0, line_vbo = 0;
  GLuint sea_vao = 0, sea_vbo = 0, sea_ebo = 0;
  GLuint text_vao = 0, text_vbo = 0, atlas_texture = 0;
  int sea_nx = 0, sea_ny = 0;  // grid layout of the indices in sea_ebo
  std::vector<Eigen::Vector3d> sphere = unitSphereTriangles(8);
  // per-frame scratch kept between frames so its capacity is reused
  std::vector<SurfaceVertex> surface_vertices;
  std::vector<SurfaceVertex> sea_vertices;
  std::vector<std::uint32_t> sea_index_scratch;
  std::vector<LineVertex> line_vertices;
  std::vector<TextVertex> text_vertices;

  GLint uniform(GLuint program, const char* name) const {
    return gl.glGetUniformLocation(program, name);
  }
  void release();
  void draw(const RenderScene& scene, Image& image);
};

void Renderer::Impl::release() {
  if (!context) return;
  const GLuint programs[] = {sky_program, surface_program, line_program, text_program};
  for (GLuint p : programs) {
    if (p != 0) gl.glDeleteProgram(p);
  }
  if (gl.glDeleteBuffers != nullptr) {
    const GLuint buffers[] = {surface_vbo, sea_vbo, sea_ebo, line_vbo, text_vbo};
    gl.glDeleteBuffers(5, buffers);
    const GLuint arrays[] = {empty_vao, surface_vao, sea_vao, line_vao, text_vao};
    gl.glDeleteVertexArrays(5, arrays);
    gl.glDeleteTextures(1, &atlas_texture);
    const GLuint renderbuffers[] = {colour_rb, depth_rb};
    gl.glDeleteRenderbuffers(2, renderbuffers);
    gl.glDeleteFramebuffers(1, &fbo);
  }
}

Renderer::Renderer(const RendererDef& def) : impl_(std::make_unique<Impl>()) {
  const std::vector<std::string> problems = def.validate();
  if (!problems.empty()) throw RenderError(joinProblems("invalid renderer definition:", problems));
  Impl& r = *impl_;
  r.def = def;
  // the font first: it needs no context and fails the most often
  r.atlas = std::make_unique<GlyphAtlas>(def.font_path.empty() ? findFontPath() : def.font_path,
                                         def.font_size);
  r.context = createContext(def.context, 3, 3);
  const GlFunctions& gl = r.gl = loadGlFunctions(*r.context);
  try {
    // framebuffer: rgba8 colour and 24-bit depth
    gl.glGenFramebuffers(1, &r.fbo);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, r.fbo);
    gl.glGenRenderbuffers(1, &r.colour_rb);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, r.colour_rb);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, def.width, def.height);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                 r.colour_rb);
    gl.glGenRenderbuffers(1, &r.depth_rb);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, r.depth_rb);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, def.width, def.height);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, r.depth_rb);
    if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("framebuffer " + std::to_string(def.width) + "x" +
                        std::to_string(def.height) + " is incomplete");
    }
    r.sky_program = buildProgram(gl, "sky", kSkyVertexShader, kSkyFragmentShader);
    r.surface_program = buildProgram(gl, "surface", kSurfaceVertexShader, kSurfaceFragmentShader);
    r.line_program = buildProgram(gl, "line", kLineVertexShader, kLineFragmentShader);
    r.text_program = buildProgram(gl, "text", kTextVertexShader, kTextFragmentShader);

    gl.glGenVertexArrays(1, &r.empty_vao);
    // attribute layouts, one vao per vertex type
    auto attrib = [&](GLuint index, GLint size, GLsizei stride, std::size_t offset) {
      gl.glEnableVertexAttribArray(index);
      gl.glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride,
                               reinterpret_cast<const void*>(offset));
    };
    gl.glGenVertexArrays(1, &r.surface_vao);
    gl.glGenBuffers(1, &r.surface_vbo);
    gl.glBindVertexArray(r.surface_vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, r.surface_vbo);
    attrib(0, 3, sizeof(SurfaceVertex), offsetof(SurfaceVertex, p));
    attrib(1, 3, sizeof(SurfaceVertex), offsetof(SurfaceVertex, n));
    attrib(2, 4, sizeof(SurfaceVertex), offsetof(SurfaceVertex, c));
    gl.glGenVertexArrays(1, &r.sea_vao);
    gl.glGenBuffers(1, &r.sea_vbo);
    gl.glGenBuffers(1, &r.sea_ebo);
    gl.glBindVertexArray(r.sea_vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, r.sea_vbo);
    gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r.sea_ebo);
    attrib(0, 3, sizeof(SurfaceVertex), offsetof(SurfaceVertex, p));
    attrib(1, 3, sizeof(SurfaceVertex), offsetof(SurfaceVertex, n));
    attrib(2, 4, sizeof(SurfaceVertex), offsetof(SurfaceVertex, c));
    gl.glGenVertexArrays(1, &r.line_vao);
    gl.glGenBuffers(1, &r.line_vbo);
    gl.glBindVertexArray(r.line_vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, r.line_vbo);
    attrib(0, 3, sizeof(LineVertex), offsetof(LineVertex, p));
    attrib(1, 3, sizeof(LineVertex), offsetof(LineVertex, other));
    attrib(2, 4, sizeof(LineVertex), offsetof(LineVertex, c));
    attrib(3, 2, sizeof(LineVertex), offsetof(LineVertex, side_width));
    gl.glGenVertexArrays(1, &r.text_vao);
    gl.glGenBuffers(1, &r.text_vbo);
    gl.glBindVertexArray(r.text_vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, r.text_vbo);
    attrib(0, 2, sizeof(TextVertex), offsetof(TextVertex, px));
    attrib(1, 2, sizeof(TextVertex), offsetof(TextVertex, uv));
    gl.glBindVertexArray(0);

    // glyph atlas as a one-channel texture, sampled texel for texel
    gl.glGenTextures(1, &r.atlas_texture);
    gl.glActiveTexture(GL_TEXTURE0);
    gl.glBindTexture(GL_TEXTURE_2D, r.atlas_texture);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, r.atlas->width(), r.atlas->height(), 0, GL_RED,
                    GL_UNSIGNED_BYTE, r.atlas->coverage().data());
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    const GLenum error = gl.glGetError();
    if (error != GL_NO_ERROR) {
      throw RenderError("OpenGL error " + std::to_string(error) + " while setting up the renderer");
    }
  } catch (...) {
    r.release();
    throw;
  }
}

Renderer::~Renderer() {
  if (!impl_ || !impl_->context) return;
  // gl objects die with the context anyway; release them early only when it can be made current
  try {
    impl_->context->makeCurrent();
    impl_->release();
  } catch (const ContextError&) {
  }
}

int Renderer::width() const { return impl_->def.width; }
int Renderer::height() const { return impl_->def.height; }

std::string Renderer::glDescription() const {
  const GlFunctions& gl = impl_->gl;
  auto text = [&](GLenum name) {
    const GLubyte* s = gl.glGetString(name);
    return s == nullptr ? std::string("?") : std::string(reinterpret_cast<const char*>(s));
  };
  return "OpenGL " + text(GL_VERSION) + " / " + text(GL_RENDERER);
}

Image Renderer::render(const RenderScene& scene) {
  Image image;
  renderInto(scene, image);
  return image;
}

void Renderer::renderInto(const RenderScene& scene, Image& image) {
  const std::vector<std::string> problems = scene.validate();
  if (!problems.empty()) throw RenderError(joinProblems("invalid render scene:", problems));
  impl_->context->makeCurrent();
  impl_->draw(scene, image);
}

void Renderer::Impl::draw(const RenderScene& scene, Image& image) {
  const int w = def.width;
  const int h = def.height;
  const CameraState& cam = scene.camera;
  const Eigen::Vector3d eye = cam.p_WC;
  const Eigen::Matrix3d R_CW = rotationCW(cam);
  const double aspect = static_cast<double>(w) / h;
  // rotation-only view, since geometry arrives relative to the eye
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = R_CW;
  const Eigen::Matrix4f view_proj = (projectionMatrix(cam, aspect) * view).cast<float>();
  const Eigen::Matrix3f R_WC = R_CW.transpose().cast<float>();
  const Eigen::Vector3f to_sun = scene.light.to_sun_W.normalized().cast<float>();

  // gather geometry: [opaque meshes] [translucent meshes] [markers], and the sea apart
  surface_vertices.clear();
  for (const MeshItem& m : scene.meshes) {
    if (m.opacity >= 1.0) appendMesh(surface_vertices, m, eye);
  }
  const GLint opaque_end = static_cast<GLint>(surface_vertices.size());
  sea_vertices.clear();
  if (!scene.sea.heights.empty()) appendSeaPoints(sea_vertices, scene.sea, eye);
  for (const MeshItem& m : scene.meshes) {
    if (m.opacity < 1.0 && m.opacity > 0.0) appendMesh(surface_vertices, m, eye);
  }
  const GLint translucent_end = static_cast<GLint>(surface_vertices.size());
  for (const Marker& mk : scene.markers) {
    for (const Eigen::Vector3d& u : sphere) {
      pushSurface(surface_vertices, mk.p_W + mk.radius * u - eye, u, mk.colour, 1.0);
    }
  }
  const GLint markers_end = static_cast<GLint>(surface_vertices.size());
  line_vertices.clear();
  for (const Polyline& l : scene.lines) appendPolyline(line_vertices, l, eye, R_CW, cam.near);

  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glViewport(0, 0, w, h);
  gl.glDisable(GL_BLEND);
  gl.glDisable(GL_CULL_FACE);
  gl.glDepthMask(GL_TRUE);
  gl.glClearDepth(1.0);
  gl.glClear(GL_DEPTH_BUFFER_BIT);

  // background
  gl.glDisable(GL_DEPTH_TEST);
  gl.glUseProgram(sky_program);
  gl.glUniformMatrix3fv(uniform(sky_program, "u_R_WC"), 1, GL_FALSE, R_WC.data());
  const double tan_half = std::tan(0.5 * cam.fov_y);
  gl.glUniform2f(uniform(sky_program, "u_tan_half"), static_cast<float>(tan_half * aspect),
                 static_cast<float>(tan_half));
  auto set3 = [&](GLuint program, const char* name, const Eigen::Vector3d& v) {
    gl.glUniform3f(uniform(program, name), static_cast<float>(v.x()), static_cast<float>(v.y()),
                   static_cast<float>(v.z()));
  };
  set3(sky_program, "u_zenith", scene.sky.zenith);
  set3(sky_program, "u_horizon", scene.sky.horizon);
  auto setTint = [&](GLuint program) {
    gl.glUniform1f(uniform(program, "u_eye_z"), static_cast<float>(eye.z()));
    set3(program, "u_deep", scene.sea.deep_colour);
    gl.glUniform1f(uniform(program, "u_visibility"), static_cast<float>(scene.sea.visibility));
  };
  setTint(sky_program);
  // the seabed is flat (normal +z), so its lambert shade is one colour
  const Eigen::Vector3d seabed_lit =
      scene.seabed.colour.cwiseProduct(Eigen::Vector3d::Constant(scene.light.ambient) +
                                       std::max(to_sun.z(), 0.0f) * scene.light.sun_colour);
  gl.glUniform1i(uniform(sky_program, "u_seabed"), scene.seabed.enabled ? 1 : 0);
  gl.glUniform1f(uniform(sky_program, "u_seabed_depth"), static_cast<float>(scene.seabed.depth));
  set3(sky_program, "u_seabed_lit", seabed_lit);
  gl.glBindVertexArray(empty_vao);
  gl.glDrawArrays(GL_TRIANGLES, 0, 3);

  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (markers_end > 0 || !sea_vertices.empty()) {
    gl.glUseProgram(surface_program);
    gl.glUniformMatrix4fv(uniform(surface_program, "u_view_proj"), 1, GL_FALSE, view_proj.data());
    gl.glUniform3f(uniform(surface_program, "u_to_sun"), to_sun.x(), to_sun.y(), to_sun.z());
    set3(surface_program, "u_sun", scene.light.sun_colour);
    gl.glUniform1f(uniform(surface_program, "u_ambient"), static_cast<float>(scene.light.ambient));
    gl.glUniform1f(uniform(surface_program, "u_specular"),
                   static_cast<float>(scene.light.specular));
    setTint(surface_program);
    set3(surface_program, "u_zenith", scene.sky.zenith);
    set3(surface_program, "u_horizon", scene.sky.horizon);
    gl.glBindVertexArray(surface_vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, surface_vbo);
    gl.glBufferData(GL_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(surface_vertices.size() * sizeof(SurfaceVertex)),
                    surface_vertices.data(), GL_STREAM_DRAW);
    const GLint mode = uniform(surface_program, "u_mode");
    gl.glUniform1i(mode, kModeLit);
    if (opaque_end > 0) gl.glDrawArrays(GL_TRIANGLES, 0, opaque_end);
  }
  if (!line_vertices.empty()) {
    gl.glUseProgram(line_program);
    gl.glUniformMatrix4fv(uniform(line_program, "u_view_proj"), 1, GL_FALSE, view_proj.data());
    gl.glUniform2f(uniform(line_program, "u_viewport"), static_cast<float>(w),
                   static_cast<float>(h));
    setTint(line_program);
    gl.glBindVertexArray(line_vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
    gl.glBufferData(GL_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(line_vertices.size() * sizeof(LineVertex)),
                    line_vertices.data(), GL_STREAM_DRAW);
    gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(line_vertices.size()));
  }
  if (!sea_vertices.empty() || markers_end > opaque_end) {
    gl.glUseProgram(surface_program);
    const GLint mode = uniform(surface_program, "u_mode");
    // blended layers test depth but do not write it, so what lies behind them stays visible
    gl.glEnable(GL_BLEND);
    gl.glDepthMask(GL_FALSE);
    if (!sea_vertices.empty()) {
      gl.glBindVertexArray(sea_vao);
      gl.glBindBuffer(GL_ARRAY_BUFFER, sea_vbo);
      gl.glBufferData(GL_ARRAY_BUFFER,
                      static_cast<GLsizeiptr>(sea_vertices.size() * sizeof(SurfaceVertex)),
                      sea_vertices.data(), GL_STREAM_DRAW);
      // the indices depend on the grid layout only
      if (scene.sea.nx != sea_nx || scene.sea.ny != sea_ny) {
        seaIndices(sea_index_scratch, scene.sea.nx, scene.sea.ny);
        gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(sea_index_scratch.size() * sizeof(std::uint32_t)),
                        sea_index_scratch.data(), GL_STATIC_DRAW);
        sea_nx = scene.sea.nx;
        sea_ny = scene.sea.ny;
      }
      gl.glUniform1i(mode, kModeWater);
      gl.glDrawElements(GL_TRIANGLES, 6 * (sea_nx - 1) * (sea_ny - 1), GL_UNSIGNED_INT, nullptr);
    }
    gl.glBindVertexArray(surface_vao);
    gl.glUniform1i(mode, kModeLit);
    if (translucent_end > opaque_end) {
      gl.glDrawArrays(GL_TRIANGLES, opaque_end, translucent_end - opaque_end);
    }
    gl.glDisable(GL_BLEND);
    gl.glDepthMask(GL_TRUE);
    gl.glUniform1i(mode, kModeEmissive);
    if (markers_end > translucent_end) {
      gl.glDrawArrays(GL_TRIANGLES, translucent_end, markers_end - translucent_end);
    }
  }

  // overlay text: a dark shadow one pixel down-right, then the text itself
  text_vertices.clear();
  std::vector<std::pair<GLint, GLint>> label_ranges;
  for (const TextLabel& label : scene.labels) {
    const GLint first = static_cast<GLint>(text_vertices.size());
    for (const GlyphQuad& q : layoutText(*atlas, label.text, label.x, label.y)) {
      const TextVertex corners[4] = {{{q.x0, q.y0}, {q.u0, q.v0}},
                                     {{q.x1, q.y0}, {q.u1, q.v0}},
                                     {{q.x1, q.y1}, {q.u1, q.v1}},
                                     {{q.x0, q.y1}, {q.u0, q.v1}}};
      for (int k : {0, 1, 2, 0, 2, 3}) text_vertices.push_back(corners[k]);
    }
    label_ranges.emplace_back(first, static_cast<GLint>(text_vertices.size()) - first);
  }
  if (!text_vertices.empty()) {
    gl.glDisable(GL_DEPTH_TEST);
    gl.glEnable(GL_BLEND);
    gl.glUseProgram(text_program);
    gl.glActiveTexture(GL_TEXTURE0);
    gl.glBindTexture(GL_TEXTURE_2D, atlas_texture);
    gl.glUniform1i(uniform(text_program, "u_atlas"), 0);
    gl.glBindVertexArray(text_vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, text_vbo);
    gl.glBufferData(GL_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(text_vertices.size() * sizeof(TextVertex)),
                    text_vertices.data(), GL_STREAM_DRAW);
    const GLint viewport = uniform(text_program, "u_viewport");
    const GLint colour = uniform(text_program, "u_colour");
    // the shadow pass shifts the viewport origin by one pixel right and down
    gl.glViewport(1, -1, w, h);
    gl.glUniform2f(viewport, static_cast<float>(w), static_cast<float>(h));
    gl.glUniform4f(colour, 0.0f, 0.0f, 0.0f, 0.7f);
    gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(text_vertices.size()));
    gl.glViewport(0, 0, w, h);
    for (std::size_t i = 0; i < scene.labels.size(); ++i) {
      if (label_ranges[i].second == 0) continue;
      const Eigen::Vector3f c = scene.labels[i].colour.cast<float>();
      gl.glUniform4f(colour, c.x(), c.y(), c.z(), 1.0f);
      gl.glDrawArrays(GL_TRIANGLES, label_ranges[i].first, label_ranges[i].second);
    }
    gl.glDisable(GL_BLEND);
  }

  // read back; gl rows run bottom-up, the image's top-down
  if (image.width != w || image.height != h) image = Image(w, h);
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.glReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  const std::size_t row = 4 * static_cast<std::size_t>(w);
  for (int y = 0; y < h / 2; ++y) {
    std::swap_ranges(image.rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                     image.rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     image.rgba.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * row));
  }
  const GLenum error = gl.glGetError();
  if (error != GL_NO_ERROR)
    throw RenderError("OpenGL error " + std::to_string(error) + " while drawing");
}

}  // namespace moonpool::render
