#include "plan_annotations.hpp"

#include <tandem/planner/human/alignment.hpp>
#include <tandem/twin/human_body.hpp>

namespace tandem::planner::detail {

void annotatePlan(Plan& plan, const twin::ObjectSpec& object, const ObjectKnowledge& knowledge,
                  const twin::HumanSpec* human) {
  plan.grasp_index.reset();
  plan.grasp_fingertip = false;
  plan.grasp_depth.reset();
  for (std::size_t i = 0; i < pickGraspCount(knowledge); ++i) {
    const GripperGrasp& g = graspForPick(knowledge, i);
    if (g.X_object_tool.matrix() == plan.X_object_tool.matrix()) {
      plan.grasp_index = i;
      plan.grasp_fingertip = g.fingertip;
      plan.grasp_depth = g.depth;
      break;
    }
  }
  // The tool point (between the fingertips) is the grasp's centre.
  plan.grasp_center_offset = (plan.X_object_tool.translation() - object.com).norm();
  if (human == nullptr) return;
  const twin::Pose X_W_eye = twin::humanFrames(*human).X_W_eye;
  if ((plan.X_W_place.translation() - X_W_eye.translation()).norm() <= 0.0) return;  // no line of sight
  const AlignmentAngles a = objectAlignment(object, plan.X_W_place, X_W_eye);
  plan.front_angle = a.front_angle;
  plan.top_angle = a.top_angle;
}

}  // namespace tandem::planner::detail
