#pragma once
// Arm configurations and trajectories of tandem_test::tableScene() shared by
// the Driver conformance suite and the gRPC tests.
#include <tandem/hw/driver.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace tandem_test {

inline constexpr double kCubeRestZ = kTableTopZ + 0.5 * kCubeSize;  // m

/// Configurations of the table scene, found once by IK.
struct Configurations {
  tandem::twin::JointPositions ready;
  tandem::twin::JointPositions pregrasp;     // TCP 10 cm above the cube's centre, top-down
  tandem::twin::JointPositions grasp;        // TCP at the cube's centre
  tandem::twin::JointPositions lift;         // TCP 15 cm above the grasp
  tandem::twin::JointPositions place_above;  // TCP 15 cm above the place point
  tandem::twin::JointPositions place;        // the cube's bottom 5 mm above the table at (0.45, −0.25)
  tandem::twin::JointPositions into_table;   // TCP 4 cm below the table top at (0.45, 0.30)
};

inline const Configurations& configurations() {
  static const Configurations c = [] {
    const tandem::twin::Scene scene = tableScene();
    auto ik = [&](const Eigen::Vector3d& p, const tandem::twin::JointPositions& seed) {
      return armConfiguration(scene, topDownTcp(p), seed);
    };
    Configurations r;
    r.ready = pandaReady();
    r.ready.erase("panda_finger_joint1");
    r.pregrasp = ik({0.45, 0.0, kCubeRestZ + 0.10}, r.ready);
    r.grasp = ik({0.45, 0.0, kCubeRestZ}, r.pregrasp);
    r.lift = ik({0.45, 0.0, kCubeRestZ + 0.15}, r.grasp);
    r.place_above = ik({0.45, -0.25, kCubeRestZ + 0.15}, r.lift);
    r.place = ik({0.45, -0.25, kCubeRestZ + 0.005}, r.place_above);
    r.into_table = ik({0.45, 0.30, kTableTopZ - 0.04}, r.ready);
    return r;
  }();
  return c;
}

/// A trajectory over the seven arm joints through `points`, `dt` seconds
/// apart starting at t = 0.
inline tandem::twin::JointTrajectory through(const std::vector<tandem::twin::JointPositions>& points, double dt = 1.0) {
  tandem::twin::JointTrajectory t;
  t.joint_names = pandaArmJoints();
  for (std::size_t k = 0; k < points.size(); ++k) {
    Eigen::VectorXd p(static_cast<Eigen::Index>(t.joint_names.size()));
    for (std::size_t j = 0; j < t.joint_names.size(); ++j) {
      p[static_cast<Eigen::Index>(j)] = points[k].at(t.joint_names[j]);
    }
    t.positions.push_back(p);
    t.time_from_start.push_back(dt * static_cast<double>(k));
  }
  return t;
}

/// The largest |actual − expected| over the joints of `expected` (rad);
/// infinite when `actual` lacks one.
inline double maxJointError(const tandem::twin::JointPositions& actual, const tandem::twin::JointPositions& expected) {
  double e = 0.0;
  for (const auto& [name, value] : expected) {
    const auto it = actual.find(name);
    if (it == actual.end()) return std::numeric_limits<double>::infinity();
    e = std::max(e, std::abs(it->second - value));
  }
  return e;
}

}  // namespace tandem_test
