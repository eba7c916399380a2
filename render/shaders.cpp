#include "render/shaders.hpp"

#include <vector>

#include "render/gl_context.hpp"

namespace moonpool::render {

const char* const kSkyVertexShader = R"(#version 330 core
out vec2 v_ndc;
void main() {
  // one triangle covering the screen: (-1,-1), (3,-1), (-1,3)
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
  v_ndc = p;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// the underwater tint shared by surfaces and lines: the part of the eye ray below z = 0 has
// length L, and the colour fades towards the deep-water colour as 1 - exp(-L / visibility)
#define MOONPOOL_WATER_TINT_GLSL                                                 \
  "uniform float u_eye_z;\n"                                                     \
  "uniform vec3 u_deep;\n"                                                       \
  "uniform float u_visibility;\n"                                                \
  "vec3 waterTint(vec3 c, vec3 p) {\n"                                           \
  "  float z = u_eye_z + p.z;\n"                                                 \
  "  float len = length(p);\n"                                                   \
  "  float below;\n"                                                             \
  "  if (u_eye_z >= 0.0) below = z >= 0.0 ? 0.0 : len * (-z) / (u_eye_z - z);\n" \
  "  else below = z <= 0.0 ? len : len * (-u_eye_z) / (z - u_eye_z);\n"          \
  "  return mix(u_deep, c, exp(-below / u_visibility));\n"                       \
  "}\n"

const char* const kSkyFragmentShader = "#version 330 core\n" MOONPOOL_WATER_TINT_GLSL R"(
in vec2 v_ndc;
uniform mat3 u_R_WC;       // eye axes to world
uniform vec2 u_tan_half;   // tan(fov_y / 2) * aspect, tan(fov_y / 2)
uniform vec3 u_zenith;
uniform vec3 u_horizon;
uniform int u_seabed;        // 1: a flat seabed at z = -u_seabed_depth
uniform float u_seabed_depth;
uniform vec3 u_seabed_lit;   // seabed colour already lit by sun and ambient
out vec4 frag;
void main() {
  // world direction of this pixel's ray; its z is the sine of the elevation
  vec3 d = normalize(u_R_WC * vec3(v_ndc * u_tan_half, -1.0));
  // an eye under the surface sees water all round: the deep-water colour, as the fog of every
  // underwater path ends in it (the surface above is drawn over this from below)
  if (u_eye_z < 0.0 && d.z >= 0.0) {
    frag = vec4(u_deep, 1.0);
    return;
  }
  if (d.z >= 0.0) {
    frag = vec4(mix(u_horizon, u_zenith, sqrt(d.z)), 1.0);
    return;
  }
  // below the horizon: the seabed where the ray meets it (ray-plane hit, then the underwater
  // tint of that path), else the deep-water colour of an unbounded sea
  float drop = u_eye_z + u_seabed_depth;
  if (u_seabed == 1 && drop > 0.0) {
    frag = vec4(waterTint(u_seabed_lit, d * (drop / -d.z)), 1.0);
  } else {
    frag = vec4(u_deep, 1.0);
  }
}
)";

const char* const kSurfaceVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_p;   // position relative to the eye, world axes [m]
layout(location = 1) in vec3 a_n;   // face normal, world axes
layout(location = 2) in vec4 a_c;   // rgba
uniform mat4 u_view_proj;           // eye-relative world to clip (rotation-only view)
out vec3 v_p;
out vec3 v_n;
out vec4 v_c;
void main() {
  v_p = a_p;
  v_n = a_n;
  v_c = a_c;
  gl_Position = u_view_proj * vec4(a_p, 1.0);
}
)";

