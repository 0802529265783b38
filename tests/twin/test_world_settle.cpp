// World::settle: physics brings released objects to rest on a support or
// tips them off its edge; restingOn and objectContacts report the result.
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

namespace tandem::twin {
namespace {

using world_test::hasContact;
using world_test::kCubeRestZ;
using world_test::kTableTopZ;
using world_test::tableSceneWithCubeAt;

TEST(WorldTest, CubeTwoMillimetresAboveTheTableSettlesOnIt) {
  World world(tableSceneWithCubeAt({0.45, 0.0, kCubeRestZ + 0.002}));
  const SettleReport report = world.settle();
  EXPECT_TRUE(report.at_rest);
  EXPECT_LT(report.displacement.at("cube"), 0.003);
  EXPECT_LT(report.rotation.at("cube"), 0.01);
  EXPECT_GT(report.simulated_time, 0.0);
  const auto on = world.restingOn("cube");
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(on->body, "support/table");
  EXPECT_NEAR(world.objectBottomZ("cube"), kTableTopZ, 0.002);
}

TEST(WorldTest, CubeReleasedFiveCentimetresAboveFallsFiveCentimetres) {
  World world(tableSceneWithCubeAt({0.45, 0.0, kCubeRestZ + 0.05}));
  EXPECT_FALSE(world.restingOn("cube").has_value());
  const SettleReport report = world.settle();
  EXPECT_TRUE(report.at_rest);
  EXPECT_NEAR(report.displacement.at("cube"), 0.05, 0.003);
  const Pose X = world.objectPose("cube");
  EXPECT_NEAR(X.translation().x(), 0.45, 0.003);
  EXPECT_NEAR(X.translation().y(), 0.0, 0.003);
  EXPECT_NEAR(X.translation().z(), kCubeRestZ, 0.003);
  ASSERT_TRUE(world.restingOn("cube").has_value());
}

TEST(WorldTest, CubeWithItsCentreOverTheEdgeTipsOffButInsideStays) {
  const double edge_x = 0.85;  // the table's +x edge
  {
    World world(tableSceneWithCubeAt({edge_x - 0.01, 0.0, kCubeRestZ + 0.001}));
    world.settle();
    EXPECT_NEAR(world.objectPose("cube").translation().z(), kCubeRestZ, 0.003);
    EXPECT_TRUE(world.restingOn("cube").has_value());
  }
  {
    World world(tableSceneWithCubeAt({edge_x + 0.01, 0.0, kCubeRestZ + 0.001}));
    SettleOptions long_enough;
    long_enough.max_time = 6.0;  // tipping starts slowly from a 1 cm overhang
    world.settle(long_enough);
    EXPECT_LT(world.objectBottomZ("cube"), 0.01);  // on the floor
    EXPECT_GT(world.objectPose("cube").translation().x(), edge_x);
    EXPECT_FALSE(world.restingOn("cube").has_value());
  }
}

TEST(WorldTest, ObjectContactsSeeTheSupportUnderARestingCube) {
  World world(tandem_test::tableScene());
  world.settle();
  EXPECT_TRUE(hasContact(world.objectContacts("cube", 0.005), "support/table"));
  EXPECT_FALSE(hasContact(world.objectContacts("cube", 0.005, {"support/table"}), "support/table"));
  world.setObjectPose("cube", makePose({0.45, 0.0, kCubeRestZ + 0.1}));
  EXPECT_TRUE(world.objectContacts("cube", 0.005).empty());
}

}  // namespace
}  // namespace tandem::twin
