// The lifting capability of a planned grasp (Chang & Pollard §IV-B).
#include "tasks.hpp"

#include <tandem/planner/kinematics/dynamics.hpp>

namespace tandem::planner::detail {

void setPayloadMargin(const RobotModel& model, const twin::ObjectSpec& object, const twin::Pose& X_object_tool,
                      const Eigen::VectorXd& q, Plan& plan) {
  RobotData data = model.makeData();
  PayloadMarginOptions o;
  o.com_in_tool = X_object_tool.inverse() * object.com;
  const PayloadMargin m = payloadMargin(model, data, q, o);
  // payloadMargin gives the largest mass the weakest joint holds at the
  // object's COM; the margin is what is left once the object is held.
  plan.payload_margin_kg = m.mass - object.mass;
  plan.limiting_joint = m.limiting_joint >= 0 ? model.jointNames()[static_cast<std::size_t>(m.limiting_joint)] : "";
}

}  // namespace tandem::planner::detail
