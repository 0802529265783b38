// World::castRay: the nearest body along a segment, ignored bodies, both
// sides of a box and the robot's links, on tandem_test::tableScene().
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

namespace tandem::twin {
namespace {

using world_test::kCubeRestZ;
using world_test::kCubeSize;
using world_test::kTableTopZ;

TEST(WorldTest, CastRayHitsTheNearestBodyAndHonoursIgnore) {
  const World world(tandem_test::tableScene());
  const Eigen::Vector3d from(0.45, 0.0, 1.0);
  const Eigen::Vector3d to(0.45, 0.0, 0.5);
  const RayHit cube = world.castRay(from, to);
  ASSERT_TRUE(cube.hit());
  EXPECT_EQ(cube.body, "object/cube");
  EXPECT_NEAR(cube.fraction, (1.0 - (kTableTopZ + kCubeSize)) / 0.5, 0.005);
  EXPECT_NEAR(cube.point.z(), kTableTopZ + kCubeSize, 0.002);

  const RayHit table = world.castRay(from, to, {"object/cube"});
  ASSERT_TRUE(table.hit());
  EXPECT_EQ(table.body, "support/table");
  EXPECT_NEAR(table.fraction, (1.0 - kTableTopZ) / 0.5, 1e-6);
  EXPECT_NEAR(table.point.z(), kTableTopZ, 1e-6);

  EXPECT_FALSE(world.castRay(from, to, {"object/cube", "support/table"}).hit());
  const RayHit floor = world.castRay(from, {0.45, 0.0, -0.5}, {"object/cube", "support/table"});
  ASSERT_TRUE(floor.hit());
  EXPECT_EQ(floor.body, "floor");
  EXPECT_NEAR(floor.point.z(), 0.0, 1e-6);
}

TEST(WorldTest, CastRayFromEitherSideHitsTheNearFace) {
  const World world(tandem_test::tableScene());
  const RayHit left = world.castRay({0.45, -0.5, kCubeRestZ}, {0.45, 0.5, kCubeRestZ});
  ASSERT_TRUE(left.hit());
  EXPECT_EQ(left.body, "object/cube");
  EXPECT_NEAR(left.point.y(), -0.5 * kCubeSize, 0.002);
  const RayHit right = world.castRay({0.45, 0.5, kCubeRestZ}, {0.45, -0.5, kCubeRestZ});
  ASSERT_TRUE(right.hit());
  EXPECT_NEAR(right.point.y(), 0.5 * kCubeSize, 0.002);
  // A ray that misses everything.
  const RayHit miss = world.castRay({-2.0, -2.0, 2.5}, {2.0, 2.0, 2.5});
  EXPECT_FALSE(miss.hit());
  EXPECT_TRUE(miss.body.empty());
}

TEST(WorldTest, CastRayHitsRobotLinks) {
  const World world(tandem_test::tableScene());
  // Straight down onto the hand from above the arm.
  const Eigen::Vector3d p = world.linkPose("panda_hand").translation();
  const RayHit hit = world.castRay(p + Eigen::Vector3d(0, 0, 1.0), p);
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit.body.rfind("robot/", 0), 0u) << hit.body;
}

}  // namespace
}  // namespace tandem::twin
