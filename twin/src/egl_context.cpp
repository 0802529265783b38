// Display selection, most capable first:
//   1. EGL_EXT_platform_device: a hardware device (not Mesa's software one),
//      so a GPU (also NVIDIA's EGL) is used when present;
//   2. EGL_MESA_platform_surfaceless: Mesa without a window system; a render
//      node when there is one, llvmpipe otherwise;
//   3. EGL_DEFAULT_DISPLAY.
// The context is desktop GL 3.3 core where the driver gives it, a
// compatibility context otherwise (both run the renderer's GLSL 3.30).
#include "egl_context.hpp"

#include "gl_check.hpp"

#include <array>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

namespace tandem::twin {

namespace {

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

// `what` followed by EGL's last error, "eglInitialize (EGL error 0x3001 EGL_NOT_INITIALIZED)".
std::string eglError(const std::string& what) {
  const EGLint code = eglGetError();
  return what + " (EGL error " + hexCode(static_cast<unsigned>(code)) + " " + eglErrorName(code) + ")";
}

// Whether the space-separated extension `list` (nullptr: none) names `name`.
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

// What one display gave: its handles, or why it gave none.
struct EglContextResult {
  std::optional<EglHandles> handles;  // set on success
  std::string error;                  // on failure: the step and EGL's error
};

// Initialises `display` and makes a current desktop-GL context on it, or
// returns why not. `tracked`: the display counts references, so terminating
// it is safe. On failure nothing remains allocated (except an initialised,
// untracked display, which EGL shares process-wide).
EglContextResult makeContext(EGLDisplay display, bool tracked) {
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) return {std::nullopt, eglError("eglInitialize")};
  auto giveUp = [&](const std::string& message) {
    if (tracked) eglTerminate(display);
    return EglContextResult{std::nullopt, message};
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
  return {EglHandles{display, context, surface, tracked}, {}};
}

}  // namespace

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
    } else {
      EglContextResult result = makeContext(display, with_references);
      if (result.handles) {
        h = *result.handles;
        return true;
      }
      error = std::move(result.error);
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

void makeEglCurrent(const EglHandles& egl) {
  // eglGetCurrentContext answers for the bound API, which other code (or
  // eglReleaseThread in another renderer's destructor) may have changed.
  if (eglQueryAPI() != EGL_OPENGL_API) eglBindAPI(EGL_OPENGL_API);
  if (eglGetCurrentContext() != egl.context &&
      eglMakeCurrent(egl.display, egl.surface, egl.surface, egl.context) != EGL_TRUE) {
    throw std::runtime_error(eglError("Renderer: eglMakeCurrent"));
  }
}

bool tryMakeEglCurrent(const EglHandles& egl) {
  return egl.context != EGL_NO_CONTEXT &&
         eglMakeCurrent(egl.display, egl.surface, egl.surface, egl.context) == EGL_TRUE;
}

void destroyEgl(EglHandles& egl) {
  if (egl.display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (egl.surface != EGL_NO_SURFACE) eglDestroySurface(egl.display, egl.surface);
  if (egl.context != EGL_NO_CONTEXT) eglDestroyContext(egl.display, egl.context);
  // Without display references EGL shares one display per platform across the
  // process; terminating it would destroy every other renderer's context.
  if (egl.terminate_display) eglTerminate(egl.display);
  eglReleaseThread();
  egl = {};
}

}  // namespace tandem::twin
