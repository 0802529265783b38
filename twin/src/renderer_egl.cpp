// Headless OpenGL rendering through EGL.
//
// Display selection, most capable first:
//   1. EGL_EXT_platform_device: a hardware device (not Mesa's software one),
//      so a GPU (also NVIDIA's EGL) is used when present;
//   2. EGL_MESA_platform_surfaceless: Mesa without a window system; a render
//      node when there is one, llvmpipe otherwise;
//   3. EGL_DEFAULT_DISPLAY.
// Rendering goes into a framebuffer object (RGBA8 colour + 24-bit depth
// renderbuffers), read back with glReadPixels and flipped to top-row-first.
// Shaders are GLSL 3.30 (a 3.3 core context; llvmpipe gives 4.5).
// countIds() draws many cropped views into tiles of a second, larger
// framebuffer (the atlas): each tile's viewport is its crop and its projection
// is the camera's followed by the crop's NDC rescale, so its pixel centres are
// the full image's; one clear and one glReadPixels serve the whole batch. The
// atlas has a stencil buffer too: a view's coverage draw marks every fragment
// it makes, hidden or not, and a second readback counts the marks.
#include <tandem/twin/renderer.hpp>

#define EGL_EGLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tandem::twin {

namespace {

std::string hex(unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", value);
  return buf;
}

const char* eglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "unknown EGL error";
  }
}

const char* glErrorName(GLenum code) {
  switch (code) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

std::string eglError(const std::string& what) {
  const EGLint code = eglGetError();
  return what + " (EGL error " + hex(static_cast<unsigned>(code)) + " " + eglErrorName(code) + ")";
}

// Throws when GL has recorded an error; `where` names the step.
void checkGl(const char* where) {
  const GLenum code = glGetError();
  if (code != GL_NO_ERROR) {
    throw std::runtime_error(std::string("Renderer: ") + where + " failed (GL error " + hex(code) + " " +
                             glErrorName(code) + ")");
  }
}

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

// ---- shaders ---------------------------------------------------------------

constexpr const char* kColorVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;  // item frame, m
layout(location = 1) in vec3 a_normal;    // item frame, unit
uniform mat4 u_mvp;                       // clip from item
uniform mat3 u_R_W_item;                  // world from item, rotation only
out vec3 v_normal_W;
invariant gl_Position;  // colour and id passes must rasterise identically
void main() {
  gl_Position = u_mvp * vec4(a_position, 1.0);
  v_normal_W = u_R_W_item * a_normal;
}
)";

// Lambert with an ambient term, a headlight (towards the camera) and a fixed
// key light. Lit from both sides, so inward-wound source meshes still shade.
constexpr const char* kColorFragment = R"(#version 330 core
in vec3 v_normal_W;
uniform vec4 u_rgba;
uniform vec3 u_to_headlight_W;  // unit, world
uniform vec3 u_to_key_W;        // unit, world
out vec4 frag_color;
void main() {
  vec3 n = normalize(v_normal_W);
  if (!gl_FrontFacing) n = -n;
  float light = 0.22 + 0.58 * max(dot(n, u_to_headlight_W), 0.0)
                     + 0.35 * max(dot(n, u_to_key_W), 0.0);
  frag_color = vec4(min(u_rgba.rgb * light, vec3(1.0)), u_rgba.a);
}
)";

constexpr const char* kIdVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_mvp;
invariant gl_Position;
void main() { gl_Position = u_mvp * vec4(a_position, 1.0); }
)";

// The id's four bytes go to R, G, B, A (least significant first). k/255 maps
// back to exactly k in an RGBA8 target, so decoding is exact.
constexpr const char* kIdFragment = R"(#version 330 core
uniform uint u_id;
out vec4 frag_color;
void main() {
  frag_color = vec4(float(u_id & 0xFFu), float((u_id >> 8) & 0xFFu),
                    float((u_id >> 16) & 0xFFu), float(u_id >> 24)) / 255.0;
}
)";

GLuint compileShader(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  if (shader == 0) checkGl("glCreateShader");
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 2048> log{};
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error(std::string("Renderer: compiling shader ") + name + " failed (GL error " +
                             hex(glGetError()) + "): " + log.data());
  }
  return shader;
}

GLuint linkProgram(const char* vertex, const char* fragment, const char* name) {
  const GLuint vs = compileShader(GL_VERTEX_SHADER, vertex, name);
  GLuint fs = 0;
  try {
    fs = compileShader(GL_FRAGMENT_SHADER, fragment, name);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);  // flagged; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 2048> log{};
    glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(program);
    throw std::runtime_error(std::string("Renderer: linking program ") + name + " failed (GL error " +
                             hex(glGetError()) + "): " + log.data());
  }
  return program;
}

// ---- camera maths (double on the CPU, float only at upload) ------------------

