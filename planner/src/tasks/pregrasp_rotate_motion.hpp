#pragma once
// The motion of one grasping posture of pregrasp_rotate (Chang & Pollard,
// ../shared/papers/chang-pollard-pregrasp-posture-optimization.txt): reach
// the handle at the object's current angle, pivot the object on its support
// to the posture's angle, lift it off there, set it down, let go, withdraw
// and go home; and the plan's actions once a posture moves. The choice of
// the posture is in pregrasp_rotate.cpp. Private to the planner.
#include "pregrasp_turning.hpp"

#include <tandem/planner/pregrasp/pregrasp_posture.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tandem::planner::detail {

/// The motion of one grasping posture, when every part of it is feasible.
struct PivotMotion {
  std::vector<Eigen::VectorXd> approach;  ///< free path to the pre-grasp, then the straight approach
  std::vector<Eigen::VectorXd> pivot;     ///< IK points, angle 0 → the posture's angle
  std::vector<Eigen::VectorXd> lift;      ///< the lift-off, held
  std::vector<Eigen::VectorXd> retreat;   ///< back along the approach, released
  std::vector<Eigen::VectorXd> home;      ///< free path back to the start
};

/// The stages every candidate posture goes through, in order.
struct MotionStages {
  StageReport pivot{"pivot_path"};
  StageReport reach{"reach_handle"};
  StageReport approach_path{"path_approach"};
  StageReport lift{"lift_off"};
  StageReport retreat{"retreat"};
  StageReport home{"path_return"};
};

/// Why a posture's motion failed.
struct MotionFailure {
  /// The handle itself cannot be reached (its straight approach or the free
  /// path to it), as opposed to a later part of the motion.
  bool unreachable_handle{false};
  std::string detail;  ///< the failing part's sentence, without "unreachable handle: "

  /// The whole sentence, "unreachable handle: …" when the handle is.
  [[nodiscard]] std::string sentence() const { return unreachable_handle ? "unreachable handle: " + detail : detail; }
};

/// A posture's motion, or why not.
struct PivotMotionResult {
  std::optional<PivotMotion> motion;
  MotionFailure failure;  ///< meaningful when !motion
};

/// Every motion for `target` held by `X_object_tool` (gripper closed to
/// `width`, m), or the failing part with its stage's rejection counted in
/// `st`. The free path to the handle starts at `approach_from` when given
/// (after a turning grasp), else at the plan's start; the path home always
/// ends there. The world is left as found.
[[nodiscard]] PivotMotionResult planPivotMotion(PregraspContext& ctx, const PivotFrames& f,
                                                const GraspingPosture& target, const twin::Pose& X_object_tool,
                                                double width, MotionStages& st,
                                                const Eigen::VectorXd* approach_from = nullptr);

/// What the plan of pregrasp_rotate is made of, once a posture moves.
struct PregraspPlanParts {
  const PivotFrames* frames{nullptr};
  twin::Pose X_object_tool{twin::Pose::Identity()};  ///< the handle grasp
  double grasp_width{0.0};                           ///< m
  const PregraspResult* chosen{nullptr};             ///< the refinement that moved (refined set)
  const PivotMotion* motion{nullptr};                ///< its motion, from the turned object when turned ≠ 0
  const std::vector<TurnMotion>* turns{nullptr};     ///< the turning grasps first, possibly none
  double turned{0.0};                                ///< rad, the angle they turned the object
};

/// The plan: its poses, angles and payload margin, and its actions (the
/// turns, then approach, grasp, pivot, lift-off, set-down, release, retreat
/// and return).
[[nodiscard]] Plan pregraspPlan(PregraspContext& ctx, const PregraspPlanParts& parts);

}  // namespace tandem::planner::detail
