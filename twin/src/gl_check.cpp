#include "gl_check.hpp"

#include <cstdio>
#include <stdexcept>

namespace tandem::twin {

namespace {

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

}  // namespace

std::string hexCode(unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", value);
  return buf;
}

void checkGl(const char* where) {
  const GLenum code = glGetError();
  if (code != GL_NO_ERROR) {
    throw std::runtime_error(std::string("Renderer: ") + where + " failed (GL error " + hexCode(code) + " " +
                             glErrorName(code) + ")");
  }
}

}  // namespace tandem::twin
