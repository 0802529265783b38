#pragma once
// Test fixtures: robots built as twin::RobotDescription values in code, so
// kinematics tests need no URDF file or loader. One call builds each robot.
#include <tandem/twin/robot_description.hpp>

#include <array>
#include <numbers>
#include <string>
#include <utility>

namespace tandem_test {

using tandem::twin::Joint;
using tandem::twin::JointType;
using tandem::twin::Pose;
using tandem::twin::RobotDescription;

/// One row of a modified (Craig) DH table: the transform from frame i−1 to
/// frame i is RotX(alpha)·TransX(a)·RotZ(θ)·TransZ(d), with θ the joint value.
struct DhRow {
  double a;      ///< m, along x_{i-1}
  double alpha;  ///< rad, about x_{i-1}
  double d;      ///< m, along z_i
};

/// Franka Panda joints 1..7 (modified DH, from the published kinematics).
inline std::array<DhRow, 7> pandaDh() {
  constexpr double h = std::numbers::pi / 2.0;
  return {{{0.0, 0.0, 0.333},
           {0.0, -h, 0.0},
           {0.0, h, 0.316},
           {0.0825, h, 0.0},
           {-0.0825, -h, 0.384},
           {0.0, h, 0.0},
           {0.088, h, 0.0}}};
}
/// Flange (panda_link8) offset along z7, m; θ = 0, a = 0, α = 0.
inline constexpr double kPandaFlangeD = 0.107;

/// Joint limits of panda_joint1..7, rad.
inline std::array<std::pair<double, double>, 7> pandaLimits() {
  return {{{-2.8973, 2.8973},
           {-1.7628, 1.7628},
           {-2.8973, 2.8973},
           {-3.0718, -0.0698},
           {-2.8973, 2.8973},
           {-0.0175, 3.7525},
           {-2.8973, 2.8973}}};
}

/// X_parent_child from roll-pitch-yaw (URDF convention: R = Rz(y)·Ry(p)·Rx(r)).
inline Pose xyzRpy(double x, double y, double z, double roll = 0, double pitch = 0, double yaw = 0) {
  Pose X = Pose::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

/// Adds a joint and its child link to `robot`. The returned reference is
/// valid until the next addJoint (it points into robot.joints).
inline Joint& addJoint(RobotDescription& robot, const std::string& name, JointType type, const std::string& parent,
                       const std::string& child, const Pose& origin,
                       const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(), double lower = 0.0, double upper = 0.0) {
  tandem::twin::Link link;
  link.name = child;
  robot.links.push_back(link);
  Joint j;
  j.name = name;
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.origin = origin;
  j.axis = axis;
  j.limits.lower = lower;
  j.limits.upper = upper;
  robot.joints.push_back(j);
  return robot.joints.back();
}

inline RobotDescription startRobot(const std::string& name, const std::string& root) {
  RobotDescription robot;
  robot.name = name;
  robot.root_link = root;
  tandem::twin::Link link;
  link.name = root;
  robot.links.push_back(link);
  return robot;
}

/// A Panda-like arm: panda_link0 .. panda_link7 (joints panda_joint1..7 from
/// pandaDh()), the flange panda_link8 (fixed), panda_hand (fixed, −45° about
/// z), panda_hand_tcp (fixed, 0.1034 m along z) and two fingers:
/// panda_finger_joint1 (prismatic, 0..0.04 m along +y) and
/// panda_finger_joint2 mimicking it along −y.
inline RobotDescription pandaDescription() {
  RobotDescription robot = startRobot("panda", "panda_link0");
  const auto dh = pandaDh();
  const auto lim = pandaLimits();
  for (int i = 0; i < 7; ++i) {
    // Modified DH as a URDF joint: the origin is RotX(α)·TransX(a)·TransZ(d)
    // (TransZ(d) commutes with the joint's RotZ(θ)), and the axis is z.
    Pose origin = Pose::Identity();
    origin.rotate(Eigen::AngleAxisd(dh[i].alpha, Eigen::Vector3d::UnitX()));
    origin.translate(Eigen::Vector3d(dh[i].a, 0.0, dh[i].d));
    const std::string n = std::to_string(i + 1);
    addJoint(robot, "panda_joint" + n, JointType::revolute, "panda_link" + std::to_string(i), "panda_link" + n, origin,
             Eigen::Vector3d::UnitZ(), lim[i].first, lim[i].second);
  }
  addJoint(robot, "panda_joint8", JointType::fixed, "panda_link7", "panda_link8", xyzRpy(0, 0, kPandaFlangeD));
  addJoint(robot, "panda_hand_joint", JointType::fixed, "panda_link8", "panda_hand",
           xyzRpy(0, 0, 0, 0, 0, -std::numbers::pi / 4.0));
  addJoint(robot, "panda_hand_tcp_joint", JointType::fixed, "panda_hand", "panda_hand_tcp", xyzRpy(0, 0, 0.1034));
  addJoint(robot, "panda_finger_joint1", JointType::prismatic, "panda_hand", "panda_leftfinger", xyzRpy(0, 0, 0.0584),
           Eigen::Vector3d::UnitY(), 0.0, 0.04);
  Joint& f2 = addJoint(robot, "panda_finger_joint2", JointType::prismatic, "panda_hand", "panda_rightfinger",
                       xyzRpy(0, 0, 0.0584), -Eigen::Vector3d::UnitY(), 0.0, 0.04);
  f2.mimic = tandem::twin::Mimic{"panda_finger_joint1", 1.0, 0.0};
  return robot;
}

/// A planar 2R arm in the base x–y plane: joints j1 (at the base origin) and
/// j2 (at x = l1 along link1) turn about z, limits ±π; `tool` sits at x = l2
/// along link2 (fixed joint tool_joint). Links: base, link1, link2, tool.
inline RobotDescription planarTwoLinkDescription(double l1 = 1.0, double l2 = 0.5) {
  RobotDescription robot = startRobot("planar2", "base");
  const double pi = std::numbers::pi;
  addJoint(robot, "j1", JointType::revolute, "base", "link1", Pose::Identity(), Eigen::Vector3d::UnitZ(), -pi, pi);
  addJoint(robot, "j2", JointType::revolute, "link1", "link2", xyzRpy(l1, 0, 0), Eigen::Vector3d::UnitZ(), -pi, pi);
  addJoint(robot, "tool_joint", JointType::fixed, "link2", "tool", xyzRpy(l2, 0, 0));
  return robot;
}

/// A 3-dof chain base -> tip mixing joint kinds, with fixed joints in
/// between and a side branch: fixed mount_joint, revolute `shoulder` about a
/// skew axis (±2 rad), fixed elbow_offset, prismatic `slide` along x
/// (0..0.5 m), continuous `wrist` about z, fixed tip_joint; plus a fixed
/// camera_joint branching off `mount` (not on the base -> tip path).
inline RobotDescription prismaticChainDescription() {
  RobotDescription robot = startRobot("slider", "base");
  addJoint(robot, "mount_joint", JointType::fixed, "base", "mount",
           xyzRpy(0.1, 0.0, 0.2, 0.0, 0.0, std::numbers::pi / 6.0));
  addJoint(robot, "shoulder", JointType::revolute, "mount", "l1", xyzRpy(0, 0, 0.05), Eigen::Vector3d(0.0, 0.6, 0.8),
           -2.0, 2.0);
  addJoint(robot, "elbow_offset", JointType::fixed, "l1", "l1b",
           xyzRpy(0.0, 0.0, 0.3, std::numbers::pi / 2.0, 0.0, 0.0));
  addJoint(robot, "slide", JointType::prismatic, "l1b", "slide_link", xyzRpy(0.02, 0, 0), Eigen::Vector3d::UnitX(), 0.0,
           0.5);
  addJoint(robot, "wrist", JointType::continuous, "slide_link", "l2", xyzRpy(0.05, 0, 0));
  addJoint(robot, "tip_joint", JointType::fixed, "l2", "tip", xyzRpy(0, 0, 0.1, 0.3, -0.2, 0.1));
  addJoint(robot, "camera_joint", JointType::fixed, "mount", "camera", xyzRpy(0, 0.2, 0.1));
  return robot;
}

}  // namespace tandem_test
