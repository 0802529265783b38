// Headless OpenGL rendering through EGL: the Renderer ties together the EGL
// context (egl_context.hpp), the two programs (gl_programs.hpp), the meshes
// on the GPU (gpu_mesh.hpp), the camera maths (render_camera.hpp) and the
// id-count atlas (id_atlas.hpp).
// renderColor() and renderIds() draw into a framebuffer object (RGBA8 colour
// + 24-bit depth renderbuffers) sized to the camera, read it back with
// glReadPixels and flip it to top-row-first.
#include <tandem/twin/renderer.hpp>

#include "egl_context.hpp"
#include "framebuffer.hpp"
#include "gl_check.hpp"
#include "gl_programs.hpp"
#include "gpu_mesh.hpp"
#include "id_atlas.hpp"
#include "render_camera.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tandem::twin {

struct Renderer::Impl {
  EglHandles egl;
  ColorProgram color;
  IdProgram id;
  Framebuffer fb;  // renderColor() and renderIds()
  GLint max_renderbuffer_size{0};
  GpuMeshCache meshes;
  IdAtlas atlas;
  std::vector<std::uint8_t> readback;  // RGBA8, bottom row first; reused between frames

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
    color = makeColorProgram();
    id = makeIdProgram();
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer_size);
    generateFramebuffer(fb);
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
    if (tryMakeEglCurrent(egl)) {
      meshes.clear();
      releaseFramebuffer(fb);
      atlas.release();
      if (color.program) glDeleteProgram(color.program);
      if (id.program) glDeleteProgram(id.program);
    }
    destroyEgl(egl);
  }

  // Makes this renderer's context current (another Renderer on this thread
  // may have switched it) and sizes the FBO for the camera.
  void begin(const Camera& camera) {
    makeEglCurrent(egl);
    validateCamera(camera, max_renderbuffer_size);
    glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
    if (camera.width != fb.width || camera.height != fb.height) {
      allocateFramebuffer(fb, camera.width, camera.height, GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT, "framebuffer");
    }
    glViewport(0, 0, camera.width, camera.height);
    // A frame that threw half-way (a bad mesh) may have left the translucent
    // pass's state behind; with depth writes off, the clear would skip depth.
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }

  // Reads the FBO into `readback` (bottom row first, RGBA8).
  void readPixels(const Camera& camera) {
    readback.resize(static_cast<std::size_t>(camera.width) * camera.height * 4);
    glReadPixels(0, 0, camera.width, camera.height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
    checkGl("glReadPixels");
  }

  // The readback row that is `row` of the image counted from the top.
  [[nodiscard]] const std::uint8_t* rowFromTop(const Camera& camera, int row) const {
    return readback.data() + static_cast<std::size_t>(camera.height - 1 - row) * camera.width * 4;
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
    glUseProgram(color.program);
    glUniform3fv(color.headlight, 1, to_headlight.data());
    glUniform3fv(color.key, 1, to_key.data());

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
        const GpuMesh* gpu = meshes.upload(item.mesh);
        if (!gpu) continue;
        setMvp(color.mvp, VP, item.X_W_item);
        const Eigen::Matrix3f R = item.X_W_item.linear().cast<float>();
        glUniformMatrix3fv(color.rotation, 1, GL_FALSE, R.data());
        const Eigen::Vector4f rgba = item.rgba.cwiseMax(0.0f).cwiseMin(1.0f);
        glUniform4fv(color.rgba, 1, rgba.data());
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
      const std::uint8_t* src = rowFromTop(camera, row);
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
    glUseProgram(id.program);
    // Every item counts, translucent or not: the id buffer answers "what is
    // nearest along this pixel's ray".
    for (const DrawItem& item : items) {
      const GpuMesh* gpu = meshes.upload(item.mesh);
      if (!gpu) continue;
      setMvp(id.mvp, VP, item.X_W_item);
      glUniform1ui(id.id, item.id);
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
      const std::uint8_t* src = rowFromTop(camera, row);
      std::uint32_t* dst = image.ids.data() + static_cast<std::size_t>(row) * camera.width;
      for (int x = 0; x < camera.width; ++x) dst[x] = idFromRgba(src + 4 * x);
    }
    return image;
  }

  std::vector<IdCount> countIds(const DrawList& items, const std::vector<IdCountView>& views) {
    makeEglCurrent(egl);
    return atlas.countIds(items, views, meshes, id, max_renderbuffer_size);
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

}  // namespace tandem::twin
