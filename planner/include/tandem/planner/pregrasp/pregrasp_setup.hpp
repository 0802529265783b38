#pragma once
// Builds the PivotSetup of pre-grasp rotation (pregrasp_posture.hpp) for one
// object of a scene: its pose and its pivot in the arm chain's base frame,
// gravity in that frame, and its handle grasps (handle_grasps.hpp) from its
// gripper grasps.
#include <tandem/planner/pregrasp/handle_grasps.hpp>
#include <tandem/planner/pregrasp/pregrasp_posture.hpp>
#include <tandem/twin/scene.hpp>

#include <cstddef>
#include <vector>

namespace tandem::planner {

struct ScenePivotSetup {
  PivotSetup setup;
  /// setup.handle_grasps[i] is grasps[grasp_ids[i]] of the grasps given.
  std::vector<std::size_t> grasp_ids;
  twin::Pose X_W_base{twin::Pose::Identity()};      ///< the arm chain's base link in the world, initial joints
  Eigen::Vector3d gravity_base{standardGravity()};  ///< world gravity (0, 0, −9.81) in the chain base frame, m/s²
};

/// The object's pose and mass from the scene; the pivot is the vertical
/// through its centre of mass (where a person would turn a handled object on
/// a table). The chain base is scene.robot.arm_base_link at the robot's
/// initial joints. Throws std::invalid_argument when the robot has no
/// description or that link, and as handleGraspIndices.
[[nodiscard]] ScenePivotSetup makeScenePivotSetup(const twin::Scene& scene, const twin::ObjectSpec& object,
                                                  const std::vector<GripperGrasp>& grasps,
                                                  const GripperGeometry& gripper,
                                                  const HandleGraspOptions& options = {});

}  // namespace tandem::planner