// GL eye frame from the camera frame: camera x forward, y left, z up; GL eye
// looks down -z with x right and y up. So x_gl = -y_cam, y_gl = z_cam,
// z_gl = -x_cam.
Eigen::Matrix4d glViewMatrix(const Pose& X_W_camera) {
  Eigen::Matrix4d R_gl_cam = Eigen::Matrix4d::Zero();
  R_gl_cam(0, 1) = -1.0;
  R_gl_cam(1, 2) = 1.0;
  R_gl_cam(2, 0) = -1.0;
  R_gl_cam(3, 3) = 1.0;
  return R_gl_cam * X_W_camera.inverse(Eigen::Isometry).matrix();
}

// Standard OpenGL perspective (right-handed eye, NDC z in [-1, 1]).
Eigen::Matrix4d glProjection(const Camera& c) {
  const double f = 1.0 / std::tan(0.5 * c.vertical_fov);
  const double aspect = static_cast<double>(c.width) / c.height;
  const double n = c.near_plane, fa = c.far_plane;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = f / aspect;
  P(1, 1) = f;
  P(2, 2) = (fa + n) / (n - fa);
  P(2, 3) = 2.0 * fa * n / (n - fa);
  P(3, 2) = -1.0;
  return P;
}

void validateCamera(const Camera& c, GLint max_size) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("Renderer: invalid camera: " + what); };
  if (c.width <= 0 || c.height <= 0 || c.width > max_size || c.height > max_size) {
    fail("size " + std::to_string(c.width) + "x" + std::to_string(c.height) + " px must be in [1, " +
         std::to_string(max_size) + "]");
  }
  if (!(c.vertical_fov > 0.0 && c.vertical_fov < std::numbers::pi)) {
    fail("vertical_fov " + std::to_string(c.vertical_fov) + " rad must be in (0, pi)");
  }
  if (!(c.near_plane > 0.0 && c.far_plane > c.near_plane && std::isfinite(c.far_plane))) {
    fail("need 0 < near_plane < far_plane, got " + std::to_string(c.near_plane) + ", " + std::to_string(c.far_plane) +
         " m");
  }
  if (!c.X_W_camera.matrix().allFinite()) fail("X_W_camera is not finite");
}

// ---- EGL setup ---------------------------------------------------------------

struct EglHandles {
  EGLDisplay display{EGL_NO_DISPLAY};
  EGLContext context{EGL_NO_CONTEXT};
  EGLSurface surface{EGL_NO_SURFACE};  // 1x1 pbuffer only without surfaceless contexts
  bool terminate_display{false};       // display is reference-counted: safe to terminate
};

// Initialises `display` and makes a current desktop-GL context on it, or
// returns an error message. On failure nothing remains allocated (except an
// initialised, untracked display, which EGL shares process-wide).
bool makeContext(EGLDisplay display, bool tracked, EglHandles& out, std::string& error) {
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    error = eglError("eglInitialize");
    return false;
  }
  auto giveUp = [&](const std::string& message) {
    error = message;
    if (tracked) eglTerminate(display);
    return false;
  };
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) return giveUp(eglError("eglBindAPI(EGL_OPENGL_API)"));

  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  const bool surfaceless = hasExtension(extensions, "EGL_KHR_surfaceless_context");
  // The FBO carries colour and depth, so the config needs neither; a surface
  // type mask of 0 matches every config (the default would demand windows).
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                   surfaceless ? 0 : EGL_PBUFFER_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, config_attribs, &config, 1, &count) != EGL_TRUE || count < 1) {
    return giveUp(eglError("eglChooseConfig found no desktop-GL config"));
  }
  const EGLint core33[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, core33);
  if (context == EGL_NO_CONTEXT) {
    // Some drivers only give a compatibility context; it runs GLSL 3.30 too.
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  }
  if (context == EGL_NO_CONTEXT) return giveUp(eglError("eglCreateContext"));

  EGLSurface surface = EGL_NO_SURFACE;
  if (!surfaceless) {
    const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pbuffer_attribs);
    if (surface == EGL_NO_SURFACE) {
      const std::string message = eglError("eglCreatePbufferSurface");
      eglDestroyContext(display, context);
      return giveUp(message);
    }
  }
  if (eglMakeCurrent(display, surface, surface, context) != EGL_TRUE) {
    const std::string message = eglError("eglMakeCurrent");
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    eglDestroyContext(display, context);
    return giveUp(message);
  }
  out.display = display;
  out.context = context;
  out.surface = surface;
  out.terminate_display = tracked;
  return true;
}

