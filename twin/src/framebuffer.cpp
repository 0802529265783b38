#include "framebuffer.hpp"

#include <stdexcept>

namespace tandem::twin {

void generateFramebuffer(Framebuffer& fb) {
  glGenFramebuffers(1, &fb.fbo);
  glGenRenderbuffers(1, &fb.color_rb);
  glGenRenderbuffers(1, &fb.depth_rb);
}

void allocateFramebuffer(Framebuffer& fb, int width, int height, GLenum depth_format, GLenum depth_attachment,
                         const std::string& what) {
  fb.width = fb.height = 0;  // until the storage below succeeds
  glBindRenderbuffer(GL_RENDERBUFFER, fb.color_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, fb.depth_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, depth_format, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb.color_rb);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, depth_attachment, GL_RENDERBUFFER, fb.depth_rb);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("Renderer: " + what + " incomplete (status " + hexCode(status) + ")");
  }
  checkGl(("allocating the " + what).c_str());
  fb.width = width;
  fb.height = height;
}

void releaseFramebuffer(Framebuffer& fb) {
  if (fb.fbo) glDeleteFramebuffers(1, &fb.fbo);
  if (fb.color_rb) glDeleteRenderbuffers(1, &fb.color_rb);
  if (fb.depth_rb) glDeleteRenderbuffers(1, &fb.depth_rb);
}

}  // namespace tandem::twin
