// The tool-frame check of checkScene: the tool frame's z axis (the approach
// direction the planner grasps along) should point out of the flange.
//
// The tool frame is X_W_tool = X_W_tip · X_tip_tool: the arm's tip link
// (RobotSpec::arm_tip_link) at the initial configuration, times the
// scenario's tool offset (identity unless `robot.tool` gives one). The
// flange's outward direction is the axis of the last revolute (or
// continuous) joint of the arm chain, walking from the tip link up to the
// arm's base link, in the world at the initial configuration; its sign is
// chosen so that it points from that joint towards the tool frame's origin
// (kept as the URDF gives it when the origin lies across the axis).
#include "scene_checks_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tandem::twin::scene_checks {

namespace {

/// The last revolute joint between `tip` and `base` (tip side first), or nullptr.
const Joint* lastRevoluteJoint(const RobotDescription& robot, const std::string& base, const std::string& tip) {
  std::string link = tip;
  while (link != base) {
    const Joint* j = robot.parentJoint(link);
    if (j == nullptr) return nullptr;
    if (j->type == JointType::revolute || j->type == JointType::continuous) return j;
    link = j->parent_link;
  }
  return nullptr;
}

/// "rotate the tool frame by 90° about its x axis": the rotation about an
/// axis of the tool frame (unit, tool coordinates, in its xy plane) by
/// `angle` (rad) that turns its z axis onto the outward direction. An axis
/// within 1° of x or y is named; others are given by their components.
std::string fixSentence(const Eigen::Vector3d& axis, double angle) {
  constexpr double kNamed = 0.99985;  // cos(1°)
  std::string about;
  double signed_angle = angle;
  if (std::abs(axis.x()) >= kNamed) {
    about = "its x axis";
    if (axis.x() < 0) signed_angle = -angle;
  } else if (std::abs(axis.y()) >= kNamed) {
    about = "its y axis";
    if (axis.y() < 0) signed_angle = -angle;
  } else {
    char text[96];
    std::snprintf(text, sizeof text, "the axis (%.2f, %.2f, %.2f) of the tool frame", axis.x(), axis.y(), axis.z());
    about = text;
  }
  return "rotate the tool frame by " + degrees(signed_angle) + " about " + about;
}

}  // namespace

std::optional<SceneIssue> toolFrameIssue(const World& world, double max_angle) {
  const RobotSpec& robot = world.scene().robot;
  if (!robot.description || robot.arm_tip_link.empty() || robot.arm_base_link.empty()) return std::nullopt;
  const Joint* joint = lastRevoluteJoint(*robot.description, robot.arm_base_link, robot.arm_tip_link);
  if (joint == nullptr) return std::nullopt;

  const Pose X_W_tool = world.linkPose(robot.arm_tip_link) * robot.tool_offset;
  const Pose X_W_joint = world.linkPose(joint->parent_link) * joint->origin;  // the axis is fixed in it
  Eigen::Vector3d out_W = (X_W_joint.linear() * joint->axis).normalized();
  constexpr double kAcross = 1e-6;  // m: a tool origin this close to the plane across the axis keeps the URDF sign
  if ((X_W_tool.translation() - X_W_joint.translation()).dot(out_W) < -kAcross) out_W = -out_W;

  const Eigen::Vector3d out_tool = X_W_tool.linear().transpose() * out_W;  // tool coordinates
  const double angle = std::acos(std::clamp(out_tool.z(), -1.0, 1.0));
  if (angle <= max_angle) return std::nullopt;
  // z × out, in the tool's xy plane; for out ≈ −z any axis of that plane turns z onto it: x.
  Eigen::Vector3d axis(-out_tool.y(), out_tool.x(), 0.0);
  axis = axis.norm() > 1e-9 ? axis.normalized() : Eigen::Vector3d::UnitX();

  const bool offset = !robot.tool_offset.isApprox(Pose::Identity());
  SceneIssue issue;
  issue.kind = SceneIssueKind::tool_frame_axis;
  issue.key = offset ? "robot.tool" : "robot.arm.tip_link";
  issue.body_a = robotBody(robot.arm_tip_link);
  issue.value = angle;
  issue.message = "the tool frame (link \"" + robot.arm_tip_link + "\"" + (offset ? " with robot.tool" : "") +
                  ") has its z axis " + degrees(angle) + " from the flange's outward direction (the axis of joint \"" +
                  joint->name + "\"): " + fixSentence(axis, angle);
  return issue;
}

}  // namespace tandem::twin::scene_checks
