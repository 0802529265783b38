#pragma once
// The renderer's EGL side: a display, a desktop-GL 3.3 context on it and,
// where the driver needs one, a 1x1 pbuffer surface. Private to the twin
// library: no public header includes it.
#ifndef EGL_EGLEXT_PROTOTYPES
#define EGL_EGLEXT_PROTOTYPES
#endif
#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace tandem::twin {

/// One renderer's EGL objects. Owned by the renderer; destroyEgl() frees them.
struct EglHandles {
  EGLDisplay display{EGL_NO_DISPLAY};
  EGLContext context{EGL_NO_CONTEXT};
  EGLSurface surface{EGL_NO_SURFACE};  // 1x1 pbuffer only without surfaceless contexts
  bool terminate_display{false};       // display is reference-counted: safe to terminate
};

/// A current desktop-GL context on the most capable display there is: a
/// hardware EGL device, then Mesa's surfaceless platform, then
/// EGL_DEFAULT_DISPLAY. Throws std::runtime_error listing each display tried
/// and its EGL error when none gives a context.
[[nodiscard]] EglHandles createEgl();

/// Makes `egl`'s context current on this thread, rebinding the desktop-GL API
/// first (other code, or eglReleaseThread in another renderer's destructor,
/// may have changed it). Throws std::runtime_error naming the EGL error.
void makeEglCurrent(const EglHandles& egl);

/// Whether `egl` has a context and it could be made current: the condition
/// for freeing the GL objects that live in it.
[[nodiscard]] bool tryMakeEglCurrent(const EglHandles& egl);

/// Releases the context from this thread, destroys the surface and the
/// context, terminates the display when that is safe and resets `egl`.
/// Does nothing for a default (never created) `egl`.
void destroyEgl(EglHandles& egl);

}  // namespace tandem::twin
