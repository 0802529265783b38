#pragma once
// Geometry on a support's top shared by the tasks that put an object down
// (make_accessible, place): the point-in-polygon test with an edge margin
// and the grid of candidate places. Private to the planner.
#include <tandem/twin/world.hpp>

#include <Eigen/Geometry>

#include <vector>

namespace tandem::planner::detail {

/// True when p (world xy, m) lies inside the convex counter-clockwise
/// polygon at least `margin` (m) from every edge.
inline bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p, double margin) {
  if (poly.size() < 3) return false;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d e = (poly[(k + 1) % poly.size()] - poly[k]).normalized();
    const Eigen::Vector2d d = p - poly[k];
    if (e.x() * d.y() - e.y() * d.x() < margin) return false;  // signed distance to the edge's left
  }
  return true;
}

/// The grid points (world xy, m) over the top's bounding box, `step` apart
/// and offset by half a step from its corner, in x-major order; the caller
/// filters them (insidePolygon and its own tests).
inline std::vector<Eigen::Vector2d> gridOverTop(const twin::SupportTop& top, double step) {
  Eigen::AlignedBox2d box;
  for (const auto& v : top.polygon) box.extend(v);
  std::vector<Eigen::Vector2d> points;
  if (box.isEmpty()) return points;
  for (double x = box.min().x() + 0.5 * step; x < box.max().x(); x += step) {
    for (double y = box.min().y() + 0.5 * step; y < box.max().y(); y += step) points.emplace_back(x, y);
  }
  return points;
}

}  // namespace tandem::planner::detail
