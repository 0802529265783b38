#pragma once
// Joint-space motion planning with OMPL's RRTConnect, validated by a
// StateValidity callback (e.g. a CollisionChecker with an attached object),
// followed by seeded shortcutting. OMPL types stay in the implementation.
//
// Determinism: a plan is a pure function of (validity, limits, start, goal,
// options). OMPL 1.5 seeds its RNGs from one process-global seed, so the
// planner never uses them: see motion_planner.cpp for how.
#include <tandem/planner/motion/joint_path.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tandem::planner {

struct MotionPlanOptions {
  /// rad (or m): the largest change of any joint between two states checked
  /// on a motion (an L∞ step). Every edge of the tree, every shortcut and the
  /// returned path are valid at this resolution.
  double resolution{0.01};
  /// rad: RRTConnect's extension range in the joint space's Euclidean metric.
  double range{1.0};
  /// Tree-growing iterations before giving up (OMPL's termination condition
  /// counts them, not the wall clock, so the outcome never depends on load).
  int max_iterations{4000};
  /// Random shortcuts tried after the greedy vertex reduction.
  int shortcut_attempts{20};
  std::uint64_t seed{0};  ///< seeds the sampler and the shortcutting (std::mt19937_64)
  /// Optional: names what makes q invalid (e.g. the colliding bodies), for
  /// the failure reason. May be empty.
  std::function<std::string(const Eigen::VectorXd& q)> explain;
};

enum class MotionPlanStatus {
  success,
  invalid_start,  ///< the start is out of limits or in collision
  invalid_goal,   ///< the goal is out of limits or in collision
  no_path,        ///< RRTConnect used its iterations without connecting the trees
  invalid_input,  ///< sizes differ or a limit is not finite
};

/// Stable lowercase name ("success", "invalid_start", ...).
[[nodiscard]] const char* toString(MotionPlanStatus status);

struct MotionPlanResult {
  MotionPlanStatus status{MotionPlanStatus::no_path};
  std::vector<Eigen::VectorXd> path;  ///< start … goal (both included) when success, else empty
  std::string reason;                 ///< why there is no path; empty on success
  int iterations{0};                  ///< RRTConnect iterations used
  std::size_t raw_waypoints{0};       ///< waypoints of RRTConnect's path before simplification
  std::size_t states_checked{0};      ///< calls of the validity callback

  [[nodiscard]] bool solved() const { return status == MotionPlanStatus::success; }
};

/// A path from `start` to `goal` in the box [lower, upper] (all dim n),
/// every consecutive pair a straight line valid at options.resolution.
/// A straight line start→goal that is valid is returned as is (two waypoints)
/// without growing a tree. Failing is a normal outcome (status + reason);
/// nothing throws for a bad query, sizes included.
[[nodiscard]] MotionPlanResult planMotion(const StateValidity& valid, const Eigen::VectorXd& lower,
                                          const Eigen::VectorXd& upper, const Eigen::VectorXd& start,
                                          const Eigen::VectorXd& goal, const MotionPlanOptions& options = {});

/// Shortens a valid path in place: greedy vertex reduction (from each
/// waypoint, the farthest one a valid straight line reaches), then
/// `attempts` seeded random shortcuts between points on two segments. The
/// ends stay; every new segment is valid at `resolution`. Returns the number
/// of validity calls.
std::size_t shortcutPath(const StateValidity& valid, std::vector<Eigen::VectorXd>& path, double resolution,
                         int attempts, std::uint64_t seed);

}  // namespace tandem::planner
