#pragma once
// Helpers shared by the World tests (tests/twin/test_world_*.cpp): the cube's
// rest height on tandem_test::tableScene()'s table, pose and contact checks.
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace tandem::twin::world_test {

using tandem_test::kCubeSize;
using tandem_test::kTableTopZ;

constexpr double kCubeRestZ = kTableTopZ + 0.5 * kCubeSize;  // m, the cube's centre on the table

/// Frobenius norm of the difference of the two 4x4 matrices: 0 for equal poses.
inline double poseError(const Pose& a, const Pose& b) { return (a.matrix() - b.matrix()).norm(); }

/// Whether any contact names `body` on either side.
inline bool hasContact(const std::vector<Contact>& contacts, const std::string& body) {
  return std::any_of(contacts.begin(), contacts.end(),
                     [&](const Contact& c) { return c.body_a == body || c.body_b == body; });
}

/// The table scene with the cube moved to p_W (its centre, world frame, m).
inline Scene tableSceneWithCubeAt(const Eigen::Vector3d& p_W) {
  Scene scene = tandem_test::tableScene();
  scene.objects.front().pose = makePose(p_W);
  return scene;
}

}  // namespace tandem::twin::world_test
