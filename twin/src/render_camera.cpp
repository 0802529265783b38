#include "render_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tandem::twin {

// GL eye frame from the camera frame: camera x forward, y left, z up; GL eye
// looks down -z with x right and y up. So x_gl = -y_cam, y_gl = z_cam,
// z_gl = -x_cam.
Eigen::Matrix4d glViewMatrix(const Pose& X_W_camera) {
  Eigen::Matrix4d R_gl_cam = Eigen::Matrix4d::Zero();
  R_gl_cam(0, 1) = -1.0;
  R_gl_cam(1, 2) = 1.0;
  R_gl_cam(2, 0) = -1.0;
  R_gl_cam(3, 3) = 1.0;
  return R_gl_cam * X_W_camera.inverse(Eigen::Isometry).matrix();
}

Eigen::Matrix4d glProjection(const Camera& c) {
  const double f = 1.0 / std::tan(0.5 * c.vertical_fov);
  const double aspect = static_cast<double>(c.width) / c.height;
  const double n = c.near_plane, fa = c.far_plane;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = f / aspect;
  P(1, 1) = f;
  P(2, 2) = (fa + n) / (n - fa);
  P(2, 3) = 2.0 * fa * n / (n - fa);
  P(3, 2) = -1.0;
  return P;
}

void validateCamera(const Camera& c, int max_size) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("Renderer: invalid camera: " + what); };
  if (c.width <= 0 || c.height <= 0 || c.width > max_size || c.height > max_size) {
    fail("size " + std::to_string(c.width) + "x" + std::to_string(c.height) + " px must be in [1, " +
         std::to_string(max_size) + "]");
  }
  if (!(c.vertical_fov > 0.0 && c.vertical_fov < std::numbers::pi)) {
    fail("vertical_fov " + std::to_string(c.vertical_fov) + " rad must be in (0, pi)");
  }
  if (!(c.near_plane > 0.0 && c.far_plane > c.near_plane && std::isfinite(c.far_plane))) {
    fail("need 0 < near_plane < far_plane, got " + std::to_string(c.near_plane) + ", " + std::to_string(c.far_plane) +
         " m");
  }
  if (!c.X_W_camera.matrix().allFinite()) fail("X_W_camera is not finite");
}

// x_ndc' = (x_ndc - c) / s per axis, where [c - s, c + s] is the crop's NDC
// range. Applied to clip coordinates (w unchanged), it keeps the perspective
// divide and so the pixel centres of the full image.
Eigen::Matrix4d cropMatrix(const Camera& c, const PixelRect& crop) {
  const double W = c.width, H = c.height;
  const double sx = crop.width / W;
  const double cx = -1.0 + (2.0 * crop.x + crop.width) / W;
  // GL rows count from the bottom: the crop's rows [y, y + h) from the top
  // are [H - y - h, H - y) from the bottom.
  const double bottom = H - crop.y - crop.height;
  const double sy = crop.height / H;
  const double cy = -1.0 + (2.0 * bottom + crop.height) / H;
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M(0, 0) = 1.0 / sx;
  M(0, 3) = -cx / sx;
  M(1, 1) = 1.0 / sy;
  M(1, 3) = -cy / sy;
  return M;
}

PixelRect clipToImage(const PixelRect& r, const Camera& c) {
  const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
  const int x1 = std::min(r.x + r.width, c.width), y1 = std::min(r.y + r.height, c.height);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

// Why culling is then safe for a closed, consistently wound mesh: with the
// box wholly beyond the near plane the eye is outside the mesh and nothing is
// clipped open, so every ray meets a front face first and the front faces
// cover the mesh's whole projection.
bool outsideViewer(const Eigen::AlignedBox3d& box, const Pose& X_W_item, const Camera& c) {
  const Pose X_camera_item = c.X_W_camera.inverse(Eigen::Isometry) * X_W_item;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = X_camera_item * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    if (!(p.x() > c.near_plane)) return false;
  }
  return true;
}

// Surely covers nothing: wholly before the near or beyond the far plane, or,
// when wholly in front of the camera, projecting beside the crop.
bool mayCover(const Eigen::AlignedBox3d& box, const Pose& X_W_item, const Camera& c, const PixelRect& crop) {
  if (box.isEmpty()) return false;
  const Pose X_camera_item = c.X_W_camera.inverse(Eigen::Isometry) * X_W_item;
  const double f = 0.5 * c.height / std::tan(0.5 * c.vertical_fov);
  double depth_min = INFINITY, depth_max = -INFINITY;
  double u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = X_camera_item * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    depth_min = std::min(depth_min, p.x());
    depth_max = std::max(depth_max, p.x());
    if (p.x() > 0.0) {
      const double u = 0.5 * c.width - f * p.y() / p.x();
      const double v = 0.5 * c.height - f * p.z() / p.x();
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
  }
  if (depth_max < c.near_plane || depth_min > c.far_plane) return false;
  if (depth_min < c.near_plane) return true;  // straddles the near plane: no safe bound
  // Pixel centres at column + 0.5; one pixel of slack for float rounding.
  return u_max >= crop.x - 1.0 && u_min <= crop.x + crop.width + 1.0 && v_max >= crop.y - 1.0 &&
         v_min <= crop.y + crop.height + 1.0;
}

Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int width, int height) {
  const Eigen::Vector3d forward = target - eye;
  if (!(forward.norm() > 0.0) || !forward.allFinite()) {
    throw std::invalid_argument("lookAt: eye and target must be distinct finite points");
  }
  const Eigen::Vector3d x = forward.normalized();
  Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);  // left
  if (y.norm() < 1e-9) {
    y = Eigen::Vector3d::UnitY();  // looking straight up or down: any left is valid
  }
  y.normalize();
  const Eigen::Vector3d z = x.cross(y);
  Camera camera;
  camera.X_W_camera.linear().col(0) = x;
  camera.X_W_camera.linear().col(1) = y;
  camera.X_W_camera.linear().col(2) = z;
  camera.X_W_camera.translation() = eye;
  camera.width = width;
  camera.height = height;
  return camera;
}

}  // namespace tandem::twin
