#pragma once
// Arm configurations for tests at the twin's level (tandem_test_support):
// the tool pose of a scene's arm and a numeric IK that puts the tool
// somewhere, both from the twin's forward kinematics (twin::linkPoses), so a
// twin or hw test needs no planner. The planner's own solvers are tested in
// tests/planner/kinematics/.
#include <tandem/twin/scene.hpp>

namespace tandem_test {

/// X_W_tool of the scene's arm chain (arm_base_link → arm_tip_link, with the
/// tool offset) for the joint positions `q` (rad; missing joints at 0).
/// Assumes arm_base_link is the robot's root, as in tableScene().
[[nodiscard]] tandem::twin::Pose toolPose(const tandem::twin::Scene& scene, const tandem::twin::JointPositions& q);

/// Arm joint positions (the movable joints of arm_base_link → arm_tip_link)
/// that put the tool frame at X_W_tool within 1e-9 (m and rad), by damped
/// least squares from `seed` (pandaReady() when empty), every joint kept
/// within its limits. Deterministic: the result depends on the inputs only.
/// The fingers are not included. Throws std::runtime_error when it does not
/// converge.
[[nodiscard]] tandem::twin::JointPositions armConfiguration(const tandem::twin::Scene& scene,
                                                            const tandem::twin::Pose& X_W_tool,
                                                            tandem::twin::JointPositions seed = {});

}  // namespace tandem_test
