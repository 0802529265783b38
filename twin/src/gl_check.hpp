#pragma once
// The OpenGL API as the renderer's files see it (core 3.3 entry points come
// from the extension prototypes), and GL's error state turned into
// exceptions. Private to the twin library: no public header includes it.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace tandem::twin {

/// `value` as four or more upper-case hex digits, "0x0502": how EGL and GL
/// error codes and framebuffer statuses appear in messages.
[[nodiscard]] std::string hexCode(unsigned value);

/// Throws std::runtime_error when GL has recorded an error since the last
/// check, naming the step (`where`) and the error ("Renderer: <where> failed
/// (GL error 0x0502 GL_INVALID_OPERATION)").
void checkGl(const char* where);

}  // namespace tandem::twin
