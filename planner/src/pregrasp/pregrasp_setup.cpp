#include <tandem/planner/pregrasp/pregrasp_setup.hpp>

#include <stdexcept>
#include <string>

namespace tandem::planner {

ScenePivotSetup makeScenePivotSetup(const twin::Scene& scene, const twin::ObjectSpec& object,
                                    const std::vector<GripperGrasp>& grasps, const GripperGeometry& gripper,
                                    const HandleGraspOptions& options) {
  if (!scene.robot.description)
    throw std::invalid_argument("makeScenePivotSetup: the scene's robot has no description");
  const auto poses = twin::linkPoses(*scene.robot.description, scene.robot.initial_joints, scene.robot.base_pose);
  const auto base = poses.find(scene.robot.arm_base_link);
  if (base == poses.end()) {
    throw std::invalid_argument("makeScenePivotSetup: the robot has no link '" + scene.robot.arm_base_link + "'");
  }
  ScenePivotSetup out;
  out.X_W_base = base->second;
  const twin::Pose X_base_W = out.X_W_base.inverse();
  out.gravity_base = X_base_W.linear() * Eigen::Vector3d(0.0, 0.0, -9.81);
  PivotSetup& s = out.setup;
  s.X_base_object = X_base_W * object.pose;
  s.pivot_base = s.X_base_object * object.com;
  s.object_mass = object.mass;
  s.com_object = object.com;
  out.grasp_ids = handleGraspIndices(object, grasps, gripper, options);
  for (const std::size_t i : out.grasp_ids) s.handle_grasps.push_back(grasps[i].X_object_tool);
  return out;
}

}  // namespace tandem::planner
