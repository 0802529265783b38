#pragma once
// The robot's kinematic tree as RobotCollisionQuery walks it: one forward-
// kinematics pass per query, with the query's joints read from its q and
// every other joint fixed at the world's value. No Bullet type appears here.
// Private to the twin library.
#include <tandem/twin/robot_description.hpp>
#include <tandem/twin/world.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tandem::twin {

/// One joint of the flattened tree, parent before child.
struct TreeJoint {
  int parent{-1};  ///< link index
  int child{-1};
  Pose origin{Pose::Identity()};
  JointType type{JointType::fixed};
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  int q_index{-1};         ///< into the query's q, or -1 for a constant value
  double multiplier{1.0};  ///< value = multiplier·q(q_index) + offset, or offset when constant
  double offset{0.0};
};

/// The tree of `robot` for the query `spec`: built once, its constant joint
/// values refreshed from the world whenever the query rebuilds.
class QueryTree {
 public:
  /// Throws std::invalid_argument when a spec joint is not an active (movable,
  /// not mimic) joint of the robot or a skipped pair names an unknown link.
  QueryTree(const RobotDescription& robot, const RobotCollisionQuerySpec& spec);

  /// Index of link `name` in link_names. Throws std::invalid_argument
  /// ("RobotCollisionQuery: unknown link 'name'").
  [[nodiscard]] int linkIndex(const std::string& name) const;

  /// The joint sources: q entries for the spec's joints (and their mimics),
  /// `world_q` for the rest (0 where it has no value).
  void refreshJointValues(const RobotDescription& robot, const JointPositions& world_q);

  /// X_W_link of every link reachable from the root, for the base at X_W_base
  /// and the spec's joints at q (rad or m, in spec order).
  void forward(const Pose& X_W_base, const Eigen::VectorXd& q);

  [[nodiscard]] const std::vector<std::string>& linkNames() const { return link_names_; }
  /// forward()'s result, per link index.
  [[nodiscard]] const Pose& X_W_link(int link) const { return X_W_link_[static_cast<std::size_t>(link)]; }

 private:
  [[nodiscard]] int queryJoint(const std::string& name) const;

  std::vector<std::string> query_joints_;  ///< spec.joints
  std::vector<std::string> link_names_;    ///< URDF order
  std::vector<TreeJoint> joints_;          ///< topological order
  int root_{0};
  std::vector<Pose> X_W_link_;  ///< scratch, per link
};

}  // namespace tandem::twin
