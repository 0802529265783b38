#pragma once
// The plan fields every task reports the same way (Pandey et al. 2012, §V's
// measures), filled once a task has chosen its plan. Private to the planner.
#include <tandem/planner/object/object_knowledge.hpp>
#include <tandem/planner/tasks/plan.hpp>
#include <tandem/twin/scene.hpp>

namespace tandem::planner::detail {

/// Sets plan.grasp_index (the grasp among knowledge.grasps with exactly
/// plan.X_object_tool, if any) and plan.grasp_center_offset (m, the tool
/// point's distance from object.com, object frame); with a human (its pose as
/// believed), plan.front_angle and plan.top_angle of the object at
/// plan.X_W_place seen from the human's eye.
void annotatePlan(Plan& plan, const twin::ObjectSpec& object, const ObjectKnowledge& knowledge,
                  const twin::HumanSpec* human);

}  // namespace tandem::planner::detail
