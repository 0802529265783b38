// Rendered visibility scores; see visibility_score.hpp.
#include <tandem/planner/human/visibility_score.hpp>

#include <tandem/twin/human_body.hpp>
#include <tandem/twin/world.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace tandem::planner {

namespace {

Eigen::AlignedBox3d worldBounds(const twin::DrawItem& item) {
  Eigen::AlignedBox3d world;
  if (!item.mesh || item.mesh->empty()) return world;  // empty: never drawn
  const Eigen::AlignedBox3d local = item.mesh->bounds();
  for (int k = 0; k < 8; ++k) {
    world.extend(item.X_W_item * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  }
  return world;
}

// Least and greatest depth (m, along the camera's x) of the box's corners.
std::pair<double, double> depthRange(const Eigen::AlignedBox3d& box, const twin::Pose& X_camera_box) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k = 0; k < 8; ++k) {
    const double d = (X_camera_box * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k))).x();
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

void checkTarget(const VisibilityTarget& object) {
  if (!object.mesh || object.mesh->empty()) {
    throw std::invalid_argument("VisibilityScorer: the target object has no mesh");
  }
  if (object.draw_id == 0) {
    throw std::invalid_argument("VisibilityScorer: the target's draw_id must be non-zero (0 is the background)");
  }
}

}  // namespace

twin::Camera eyeCamera(const twin::HumanSpec& human, const VisibilityParams& params) {
  twin::Camera camera;
  camera.X_W_camera = twin::humanFrames(human).X_W_eye;
  camera.width = params.width;
  camera.height = params.height;
  camera.vertical_fov = params.vertical_fov;
  camera.near_plane = params.near_plane;
  camera.far_plane = params.far_plane;
  return camera;
}

VisibilityTarget visibilityTarget(const twin::Scene& scene, const std::string& object) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == object) return {scene.objects[i].mesh, twin::objectDrawId(i)};
  }
  throw std::invalid_argument("no object named '" + object + "' in the scene");
}

twin::PixelRect screenRect(const Eigen::AlignedBox3d& box, const twin::Pose& X_W_object, const twin::Camera& camera) {
  const twin::PixelRect whole{0, 0, camera.width, camera.height};
  if (box.isEmpty()) return {};
  const twin::Pose X_camera_object = camera.X_W_camera.inverse(Eigen::Isometry) * X_W_object;
  const auto [near_depth, far_depth] = depthRange(box, X_camera_object);
  if (far_depth < camera.near_plane || near_depth > camera.far_plane) return {};
  if (near_depth < camera.near_plane) return whole;  // no finite projection of every corner
  // Pinhole with square pixels: f px = (H / 2) / tan(fov_v / 2); column
  // u = W/2 − f·y/x, row v = H/2 − f·z/x (camera x forward, y left, z up).
  const double f = 0.5 * camera.height / std::tan(0.5 * camera.vertical_fov);
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = X_camera_object * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    const double u = 0.5 * camera.width - f * p.y() / p.x();
    const double v = 0.5 * camera.height - f * p.z() / p.x();
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  // The box's projection's hull holds the mesh's; one pixel of slack each
  // side for float rounding. Clamp before converting to int (far off-screen
  // corners can be huge).
  const double W = camera.width, H = camera.height;
  const int x0 = static_cast<int>(std::floor(std::clamp(u0, -1.0, W + 1.0))) - 1;
  const int x1 = static_cast<int>(std::ceil(std::clamp(u1, -1.0, W + 1.0))) + 1;
  const int y0 = static_cast<int>(std::floor(std::clamp(v0, -1.0, H + 1.0))) - 1;
  const int y1 = static_cast<int>(std::ceil(std::clamp(v1, -1.0, H + 1.0))) + 1;
  const int cx0 = std::max(x0, 0), cy0 = std::max(y0, 0);
  const int cx1 = std::min(x1, camera.width), cy1 = std::min(y1, camera.height);
  if (cx1 <= cx0 || cy1 <= cy0) return {};
  return {cx0, cy0, cx1 - cx0, cy1 - cy0};
}

VisibilityScorer::VisibilityScorer(twin::DrawList scene) : renderer_(std::make_unique<twin::Renderer>()) {
  setScene(std::move(scene));
}
VisibilityScorer::~VisibilityScorer() = default;
VisibilityScorer::VisibilityScorer(VisibilityScorer&&) noexcept = default;
VisibilityScorer& VisibilityScorer::operator=(VisibilityScorer&&) noexcept = default;

void VisibilityScorer::setScene(twin::DrawList scene) {
  scene_ = std::move(scene);
  world_bounds_.clear();
  world_bounds_.reserve(scene_.size());
  for (const twin::DrawItem& item : scene_) world_bounds_.push_back(worldBounds(item));
}

std::vector<VisibilityScore> VisibilityScorer::score(const VisibilityTarget& object,
                                                     const std::vector<twin::Pose>& X_W_object,
                                                     const twin::Camera& eye) {
  checkTarget(object);
  // The scene plus the object as the last item; the renderer's views index it.
  twin::DrawList items = scene_;
  twin::DrawItem target;
  target.mesh = object.mesh;
  target.id = object.draw_id;
  target.name = "visibility target";
  items.push_back(std::move(target));
  const std::size_t object_index = items.size() - 1;

  const Eigen::AlignedBox3d object_box = object.mesh->bounds();
  const twin::Pose X_camera_W = eye.X_W_camera.inverse(Eigen::Isometry);
  std::vector<twin::IdCountView> views;
  views.reserve(X_W_object.size());
  for (const twin::Pose& X : X_W_object) {
    const twin::PixelRect crop = screenRect(object_box, X, eye);
    twin::IdCountView with_scene{eye, crop, {}, object.draw_id};
    if (!crop.empty()) {
      const double object_far = depthRange(object_box, X_camera_W * X).second;
      for (std::size_t i = 0; i < scene_.size(); ++i) {
        if (scene_[i].id == object.draw_id || world_bounds_[i].isEmpty()) continue;
        // Wholly behind the object's farthest point: it can hide none of it.
        if (depthRange(world_bounds_[i], X_camera_W).first > object_far) continue;
        with_scene.draws.push_back({i, scene_[i].X_W_item});
      }
      // The object alone: its coverage, marked in the same pass.
      with_scene.coverage_draw = static_cast<int>(with_scene.draws.size());
      with_scene.draws.push_back({object_index, X});
    }
    views.push_back(std::move(with_scene));
  }
  const std::vector<twin::IdCount> counts = renderer_->countIds(items, views);

  const std::int64_t fov = static_cast<std::int64_t>(eye.width) * eye.height;
  std::vector<VisibilityScore> scores(X_W_object.size());
  for (std::size_t c = 0; c < scores.size(); ++c) {
    VisibilityScore& s = scores[c];
    s.object_pixels = counts[c].id_pixels;
    s.alone_pixels = counts[c].coverage_pixels;
    s.fov_pixels = fov;
    s.score = static_cast<double>(s.object_pixels) / static_cast<double>(fov);
    s.visible_fraction =
        s.alone_pixels > 0 ? static_cast<double>(s.object_pixels) / static_cast<double>(s.alone_pixels) : 0.0;
  }
  return scores;
}

VisibilityScore VisibilityScorer::score(const VisibilityTarget& object, const twin::Pose& X_W_object,
                                        const twin::Camera& eye) {
  return score(object, std::vector<twin::Pose>{X_W_object}, eye).front();
}

}  // namespace tandem::planner
