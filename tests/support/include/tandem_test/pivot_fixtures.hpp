#pragma once
// The kettle pivot of scenarios/pregrasp_kettle.yaml as a one-line fixture:
// the scene, the Panda's model and analytic IK, the kettle's handle grasps,
// and a pivot found directly (a handle grasp reachable at the current angle
// whose pivot to a chosen angle is collision-free), without the posture
// optimizer. For the planner's pivot tests and the twin's physics tests.
#include <tandem/planner/collision/arm_checker.hpp>
#include <tandem/planner/kinematics/ik_sweep.hpp>
#include <tandem/planner/kinematics/robot_model.hpp>
#include <tandem/planner/object/object_knowledge.hpp>
#include <tandem/planner/pregrasp/pivot_path.hpp>
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace tandem_test {

/// The loaded kettle scenario and what a pivot of its kettle needs.
struct KettlePivot {
  tandem::twin::Scenario scenario{
      tandem::twin::loadScenario(sourcePath("scenarios/pregrasp_kettle.yaml"), tandem::twin::AssetResolver{})};
  const tandem::twin::ObjectSpec& kettle{*scenario.scene.findObject("kettle")};
  tandem::planner::RobotModel model{*scenario.scene.robot.description, scenario.scene.robot.arm_base_link,
                                    scenario.scene.robot.arm_tip_link, scenario.scene.robot.tool_offset};
  tandem::planner::PandaIk ik{model};
  double table_top{0.74};  ///< m, the table's top in scenarios/pregrasp_kettle.yaml
  tandem::twin::Pose X_W_base{scenario.scene.robot.base_pose};
  /// The kettle as it stands (the scenario's pose), in the arm base frame.
  tandem::twin::Pose X_base_object0{X_W_base.inverse() * kettle.pose};
  /// The vertical through the kettle's COM, on the table: base frame, m.
  Eigen::Vector3d pivot_base{pivotBase()};

  Eigen::Vector3d pivotBase() const {
    const Eigen::Vector3d com_W = kettle.pose * kettle.com;
    return X_W_base.inverse() * Eigen::Vector3d(com_W.x(), com_W.y(), table_top);
  }

  /// The kettle's gripper grasps at least 12 cm from its pivot axis, on the
  /// handle side (object −x, opposite the spout at +x).
  std::vector<tandem::planner::GripperGrasp> handleGrasps() const {
    tandem::planner::KnowledgeParams params;
    const tandem::planner::ObjectKnowledge k = tandem::planner::computeObjectKnowledge(kettle, params);
    std::vector<tandem::planner::GripperGrasp> out;
    for (const auto& g : k.grasps) {
      const Eigen::Vector3d p = g.X_object_tool.translation() - kettle.com;
      if (p.head<2>().norm() >= 0.12 && p.x() < 0.0) out.push_back(g);
    }
    return out;
  }

  struct Found {
    tandem::planner::GripperGrasp grasp;
    tandem::planner::PivotPath path;
  };

  /// The first handle grasp and IK solution at angle 0 (sweeping q7) whose
  /// pivot to `angle` (rad) is collision-free with the kettle held (its table
  /// ignored, as it slides on it) in `world`; nullopt when there is none.
  std::optional<Found> findPivot(tandem::twin::World& world, double angle) const {
    const tandem::planner::KinematicChain& chain = model.chain();
    tandem::planner::ArmChecker checker(world, chain);
    for (const auto& g : handleGrasps()) {
      const tandem::twin::Pose X_base_tool0 = X_base_object0 * g.X_object_tool;
      for (const auto& q0 : tandem::planner::sweepRedundancy(ik, X_base_tool0, {0.1})) {
        const tandem::twin::Snapshot saved = world.snapshot();
        world.setObjectPose(kettle.name, kettle.pose);
        checker.setArm(q0);
        checker.setGripperWidth(g.width);
        world.attachObject(kettle.name, scenario.scene.robot.arm_tip_link);
        checker.setIgnored({"support/table"});
        if (!checker.valid(q0)) {
          world.restore(saved);
          continue;
        }
        tandem::planner::PivotPath path =
            tandem::planner::planPivotPath(ik, X_base_object0, pivot_base, g.X_object_tool, 0.0, angle, q0[6], q0[6],
                                           q0, [&checker](const Eigen::VectorXd& q) { return checker.valid(q); });
        checker.setIgnored({});
        world.restore(saved);
        if (path.track.solved()) return Found{g, std::move(path)};
      }
    }
    return std::nullopt;
  }
};

}  // namespace tandem_test
