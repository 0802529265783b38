// give (Pandey et al. 2012, §IV "Give an object to the human", §V Fig. 8):
// show's hold, plus the human reaches the object with the least effort and
// "the constraint of the simultaneous compatible grasps" (§III-D): the
// robot's grasp leaves room for the person's hand. The search is
// hold_in_space's, over the reach levels.
#include "hold_in_space.hpp"

namespace tandem::planner::detail {

PlanResult planGive(HoldContext& ctx) {
  const GiveParams& P = ctx.request.give;
  HoldTask task;
  task.name = "give";
  task.params = &P.hold;
  task.reach = true;
  task.simultaneous = P.use_simultaneous;
  task.max_hand_approach_angle = P.max_hand_approach_angle;
  return planHoldInSpace(ctx, task);
}

}  // namespace tandem::planner::detail