EglHandles createEgl() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const bool platform_base = hasExtension(client, "EGL_EXT_platform_base");
  // With display references, eglTerminate only drops our reference, so other
  // renderers on the same display survive this one's destruction.
  const bool tracked = hasExtension(client, "EGL_KHR_display_reference");
  const EGLint display_attribs[] = {tracked ? EGL_TRACK_REFERENCES_KHR : EGL_NONE, EGL_TRUE, EGL_NONE};

  std::string errors;
  EglHandles h;
  // `with_references`: the display came from eglGetPlatformDisplayEXT with
  // display_attribs, so it tracks references.
  auto attempt = [&](const char* platform_name, EGLDisplay display, bool with_references) {
    std::string error;
    if (display == EGL_NO_DISPLAY) {
      error = eglError("no display");
    } else if (makeContext(display, with_references, h, error)) {
      return true;
    }
    errors += std::string("\n  ") + platform_name + ": " + error;
    return false;
  };

  if (platform_base) {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));

    if (getPlatformDisplay && queryDevices && hasExtension(client, "EGL_EXT_platform_device")) {
      std::array<EGLDeviceEXT, 16> devices{};
      EGLint n = 0;
      if (queryDevices(static_cast<EGLint>(devices.size()), devices.data(), &n) == EGL_TRUE) {
        for (EGLint i = 0; i < n; ++i) {
          const char* device_ext = queryDeviceString ? queryDeviceString(devices[i], EGL_EXTENSIONS) : nullptr;
          // Mesa's software device is what surfaceless gives anyway.
          if (hasExtension(device_ext, "EGL_MESA_device_software")) continue;
          if (attempt("EGL device", getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], display_attribs),
                      tracked)) {
            return h;
          }
        }
      }
    }
    if (getPlatformDisplay && hasExtension(client, "EGL_MESA_platform_surfaceless")) {
      if (attempt("Mesa surfaceless",
                  getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, display_attribs), tracked)) {
        return h;
      }
    }
  }
  if (attempt("EGL_DEFAULT_DISPLAY", eglGetDisplay(EGL_DEFAULT_DISPLAY), false)) return h;
  throw std::runtime_error(
      "Renderer: no EGL display gave an OpenGL context (is Mesa's libegl-mesa0 "
      "installed?):" +
      errors);
}

// Per-vertex position and face normal (item frame): the triangles are
// un-indexed so each face shades flat. The id counts use a second, indexed
// copy of the positions alone: each shared vertex is transformed once.
struct GpuMesh {
  std::weak_ptr<const TriangleMesh> source;  // expired => the address may be reused
  GLuint vao{0};
  GLuint vbo{0};
  GLsizei vertex_count{0};
  GLuint indexed_vao{0};
  GLuint positions_vbo{0};
  GLuint indices_ebo{0};
  GLsizei index_count{0};
  Eigen::AlignedBox3d bounds;  // item frame, m
  // Which faces countIds() may cull: GL_BACK for a closed mesh wound
  // counter-clockwise seen from outside, GL_FRONT for one wound the other
  // way, 0 (never cull) for open, non-manifold or inconsistently wound ones.
  GLenum cullable{0};
};

// The faces of a closed, consistently wound mesh that no outside viewer can
// see (see GpuMesh::cullable). Closed and consistent: every directed edge
// (a, b) occurs once and its reverse (b, a) once. Outward or inward: the sign
// of the enclosed volume, sum of a·(b × c) / 6 over the triangles.
GLenum hiddenFaces(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> edges;  // (a << 32 | b) -> uses
  edges.reserve(mesh.triangles.size() * 3);
  double volume6 = 0.0;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return 0;
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint64_t>(t[k]), b = static_cast<std::uint64_t>(t[(k + 1) % 3]);
      if (++edges[(a << 32) | b] > 1) return 0;
    }
    volume6 += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  for (const auto& [edge, uses] : edges) {
    const std::uint64_t reverse = (edge << 32) | (edge >> 32);
    if (edges.find(reverse) == edges.end()) return 0;
  }
  // A flat closed sheet (both sides drawn) encloses no volume; its rounding
  // residue may have either sign, so anything below a billionth of the
  // cube of the bounding box's diagonal (1e-9) is treated as flat and never culled.
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  const double diagonal = box.sizes().norm();
  if (!std::isfinite(volume6) || !(std::abs(volume6) > 6e-9 * diagonal * diagonal * diagonal)) return 0;
  return volume6 > 0.0 ? GL_BACK : GL_FRONT;
}

// Gives the bound framebuffer an RGBA8 colour and a depth (or depth-stencil)
// renderbuffer of width × height px. Throws naming `what` when incomplete.
void allocateRenderbuffers(GLuint color_rb, GLuint depth_rb, int width, int height, GLenum depth_format,
                           GLenum depth_attachment, const std::string& what) {
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, depth_format, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, depth_attachment, GL_RENDERBUFFER, depth_rb);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("Renderer: " + what + " incomplete (status " + hex(status) + ")");
  }
  checkGl(("allocating the " + what).c_str());
}

void freeGpuMesh(GpuMesh& m) {
  glDeleteBuffers(1, &m.vbo);
  glDeleteVertexArrays(1, &m.vao);
  glDeleteBuffers(1, &m.positions_vbo);
  glDeleteBuffers(1, &m.indices_ebo);
  glDeleteVertexArrays(1, &m.indexed_vao);
}

