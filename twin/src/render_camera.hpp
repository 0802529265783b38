#pragma once
// Camera maths of the renderer, in double on the CPU (float only at upload):
// GL view and projection matrices, camera validation, the crop of a view and
// the conservative bounds tests that let countIds() skip or cull a draw.
// No GL type appears here. Private to the twin library.
#include <tandem/twin/renderer.hpp>

#include <Eigen/Geometry>

namespace tandem::twin {

/// GL eye from world: the inverse of X_W_camera, then camera axes (x forward,
/// y left, z up) to GL eye axes (x right, y up, looking down −z).
[[nodiscard]] Eigen::Matrix4d glViewMatrix(const Pose& X_W_camera);

/// Standard OpenGL perspective of `c` (right-handed eye, NDC z in [−1, 1]).
[[nodiscard]] Eigen::Matrix4d glProjection(const Camera& c);

/// Throws std::invalid_argument ("Renderer: invalid camera: ...") unless the
/// size is in [1, max_size] px per edge, 0 < vertical_fov < π, 0 < near_plane
/// < far_plane < ∞ and X_W_camera is finite.
void validateCamera(const Camera& c, int max_size);

/// Clip-space transform that maps the crop's part of `c`'s image onto a whole
/// viewport, keeping the full image's pixel centres.
[[nodiscard]] Eigen::Matrix4d cropMatrix(const Camera& c, const PixelRect& crop);

/// `r` clipped to `c`'s image (possibly empty).
[[nodiscard]] PixelRect clipToImage(const PixelRect& r, const Camera& c);

/// Whether `box` (item frame, m) at X_W_item lies wholly beyond `c`'s near
/// plane, so back-face culling of a closed mesh in it changes no count.
[[nodiscard]] bool outsideViewer(const Eigen::AlignedBox3d& box, const Pose& X_W_item, const Camera& c);

/// False only when `box` (item frame, m) at X_W_item surely covers no pixel
/// centre of `crop` in `c`'s image.
[[nodiscard]] bool mayCover(const Eigen::AlignedBox3d& box, const Pose& X_W_item, const Camera& c,
                            const PixelRect& crop);

}  // namespace tandem::twin
