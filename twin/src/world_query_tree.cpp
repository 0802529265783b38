#include "world_query_tree.hpp"

#include <Eigen/Geometry>

#include <stdexcept>

namespace tandem::twin {

QueryTree::QueryTree(const RobotDescription& robot, const RobotCollisionQuerySpec& spec) : query_joints_(spec.joints) {
  for (const auto& l : robot.links) link_names_.push_back(l.name);
  for (const auto& name : spec.joints) {
    const Joint* j = robot.findJoint(name);
    if (!j || !j->movable() || j->mimic) {
      throw std::invalid_argument("RobotCollisionQuery: '" + name + "' is not an active joint of the robot");
    }
  }
  for (const auto& [a, b] : spec.skipped_link_pairs) {
    (void)linkIndex(a);
    (void)linkIndex(b);
  }
  root_ = linkIndex(robot.root_link);
  std::vector<int> frontier{root_};
  while (!frontier.empty()) {
    const int parent = frontier.back();
    frontier.pop_back();
    for (const auto& j : robot.joints) {
      if (j.parent_link != link_names_[static_cast<std::size_t>(parent)]) continue;
      TreeJoint t;
      t.parent = parent;
      t.child = linkIndex(j.child_link);
      t.origin = j.origin;
      t.type = j.type;
      t.axis = j.axis.normalized();
      joints_.push_back(t);
      frontier.push_back(t.child);
    }
  }
  X_W_link_.assign(link_names_.size(), Pose::Identity());
}

int QueryTree::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < link_names_.size(); ++i) {
    if (link_names_[i] == name) return static_cast<int>(i);
  }
  throw std::invalid_argument("RobotCollisionQuery: unknown link '" + name + "'");
}

int QueryTree::queryJoint(const std::string& name) const {
  for (std::size_t i = 0; i < query_joints_.size(); ++i) {
    if (query_joints_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

void QueryTree::refreshJointValues(const RobotDescription& robot, const JointPositions& world_q) {
  for (const auto& j : robot.joints) {
    // joints_ holds the same joints in another order: find by child link.
    TreeJoint* t = nullptr;
    const int child = linkIndex(j.child_link);
    for (auto& tj : joints_) {
      if (tj.child == child) t = &tj;
    }
    if (!t) continue;  // not reachable from the root
    const std::string& leader = j.mimic ? j.mimic->joint : j.name;
    t->multiplier = j.mimic ? j.mimic->multiplier : 1.0;
    const double base_offset = j.mimic ? j.mimic->offset : 0.0;
    t->q_index = queryJoint(leader);
    if (t->q_index >= 0) {
      t->offset = base_offset;
    } else {
      const auto it = world_q.find(leader);
      t->offset = t->multiplier * (it == world_q.end() ? 0.0 : it->second) + base_offset;
    }
  }
}

void QueryTree::forward(const Pose& X_W_base, const Eigen::VectorXd& q) {
  X_W_link_[static_cast<std::size_t>(root_)] = X_W_base;
  for (const TreeJoint& t : joints_) {
    const double value = t.q_index >= 0 ? t.multiplier * q[t.q_index] + t.offset : t.offset;
    Pose X = X_W_link_[static_cast<std::size_t>(t.parent)] * t.origin;
    switch (t.type) {
      case JointType::revolute:
      case JointType::continuous: X.linear() = X.linear() * Eigen::AngleAxisd(value, t.axis).toRotationMatrix(); break;
      case JointType::prismatic: X.translation() += X.linear() * (value * t.axis); break;
      default: break;
    }
    X_W_link_[static_cast<std::size_t>(t.child)] = X;
  }
}

}  // namespace tandem::twin
