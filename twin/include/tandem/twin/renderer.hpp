#pragma once
// Headless OpenGL rendering through EGL (Mesa's surfaceless platform on the
// CPU; a GPU where present). No EGL or GL type appears here.
#include <tandem/twin/draw_list.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tandem::twin {

/// A pinhole camera. Its frame follows the eye convention: x forward (the
/// viewing direction), y left, z up.
struct Camera {
  Pose X_W_camera{Pose::Identity()};
  double vertical_fov{1.0471975511965976};  ///< rad (60°)
  int width{640};                           ///< px
  int height{480};                          ///< px
  double near_plane{0.02};                  ///< m
  double far_plane{30.0};                   ///< m
};

struct ColorImage {
  int width{0};
  int height{0};
  std::vector<std::uint8_t> rgb;  ///< row-major, top row first, 3 bytes per pixel
};

struct IdImage {
  int width{0};
  int height{0};
  std::vector<std::uint32_t> ids;  ///< row-major, top row first; 0 = background
};

/// A rectangle of a camera's image in pixels: columns [x, x + width) and rows
/// [y, y + height), row 0 at the top (as in IdImage).
struct PixelRect {
  int x{0};
  int y{0};
  int width{0};
  int height{0};
  [[nodiscard]] bool empty() const { return width <= 0 || height <= 0; }
};

/// One thing to draw in an id-count view: an entry of the DrawList passed to
/// Renderer::countIds, at a pose of its own.
struct IdDraw {
  std::size_t item{0};              ///< index into the DrawList
  Pose X_W_item{Pose::Identity()};  ///< where to draw it (replaces the list's pose)
};

/// One view of Renderer::countIds: `draws` seen through `camera`, rasterised
/// only over `crop` of its image (clipped to the image), counting the pixels
/// whose nearest item has the id `counted_id`, and, when coverage_draw names
/// one of the draws, the pixels that draw covers by itself (as if nothing
/// else were drawn).
struct IdCountView {
  Camera camera;
  PixelRect crop;
  std::vector<IdDraw> draws;
  std::uint32_t counted_id{0};
  int coverage_draw{-1};  ///< index into draws, or −1 for none
};

/// The counts of one IdCountView.
struct IdCount {
  std::int64_t id_pixels{0};        ///< pixels whose nearest item has counted_id
  std::int64_t coverage_pixels{0};  ///< pixels the coverage draw covers alone; 0 without one
};

/// Owns an EGL context. Not thread safe; make one per thread.
class Renderer {
 public:
  /// Throws std::runtime_error when no EGL display or context can be made,
  /// naming the EGL error.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Shaded colour image (headlight plus a fixed key light).
  [[nodiscard]] ColorImage renderColor(const DrawList& items, const Camera& camera);
  /// Object-id buffer: each pixel holds the id of the nearest item.
  [[nodiscard]] IdImage renderIds(const DrawList& items, const Camera& camera);

  /// Counts, for each view, the pixels of its crop whose nearest item has its
  /// counted_id (and the coverage draw's pixels): the counts renderIds() of
  /// the full image with the same items and poses gives inside the crop (the
  /// same pixel centres; a cropped projection, so results may differ only
  /// where float rounding moves a triangle edge across a pixel centre). Many
  /// views go into tiles of one framebuffer with one readback; draws whose
  /// bounds miss the crop are skipped; the coverage comes from a stencil mark
  /// in the same pass, not from a second render. An empty crop counts 0.
  /// Throws std::invalid_argument for an invalid camera, an item index outside
  /// `items` or a coverage_draw outside the view's draws.
  [[nodiscard]] std::vector<IdCount> countIds(const DrawList& items, const std::vector<IdCountView>& views);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A camera looking from `eye` at `target`, z up.
[[nodiscard]] Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int width = 640,
                            int height = 480);

/// Writes an 8-bit RGB PNG. Throws std::runtime_error naming the path when the
/// file cannot be written; never leaves a partial file at `path`.
void writePng(const std::string& path, const ColorImage& image);

/// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws on failure.
[[nodiscard]] ColorImage readPng(const std::string& path);

}  // namespace tandem::twin
