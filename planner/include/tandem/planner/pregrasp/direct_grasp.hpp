#pragma once
// Direct grasping, the baseline pre-grasp rotation is measured against
// (Chang & Pollard, ../shared/papers/chang-pollard-pregrasp-posture-
// optimization.txt, §V): can the handle be grasped and the object lifted
// where it stands, without turning it first? The posture comes from the
// optimizer with the object angle fixed at 0 (pregrasp_posture.hpp); it must
// hold the object's weight within every joint's effort limit, and its
// straight approach must be collision-free, checked as the pregrasp_rotate
// task's reach check does (approachToGrasp, pivot_reach.hpp). Used by
// `tandem pregrasp` and its `--sweep`.
#include <tandem/planner/collision/collision_checker.hpp>
#include <tandem/planner/pregrasp/pregrasp_posture.hpp>

#include <string>

namespace tandem::planner {

/// How the approach to the handle is checked: the pregrasp_rotate task's
/// own values (its MotionParams).
struct DirectGraspApproach {
  double approach_distance{0.0};  ///< m, the pre-grasp's offset back along the tool's z
  double grasp_margin{0.0};       ///< m, the contact tolerance at the grasp (negative: the pads touch)
};

struct DirectGraspResult {
  PregraspResult posture;  ///< the optimizer's, the object angle fixed at 0
  bool success{false};     ///< a liftable posture whose straight approach is collision-free
  std::string failure;     ///< why not; empty on success
};

/// Direct grasping of the object in `setup` (the chain base frame, the
/// object where it stands; options.gravity in that frame): the optimizer
/// with angle_min = angle_max = 0, postures admissible when
/// `checker.valid(q)` holds in the checker's state as given (the caller
/// usually ignores the object, whose hand-vs-support clearance is part of
/// the handle grasps). Then the refined posture's straight approach, and the
/// global selection's pick when the refinement moved, each only when its
/// payload margin is ≥ 0 kg: `object` at X_W_object (world), nothing
/// ignored, contacts at approach.grasp_margin, the gripper as the checker
/// has it (open). The checker's object pose, ignores and margin are
/// restored. Throws as optimizePregraspPosture.
[[nodiscard]] DirectGraspResult checkDirectGrasp(const PandaIk& ik, const PivotSetup& setup,
                                                 const PregraspOptions& options, CollisionChecker& checker,
                                                 const std::string& object, const twin::Pose& X_W_object,
                                                 const DirectGraspApproach& approach);

}  // namespace tandem::planner
