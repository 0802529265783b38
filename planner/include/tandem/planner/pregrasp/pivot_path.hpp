#pragma once
// Motions that follow a sequence of tool poses exactly with the analytic IK
// of a Panda-class arm (panda_ik.hpp): the pre-grasp pivot of a handled
// object about the vertical through its pivot point (Chang & Pollard,
// ../shared/papers/chang-pollard-pregrasp-posture-optimization.txt, §III-B:
// a 1-DoF rotation about the axis normal to the support), and the short
// straight approach, retreat and lift segments around it. At every pose the
// redundancy parameter (joint 7) follows a schedule and the solution nearest
// the previous one is kept, so the arm stays on one IK branch; the joint-space
// chord between two poses is checked for jumps, tool deviation and collision.
#include <tandem/planner/kinematics/ik_sweep.hpp>
#include <tandem/planner/kinematics/panda_ik.hpp>
#include <tandem/planner/motion/joint_path.hpp>

#include <string>
#include <vector>

namespace tandem::planner {

/// X_base_object turned by `angle` (rad, counter-clockwise seen from above)
/// about the base-frame vertical through `pivot_base` (m, chain base frame).
/// The base z axis must be the world vertical (a level-mounted arm).
[[nodiscard]] twin::Pose rotatedAboutPivot(const twin::Pose& X_base_object, const Eigen::Vector3d& pivot_base,
                                           double angle);

struct PoseTrackOptions {
  double max_joint_step{0.15};    ///< rad: largest joint change between consecutive poses
  double max_deviation{0.002};    ///< m: tool origin at each chord's midpoint vs the interpolated pose
  double check_resolution{0.01};  ///< rad: collision checks along each chord (L∞ step)
  /// q7 spacing when the scheduled q7 has no solution (solveAnalyticFromSeed).
  SweepOptions sweep{};
};

enum class PoseTrackStatus {
  success,
  no_ik,       ///< a pose has no in-limit IK solution near the previous one
  joint_jump,  ///< consecutive solutions differ by more than max_joint_step
  deviation,   ///< the tool leaves the path between two poses
  collision,   ///< a state on a chord is invalid
};

/// Stable lowercase name ("success", "no_ik", ...).
[[nodiscard]] const char* toString(PoseTrackStatus status);

struct PoseTrackResult {
  PoseTrackStatus status{PoseTrackStatus::no_ik};
  /// One configuration per pose solved, in order (all of them on success).
  std::vector<Eigen::VectorXd> waypoints;
  std::string reason;  ///< empty on success: which pose failed and why

  [[nodiscard]] bool solved() const { return status == PoseTrackStatus::success; }
};

/// Follows X_base_tool[0 … n−1] (tool poses in the chain base frame): pose k
/// is solved with joint 7 at q7[k] (the solution nearest the previous
/// waypoint, or q_seed for k = 0); when that q7 has no solution or its
/// solution would jump, the solution nearest the previous waypoint over all
/// q7 (solveAnalyticNearest) is taken instead. Every waypoint's FK equals its pose to the IK's tolerance
/// (PandaIkOptions, 1e-6 m by default). Throws std::invalid_argument when the
/// vectors' sizes differ, are empty, or q_seed is not dim 7.
[[nodiscard]] PoseTrackResult trackToolPoses(const PandaIk& ik, const std::vector<twin::Pose>& X_base_tool,
                                             const std::vector<double>& q7, const Eigen::VectorXd& q_seed,
                                             const StateValidity& valid, const PoseTrackOptions& options = {});

/// The straight tool motion from X_from to X_to (chain base frame) sampled
/// every `step` m (and at most 0.05 rad), ends included, with q7 held at
/// q_seed's. The first waypoint is the IK of X_from nearest q_seed.
[[nodiscard]] PoseTrackResult trackStraightLine(const PandaIk& ik, const twin::Pose& X_from, const twin::Pose& X_to,
                                                const Eigen::VectorXd& q_seed, const StateValidity& valid,
                                                double step = 0.01, const PoseTrackOptions& options = {});

struct PivotPathOptions {
  double angle_step{M_PI / 180.0};  ///< rad between consecutive object angles
  PoseTrackOptions track{};
};

/// The pivot: the object at X_base_object0 (angle 0) turned from angle_from
/// to angle_to (rad) about the vertical through pivot_base, the tool holding
/// it at X_object_tool; joint 7 moves linearly from q7_from to q7_to. When
/// the tool leaves the arc between two IK points (deviation), the pivot is
/// planned again at half the angle step, up to three times.
struct PivotPath {
  PoseTrackResult track;
  std::vector<double> angles;  ///< rad, the object angle of each waypoint
};
[[nodiscard]] PivotPath planPivotPath(const PandaIk& ik, const twin::Pose& X_base_object0,
                                      const Eigen::Vector3d& pivot_base, const twin::Pose& X_object_tool,
                                      double angle_from, double angle_to, double q7_from, double q7_to,
                                      const Eigen::VectorXd& q_seed, const StateValidity& valid,
                                      const PivotPathOptions& options = {});

}  // namespace tandem::planner
