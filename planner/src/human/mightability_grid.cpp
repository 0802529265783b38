#include <tandem/planner/human/mightability_map.hpp>

#include "body_boxes.hpp"

#include <tandem/twin/human_body.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tandem::planner {

std::array<int, 3> GridSpec::ijk(std::size_t cell) const {
  const auto nx = static_cast<std::size_t>(size[0]);
  const auto ny = static_cast<std::size_t>(size[1]);
  return {static_cast<int>(cell % nx), static_cast<int>((cell / nx) % ny), static_cast<int>(cell / (nx * ny))};
}

Eigen::Vector3d GridSpec::centre(std::size_t cell) const {
  const std::array<int, 3> c = ijk(cell);
  return origin + resolution * Eigen::Vector3d(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
}

std::optional<std::size_t> GridSpec::cellAt(const Eigen::Vector3d& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double u = (p[a] - origin[a]) / resolution;
    if (!(u >= 0.0) || u >= size[a]) return std::nullopt;
    c[a] = static_cast<int>(std::floor(u));
  }
  return index(c[0], c[1], c[2]);
}

Eigen::AlignedBox3d sceneBounds(const twin::World& world, double margin) {
  Eigen::AlignedBox3d box;
  for (const detail::BodyBox& b : detail::bodyBoxes(world)) {
    if (b.name == "floor") continue;
    box.extend(b.lo);
    box.extend(b.hi);
  }
  for (const twin::HumanSpec& h : world.scene().humans) {
    twin::HumanSpec standing = h;
    standing.pose = world.humanPose(h.name);
    standing.posture = twin::Posture::standing;
    box.extend(twin::humanFrames(standing).X_W_eye.translation());
  }
  if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero());
  box.min() -= Eigen::Vector3d::Constant(margin);
  box.max() += Eigen::Vector3d::Constant(margin);
  box.min().z() = std::max(0.0, box.min().z());
  return box;
}

GridSpec gridOver(const Eigen::AlignedBox3d& box, double resolution) {
  if (!(resolution > 0.0)) throw std::invalid_argument("Mightability grid: resolution must be > 0 m");
  if (box.isEmpty()) throw std::invalid_argument("Mightability grid: the bounds are empty");
  GridSpec g;
  g.origin = box.min();
  g.resolution = resolution;
  for (int a = 0; a < 3; ++a) {
    g.size[a] = std::max(1, static_cast<int>(std::ceil(box.sizes()[a] / resolution - 1e-9)));
  }
  return g;
}

GridSpec gridWithSize(const Eigen::AlignedBox3d& box, const std::array<int, 3>& size) {
  if (box.isEmpty()) throw std::invalid_argument("Mightability grid: the bounds are empty");
  GridSpec g;
  g.resolution = 0.0;
  for (int a = 0; a < 3; ++a) {
    if (size[a] < 1) throw std::invalid_argument("Mightability grid: size must be >= 1 cell per axis");
    g.resolution = std::max(g.resolution, box.sizes()[a] / size[a]);
  }
  if (!(g.resolution > 0.0)) throw std::invalid_argument("Mightability grid: the bounds have no extent");
  g.size = size;
  g.origin = box.min();  // the cells overhang the box's max side, never below its floor
  return g;
}

}  // namespace tandem::planner
