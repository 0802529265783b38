#pragma once
// An off-screen render target: a framebuffer object with an RGBA8 colour and
// a depth (or depth-stencil) renderbuffer. Private to the twin library.
#include "gl_check.hpp"

#include <string>

namespace tandem::twin {

struct Framebuffer {
  GLuint fbo{0};
  GLuint color_rb{0};
  GLuint depth_rb{0};  ///< depth, or depth and stencil
  int width{0};        ///< px of the allocated storage; 0 until allocateFramebuffer() succeeds
  int height{0};       ///< px
};

/// Creates the framebuffer's GL names (no storage yet).
void generateFramebuffer(Framebuffer& fb);

/// Gives `fb`, which must be bound to GL_FRAMEBUFFER, storage of width ×
/// height px: RGBA8 colour and `depth_format` at `depth_attachment`. Throws
/// std::runtime_error naming `what` when the framebuffer is incomplete or GL
/// fails; `fb`'s size stays 0 × 0 then.
void allocateFramebuffer(Framebuffer& fb, int width, int height, GLenum depth_format, GLenum depth_attachment,
                         const std::string& what);

/// Deletes the GL objects it holds (the context must be current).
void releaseFramebuffer(Framebuffer& fb);

}  // namespace tandem::twin
