// World: an attached object follows its link, keeps its grip until
// detached, and falls under physics again afterwards.
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace tandem::twin {
namespace {

using world_test::kCubeRestZ;
using world_test::poseError;

TEST(WorldTest, AttachedObjectFollowsTheLinkAndStaysWhenDetached) {
  World world(tandem_test::tableScene());
  const std::string link = "panda_hand_tcp";
  world.attachObject("cube", link);
  ASSERT_EQ(world.heldObject(), std::optional<std::string>("cube"));
  const Pose X_link_cube = world.linkPose(link).inverse() * world.objectPose("cube");
  const Pose X_W_before = world.objectPose("cube");

  world.setJointPositions({{"panda_joint1", 0.4}, {"panda_joint4", -2.0}});
  EXPECT_LT(poseError(world.linkPose(link).inverse() * world.objectPose("cube"), X_link_cube), 1e-9);
  EXPECT_GT((world.objectPose("cube").translation() - X_W_before.translation()).norm(), 0.05);

  // Settling does not move a held object relative to its link.
  world.settle();
  EXPECT_LT(poseError(world.linkPose(link).inverse() * world.objectPose("cube"), X_link_cube), 1e-9);

  world.detachObject();
  EXPECT_FALSE(world.heldObject().has_value());
  const Pose X_W_released = world.objectPose("cube");
  world.setJointPositions(tandem_test::pandaReady());
  EXPECT_LT(poseError(world.objectPose("cube"), X_W_released), 1e-12);
}

TEST(WorldTest, DetachedObjectFallsUnderPhysicsAgain) {
  World world(tandem_test::tableScene());
  world.attachObject("cube", "panda_hand_tcp");
  world.setObjectPose("cube", makePose({0.45, 0.0, kCubeRestZ + 0.05}));  // lifted 5 cm with the hand
  world.detachObject();
  const SettleReport report = world.settle();
  EXPECT_NEAR(report.displacement.at("cube"), 0.05, 0.003);
  EXPECT_TRUE(world.restingOn("cube").has_value());
}

TEST(WorldTest, SetObjectPoseOfAHeldObjectChangesItsGrip) {
  World world(tandem_test::tableScene());
  const std::string link = "panda_hand_tcp";
  world.attachObject("cube", link);
  const Pose X_W_new = makePose({0.40, 0.05, 1.0});
  world.setObjectPose("cube", X_W_new);
  const Pose X_link_cube = world.linkPose(link).inverse() * X_W_new;
  world.setJointPositions({{"panda_joint1", -0.3}});
  EXPECT_LT(poseError(world.linkPose(link).inverse() * world.objectPose("cube"), X_link_cube), 1e-9);
}

}  // namespace
}  // namespace tandem::twin