// Clip-space transform that maps the crop's part of the image onto the whole
// viewport: x_ndc' = (x_ndc - c) / s per axis, where [c - s, c + s] is the
// crop's NDC range. Applied to clip coordinates (w unchanged), it keeps the
// perspective divide and so the pixel centres of the full image.
Eigen::Matrix4d cropMatrix(const Camera& c, const PixelRect& crop) {
  const double W = c.width, H = c.height;
  const double sx = crop.width / W;
  const double cx = -1.0 + (2.0 * crop.x + crop.width) / W;
  // GL rows count from the bottom: the crop's rows [y, y + h) from the top
  // are [H - y - h, H - y) from the bottom.
  const double bottom = H - crop.y - crop.height;
  const double sy = crop.height / H;
  const double cy = -1.0 + (2.0 * bottom + crop.height) / H;
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M(0, 0) = 1.0 / sx;
  M(0, 3) = -cx / sx;
  M(1, 1) = 1.0 / sy;
  M(1, 3) = -cy / sy;
  return M;
}

PixelRect clipToImage(const PixelRect& r, const Camera& c) {
  const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
  const int x1 = std::min(r.x + r.width, c.width), y1 = std::min(r.y + r.height, c.height);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

// Whether back-face culling leaves the id and coverage counts of a closed,
// consistently wound mesh in `box` (item frame) at X_W_item unchanged: when
// the box lies wholly beyond the near plane the eye is outside the mesh and
// nothing is clipped open, so every ray meets a front face first and the
// front faces cover the mesh's whole projection.
bool outsideViewer(const Eigen::AlignedBox3d& box, const Pose& X_W_item, const Camera& c) {
  const Pose X_camera_item = c.X_W_camera.inverse(Eigen::Isometry) * X_W_item;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = X_camera_item * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    if (!(p.x() > c.near_plane)) return false;
  }
  return true;
}

// False only when the box (item frame) at X_W_item surely covers no pixel
// centre of `crop`: wholly before the near or beyond the far plane, or, when
// wholly in front of the camera, projecting beside the crop.
bool mayCover(const Eigen::AlignedBox3d& box, const Pose& X_W_item, const Camera& c, const PixelRect& crop) {
  if (box.isEmpty()) return false;
  const Pose X_camera_item = c.X_W_camera.inverse(Eigen::Isometry) * X_W_item;
  const double f = 0.5 * c.height / std::tan(0.5 * c.vertical_fov);
  double depth_min = INFINITY, depth_max = -INFINITY;
  double u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = X_camera_item * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    depth_min = std::min(depth_min, p.x());
    depth_max = std::max(depth_max, p.x());
    if (p.x() > 0.0) {
      const double u = 0.5 * c.width - f * p.y() / p.x();
      const double v = 0.5 * c.height - f * p.z() / p.x();
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
  }
  if (depth_max < c.near_plane || depth_min > c.far_plane) return false;
  if (depth_min < c.near_plane) return true;  // straddles the near plane: no safe bound
  // Pixel centres at column + 0.5; one pixel of slack for float rounding.
  return u_max >= crop.x - 1.0 && u_min <= crop.x + crop.width + 1.0 && v_max >= crop.y - 1.0 &&
         v_min <= crop.y + crop.height + 1.0;
}

// A view's tile in the atlas (bottom-left corner, GL rows from the bottom).
struct Tile {
  std::size_t view{0};
  PixelRect crop;
  int x{0};
  int y{0};
};

constexpr int kAtlasSize = 1024;  // px, default edge of the countIds() atlas

}  // namespace

struct Renderer::Impl {
  EglHandles egl;
  GLuint color_program{0};
  GLuint id_program{0};
  GLint color_mvp{-1}, color_rotation{-1}, color_rgba{-1}, color_headlight{-1}, color_key{-1};
  GLint id_mvp{-1}, id_value{-1};
  GLuint fbo{0}, color_rb{0}, depth_rb{0};
  int fbo_width{0}, fbo_height{0};
  GLuint atlas_fbo{0}, atlas_color_rb{0}, atlas_depth_rb{0};
  int atlas_width{0}, atlas_height{0};
  GLint max_renderbuffer_size{0};
  std::unordered_map<const TriangleMesh*, GpuMesh> meshes;
  std::vector<std::uint8_t> readback;          // RGBA8, bottom row first; reused between frames
  std::vector<std::uint8_t> stencil_readback;  // countIds() coverage marks, bottom row first

  Impl() {
    egl = createEgl();
    try {
      initGl();
    } catch (...) {
      release();
      throw;
    }
  }
  ~Impl() { release(); }

