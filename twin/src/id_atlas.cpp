// countIds() draws many cropped views into tiles of the atlas: each tile's
// viewport is its crop and its projection is the camera's followed by the
// crop's NDC rescale, so its pixel centres are the full image's; one clear
// and one glReadPixels serve the whole batch. The atlas has a stencil buffer
// too: a view's coverage draw marks every fragment it makes, hidden or not,
// and a second readback counts the marks.
#include "id_atlas.hpp"

#include "render_camera.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tandem::twin {

namespace {

constexpr int kAtlasSize = 1024;  // px, default edge of the atlas

}  // namespace

// Sizes the atlas to at least width x height (px), never below kAtlasSize
// per edge unless the driver's limit is lower.
void IdAtlas::ensureSize(int width, int height, int max_size) {
  width = std::min(std::max(width, kAtlasSize), max_size);
  height = std::min(std::max(height, kAtlasSize), max_size);
  if (fb_.fbo != 0 && width <= fb_.width && height <= fb_.height) return;
  if (fb_.fbo == 0) generateFramebuffer(fb_);
  width = std::max(width, fb_.width);
  height = std::max(height, fb_.height);
  glBindFramebuffer(GL_FRAMEBUFFER, fb_.fbo);
  allocateFramebuffer(fb_, width, height, GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT, "atlas framebuffer");
}

std::vector<IdCount> IdAtlas::countIds(const DrawList& items, const std::vector<IdCountView>& views,
                                       GpuMeshCache& meshes, const IdProgram& program, int max_size) {
  int widest = 1, tallest = 1;
  for (const IdCountView& view : views) {
    validateCamera(view.camera, max_size);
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
  ensureSize(widest, tallest, max_size);

  // Shelf packing: tiles left to right in rows; a full atlas is drawn,
  // read back and counted before the next tiles go in.
  std::vector<Tile> batch;
  int shelf_x = 0, shelf_y = 0, shelf_height = 0, used_width = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const PixelRect crop = clipToImage(views[v].crop, views[v].camera);
    if (crop.empty()) continue;
    if (shelf_x + crop.width > fb_.width) {
      shelf_y += shelf_height;
      shelf_x = 0;
      shelf_height = 0;
    }
    if (shelf_y + crop.height > fb_.height) {
      drawAndCount(items, views, batch, used_width, shelf_y + shelf_height, meshes, program, counts);
      batch.clear();
      shelf_x = shelf_y = shelf_height = used_width = 0;
    }
    batch.push_back({v, crop, shelf_x, shelf_y});
    shelf_x += crop.width;
    used_width = std::max(used_width, shelf_x);
    shelf_height = std::max(shelf_height, crop.height);
  }
  if (!batch.empty()) drawAndCount(items, views, batch, used_width, shelf_y + shelf_height, meshes, program, counts);
  return counts;
}

// Draws the tiles of one atlas batch, reads the used region back once and
// stores each tile's count in counts[tile.view].
void IdAtlas::drawAndCount(const DrawList& items, const std::vector<IdCountView>& views, const std::vector<Tile>& batch,
                           int used_width, int used_height, GpuMeshCache& meshes, const IdProgram& program,
                           std::vector<IdCount>& counts) {
  glBindFramebuffer(GL_FRAMEBUFFER, fb_.fbo);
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
  glUseProgram(program.program);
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
      const GpuMesh* gpu = meshes.upload(item.mesh);
      if (!gpu || !mayCover(gpu->bounds, d.X_W_item, view.camera, tile.crop)) continue;
      const bool coverage = static_cast<int>(j) == view.coverage_draw;
      if (coverage) {
        glEnable(GL_STENCIL_TEST);
        any_coverage = true;
      }
      // Halves the triangles llvmpipe sets up for closed meshes.
      const GLenum cull = gpu->cullable != 0 && outsideViewer(gpu->bounds, d.X_W_item, view.camera) ? gpu->cullable : 0;
      if (cull != culling) {
        if (cull == 0) {
          glDisable(GL_CULL_FACE);
        } else {
          if (culling == 0) glEnable(GL_CULL_FACE);
          glCullFace(cull);
        }
        culling = cull;
      }
      setMvp(program.mvp, VP, d.X_W_item);
      glUniform1ui(program.id, item.id);
      glBindVertexArray(gpu->indexed_vao);
      glDrawElements(GL_TRIANGLES, gpu->index_count, GL_UNSIGNED_INT, nullptr);
      if (coverage) glDisable(GL_STENCIL_TEST);
    }
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);  // the other passes draw both sides
  checkGl("drawing the id tiles");
  readback_.resize(static_cast<std::size_t>(used_width) * used_height * 4);
  glReadPixels(0, 0, used_width, used_height, GL_RGBA, GL_UNSIGNED_BYTE, readback_.data());
  checkGl("glReadPixels (atlas)");
  if (any_coverage) {
    stencil_readback_.resize(static_cast<std::size_t>(used_width) * used_height);
    glReadPixels(0, 0, used_width, used_height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil_readback_.data());
    checkGl("glReadPixels (atlas stencil)");
  }
  for (const Tile& tile : batch) {
    const std::array<std::uint8_t, 4> want = idToRgba(views[tile.view].counted_id);
    std::int64_t n = 0;
    for (int row = 0; row < tile.crop.height; ++row) {
      const std::uint8_t* p = readback_.data() + (static_cast<std::size_t>(tile.y + row) * used_width + tile.x) * 4;
      for (int col = 0; col < tile.crop.width; ++col, p += 4) {
        n += (p[0] == want[0] && p[1] == want[1] && p[2] == want[2] && p[3] == want[3]) ? 1 : 0;
      }
    }
    counts[tile.view].id_pixels = n;
    if (views[tile.view].coverage_draw >= 0) {
      std::int64_t covered = 0;
      for (int row = 0; row < tile.crop.height; ++row) {
        const std::uint8_t* p = stencil_readback_.data() + static_cast<std::size_t>(tile.y + row) * used_width + tile.x;
        for (int col = 0; col < tile.crop.width; ++col) covered += p[col] != 0 ? 1 : 0;
      }
      counts[tile.view].coverage_pixels = covered;
    }
  }
}

}  // namespace tandem::twin
