// World: snapshots and restore, independent clones, and syncing the state
// from observations (joints, objects, humans, the held object).
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace tandem::twin {
namespace {

using world_test::kCubeRestZ;
using world_test::poseError;

TEST(WorldTest, SnapshotRestoreRoundTripsJointsObjectsAndHumans) {
  World world(tandem_test::demoScenario().scene);
  const Snapshot s = world.snapshot();
  ASSERT_EQ(s.objects.size(), 3u);
  ASSERT_EQ(s.humans.size(), 1u);

  world.setJointPositions({{"panda_joint1", 1.0}, {"panda_joint3", -0.5}});
  world.setObjectPose("mug", makePose({0.1, 0.2, 1.5}));
  world.setHumanPose("alice", makePose({2.0, 1.0, 0.0}));
  world.attachObject("bottle", "panda_hand_tcp");
  world.setJointPositions({{"panda_joint2", 0.3}});  // carries the bottle away

  world.restore(s);
  EXPECT_EQ(world.jointPositions(), s.joints);
  for (const auto& [name, X] : s.objects) EXPECT_LT(poseError(world.objectPose(name), X), 1e-9) << name;
  EXPECT_LT(poseError(world.humanPose("alice"), s.humans.at("alice")), 1e-12);
  EXPECT_FALSE(world.heldObject().has_value());
  const Snapshot again = world.snapshot();
  EXPECT_EQ(again.joints, s.joints);
}

TEST(WorldTest, SnapshotRestoreKeepsTheHeldObjectAndItsGrip) {
  World world(tandem_test::tableScene());
  const std::string link = "panda_hand_tcp";
  world.attachObject("cube", link);
  const Pose X_link_cube = world.linkPose(link).inverse() * world.objectPose("cube");
  const Snapshot s = world.snapshot();
  EXPECT_EQ(s.held_object, std::optional<std::string>("cube"));
  EXPECT_EQ(s.held_by_link, link);

  world.detachObject();
  world.setObjectPose("cube", makePose({0.2, -0.4, kCubeRestZ}));
  world.restore(s);
  ASSERT_EQ(world.heldObject(), std::optional<std::string>("cube"));
  world.setJointPositions({{"panda_joint1", 0.6}});
  EXPECT_LT(poseError(world.linkPose(link).inverse() * world.objectPose("cube"), X_link_cube), 1e-9);
}

TEST(WorldTest, CloneCopiesTheStateAndIsIndependent) {
  World world(tandem_test::tableScene());
  world.setJointPositions({{"panda_joint1", 0.2}});
  world.setObjectPose("cube", makePose({0.40, 0.10, kCubeRestZ}));
  const Snapshot before = world.snapshot();

  const std::unique_ptr<World> copy = world.clone();
  EXPECT_EQ(copy->jointPositions(), world.jointPositions());
  EXPECT_LT(poseError(copy->objectPose("cube"), world.objectPose("cube")), 1e-12);
  EXPECT_LT(poseError(copy->linkPose("panda_hand"), world.linkPose("panda_hand")), 1e-12);

  copy->setJointPositions({{"panda_joint1", -1.0}});
  copy->setObjectPose("cube", makePose({0.40, 0.10, kCubeRestZ + 0.1}));
  copy->settle();
  copy->attachObject("cube", "panda_hand_tcp");

  EXPECT_EQ(world.jointPositions(), before.joints);
  EXPECT_LT(poseError(world.objectPose("cube"), before.objects.at("cube")), 1e-12);
  EXPECT_FALSE(world.heldObject().has_value());
  EXPECT_NEAR(world.linkPose("panda_link1").linear()(1, 0), std::sin(0.2), 1e-12);
}

TEST(WorldTest, CloneSharesGeometryAndOutlivesItsSource) {
  // The clone shares the source's collision shapes and hulls (they never
  // change): it must answer every query as the source does, and keep working
  // when the source is gone.
  auto source = std::make_unique<World>(tandem_test::demoScenario().scene);
  source->setObjectPose("mug", makePose({0.40, -0.32, 0.80}));
  const std::unique_ptr<World> copy = source->clone();
  EXPECT_EQ(copy->supportTops().size(), source->supportTops().size());
  EXPECT_DOUBLE_EQ(copy->objectBottomZ("mug"), source->objectBottomZ("mug"));
  EXPECT_EQ(copy->drawList().size(), source->drawList().size());
  const double gap = source->distance("object/mug", "support/table");
  EXPECT_NEAR(gap, source->objectBottomZ("mug") - 0.74, 2e-3);  // 1 mm collision margin
  source.reset();
  EXPECT_DOUBLE_EQ(copy->distance("object/mug", "support/table"), gap);
  const SettleReport r = copy->settle();
  EXPECT_TRUE(r.at_rest);
  EXPECT_TRUE(copy->restingOn("mug").has_value());
}

TEST(WorldTest, SyncAppliesJointsObjectsHumansAndTheHeldObject) {
  World world(tandem_test::demoScenario().scene);
  Observation obs;
  obs.joints = {{"panda_joint1", 0.3}, {"panda_joint7", 0.1}};
  obs.objects["mug"] = makePose({0.5, -0.2, 0.80});
  obs.humans["alice"] = makePose({1.4, 0.1, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ())));
  world.sync(obs);
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint1"), 0.3);
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint7"), 0.1);
  EXPECT_LT(poseError(world.objectPose("mug"), obs.objects["mug"]), 1e-9);
  EXPECT_LT(poseError(world.humanPose("alice"), obs.humans["alice"]), 1e-12);
  EXPECT_FALSE(world.heldObject().has_value());

  // The held object is attached to the arm's tip link and follows it.
  obs.held_object = "mug";
  world.sync(obs);
  ASSERT_EQ(world.heldObject(), std::optional<std::string>("mug"));
  const std::string& tip = world.scene().robot.arm_tip_link;
  const Pose X_tip_mug = world.linkPose(tip).inverse() * world.objectPose("mug");
  obs.joints["panda_joint1"] = 0.5;
  obs.objects.clear();
  world.sync(obs);
  EXPECT_LT(poseError(world.linkPose(tip).inverse() * world.objectPose("mug"), X_tip_mug), 1e-9);

  obs.held_object.reset();
  world.sync(obs);
  EXPECT_FALSE(world.heldObject().has_value());
}

TEST(WorldTest, SyncWithUnknownNamesThrows) {
  World world(tandem_test::demoScenario().scene);
  Observation bad_joint;
  bad_joint.joints["elbow"] = 0.1;
  EXPECT_THROW(world.sync(bad_joint), std::invalid_argument);
  Observation bad_object;
  bad_object.objects["teapot"] = Pose::Identity();
  EXPECT_THROW(world.sync(bad_object), std::invalid_argument);
  Observation bad_human;
  bad_human.humans["bob"] = Pose::Identity();
  EXPECT_THROW(world.sync(bad_human), std::invalid_argument);
  Observation bad_held;
  bad_held.held_object = "teapot";
  EXPECT_THROW(world.sync(bad_held), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::twin
