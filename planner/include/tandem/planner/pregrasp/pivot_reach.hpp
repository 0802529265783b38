#pragma once
// Whether the arm can turn a handled object into a grasping posture from the
// object's current angle (Chang & Pollard, ../shared/papers/chang-pollard-
// pregrasp-posture-optimization.txt, §III-B): the robot grasps the handle at
// the current angle and pivots the object on its support, so a posture at
// object angle θ is only usable when the pivot θ → 0 holding the same grasp
// stays on one IK branch. Shared by the pregrasp_rotate task and the
// `tandem pregrasp --sweep` count so both mean the same thing.
#include <tandem/planner/pregrasp/pivot_path.hpp>
#include <tandem/planner/pregrasp/pregrasp_posture.hpp>

namespace tandem::planner {

/// The backward pivot of `posture` (object angle θ, grasp grasp_index, q at
/// θ) to the object's current angle 0: setup.X_base_object turned from θ to 0
/// about the vertical through setup.pivot_base (chain base frame), joint 7
/// held at posture.q[6], one IK point every `pivot_step` rad, each state
/// checked with `valid` (an empty function accepts all). On success
/// track.waypoints.back() is the grasp at angle 0. Throws
/// std::invalid_argument on a grasp_index outside setup.handle_grasps, a q
/// that is not dim 7, or a non-positive pivot_step.
[[nodiscard]] PivotPath pivotFromCurrentAngle(const PandaIk& ik, const PivotSetup& setup,
                                              const GraspingPosture& posture, double pivot_step,
                                              const StateValidity& valid = {});

/// The straight approach to a grasp, planned backwards: the tool from
/// X_base_tool (the grasp, chain base frame) back `approach_distance` m along
/// its own −z to the pre-grasp, the first waypoint the IK of X_base_tool
/// nearest q_grasp (dim 7), q7 held. The pregrasp_rotate task's reach check
/// for the handle and for a turning grasp, and the `--sweep` direct-grasp
/// check: `valid` decides with the gripper open and the object where it
/// stands. On success the waypoints run grasp → pre-grasp.
[[nodiscard]] PoseTrackResult approachToGrasp(const PandaIk& ik, const twin::Pose& X_base_tool,
                                              double approach_distance, const Eigen::VectorXd& q_grasp,
                                              const StateValidity& valid);

/// A turning pivot (Chang & Pollard §III-B-1: the object adjusted on its
/// support by a contact other than the lifting grasp): the object at
/// X_base_object0 (angle 0) turned from angle_from to angle_to (rad) about
/// the vertical through pivot_base (chain base frame), held by X_object_tool,
/// from q_start (the IK at angle_from). Joint 7 turns with the object: it is
/// scheduled from q_start[6] to q_start[6] − s·(angle_to − angle_from), s the
/// tool's approach axis against the downward vertical (1 for a grasp from
/// straight above, whose wrist alone turns the object), and held when that
/// schedule fails; one IK point every `pivot_step` rad. Throws
/// std::invalid_argument on a q_start that is not dim 7 or a non-positive
/// pivot_step.
[[nodiscard]] PivotPath turningPivot(const PandaIk& ik, const twin::Pose& X_base_object0,
                                     const Eigen::Vector3d& pivot_base, const twin::Pose& X_object_tool,
                                     double angle_from, double angle_to, const Eigen::VectorXd& q_start,
                                     double pivot_step, const StateValidity& valid = {});

}  // namespace tandem::planner
