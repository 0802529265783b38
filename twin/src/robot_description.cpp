#include <tandem/twin/robot_description.hpp>

#include <functional>

namespace tandem::twin {

const Link* RobotDescription::findLink(const std::string& link_name) const {
  for (const auto& l : links) {
    if (l.name == link_name) return &l;
  }
  return nullptr;
}

const Joint* RobotDescription::findJoint(const std::string& joint_name) const {
  for (const auto& j : joints) {
    if (j.name == joint_name) return &j;
  }
  return nullptr;
}

const Joint* RobotDescription::parentJoint(const std::string& link) const {
  for (const auto& j : joints) {
    if (j.child_link == link) return &j;
  }
  return nullptr;
}

std::vector<std::string> RobotDescription::activeJointNames() const {
  std::vector<std::string> names;
  for (const auto& j : joints) {
    if (j.movable() && !j.mimic) names.push_back(j.name);
  }
  return names;
}

Pose jointMotion(const Joint& j, double value) {
  Pose X = Pose::Identity();
  switch (j.type) {
    case JointType::revolute:
    case JointType::continuous: X.linear() = Eigen::AngleAxisd(value, j.axis.normalized()).toRotationMatrix(); break;
    case JointType::prismatic: X.translation() = value * j.axis.normalized(); break;
    default: break;  // fixed, and floating/planar joints held at their origin
  }
  return X;
}

namespace {

double jointValue(const RobotDescription& robot, const Joint& j, const JointPositions& q) {
  if (j.mimic) {
    const auto it = q.find(j.mimic->joint);
    const double leader = it == q.end() ? 0.0 : it->second;
    return j.mimic->multiplier * leader + j.mimic->offset;
  }
  (void)robot;
  const auto it = q.find(j.name);
  return it == q.end() ? 0.0 : it->second;
}

}  // namespace

std::map<std::string, Pose> linkPoses(const RobotDescription& robot, const JointPositions& q, const Pose& X_W_root) {
  std::map<std::string, Pose> poses;
  poses.emplace(robot.root_link, X_W_root);
  // Children by parent link, so the walk is linear in the number of joints.
  std::multimap<std::string, const Joint*> children;
  for (const auto& j : robot.joints) children.emplace(j.parent_link, &j);

  std::vector<std::string> frontier{robot.root_link};
  while (!frontier.empty()) {
    const std::string parent = frontier.back();
    frontier.pop_back();
    const Pose X_W_parent = poses.at(parent);
    const auto [first, last] = children.equal_range(parent);
    for (auto it = first; it != last; ++it) {
      const Joint& j = *it->second;
      poses[j.child_link] = X_W_parent * j.origin * jointMotion(j, jointValue(robot, j, q));
      frontier.push_back(j.child_link);
    }
  }
  return poses;
}

}  // namespace tandem::twin
