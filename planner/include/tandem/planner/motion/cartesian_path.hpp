#pragma once
// Straight-line Cartesian segments (approach, retreat, lift, place): the tool
// pose is interpolated from where the arm is to a goal (position linearly,
// orientation by slerp), each step solved by IK from the previous solution.
// Consecutive solutions must not jump (a branch switch), and the returned
// joint waypoints keep the tool on the line when the arm moves linearly in
// joint space between them (as twin::JointTrajectory is executed).
#include <tandem/planner/kinematics/kinematic_chain.hpp>
#include <tandem/planner/kinematics/numeric_ik.hpp>
#include <tandem/planner/motion/joint_path.hpp>

#include <string>
#include <vector>

namespace tandem::planner {

struct CartesianPathOptions {
  double position_step{0.01};          ///< m between consecutive IK targets
  double rotation_step{0.05};          ///< rad between consecutive IK targets
  double max_joint_step{0.2};          ///< rad (or m): largest joint change between consecutive IK solutions
  double position_tolerance{0.002};    ///< m: tool origin to the line, anywhere on the returned path
  double orientation_tolerance{0.02};  ///< rad: tool orientation to the interpolated one
  double check_resolution{0.01};       ///< rad: collision checks along each joint-space segment (L∞ step)
  /// IK per step; the path always uses no restarts and no wall-clock budget
  /// (the solution must stay on the branch of the previous one, and be a
  /// function of the inputs).
  IkOptions ik;
};

enum class CartesianStatus {
  success,
  ik_failed,   ///< a step's pose has no IK solution near the previous one
  joint_jump,  ///< a step moved some joint more than max_joint_step
  deviation,   ///< between two IK steps the tool left the line by more than the tolerance
  collision,   ///< a state on the path is invalid
};

/// Stable lowercase name ("success", "ik_failed", ...).
[[nodiscard]] const char* toString(CartesianStatus status);

struct CartesianPathResult {
  CartesianStatus status{CartesianStatus::ik_failed};
  /// q_start … q_end when success (at least two), else the valid prefix.
  std::vector<Eigen::VectorXd> waypoints;
  double fraction{0.0};  ///< of the line achieved, in [0, 1]
  std::string reason;    ///< empty on success

  [[nodiscard]] bool solved() const { return status == CartesianStatus::success; }
};

/// The straight tool motion from chain.toolPose(q_start) to X_base_tool_goal
/// (both in the chain's base frame), checked with `valid` at
/// options.check_resolution. Throws std::invalid_argument when q_start is
/// not dim dof or a step option is not positive.
[[nodiscard]] CartesianPathResult planCartesianPath(const KinematicChain& chain, const StateValidity& valid,
                                                    const Eigen::VectorXd& q_start, const twin::Pose& X_base_tool_goal,
                                                    const CartesianPathOptions& options = {});

/// The tool's deviation from the segment X_base_from → X_base_to at q:
/// position (m) to the segment, and orientation (rad) to the slerp at the
/// fraction `s` along it. For tests and reports.
struct LineDeviation {
  double position{0.0};
  double orientation{0.0};
};
[[nodiscard]] LineDeviation lineDeviation(const twin::Pose& X_from, const twin::Pose& X_to, double s,
                                          const twin::Pose& X_tool);

}  // namespace tandem::planner
