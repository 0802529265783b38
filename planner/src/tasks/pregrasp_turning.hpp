#pragma once
// The turning grasp of pregrasp_rotate (Chang & Pollard, ../shared/papers/
// chang-pollard-pregrasp-posture-optimization.txt, §I and §III-B-1: "the
// manipulator can often adjust object placement with ... contact that is
// less constrained than grasping contact"; "a single preparatory rotation
// routine that adjusted the object from any initial orientation into the
// grasp region"). When no handle grasp can start the pivot where the object
// stands, a grasp on another part of it turns the object on its support to
// an angle where the handle is reachable; the arm lets go, withdraws and
// takes the handle there. The turning grasps are the object's own gripper
// grasps (ObjectKnowledge) off the handle; on the kettle asset they are the
// handle's top bar next to the body, taken from above (the lid knob yields
// no gripper grasp, and the object's collision shape is its convex hull, so
// grasps on the spout next to the body strike it). Private to the planner.
#include "tasks.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tandem::planner::detail {

/// The frames of the pivot, fixed for one plan.
struct PivotFrames {
  twin::Pose X_W_base, X_base_W, X_W_object0, X_base_object0;  ///< object at angle 0
  Eigen::Vector3d pivot_W, pivot_base;                         ///< a point on the vertical axis, on the support, m
  std::string support;                                         ///< the body the object slides on
};

/// The object at X_W_object held at q with the gripper at `width`; the
/// support is ignored (the object slides on it), contacts count at 0 m.
void holdAt(ArmChecker& chk, const std::string& object, const twin::Pose& X_W_object, const Eigen::VectorXd& q,
            double width, const std::string& support);

/// One turn of the object by a turning grasp, angles in rad from the object's
/// pose at the plan's start (counter-clockwise seen from above).
struct TurnMotion {
  std::size_t grasp_id{0};  ///< into ObjectKnowledge::grasps
  double width{0.0};        ///< m, the grasp width
  double opening{0.0};      ///< m, the finger gap before the grasp and after the release
  double angle_from{0.0}, angle_to{0.0};
  /// Free path from the previous configuration (gripper checked at its
  /// widest), then the straight approach (gripper at `opening`).
  std::vector<Eigen::VectorXd> approach;
  std::vector<Eigen::VectorXd> pivot;    ///< held, angle_from → angle_to
  std::vector<Eigen::VectorXd> retreat;  ///< released, straight back from the grasp
};

/// The stages of the turning route, reported in order.
struct TurningStages {
  StageReport grasps{"turning_grasps"};
  StageReport pivot{"turning_pivot"};
  StageReport reach{"turning_reach"};
  StageReport path{"path_turning"};
  StageReport retreat{"turning_retreat"};
};

/// Indices into ctx.knowledge.grasps that may turn the object: every
/// gripper grasp that is not one of `handle` and whose hand stays above the
/// support (handClearsSupport), in the knowledge's order (best score first).
[[nodiscard]] std::vector<std::size_t> turningGrasps(const PregraspContext& ctx,
                                                     const std::vector<const GripperGrasp*>& handle,
                                                     StageReport& stage);

/// The turns of planTurns, or why there are none.
struct TurnsResult {
  std::optional<std::vector<TurnMotion>> turns;
  std::string why;  ///< when !turns: the failing stage and the angle
  /// When !turns: no turning grasp could even be reached where the object
  /// stands, so no other target angle can help.
  bool no_turning_grasp_reachable{false};
};

/// The turns taking the object from angle 0 to `target` (rad) with the
/// turning grasps `grasp_ids`: one turn, else 2 … max_turns equal turns
/// (a regrasp between them when the wrist's range or the reach is not enough
/// for one). The first turn starts at ctx.motion.q_start, each later one at
/// the previous retreat. The world is left as found.
[[nodiscard]] TurnsResult planTurns(PregraspContext& ctx, const PivotFrames& f,
                                    const std::vector<std::size_t>& grasp_ids, double target, TurningStages& st);

}  // namespace tandem::planner::detail
