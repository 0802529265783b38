// World: construction from a scene, its initial state, the robot links' poses
// from the joint positions, and the refusal of unknown names (on
// tandem_test::tableScene()).
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tandem::twin {
namespace {

using world_test::poseError;

// --- construction ----------------------------------------------------------

TEST(WorldTest, SceneWithoutRobotDescriptionThrows) {
  Scene scene = tandem_test::tableScene();
  scene.robot.description.reset();
  EXPECT_THROW(World{scene}, std::invalid_argument);
}

TEST(WorldTest, ObjectWithoutMeshThrows) {
  Scene scene = tandem_test::tableScene();
  scene.objects.front().mesh.reset();
  EXPECT_THROW(World{scene}, std::invalid_argument);
}

TEST(WorldTest, InitialStateIsTheScenes) {
  const Scene scene = tandem_test::tableScene();
  const World world(scene);
  for (const auto& [name, value] : tandem_test::pandaReady())
    EXPECT_DOUBLE_EQ(world.jointPositions().at(name), value) << name;
  EXPECT_LT(poseError(world.objectPose("cube"), scene.objects.front().pose), 1e-12);
  EXPECT_LT(poseError(world.linkPose("panda_link0"), scene.robot.base_pose), 1e-12);
  EXPECT_FALSE(world.heldObject().has_value());
}

// --- robot kinematics ------------------------------------------------------

TEST(WorldTest, LinkPosesFollowSetJointPositions) {
  const Scene scene = tandem_test::tableScene();
  World world(scene);
  world.setJointPositions({{"panda_joint1", 0.5}, {"panda_joint2", -0.3}});
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint1"), 0.5);
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint2"), -0.3);
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint4"), tandem_test::pandaReady().at("panda_joint4"));

  // panda_joint1 sits 0.333 m above the base and turns about its z.
  Pose expected_link1 = scene.robot.base_pose;
  expected_link1.translate(Eigen::Vector3d(0.0, 0.0, 0.333));
  expected_link1.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(poseError(world.linkPose("panda_link1"), expected_link1), 1e-12);

  const auto expected = linkPoses(*scene.robot.description, world.jointPositions(), scene.robot.base_pose);
  for (const auto& link : scene.robot.description->links) {
    EXPECT_LT(poseError(world.linkPose(link.name), expected.at(link.name)), 1e-12) << link.name;
  }
}

TEST(WorldTest, FingerJointMovesBothFingersThroughTheMimic) {
  World world(tandem_test::tableScene());
  world.setJointPositions({{"panda_finger_joint1", 0.01}});
  const Pose X_hand = world.linkPose("panda_hand");
  const Eigen::Vector3d left = (X_hand.inverse() * world.linkPose("panda_leftfinger")).translation();
  const Eigen::Vector3d right = (X_hand.inverse() * world.linkPose("panda_rightfinger")).translation();
  EXPECT_NEAR(left.y(), 0.01, 1e-12);
  EXPECT_NEAR(right.y(), -0.01, 1e-12);
}

// --- unknown names ---------------------------------------------------------

TEST(WorldTest, UnknownNamesThrowInvalidArgument) {
  World world(tandem_test::tableScene());
  EXPECT_THROW(world.setJointPositions({{"panda_joint9", 0.0}}), std::invalid_argument);
  EXPECT_THROW(world.setJointPositions({{"panda_finger_joint2", 0.01}}), std::invalid_argument);  // a mimic
  EXPECT_THROW((void)world.linkPose("panda_link9"), std::invalid_argument);
  EXPECT_THROW(world.setObjectPose("sphere", Pose::Identity()), std::invalid_argument);
  EXPECT_THROW((void)world.objectPose("sphere"), std::invalid_argument);
  EXPECT_THROW(world.setHumanPose("bob", Pose::Identity()), std::invalid_argument);
  EXPECT_THROW((void)world.humanPose("bob"), std::invalid_argument);
  EXPECT_THROW(world.attachObject("sphere", "panda_hand"), std::invalid_argument);
  EXPECT_THROW(world.attachObject("cube", "panda_link9"), std::invalid_argument);
  EXPECT_FALSE(world.heldObject().has_value());
  EXPECT_THROW((void)world.distance("object/cube", "object/sphere"), std::invalid_argument);
  EXPECT_THROW((void)world.objectContacts("sphere"), std::invalid_argument);
  EXPECT_THROW((void)world.restingOn("sphere"), std::invalid_argument);
}

TEST(WorldTest, RejectedJointUpdateLeavesTheStateAsIs) {
  World world(tandem_test::tableScene());
  const JointPositions before = world.jointPositions();
  const Pose hand = world.linkPose("panda_hand");
  // A known joint next to an unknown one: the whole update is refused, so the
  // joint state and the link poses stay consistent.
  EXPECT_THROW(world.setJointPositions({{"panda_joint1", 0.9}, {"zz_unknown", 0.0}}), std::invalid_argument);
  EXPECT_EQ(world.jointPositions(), before);
  EXPECT_LT(poseError(world.linkPose("panda_hand"), hand), 1e-12);
}

}  // namespace
}  // namespace tandem::twin
