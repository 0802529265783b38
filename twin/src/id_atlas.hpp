#pragma once
// Object ids as pixel colours, and the atlas that batches many cropped id
// views into one framebuffer for Renderer::countIds(). Private to the twin
// library.
#include <tandem/twin/renderer.hpp>

#include "framebuffer.hpp"
#include "gl_programs.hpp"
#include "gpu_mesh.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tandem::twin {

/// The RGBA8 bytes the id program writes for `id`: R, G, B, A hold its bytes,
/// least significant first (k/255 reads back as exactly k, so this is exact).
[[nodiscard]] constexpr std::array<std::uint8_t, 4> idToRgba(std::uint32_t id) {
  return {static_cast<std::uint8_t>(id & 0xFFu), static_cast<std::uint8_t>((id >> 8) & 0xFFu),
          static_cast<std::uint8_t>((id >> 16) & 0xFFu), static_cast<std::uint8_t>(id >> 24)};
}

/// The id of an RGBA8 pixel the id program wrote (the inverse of idToRgba).
[[nodiscard]] constexpr std::uint32_t idFromRgba(const std::uint8_t* rgba) {
  return std::uint32_t{rgba[0]} | (std::uint32_t{rgba[1]} << 8) | (std::uint32_t{rgba[2]} << 16) |
         (std::uint32_t{rgba[3]} << 24);
}

/// The id-count atlas: a framebuffer (RGBA8 + depth-stencil) of at least
/// 1024 px per edge (less only where the driver's limit is lower), grown to
/// the largest crop, and its readback buffers. Its GL objects live in the
/// renderer's context, which must be current for every call.
class IdAtlas {
 public:
  /// Renderer::countIds() (see renderer.hpp) with the renderer's meshes and id
  /// program; `max_size` is GL_MAX_RENDERBUFFER_SIZE (px). Throws
  /// std::invalid_argument for an invalid camera, item or coverage_draw.
  std::vector<IdCount> countIds(const DrawList& items, const std::vector<IdCountView>& views, GpuMeshCache& meshes,
                                const IdProgram& program, int max_size);
  /// Deletes the framebuffer.
  void release() { releaseFramebuffer(fb_); }

 private:
  // A view's tile in the atlas (bottom-left corner, GL rows from the bottom).
  struct Tile {
    std::size_t view{0};
    PixelRect crop;
    int x{0};
    int y{0};
  };

  void ensureSize(int width, int height, int max_size);
  void drawAndCount(const DrawList& items, const std::vector<IdCountView>& views, const std::vector<Tile>& batch,
                    int used_width, int used_height, GpuMeshCache& meshes, const IdProgram& program,
                    std::vector<IdCount>& counts);

  Framebuffer fb_;
  std::vector<std::uint8_t> readback_;          // RGBA8, bottom row first; reused between batches
  std::vector<std::uint8_t> stencil_readback_;  // coverage marks, bottom row first
};

}  // namespace tandem::twin
