// Handle grasps from an object's gripper grasps (handle_grasps.hpp) and the
// pivot setup of a scene (pregrasp_setup.hpp), on the kettle asset: its
// handle is the tube on the −x side (scripts/make_assets.py), its front +x.
#include <tandem/planner/kinematics/robot_model.hpp>
#include <tandem/planner/object/object_knowledge.hpp>
#include <tandem/planner/pregrasp/pregrasp_setup.hpp>
#include <tandem/twin/loaders.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace {

using namespace tandem::planner;
using tandem::twin::ObjectSpec;

const std::string kSource = TANDEM_SOURCE_DIR;

ObjectSpec kettle() {
  ObjectSpec o;
  o.name = "kettle";
  o.mesh_path = kSource + "/scenarios/assets/objects/kettle.obj";
  o.mesh = std::make_shared<const tandem::twin::TriangleMesh>(tandem::twin::loadMesh(o.mesh_path));
  o.mass = 1.2;
  o.com = Eigen::Vector3d(-0.0006, 0.0, 0.067);
  o.front = Eigen::Vector3d::UnitX();
  o.top = Eigen::Vector3d::UnitZ();
  return o;
}

const std::vector<GripperGrasp>& kettleGrasps() {
  static const std::vector<GripperGrasp> grasps = computeObjectKnowledge(kettle(), KnowledgeParams{}).grasps;
  return grasps;
}

/// Distance from p (object frame) to the handle tube's centre line: the arc
/// centred at (−0.085, 0, 0.075) with radii 0.065 (x) and 0.045 (z) on the
/// −x half, sampled finely (scripts/make_assets.py, make_kettle).
double distanceToHandleAxis(const Eigen::Vector3d& p) {
  double best = 1e9;
  for (int i = 0; i <= 2000; ++i) {
    const double t = M_PI / 2 + M_PI * i / 2000.0;
    const Eigen::Vector3d c(-0.085 + 0.065 * std::cos(t), 0.0, 0.075 + 0.045 * std::sin(t));
    best = std::min(best, (p - c).norm());
  }
  return best;
}

TEST(HandleGrasps, KeepOnlyGraspsOnTheKettleHandleWithTheHandAboveTheTable) {
  const auto& grasps = kettleGrasps();
  const GripperGeometry gripper;
  const auto ids = handleGraspIndices(kettle(), grasps, gripper);
  ASSERT_GE(ids.size(), 5u);
  ASSERT_LT(ids.size(), grasps.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const GripperGrasp& g = grasps[ids[k]];
    if (k > 0) {
      EXPECT_GT(ids[k], ids[k - 1]);  // order kept
    }
    const Eigen::Vector3d p = g.X_object_tool.translation();
    EXPECT_LT(p.x(), -0.12) << "grasp " << ids[k];
    // The TCP is inside the 22 mm tube (within its radius of the centre line).
    EXPECT_LT(distanceToHandleAxis(p), 0.0111) << "grasp " << ids[k] << " at " << p.transpose();
    for (const OrientedBox& box : gripperBoxes(gripper, g.X_object_tool, std::min(g.width + 0.005, 0.08))) {
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? box.half_size.x() : -box.half_size.x(),
                                     c & 2 ? box.half_size.y() : -box.half_size.y(),
                                     c & 4 ? box.half_size.z() : -box.half_size.z());
        EXPECT_GE((box.X_object_box * corner).z(), 0.005 - 1e-12);
      }
    }
  }
  // A looser back fraction admits more of the handle (and never fewer grasps).
  HandleGraspOptions loose;
  loose.min_back_fraction = 0.7;
  EXPECT_GE(handleGraspIndices(kettle(), grasps, gripper, loose).size(), ids.size());
  // The hand is a box model reaching ≥ 4 cm below the TCP's height in any
  // grasp of the handle (top of the tube ≈ 0.131 m): with the support plane
  // raised to 0.2 m no handle grasp keeps the whole hand above it.
  HandleGraspOptions high;
  high.support_clearance = 0.2;
  EXPECT_TRUE(handleGraspIndices(kettle(), grasps, gripper, high).empty());
}

TEST(HandleGrasps, FollowTheBackSideWhenTheFrontIsFlipped) {
  ObjectSpec flipped = kettle();
  flipped.front = -Eigen::Vector3d::UnitX();  // now the back is +x: the spout
  const auto ids = handleGraspIndices(flipped, kettleGrasps(), GripperGeometry{});
  for (const std::size_t i : ids) {
    EXPECT_GT(kettleGrasps()[i].X_object_tool.translation().x(), 0.1);  // on the spout side
  }
  for (const std::size_t i : handleGraspIndices(kettle(), kettleGrasps(), GripperGeometry{})) {
    EXPECT_EQ(std::find(ids.begin(), ids.end(), i), ids.end());
  }
}

TEST(HandleGrasps, BadObjectsThrowNamingTheProblem) {
  ObjectSpec up = kettle();
  up.front = Eigen::Vector3d::UnitZ();
  try {
    (void)handleGraspIndices(up, kettleGrasps(), GripperGeometry{});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("front parallel to its top"), std::string::npos) << e.what();
  }
  ObjectSpec no_mesh = kettle();
  no_mesh.mesh.reset();
  EXPECT_THROW((void)handleGraspIndices(no_mesh, kettleGrasps(), GripperGeometry{}), std::invalid_argument);
  HandleGraspOptions bad;
  bad.min_back_fraction = 0.0;
  EXPECT_THROW((void)handleGraspIndices(kettle(), kettleGrasps(), GripperGeometry{}, bad), std::invalid_argument);
}

