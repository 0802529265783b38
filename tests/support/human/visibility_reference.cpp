// The ray-cast reference for the rendered visibility scores; see
// visibility_reference.hpp. Deliberately simple: no acceleration beyond one
// box test per item and ray.
#include <tandem_test/visibility_reference.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace tandem_test {

namespace twin = tandem::twin;
using tandem::planner::VisibilityScore;
using tandem::planner::VisibilityTarget;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One item in world coordinates: its triangles' corners and their box.
struct WorldMesh {
  std::vector<Eigen::Vector3d> corners;  // 3 per triangle
  Eigen::AlignedBox3d box;
  bool is_object{false};
};

WorldMesh toWorld(const twin::TriangleMesh& mesh, const twin::Pose& X_W, bool is_object) {
  WorldMesh w;
  w.is_object = is_object;
  w.corners.reserve(mesh.triangles.size() * 3);
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = X_W * mesh.vertices.at(static_cast<std::size_t>(t[k]));
      w.corners.push_back(p);
      w.box.extend(p);
    }
  }
  return w;
}

// Ray parameter range [t0, t1] inside the box, or false (slab method).
bool rayBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Eigen::AlignedBox3d& box, double t_max) {
  double t0 = 0.0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-300) {
      if (origin[a] < box.min()[a] || origin[a] > box.max()[a]) return false;
      continue;
    }
    double n = (box.min()[a] - origin[a]) / dir[a];
    double f = (box.max()[a] - origin[a]) / dir[a];
    if (n > f) std::swap(n, f);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
    if (t0 > t1) return false;
  }
  return true;
}

// Möller–Trumbore (1997): the ray parameter of the hit, or +inf. Two-sided,
// as the renderer draws without face culling.
double rayTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = dir.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-18) return kInf;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return kInf;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = dir.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return kInf;
  return e2.dot(q) * inv;
}

}  // namespace

VisibilityScore rayCastVisibility(const twin::DrawList& scene, const VisibilityTarget& object,
                                  const twin::Pose& X_W_object, const twin::Camera& eye) {
  if (!object.mesh || object.mesh->empty()) {
    throw std::invalid_argument("rayCastVisibility: the target object has no mesh");
  }
  if (object.draw_id == 0) throw std::invalid_argument("rayCastVisibility: the target's draw_id must be non-zero");
  std::vector<WorldMesh> meshes;
  meshes.reserve(scene.size() + 1);
  for (const twin::DrawItem& item : scene) {
    if (item.id == object.draw_id || !item.mesh || item.mesh->empty()) continue;
    meshes.push_back(toWorld(*item.mesh, item.X_W_item, false));
  }
  meshes.push_back(toWorld(*object.mesh, X_W_object, true));

  // A ray through pixel centre (column i, row r from the top) in the camera
  // frame (x forward, y left, z up) is (1, −(i + ½ − W/2)/f, −(r + ½ − H/2)/f)
  // with f = (H/2)/tan(fov/2) px; with this unnormalised direction the ray
  // parameter is the depth along the viewing axis, which is what the depth
  // buffer's near and far planes clip.
  const double f = 0.5 * eye.height / std::tan(0.5 * eye.vertical_fov);
  const Eigen::Vector3d origin = eye.X_W_camera.translation();
  const Eigen::Matrix3d R = eye.X_W_camera.linear();
  VisibilityScore s;
  s.fov_pixels = static_cast<std::int64_t>(eye.width) * eye.height;
  for (int r = 0; r < eye.height; ++r) {
    for (int i = 0; i < eye.width; ++i) {
      const Eigen::Vector3d dir =
          R * Eigen::Vector3d(1.0, -(i + 0.5 - 0.5 * eye.width) / f, -(r + 0.5 - 0.5 * eye.height) / f);
      double nearest_scene = kInf, nearest_object = kInf;
      for (const WorldMesh& m : meshes) {
        const double best = m.is_object ? nearest_object : nearest_scene;
        if (!rayBox(origin, dir, m.box, std::min(best, eye.far_plane))) continue;
        double t_best = best;
        for (std::size_t k = 0; k < m.corners.size(); k += 3) {
          const double t = rayTriangle(origin, dir, m.corners[k], m.corners[k + 1], m.corners[k + 2]);
          if (t >= eye.near_plane && t <= eye.far_plane && t < t_best) t_best = t;
        }
        (m.is_object ? nearest_object : nearest_scene) = t_best;
      }
      if (nearest_object < kInf) {
        ++s.alone_pixels;
        if (nearest_object < nearest_scene) ++s.object_pixels;
      }
    }
  }
  s.score = static_cast<double>(s.object_pixels) / static_cast<double>(s.fov_pixels);
  s.visible_fraction =
      s.alone_pixels > 0 ? static_cast<double>(s.object_pixels) / static_cast<double>(s.alone_pixels) : 0.0;
  return s;
}

}  // namespace tandem_test