const char* const kSurfaceFragmentShader = "#version 330 core\n" MOONPOOL_WATER_TINT_GLSL R"(
in vec3 v_p;
in vec3 v_n;
in vec4 v_c;
uniform int u_mode;
uniform vec3 u_to_sun;     // unit vector towards the sun, world axes
uniform vec3 u_sun;        // sun colour
uniform float u_ambient;
uniform float u_specular;
uniform vec3 u_zenith;     // sky colours, for the sea's reflection
uniform vec3 u_horizon;
out vec4 frag;
void main() {
  vec3 n = normalize(v_n);
  vec3 to_eye = normalize(-v_p);
  // two-sided: light the side facing the eye
  if (dot(n, to_eye) < 0.0) n = -n;
  if (u_mode == 2) {
    frag = vec4(v_c.rgb * (0.6 + 0.4 * dot(n, to_eye)), v_c.a);
    return;
  }
  float diffuse = max(dot(n, u_to_sun), 0.0);
  vec3 h = normalize(u_to_sun + to_eye);
  float spec = u_specular * pow(max(dot(n, h), 0.0), u_mode == 1 ? 96.0 : 32.0);
  vec3 c = v_c.rgb * (u_ambient + diffuse * u_sun) + spec * u_sun;
  if (u_mode == 1) {
    // the sea, shaded from the wave field's normals: schlick fresnel f weighs the sky reflected
    // about the normal against the lit water body, water is more opaque at grazing views, and
    // the sun's glint is a narrow lobe of the reflected ray around the sun
    float m = 1.0 - max(dot(n, to_eye), 0.0);
    float m2 = m * m;
    float f = 0.02 + 0.98 * m2 * m2 * m;
    vec3 r = reflect(-to_eye, n);
    vec3 sky = mix(u_horizon, u_zenith, sqrt(max(r.z, 0.0)));
    vec3 body = v_c.rgb * (u_ambient + diffuse * u_sun);
    float glint = 8.0 * u_specular * pow(max(dot(r, u_to_sun), 0.0), 600.0);
    vec3 sea = mix(body, sky, f) + glint * u_sun;
    if (u_eye_z < 0.0) sea = waterTint(body, v_p);  // seen from below: the water body in the fog
    frag = vec4(sea, min(mix(v_c.a, 1.0, f) + glint, 1.0));
    return;
  }
  frag = vec4(waterTint(c, v_p), v_c.a);
}
)";

const char* const kLineVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_p;      // this end, eye-relative [m]
layout(location = 1) in vec3 a_other;  // the other end of the segment, eye-relative [m]
layout(location = 2) in vec4 a_c;      // rgba
layout(location = 3) in vec2 a_side_width;  // side (+1/-1), width [px]
uniform mat4 u_view_proj;
uniform vec2 u_viewport;               // [px]
out vec3 v_p;
out vec4 v_c;
void main() {
  vec4 a = u_view_proj * vec4(a_p, 1.0);
  vec4 b = u_view_proj * vec4(a_other, 1.0);
  // segment direction in pixels, then offset this end sideways by half the width
  vec2 sa = a.xy / a.w * u_viewport;
  vec2 sb = b.xy / b.w * u_viewport;
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 offset = vec2(-dir.y, dir.x) * a_side_width.x * a_side_width.y;
  // half the width to each side: width / 2 px is width / viewport in ndc; times w to undo the
  // perspective divide
  a.xy += offset / u_viewport * a.w;
  v_p = a_p;
  v_c = a_c;
  gl_Position = a;
}
)";

const char* const kLineFragmentShader = "#version 330 core\n" MOONPOOL_WATER_TINT_GLSL R"(
in vec3 v_p;
in vec4 v_c;
out vec4 frag;
void main() { frag = vec4(waterTint(v_c.rgb, v_p), v_c.a); }
)";

#undef MOONPOOL_WATER_TINT_GLSL

const char* const kTextVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_px;   // [px], y down from the top
layout(location = 1) in vec2 a_uv;
uniform vec2 u_viewport;             // [px]
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  vec2 ndc = vec2(2.0 * a_px.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_px.y / u_viewport.y);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
)";

const char* const kTextFragmentShader = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_atlas;
uniform vec4 u_colour;
out vec4 frag;
void main() { frag = vec4(u_colour.rgb, u_colour.a * texture(u_atlas, v_uv).r); }
)";

namespace {

GLuint compileStage(const GlFunctions& gl, const std::string& name, GLenum stage,
                    const char* source) {
  const GLuint shader = gl.glCreateShader(stage);
  gl.glShaderSource(shader, 1, &source, nullptr);
  gl.glCompileShader(shader);
  GLint ok = GL_FALSE;
  gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    gl.glGetShaderInfoLog(shader, length, nullptr, log.data());
    gl.glDeleteShader(shader);
    throw RenderError("shader program " + name +
                      (stage == GL_VERTEX_SHADER ? ": vertex" : ": fragment") +
                      " stage does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

GLuint buildProgram(const GlFunctions& gl, const std::string& name, const char* vertex_source,
                    const char* fragment_source) {
  const GLuint vs = compileStage(gl, name, GL_VERTEX_SHADER, vertex_source);
  GLuint fs = 0;
  try {
    fs = compileStage(gl, name, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    gl.glDeleteShader(vs);
    throw;
  }
  const GLuint program = gl.glCreateProgram();
  gl.glAttachShader(program, vs);
  gl.glAttachShader(program, fs);
  gl.glLinkProgram(program);
  gl.glDeleteShader(vs);
  gl.glDeleteShader(fs);
  GLint ok = GL_FALSE;
  gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    gl.glGetProgramInfoLog(program, length, nullptr, log.data());
    gl.glDeleteProgram(program);
    throw RenderError("shader program " + name + " does not link: " + log.data());
  }
  return program;
}

}  // namespace moonpool::render
