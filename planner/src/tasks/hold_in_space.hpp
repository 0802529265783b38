#pragma once
// Holding an object up in space in front of a human, the part show and give
// share (Pandey et al. 2012, §IV and Fig. 6), searched with the constraint
// hierarchy (constraint_hierarchy.hpp). Outer loop: the human's effort, least
// first (show: to see the point; give: to see and reach it). Stages, cheap
// first: hold points PL, orientations PO, the object's alignment (Φ, θ),
// grasps GL, [give: a simultaneous compatible human hand grasp], the wrist's
// alignment; then IK and collision at the hold pose and at the pick (IK and
// collision before the expensive checks, DESIGN.md), the visibility render
// with the robot drawn at the hold, and last the approach and carry paths.
// The plan ends with the object held (no release, no retreat). Private.
#include "tasks.hpp"

#include <string>

namespace tandem::planner::detail {

/// What makes show and give differ.
struct HoldTask {
  std::string name;                   ///< "show" or "give": Plan::task and the failure wording
  const ShowParams* params{nullptr};  ///< the hold's parameters
  /// give: the levels are the reach levels, a point's effort the larger of
  /// its see and reach efforts; show: the see levels and efforts.
  bool reach{false};
  /// give with use_simultaneous: only grasps with a compatible human hand grasp.
  bool simultaneous{false};
  double max_hand_approach_angle{M_PI / 2.0};  ///< rad (GiveParams)
};

/// Plans `task` in ctx's world (its clone; left as found). Not finding a plan
/// is a result: the reason is the hierarchy's failure sentence.
[[nodiscard]] PlanResult planHoldInSpace(HoldContext& ctx, const HoldTask& task);

}  // namespace tandem::planner::detail
