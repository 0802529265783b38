// show (Pandey et al. 2012, §IV "Show an object to the human", §V Fig. 7):
// hold the object up in front of the human, front visible, top up from the
// human's perspective (Φ = θ = 60°), wrist within ±75°, maximal parts
// visible (ranked by visibility score), with the least effort of the human
// to see it. The search is hold_in_space's, over the see levels.
#include "hold_in_space.hpp"

namespace tandem::planner::detail {

PlanResult planShow(HoldContext& ctx) {
  HoldTask task;
  task.name = "show";
  task.params = &ctx.request.show;
  task.reach = false;
  task.simultaneous = false;
  return planHoldInSpace(ctx, task);
}

}  // namespace tandem::planner::detail
