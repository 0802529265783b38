#pragma once
// What the planner returns: the paper's "Pose & Config" plus its trajectories,
// or a failure that carries its reasons, always with a per-stage report.
#include <tandem/planner/search/stage_report.hpp>
#include <tandem/twin/trajectory.hpp>
#include <tandem/twin/types.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tandem::planner {

struct Plan {
  std::string task;
  std::string object;
  std::string support;                               ///< body the object is placed on ("support/<name>")
  twin::Pose X_object_tool{twin::Pose::Identity()};  ///< the chosen grasp
  double grasp_width{0.0};                           ///< m
  twin::Pose X_W_place{twin::Pose::Identity()};      ///< the object's placement pose
  Eigen::VectorXd q_grasp;                           ///< arm joints at the grasp, dim = chain dof
  Eigen::VectorXd q_place;                           ///< arm joints at the placement
  std::vector<twin::PlanAction> actions;             ///< executed in order

  // Scores from the human's perspective.
  std::string effort;  ///< effort level at which the human sees and reaches it
  /// The human's least effort to see and to reach the object where the plan
  /// leaves it (effortName(Ability::see / ::reach, ...)); empty when the task
  /// has no human or did not measure it.
  std::string effort_see, effort_reach;
  double reach_distance{0.0};  ///< m, nearest shoulder to the object's centre of mass
  double upright_error{0.0};   ///< rad, top vector vs world up
  /// Visibility score and visible fraction (visibility_score.hpp) of the
  /// object where the plan leaves it, when the task rendered them.
  std::optional<double> visibility_score, visible_fraction;
  /// rad: the object's front (Φ) and top (θ) angles from the human's eye where
  /// the plan leaves it (alignment.hpp); unset without a human.
  std::optional<double> front_angle, top_angle;
  /// The grasp's index among the object's pick grasps (graspForPick: the
  /// full-depth ObjectKnowledge::grasps, then the fingertip_grasps; unset when
  /// the grasp is not one of them), and its centre's distance from the centre
  /// of mass (m).
  std::optional<std::size_t> grasp_index;
  double grasp_center_offset{0.0};
  /// Whether the grasp is a fingertip grasp (the pads only partly around the
  /// object, the fingertips clear of the support), and its pad depth (m of pad
  /// alongside the object; unset when the grasp is not one of the object's).
  bool grasp_fingertip{false};
  std::optional<double> grasp_depth;

  // Lifting capability (Chang & Pollard §IV-B) and pre-grasp rotation.
  /// kg: the payload margin at q_grasp with the object held (how much more
  /// mass the weakest joint could hold); unset when not computed.
  std::optional<double> payload_margin_kg;
  std::string limiting_joint;  ///< the joint that sets payload_margin_kg
  /// pregrasp_rotate: rad about the vertical, the object's planned turn (+ = counter-clockwise from above).
  double object_angle{0.0};
  Eigen::Vector3d pivot_point{Eigen::Vector3d::Zero()};  ///< pregrasp_rotate: world, m, on the support
  /// pregrasp_rotate: the grasping posture the optimizer chose before refinement (rad), and after.
  double initial_object_angle{0.0};
  int refinement_steps{0};  ///< gradient steps of the refinement
  /// pregrasp_rotate: the turning grasps (indices into the object's gripper
  /// grasps, ObjectKnowledge::grasps), one per turn, that turned the object
  /// before the handle grasp; empty when the handle was grasped where it stood.
  std::vector<std::size_t> turning_grasps;
  double turned_angle{0.0};  ///< rad: the turn by the turning grasps (θ*), part of object_angle
  /// Constraints of the hierarchy relaxed to find this plan, in the order dropped (place: "upright").
  std::vector<std::string> relaxed;
};

/// How a plan request ended. Only `infeasible` means a search ran and found
/// nothing; the other failures say the search could not start.
enum class PlanStatus {
  success,     ///< a plan was found
  infeasible,  ///< the search found nothing: the stages' rejections say why
  precondition,  ///< the world does not allow the task now (the gripper holds something, the object is not on a support, ...)
  unavailable,  ///< a resource the task needs failed or is missing (the renderer's EGL context, the analytic IK)
};

/// "success", "infeasible", "precondition" or "unavailable" (the report's words).
[[nodiscard]] const char* toString(PlanStatus status);

struct PlanResult {
  PlanStatus status{PlanStatus::infeasible};
  std::optional<Plan> plan;
  std::vector<StageReport> stages;
  /// For failures, in words: which stage emptied and its main rejections
  /// (infeasible), or what the world or the planner lacked (the others).
  std::string reason;
  double total_ms{0.0};
  /// Calls of the search's expensive stages (IK, collision at the placement,
  /// render, paths): what the hierarchy saves over the flat baseline. 0 for
  /// tasks not planned with the constraint hierarchy.
  std::size_t expensive_checks{0};

  [[nodiscard]] bool ok() const { return status == PlanStatus::success && plan.has_value(); }
};

}  // namespace tandem::planner
