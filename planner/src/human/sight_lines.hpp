#pragma once
// Line-of-sight tests for Mightability maps: World::castRay behind a
// conservative prefilter. Private to the planner.
#include <tandem/planner/human/mightability_map.hpp>

#include <Eigen/Core>

#include <set>
#include <string>
#include <vector>

namespace tandem::planner::detail {

/// A convex solid as half-spaces n·x ≤ d, rows (n, d), world frame.
struct Polytope {
  std::vector<Eigen::Vector4d> planes;
  [[nodiscard]] bool contains(const Eigen::Vector3d& p) const;
};

/// One body that may block a view: a box that holds it (bodyBoxes()); for
/// the floor, supports and objects whose shape is convex, also its hull
/// shrunk by the options' solid_shrink (`solid`: a segment through it is
/// certainly blocked) and grown by the same plus the collision margin
/// (`outer`: a segment that misses it cannot hit the body).
struct Occluder {
  std::string name;
  Eigen::Vector3d lo{Eigen::Vector3d::Zero()};
  Eigen::Vector3d hi{Eigen::Vector3d::Zero()};
  std::vector<Polytope> solids;
  std::vector<Polytope> outer;  ///< empty: the box is the only outer bound
  bool is_support{false};
};

/// True when the segment from + t·(to − from), t ∈ [0, t_max], meets the box.
[[nodiscard]] bool segmentHitsBox(const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double t_max,
                                  const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

class SightLines {
 public:
  /// Bodies in `ignore` never block. Reads the world's current boxes.
  SightLines(const twin::World& world, std::set<std::string> ignore, double solid_shrink);

  /// Re-reads every body's box (after objects moved); the solids are static.
  void refresh(const twin::World& world);

  /// True when nothing blocks the segment eye → centre of the cell of half
  /// edge `half` before it enters that cell, as World::castRay decides it.
  [[nodiscard]] bool clear(const twin::World& world, const Eigen::Vector3d& eye, const Eigen::Vector3d& centre,
                           double half, MightabilityStats& stats) const;

  /// The solids of the supports (for cells wholly inside one).
  [[nodiscard]] std::vector<const Occluder*> supports() const;
  [[nodiscard]] const std::set<std::string>& ignore() const { return ignore_; }

 private:
  std::set<std::string> ignore_;
  double shrink_;
  std::vector<Occluder> occluders_;
  /// Object-frame hull faces (normal, offset) of each object, by scene index.
  std::vector<std::vector<Eigen::Vector4d>> object_hulls_;
  /// Support-frame hull faces of each support's tessellated shape, by scene index.
  std::vector<std::vector<Eigen::Vector4d>> support_hulls_;
  /// clear()'s working memory (the outcome never depends on it): the
  /// occluder that blocked the last segment, tested first, and the indices
  /// of the occluders whose boxes the current segment crosses.
  mutable std::size_t last_blocker_{0};
  mutable std::vector<std::size_t> hit_scratch_;
};

}  // namespace tandem::planner::detail
