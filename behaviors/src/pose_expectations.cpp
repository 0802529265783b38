#include "pose_expectations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace tandem::behaviors::detail {

namespace {

double degrees(double rad) { return rad * 180.0 / M_PI; }

std::string heldText(const std::optional<std::string>& held) {
  return held ? "the gripper holds " + *held : std::string("the gripper holds nothing");
}

}  // namespace

double topTilt(const twin::World& world, const std::string& object) {
  const twin::ObjectSpec& spec = *world.scene().findObject(object);
  const Eigen::Vector3d top_W = (world.objectPose(object).linear() * spec.top).normalized();
  return std::acos(std::clamp(top_W.z(), -1.0, 1.0));
}

double graspOffset(const twin::World& world, const std::string& object) {
  const twin::RobotSpec& robot = world.scene().robot;
  const Eigen::Vector3d tcp = (world.linkPose(robot.arm_tip_link) * robot.tool_offset).translation();
  const Eigen::Vector3d com = world.objectPose(object) * world.scene().findObject(object)->com;
  return (tcp - com).norm();
}

void checkPoseAndHold(const twin::ObjectExpectation& e, const twin::World& world,
                      std::vector<ExpectationResult>& results) {
  char text[160];
  if (e.max_top_tilt || e.min_top_tilt) {
    const double tilt = topTilt(world, e.object);
    if (e.max_top_tilt) {
      std::snprintf(text, sizeof text, "top %.1f deg from world up, max %.1f deg", degrees(tilt),
                    degrees(*e.max_top_tilt));
      results.push_back({e.object, "max_top_tilt", tilt <= *e.max_top_tilt, text});
    }
    if (e.min_top_tilt) {
      std::snprintf(text, sizeof text, "top %.1f deg from world up, min %.1f deg", degrees(tilt),
                    degrees(*e.min_top_tilt));
      results.push_back({e.object, "min_top_tilt", tilt >= *e.min_top_tilt, text});
    }
  }
  const std::optional<std::string> held = world.heldObject();
  const bool is_held = held && *held == e.object;
  if (e.held) {
    results.push_back(
        {e.object, "held", is_held == *e.held, heldText(held) + ", expected " + (*e.held ? "held" : "not held")});
  }
  if (!e.min_grasp_offset && !e.max_grasp_offset) return;
  if (!is_held) {
    const std::string why = "not held (" + heldText(held) + "), so it has no grasp offset";
    if (e.min_grasp_offset) results.push_back({e.object, "min_grasp_offset", false, why});
    if (e.max_grasp_offset) results.push_back({e.object, "max_grasp_offset", false, why});
    return;
  }
  const double offset = graspOffset(world, e.object);
  if (e.min_grasp_offset) {
    std::snprintf(text, sizeof text, "TCP %.4f m from the centre of mass, min %.4f m", offset, *e.min_grasp_offset);
    results.push_back({e.object, "min_grasp_offset", offset >= *e.min_grasp_offset, text});
  }
  if (e.max_grasp_offset) {
    std::snprintf(text, sizeof text, "TCP %.4f m from the centre of mass, max %.4f m", offset, *e.max_grasp_offset);
    results.push_back({e.object, "max_grasp_offset", offset <= *e.max_grasp_offset, text});
  }
}

}  // namespace tandem::behaviors::detail