// The support check turning grasps share with the handle grasps: a hand from
// straight above the kettle's lid clears the table; the same hand lowered
// until its fingertips (1 cm past the TCP) are under the kettle's base does
// not; an object without a mesh throws, naming it.
TEST(HandClearsSupport, AHandAboveTheLidClearsTheTableAndOneBelowTheBaseDoesNot) {
  const ObjectSpec k = kettle();
  GripperGeometry gripper;
  GripperGrasp top;
  top.width = 0.03;
  top.X_object_tool = Eigen::Translation3d(0.0, 0.0, 0.20) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(handClearsSupport(k, top, gripper));
  GripperGrasp low = top;
  // TCP 4 mm above the base: the fingertips reach 6 mm below it.
  low.X_object_tool.translation().z() = 0.004;
  EXPECT_FALSE(handClearsSupport(k, low, gripper));
  ObjectSpec bare = k;
  bare.mesh.reset();
  try {
    (void)handClearsSupport(bare, top, gripper);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'kettle' has no mesh"), std::string::npos) << e.what();
  }
}

TEST(ScenePivotSetup, PlacesTheKettleAndItsPivotInTheArmBaseFrame) {
  const auto scenario =
      tandem::twin::loadScenario(kSource + "/scenarios/kettle_heavy.yaml", tandem::twin::AssetResolver{});
  const ObjectSpec& object = *scenario.scene.findObject("kettle");
  const auto s = makeScenePivotSetup(scenario.scene, object, kettleGrasps(), GripperGeometry{});
  // Base at (0.10, 0, 0.74) in the world, unrotated; the kettle at (0.78, 0, 0.741), yawed 90°.
  EXPECT_TRUE(s.setup.X_base_object.translation().isApprox(Eigen::Vector3d(0.68, 0.0, 0.001), 1e-9))
      << s.setup.X_base_object.translation().transpose();
  EXPECT_NEAR(s.setup.X_base_object.linear()(1, 0), 1.0, 1e-9);
  EXPECT_TRUE(s.setup.pivot_base.isApprox(s.setup.X_base_object * object.com, 1e-12));
  EXPECT_TRUE(s.gravity_base.isApprox(Eigen::Vector3d(0, 0, -9.81), 1e-12));
  EXPECT_EQ(s.setup.object_mass, 2.5);
  ASSERT_EQ(s.setup.handle_grasps.size(), s.grasp_ids.size());
  ASSERT_FALSE(s.grasp_ids.empty());
  for (std::size_t i = 0; i < s.grasp_ids.size(); ++i) {
    EXPECT_TRUE(s.setup.handle_grasps[i].isApprox(kettleGrasps()[s.grasp_ids[i]].X_object_tool, 1e-12));
  }
}

TEST(ScenePivotSetup, TheKettleSearchNeverIncreasesTheCostAndHoldsTheHandle) {
  // The whole pipeline on the scenario's kettle: mesh grasps -> handle grasps
  // -> global selection -> refinement, for both cost functions.
  const auto scenario =
      tandem::twin::loadScenario(kSource + "/scenarios/kettle_heavy.yaml", tandem::twin::AssetResolver{});
  const auto& robot = scenario.scene.robot;
  const RobotModel model(*robot.description, robot.arm_base_link, robot.arm_tip_link, robot.tool_offset);
  const PandaIk ik(model);
  const auto s =
      makeScenePivotSetup(scenario.scene, *scenario.scene.findObject("kettle"), kettleGrasps(), GripperGeometry{});
  for (const PostureCost cost :
       {PostureCost{PostureCostKind::payload_margin, -1}, PostureCost{PostureCostKind::joint_torque, 5}}) {
    SCOPED_TRACE(toString(cost.kind));
    PregraspOptions o;
    o.cost = cost;
    o.gravity = s.gravity_base;
    const PregraspResult r = optimizePregraspPosture(ik, s.setup, o);
    ASSERT_TRUE(r.initial && r.refined) << r.reason;
    std::vector<GraspingPosture> visited{*r.initial};
    visited.insert(visited.end(), r.steps.begin(), r.steps.end());
    visited.push_back(*r.refined);
    EXPECT_GE(r.steps.size(), 1u);
    for (std::size_t i = 0; i < visited.size(); ++i) {
      const GraspingPosture& p = visited[i];
      if (i > 0) { EXPECT_LE(p.cost, visited[i - 1].cost) << "posture " << i; }
      const tandem::twin::Pose target = graspTarget(s.setup, p.object_angle, p.grasp_index, s.gravity_base);
      const tandem::twin::Pose X = model.chain().toolPose(p.q);
      EXPECT_LT((X.translation() - target.translation()).norm(), 1e-6) << "posture " << i;
      EXPECT_LT(Eigen::AngleAxisd(Eigen::Matrix3d(X.linear().transpose() * target.linear())).angle(), 1e-6);
      EXPECT_GE(p.limiting_joint, 0);
      EXPECT_LT(p.limiting_joint, 7);
    }
    EXPECT_LT(r.refined->cost, r.initial->cost);
  }
}

}  // namespace
