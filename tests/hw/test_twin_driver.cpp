// TwinDriver beyond the Driver conformance suite (driver_conformance.cpp):
// stable error names, settling at start, the simulated clock, and what the
// simulated world does with a held and a released cube.
#include "driver_fixtures.hpp"

#include <tandem/hw/twin_driver.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace tandem::hw {
namespace {

using tandem_test::configurations;
using tandem_test::Configurations;
using tandem_test::kCubeRestZ;
using tandem_test::kCubeSize;
using tandem_test::through;
using twin::JointPositions;
using twin::JointTrajectory;
using twin::Pose;

TEST(TwinDriverTest, ErrorCodesHaveStableNames) {
  EXPECT_STREQ(toString(ErrorCode::ok), "ok");
  EXPECT_STREQ(toString(ErrorCode::rejected), "rejected");
  EXPECT_STREQ(toString(ErrorCode::timeout), "timeout");
  EXPECT_STREQ(toString(ErrorCode::disconnected), "disconnected");
  EXPECT_STREQ(toString(ErrorCode::aborted), "aborted");
}

TEST(TwinDriverTest, ObjectsSettleWhenTheDriverStarts) {
  twin::Scene scene = tandem_test::tableScene();
  scene.objects.front().pose = twin::makePose({0.45, 0.0, kCubeRestZ + 0.02});
  const TwinDriver driver(scene);
  EXPECT_NEAR(driver.simulatedWorld().objectPose("cube").translation().z(), kCubeRestZ, 0.003);
  const auto on = driver.simulatedWorld().restingOn("cube");
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(on->body, "support/table");
}

TEST(TwinDriverTest, InitialGripperWidthIsTheDistanceBetweenTheFingers) {
  // The scene opens each finger 0.04 m (panda_finger_joint2 mimics joint1).
  TwinDriver driver(tandem_test::tableScene());
  const twin::World& w = driver.simulatedWorld();
  const double pads =
      (w.linkPose("panda_leftfinger").translation() - w.linkPose("panda_rightfinger").translation()).norm();
  EXPECT_NEAR(pads, 0.08, 1e-12);
  EXPECT_NEAR(driver.observe().observation.gripper_width, 0.08, 1e-12);
}

TEST(TwinDriverTest, ClockAdvancesByTheTrajectoryDurationOnly) {
  TwinDriver driver(tandem_test::tableScene());
  const double start = driver.clock();
  const Configurations& c = configurations();
  ASSERT_TRUE(driver.execute(through({c.ready, c.pregrasp}, 1.5)).ok());
  EXPECT_NEAR(driver.clock() - start, 1.5, 1e-9);
  EXPECT_NEAR(driver.observe().observation.stamp, driver.clock(), 1e-12);
  JointTrajectory bad = through({c.pregrasp, c.ready});
  bad.positions[1][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(driver.execute(bad).code, ErrorCode::rejected);
  EXPECT_NEAR(driver.clock() - start, 1.5, 1e-9);
}

TEST(TwinDriverTest, CloseAttachesTheCubeToTheTipLinkOfTheSimulatedWorld) {
  TwinDriver driver(tandem_test::tableScene());
  const Configurations& c = configurations();
  ASSERT_TRUE(driver.execute(through({c.ready, c.pregrasp, c.grasp})).ok());
  ASSERT_TRUE(driver.gripper({twin::GripperCommand::Kind::close, kCubeSize, "cube"}).ok());
  const twin::World& w = driver.simulatedWorld();
  EXPECT_EQ(w.heldObject(), std::optional<std::string>("cube"));
  // The fingers closed onto the cube's faces.
  const double pads =
      (w.linkPose("panda_leftfinger").translation() - w.linkPose("panda_rightfinger").translation()).norm();
  EXPECT_NEAR(pads, kCubeSize, 1e-9);
  EXPECT_FALSE(w.robotInCollision(-0.005));
}

TEST(TwinDriverTest, CarriedCubePushedIntoTheTableAborts) {
  twin::Scene scene = tandem_test::tableScene();
  TwinDriver driver(scene);
  const Configurations& c = configurations();
  ASSERT_TRUE(driver.execute(through({c.ready, c.pregrasp, c.grasp})).ok());
  ASSERT_TRUE(driver.gripper({twin::GripperCommand::Kind::close, kCubeSize, "cube"}).ok());
  // 1 cm lower: the cube's bottom goes into the table, the finger tips (9 mm
  // beyond the TCP, 16 mm above the cube's bottom) stay clear of it.
  const JointPositions deeper =
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.0, kCubeRestZ - 0.01}), c.grasp);
  const Status s = driver.execute(through({c.grasp, deeper}));
  EXPECT_EQ(s.code, ErrorCode::aborted) << s.message;
  EXPECT_NE(s.message.find("object/cube"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("support/table"), std::string::npos) << s.message;
}

TEST(TwinDriverTest, ReleasedCubeRestsOnTheTableInTheSimulatedWorld) {
  TwinDriver driver(tandem_test::tableScene());
  const Configurations& c = configurations();
  ASSERT_TRUE(driver.execute(through({c.ready, c.pregrasp, c.grasp})).ok());
  ASSERT_TRUE(driver.gripper({twin::GripperCommand::Kind::close, kCubeSize, "cube"}).ok());
  ASSERT_TRUE(driver.execute(through({c.grasp, c.lift})).ok());
  const double before = driver.clock();
  ASSERT_TRUE(driver.gripper({twin::GripperCommand::Kind::open, 0.08, ""}).ok());
  EXPECT_GT(driver.clock(), before);  // the drop took simulated time
  const twin::World& w = driver.simulatedWorld();
  EXPECT_FALSE(w.heldObject().has_value());
  const auto on = w.restingOn("cube");
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(on->body, "support/table");
}

}  // namespace
}  // namespace tandem::hw
