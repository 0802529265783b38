#pragma once
// Scene fixtures: realistic scenes that a test builds in one line, from the
// twin alone (the arm configurations that put the TCP somewhere are in
// arm_fixtures.hpp).
//
// Conventions of tableScene() (world frame, z up, metres):
//   * a table `table`, a box support 1.00 × 1.20 × 0.74 centred at
//     (0.35, 0, 0.37), so its top is the plane z = 0.74 over
//     x ∈ [−0.15, 0.85], y ∈ [−0.60, 0.60];
//   * the Panda (scenarios/assets/robots/panda/panda.urdf) mounted on the
//     table at (0.10, 0, 0.74), in the ready pose kPandaReady, gripper open;
//   * one cube `cube` (a tessellated box, 5 cm, 0.1 kg) standing on the table
//     at (0.45, 0, 0.765), in front of the robot and clear of the arm;
//   * a seated person `alice` (1.70 m) at (1.50, 0, 0) facing the robot (−x),
//     her knees 23 cm clear of the table's edge.
// Requires the TANDEM_SOURCE_DIR macro (a string literal), which
// tests/CMakeLists.txt defines for every test suite.
#include <tandem/twin/asset_resolver.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/scenario.hpp>
#include <tandem/twin/scene.hpp>

#include <memory>
#include <numbers>
#include <string>
#include <vector>

#ifndef TANDEM_SOURCE_DIR
#error "scene_fixtures.hpp needs TANDEM_SOURCE_DIR (set by tests/CMakeLists.txt)"
#endif

namespace tandem_test {

/// An absolute path under the source tree, e.g. sourcePath("scenarios/x.yaml").
inline std::string sourcePath(const std::string& relative) { return std::string(TANDEM_SOURCE_DIR) + "/" + relative; }

/// scenarios/make_accessible_three.yaml: a seated human (alice), the table and
/// the box, a mug, a bottle and a small box, the Panda in its ready pose.
inline tandem::twin::Scenario demoScenario() {
  return tandem::twin::loadScenario(sourcePath("scenarios/make_accessible_three.yaml"), tandem::twin::AssetResolver{});
}

/// The Panda description from scenarios/assets, loaded once per process.
inline std::shared_ptr<const tandem::twin::RobotDescription> pandaRobot() {
  static const auto robot = std::make_shared<const tandem::twin::RobotDescription>(
      tandem::twin::loadUrdf(sourcePath("scenarios/assets/robots/panda/panda.urdf"), tandem::twin::AssetResolver{}));
  return robot;
}

/// The Panda's ready pose (the demo scenario's): rad; the fingers fully open
/// (0.04 m each, 0.08 m between the pads).
inline tandem::twin::JointPositions pandaReady() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  return {{"panda_joint1", 0.0},           {"panda_joint2", -45.0 * kDeg}, {"panda_joint3", 0.0},
          {"panda_joint4", -135.0 * kDeg}, {"panda_joint5", 0.0},          {"panda_joint6", 90.0 * kDeg},
          {"panda_joint7", 45.0 * kDeg},   {"panda_finger_joint1", 0.04}};
}

/// The seven arm joints, base to tip.
inline std::vector<std::string> pandaArmJoints() {
  return {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
          "panda_joint5", "panda_joint6", "panda_joint7"};
}

/// A fixed box support of full extents `size` (m), its centre at X_W_support.
inline tandem::twin::SupportSpec boxSupport(const std::string& name, const Eigen::Vector3d& size,
                                            const tandem::twin::Pose& X_W_support) {
  tandem::twin::SupportSpec s;
  s.name = name;
  s.geometry.shape = tandem::twin::Shape::box(size);
  s.pose = X_W_support;
  return s;
}

/// A movable box of full extents `size` (m) and `mass` (kg), its mesh
/// tessellate(Shape::box(size)), centre of mass at the centre, at X_W_object.
inline tandem::twin::ObjectSpec boxObject(const std::string& name, const Eigen::Vector3d& size, double mass,
                                          const tandem::twin::Pose& X_W_object) {
  tandem::twin::ObjectSpec o;
  o.name = name;
  o.mesh = std::make_shared<const tandem::twin::TriangleMesh>(tandem::twin::tessellate(tandem::twin::Shape::box(size)));
  o.mass = mass;
  o.pose = X_W_object;
  return o;
}

inline constexpr double kTableTopZ = 0.74;  ///< m, top of tableScene()'s table
inline constexpr double kCubeSize = 0.05;   ///< m, edge of tableScene()'s cube

/// The Panda on a table with one cube; see the file comment for the numbers.
inline tandem::twin::Scene tableScene() {
  using tandem::twin::makePose;
  tandem::twin::Scene scene;
  tandem::twin::RobotSpec& r = scene.robot;
  r.urdf_path = sourcePath("scenarios/assets/robots/panda/panda.urdf");
  r.description = pandaRobot();
  r.base_pose = makePose({0.10, 0.0, kTableTopZ});
  r.initial_joints = pandaReady();
  r.arm_base_link = "panda_link0";
  r.arm_tip_link = "panda_hand_tcp";
  r.gripper.finger_joints = {"panda_finger_joint1"};
  r.gripper.max_width = 0.08;
  scene.supports.push_back(boxSupport("table", {1.00, 1.20, kTableTopZ}, makePose({0.35, 0.0, 0.5 * kTableTopZ})));
  scene.objects.push_back(boxObject("cube", Eigen::Vector3d::Constant(kCubeSize), 0.1,
                                    makePose({0.45, 0.0, kTableTopZ + 0.5 * kCubeSize})));
  tandem::twin::HumanSpec alice;
  alice.name = "alice";
  alice.posture = tandem::twin::Posture::sitting;
  alice.stature = 1.70;
  alice.pose =
      makePose({1.50, 0.0, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ())));
  scene.humans.push_back(alice);
  return scene;
}

/// X_W_tcp for a top-down grasp at `p_W` (m): the TCP's z (approach) points
/// down, its y (the fingers' closing direction) along world y.
inline tandem::twin::Pose topDownTcp(const Eigen::Vector3d& p_W) {
  tandem::twin::Pose X = tandem::twin::Pose::Identity();
  X.linear() << 1, 0, 0,  //
      0, -1, 0,           //
      0, 0, -1;
  X.translation() = p_W;
  return X;
}

}  // namespace tandem_test