  void initGl() {
    color_program = linkProgram(kColorVertex, kColorFragment, "colour");
    id_program = linkProgram(kIdVertex, kIdFragment, "id");
    color_mvp = glGetUniformLocation(color_program, "u_mvp");
    color_rotation = glGetUniformLocation(color_program, "u_R_W_item");
    color_rgba = glGetUniformLocation(color_program, "u_rgba");
    color_headlight = glGetUniformLocation(color_program, "u_to_headlight_W");
    color_key = glGetUniformLocation(color_program, "u_to_key_W");
    id_mvp = glGetUniformLocation(id_program, "u_mvp");
    id_value = glGetUniformLocation(id_program, "u_id");
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer_size);
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &color_rb);
    glGenRenderbuffers(1, &depth_rb);
    // Exact id values need no dithering and no multisampling.
    glDisable(GL_DITHER);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_CULL_FACE);  // source meshes may wind either way
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    checkGl("GL setup");
  }

  void release() {
    if (egl.display == EGL_NO_DISPLAY) return;
    if (egl.context != EGL_NO_CONTEXT &&
        eglMakeCurrent(egl.display, egl.surface, egl.surface, egl.context) == EGL_TRUE) {
      for (auto& [key, m] : meshes) freeGpuMesh(m);
      meshes.clear();
      if (fbo) glDeleteFramebuffers(1, &fbo);
      if (color_rb) glDeleteRenderbuffers(1, &color_rb);
      if (depth_rb) glDeleteRenderbuffers(1, &depth_rb);
      if (atlas_fbo) glDeleteFramebuffers(1, &atlas_fbo);
      if (atlas_color_rb) glDeleteRenderbuffers(1, &atlas_color_rb);
      if (atlas_depth_rb) glDeleteRenderbuffers(1, &atlas_depth_rb);
      if (color_program) glDeleteProgram(color_program);
      if (id_program) glDeleteProgram(id_program);
    }
    eglMakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (egl.surface != EGL_NO_SURFACE) eglDestroySurface(egl.display, egl.surface);
    if (egl.context != EGL_NO_CONTEXT) eglDestroyContext(egl.display, egl.context);
    // Without display references EGL shares one display per platform across the
    // process; terminating it would destroy every other renderer's context.
    if (egl.terminate_display) eglTerminate(egl.display);
    eglReleaseThread();
    egl = {};
  }

  // Makes this renderer's context current (another Renderer on this thread
  // may have switched it) and sizes the FBO for the camera.
  void makeCurrent() {
    // eglGetCurrentContext answers for the bound API, which other code (or
    // eglReleaseThread in another renderer's destructor) may have changed.
    if (eglQueryAPI() != EGL_OPENGL_API) eglBindAPI(EGL_OPENGL_API);
    if (eglGetCurrentContext() != egl.context &&
        eglMakeCurrent(egl.display, egl.surface, egl.surface, egl.context) != EGL_TRUE) {
      throw std::runtime_error(eglError("Renderer: eglMakeCurrent"));
    }
  }

  void begin(const Camera& camera) {
    makeCurrent();
    validateCamera(camera, max_renderbuffer_size);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    if (camera.width != fbo_width || camera.height != fbo_height) {
      fbo_width = fbo_height = 0;  // until the storage below succeeds
      allocateRenderbuffers(color_rb, depth_rb, camera.width, camera.height, GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT,
                            "framebuffer");
      fbo_width = camera.width;
      fbo_height = camera.height;
    }
    glViewport(0, 0, camera.width, camera.height);
    // A frame that threw half-way (a bad mesh) may have left the translucent
    // pass's state behind; with depth writes off, the clear would skip depth.
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }

  // The GPU copy of `mesh`, uploaded on first use. nullptr for empty meshes.
  const GpuMesh* upload(const MeshPtr& mesh) {
    if (!mesh || mesh->empty()) return nullptr;
    auto it = meshes.find(mesh.get());
    if (it != meshes.end()) {
      if (!it->second.source.expired()) return &it->second;  // live object: same mesh
      freeGpuMesh(it->second);                               // a new mesh at a freed address
      meshes.erase(it);
    }
    evictExpired();

    std::vector<float> data;  // x y z nx ny nz per vertex
    data.reserve(mesh->triangles.size() * 18);
    const auto n = static_cast<int>(mesh->vertices.size());
    for (const auto& t : mesh->triangles) {
      if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
        throw std::invalid_argument("Renderer: mesh triangle index out of range");
      }
      const Eigen::Vector3d& a = mesh->vertices[t[0]];
      const Eigen::Vector3d& b = mesh->vertices[t[1]];
      const Eigen::Vector3d& c = mesh->vertices[t[2]];
      Eigen::Vector3d normal = (b - a).cross(c - a);
      const double len = normal.norm();
      normal = len > 0.0 ? Eigen::Vector3d(normal / len) : Eigen::Vector3d::UnitZ();
      for (const Eigen::Vector3d* v : {&a, &b, &c}) {
        for (int k = 0; k < 3; ++k) data.push_back(static_cast<float>((*v)[k]));
        for (int k = 0; k < 3; ++k) data.push_back(static_cast<float>(normal[k]));
      }
    }
    GpuMesh gpu;
    gpu.source = mesh;
    gpu.bounds = mesh->bounds();
    gpu.cullable = hiddenFaces(*mesh);
    gpu.vertex_count = static_cast<GLsizei>(mesh->triangles.size() * 3);
    glGenVertexArrays(1, &gpu.vao);
    glGenBuffers(1, &gpu.vbo);
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    constexpr GLsizei stride = 6 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);

    std::vector<float> positions;
    positions.reserve(mesh->vertices.size() * 3);
    for (const Eigen::Vector3d& v : mesh->vertices) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(v[k]));
    }
    std::vector<GLuint> indices;
    indices.reserve(mesh->triangles.size() * 3);
    for (const auto& t : mesh->triangles) {
      for (int k = 0; k < 3; ++k) indices.push_back(static_cast<GLuint>(t[k]));
    }
    gpu.index_count = static_cast<GLsizei>(indices.size());
    glGenVertexArrays(1, &gpu.indexed_vao);
    glGenBuffers(1, &gpu.positions_vbo);
    glGenBuffers(1, &gpu.indices_ebo);
    glBindVertexArray(gpu.indexed_vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.positions_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices_ebo);  // recorded in the VAO
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    checkGl("uploading a mesh");
    return &meshes.emplace(mesh.get(), std::move(gpu)).first->second;
  }

  // Frees the GPU copies of meshes nobody holds any more.
  void evictExpired() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (it->second.source.expired()) {
        freeGpuMesh(it->second);
        it = meshes.erase(it);
      } else {
        ++it;
      }
    }
  }

  static void setMatrices(GLint mvp_location, const Eigen::Matrix4d& VP, const Pose& X_W_item) {
    const Eigen::Matrix4f mvp = (VP * X_W_item.matrix()).cast<float>();
    glUniformMatrix4fv(mvp_location, 1, GL_FALSE, mvp.data());  // Eigen is column-major, like GL
  }

  // Reads the FBO into `readback` (bottom row first, RGBA8).
  void readPixels(const Camera& camera) {
    readback.resize(static_cast<std::size_t>(camera.width) * camera.height * 4);
    glReadPixels(0, 0, camera.width, camera.height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
    checkGl("glReadPixels");
  }

  ColorImage renderColor(const DrawList& items, const Camera& camera) {
    begin(camera);
    const Eigen::Matrix4d VP = glProjection(camera) * glViewMatrix(camera.X_W_camera);
    // Headlight: from the camera towards the scene, so "to light" is -forward.
    const Eigen::Vector3f to_headlight = (-camera.X_W_camera.linear().col(0)).cast<float>();
    // Key light: fixed in the world, high and off to one side, so faces the
    // headlight sees equally still differ.
    const Eigen::Vector3f to_key = Eigen::Vector3f(0.35f, 0.45f, 0.82f).normalized();

    // Light grey-blue background.
    glClearColor(0.80f, 0.85f, 0.90f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(color_program);
    glUniform3fv(color_headlight, 1, to_headlight.data());
    glUniform3fv(color_key, 1, to_key.data());

    // Opaque items first; translucent ones (alpha < 1) blend over them
    // without writing depth. Translucent items are not sorted among themselves.
    for (int pass = 0; pass < 2; ++pass) {
      const bool translucent = pass == 1;
      if (translucent) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
      }
      for (const DrawItem& item : items) {
        if ((item.rgba[3] < 1.0f) != translucent || item.rgba[3] <= 0.0f) continue;
        const GpuMesh* gpu = upload(item.mesh);
        if (!gpu) continue;
        setMatrices(color_mvp, VP, item.X_W_item);
        const Eigen::Matrix3f R = item.X_W_item.linear().cast<float>();
        glUniformMatrix3fv(color_rotation, 1, GL_FALSE, R.data());
        const Eigen::Vector4f rgba = item.rgba.cwiseMax(0.0f).cwiseMin(1.0f);
        glUniform4fv(color_rgba, 1, rgba.data());
        glBindVertexArray(gpu->vao);
        glDrawArrays(GL_TRIANGLES, 0, gpu->vertex_count);
      }
    }
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glBindVertexArray(0);
    checkGl("drawing the colour image");
    readPixels(camera);

    ColorImage image;
    image.width = camera.width;
    image.height = camera.height;
    image.rgb.resize(static_cast<std::size_t>(camera.width) * camera.height * 3);
    for (int row = 0; row < camera.height; ++row) {
      const std::uint8_t* src = readback.data() + static_cast<std::size_t>(camera.height - 1 - row) * camera.width * 4;
      std::uint8_t* dst = image.rgb.data() + static_cast<std::size_t>(row) * camera.width * 3;
      for (int x = 0; x < camera.width; ++x) {
        dst[3 * x + 0] = src[4 * x + 0];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 2];
      }
    }
    return image;
  }

  IdImage renderIds(const DrawList& items, const Camera& camera) {
    begin(camera);
    const Eigen::Matrix4d VP = glProjection(camera) * glViewMatrix(camera.X_W_camera);
    glDisable(GL_BLEND);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);  // id 0 = background
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(id_program);
    // Every item counts, translucent or not: the id buffer answers "what is
    // nearest along this pixel's ray".
    for (const DrawItem& item : items) {
      const GpuMesh* gpu = upload(item.mesh);
      if (!gpu) continue;
      setMatrices(id_mvp, VP, item.X_W_item);
      glUniform1ui(id_value, item.id);
      glBindVertexArray(gpu->vao);
      glDrawArrays(GL_TRIANGLES, 0, gpu->vertex_count);
    }
    glBindVertexArray(0);
    checkGl("drawing the id image");
    readPixels(camera);

    IdImage image;
    image.width = camera.width;
    image.height = camera.height;
    image.ids.resize(static_cast<std::size_t>(camera.width) * camera.height);
    for (int row = 0; row < camera.height; ++row) {
      const std::uint8_t* src = readback.data() + static_cast<std::size_t>(camera.height - 1 - row) * camera.width * 4;
      std::uint32_t* dst = image.ids.data() + static_cast<std::size_t>(row) * camera.width;
      for (int x = 0; x < camera.width; ++x) {
        const std::uint8_t* p = src + 4 * x;
        dst[x] = std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
                 (std::uint32_t{p[3]} << 24);
      }
    }
    return image;
  }

  // Sizes the atlas to at least width x height (px), never below kAtlasSize
  // per edge unless the driver's limit is lower.
  void ensureAtlas(int width, int height) {
    width = std::min(std::max(width, kAtlasSize), max_renderbuffer_size);
    height = std::min(std::max(height, kAtlasSize), max_renderbuffer_size);
    if (atlas_fbo != 0 && width <= atlas_width && height <= atlas_height) return;
    if (atlas_fbo == 0) {
      glGenFramebuffers(1, &atlas_fbo);
      glGenRenderbuffers(1, &atlas_color_rb);
      glGenRenderbuffers(1, &atlas_depth_rb);
    }
    width = std::max(width, atlas_width);
    height = std::max(height, atlas_height);
    glBindFramebuffer(GL_FRAMEBUFFER, atlas_fbo);
    atlas_width = atlas_height = 0;  // until the storage below succeeds
    allocateRenderbuffers(atlas_color_rb, atlas_depth_rb, width, height, GL_DEPTH24_STENCIL8,
                          GL_DEPTH_STENCIL_ATTACHMENT, "atlas framebuffer");
    atlas_width = width;
    atlas_height = height;
  }

  std::vector<IdCount> countIds(const DrawList& items, const std::vector<IdCountView>& views) {
    makeCurrent();
    int widest = 1, tallest = 1;
    for (const IdCountView& view : views) {
      validateCamera(view.camera, max_renderbuffer_size);
      for (const IdDraw& d : view.draws) {
        if (d.item >= items.size()) {
          throw std::invalid_argument("Renderer::countIds: item index " + std::to_string(d.item) +
                                      " outside the draw list of " + std::to_string(items.size()));
        }
      }
      if (view.coverage_draw < -1 || view.coverage_draw >= static_cast<int>(view.draws.size())) {
        throw std::invalid_argument("Renderer::countIds: coverage_draw " + std::to_string(view.coverage_draw) +
                                    " outside the view's " + std::to_string(view.draws.size()) + " draws");
      }
      const PixelRect crop = clipToImage(view.crop, view.camera);
      widest = std::max(widest, crop.width);
      tallest = std::max(tallest, crop.height);
    }
    std::vector<IdCount> counts(views.size());
    if (views.empty()) return counts;
    ensureAtlas(widest, tallest);

    // Shelf packing: tiles left to right in rows; a full atlas is drawn,
    // read back and counted before the next tiles go in.
    std::vector<Tile> batch;
    int shelf_x = 0, shelf_y = 0, shelf_height = 0, used_width = 0;
    for (std::size_t v = 0; v < views.size(); ++v) {
      const PixelRect crop = clipToImage(views[v].crop, views[v].camera);
      if (crop.empty()) continue;
      if (shelf_x + crop.width > atlas_width) {
        shelf_y += shelf_height;
        shelf_x = 0;
        shelf_height = 0;
      }
      if (shelf_y + crop.height > atlas_height) {
        drawAndCount(items, views, batch, used_width, shelf_y + shelf_height, counts);
        batch.clear();
        shelf_x = shelf_y = shelf_height = used_width = 0;
      }
      batch.push_back({v, crop, shelf_x, shelf_y});
      shelf_x += crop.width;
      used_width = std::max(used_width, shelf_x);
      shelf_height = std::max(shelf_height, crop.height);
    }
    if (!batch.empty()) drawAndCount(items, views, batch, used_width, shelf_y + shelf_height, counts);
    return counts;
  }

  // Draws the tiles of one atlas batch, reads the used region back once and
  // stores each tile's count in counts[tile.view].
  void drawAndCount(const DrawList& items, const std::vector<IdCountView>& views, const std::vector<Tile>& batch,
                    int used_width, int used_height, std::vector<IdCount>& counts) {
    glBindFramebuffer(GL_FRAMEBUFFER, atlas_fbo);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, used_width, used_height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);  // id 0 = background
    glClearStencil(0);
    glStencilMask(0xFF);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    // The coverage draw marks every fragment it produces, whether or not it
    // passes the depth test; with the stencil test off nothing else writes.
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_REPLACE, GL_REPLACE);
    glUseProgram(id_program);
    bool any_coverage = false;
    GLenum culling = 0;  // GL_CULL_FACE state: off (0) or the faces culled
    for (const Tile& tile : batch) {
      const IdCountView& view = views[tile.view];
      glViewport(tile.x, tile.y, tile.crop.width, tile.crop.height);
      glScissor(tile.x, tile.y, tile.crop.width, tile.crop.height);
      const Eigen::Matrix4d VP =
          cropMatrix(view.camera, tile.crop) * glProjection(view.camera) * glViewMatrix(view.camera.X_W_camera);
      for (std::size_t j = 0; j < view.draws.size(); ++j) {
        const IdDraw& d = view.draws[j];
        const DrawItem& item = items[d.item];
        const GpuMesh* gpu = upload(item.mesh);
        if (!gpu || !mayCover(gpu->bounds, d.X_W_item, view.camera, tile.crop)) continue;
        const bool coverage = static_cast<int>(j) == view.coverage_draw;
        if (coverage) {
          glEnable(GL_STENCIL_TEST);
          any_coverage = true;
        }
        // Halves the triangles llvmpipe sets up for closed meshes.
        const GLenum cull =
            gpu->cullable != 0 && outsideViewer(gpu->bounds, d.X_W_item, view.camera) ? gpu->cullable : 0;
        if (cull != culling) {
          if (cull == 0) {
            glDisable(GL_CULL_FACE);
          } else {
            if (culling == 0) glEnable(GL_CULL_FACE);
            glCullFace(cull);
          }
          culling = cull;
        }
        setMatrices(id_mvp, VP, d.X_W_item);
        glUniform1ui(id_value, item.id);
        glBindVertexArray(gpu->indexed_vao);
        glDrawElements(GL_TRIANGLES, gpu->index_count, GL_UNSIGNED_INT, nullptr);
        if (coverage) glDisable(GL_STENCIL_TEST);
      }
    }
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);  // the other passes draw both sides
    checkGl("drawing the id tiles");
    readback.resize(static_cast<std::size_t>(used_width) * used_height * 4);
    glReadPixels(0, 0, used_width, used_height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
    checkGl("glReadPixels (atlas)");
    if (any_coverage) {
      stencil_readback.resize(static_cast<std::size_t>(used_width) * used_height);
      glReadPixels(0, 0, used_width, used_height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil_readback.data());
      checkGl("glReadPixels (atlas stencil)");
    }
    for (const Tile& tile : batch) {
      const std::uint32_t id = views[tile.view].counted_id;
      const std::uint8_t want[4] = {static_cast<std::uint8_t>(id & 0xFFu), static_cast<std::uint8_t>((id >> 8) & 0xFFu),
                                    static_cast<std::uint8_t>((id >> 16) & 0xFFu), static_cast<std::uint8_t>(id >> 24)};
      std::int64_t n = 0;
      for (int row = 0; row < tile.crop.height; ++row) {
        const std::uint8_t* p = readback.data() + (static_cast<std::size_t>(tile.y + row) * used_width + tile.x) * 4;
        for (int col = 0; col < tile.crop.width; ++col, p += 4) {
          n += (p[0] == want[0] && p[1] == want[1] && p[2] == want[2] && p[3] == want[3]) ? 1 : 0;
        }
      }
      counts[tile.view].id_pixels = n;
      if (views[tile.view].coverage_draw >= 0) {
        std::int64_t covered = 0;
        for (int row = 0; row < tile.crop.height; ++row) {
          const std::uint8_t* p =
              stencil_readback.data() + static_cast<std::size_t>(tile.y + row) * used_width + tile.x;
          for (int col = 0; col < tile.crop.width; ++col) covered += p[col] != 0 ? 1 : 0;
        }
        counts[tile.view].coverage_pixels = covered;
      }
    }
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

ColorImage Renderer::renderColor(const DrawList& items, const Camera& camera) {
  return impl_->renderColor(items, camera);
}

IdImage Renderer::renderIds(const DrawList& items, const Camera& camera) { return impl_->renderIds(items, camera); }

std::vector<IdCount> Renderer::countIds(const DrawList& items, const std::vector<IdCountView>& views) {
  return impl_->countIds(items, views);
}

Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int width, int height) {
  const Eigen::Vector3d forward = target - eye;
  if (!(forward.norm() > 0.0) || !forward.allFinite()) {
    throw std::invalid_argument("lookAt: eye and target must be distinct finite points");
  }
  const Eigen::Vector3d x = forward.normalized();
  Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);  // left
  if (y.norm() < 1e-9) {
    y = Eigen::Vector3d::UnitY();  // looking straight up or down: any left is valid
  }
  y.normalize();
  const Eigen::Vector3d z = x.cross(y);
  Camera camera;
  camera.X_W_camera.linear().col(0) = x;
  camera.X_W_camera.linear().col(1) = y;
  camera.X_W_camera.linear().col(2) = z;
  camera.X_W_camera.translation() = eye;
  camera.width = width;
  camera.height = height;
  return camera;
}

}  // namespace tandem::twin
