// World: the robot's contacts with margins and ignored bodies, and distances
// between bodies, on the demo scenario and on tandem_test::tableScene().
#include <tandem/twin/world.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace tandem::twin {
namespace {

using world_test::hasContact;
using world_test::kCubeRestZ;
using world_test::kCubeSize;
using world_test::kTableTopZ;

// --- robot contacts --------------------------------------------------------

TEST(WorldTest, DemoReadyPoseIsCollisionFree) {
  const World world(tandem_test::demoScenario().scene);
  const auto contacts = world.robotContacts();
  EXPECT_TRUE(contacts.empty()) << contacts.front().body_a << " touches " << contacts.front().body_b;
  EXPECT_FALSE(world.robotInCollision());
}

TEST(WorldTest, HandPushedIntoTheTableTouchesTheTable) {
  const Scene scene = tandem_test::tableScene();
  World world(scene);
  // The TCP 4 cm below the table top, away from the cube.
  world.setJointPositions(tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, 0.70})));
  const auto contacts = world.robotContacts();
  const auto it =
      std::find_if(contacts.begin(), contacts.end(), [](const Contact& c) { return c.body_b == "support/table"; });
  ASSERT_NE(it, contacts.end());
  EXPECT_EQ(it->body_a.rfind("robot/", 0), 0u) << it->body_a;
  EXPECT_LT(it->distance, -0.01);  // the fingers are 4 cm deep at the TCP
  EXPECT_LT(it->point_on_a.z(), kTableTopZ + 1e-3);

  // Ignoring the table leaves nothing else in contact.
  EXPECT_FALSE(hasContact(world.robotContacts(0.0, {"support/table"}), "support/table"));
  EXPECT_FALSE(world.robotInCollision(0.0, {"support/table"}));
}

TEST(WorldTest, NegativeMarginToleratesShallowPenetration) {
  const Scene scene = tandem_test::tableScene();
  World world(scene);
  // Finger tips (9 mm beyond the TCP) 2 mm into the table.
  world.setJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, kTableTopZ + 0.009 - 0.002})));
  EXPECT_TRUE(hasContact(world.robotContacts(0.0), "support/table"));
  EXPECT_FALSE(hasContact(world.robotContacts(-0.005), "support/table"));
}

TEST(WorldTest, PositiveMarginReportsNearbyBodies) {
  const Scene scene = tandem_test::tableScene();
  World world(scene);
  // Finger tips 1 cm above the table.
  world.setJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, kTableTopZ + 0.009 + 0.01})));
  EXPECT_FALSE(hasContact(world.robotContacts(0.0), "support/table"));
  EXPECT_TRUE(hasContact(world.robotContacts(0.02), "support/table"));
}

// --- distances -------------------------------------------------------------

Scene twoCubes() {
  Scene scene = tandem_test::tableScene();
  scene.objects.clear();
  const Eigen::Vector3d size = Eigen::Vector3d::Constant(kCubeSize);
  scene.objects.push_back(tandem_test::boxObject("a", size, 0.1, makePose({0.30, -0.30, kCubeRestZ})));
  // Centres 15 cm apart along y: the facing faces are 10 cm apart.
  scene.objects.push_back(tandem_test::boxObject("b", size, 0.1, makePose({0.30, -0.15, kCubeRestZ})));
  return scene;
}

TEST(WorldTest, DistanceBetweenCubesIsTheGapBetweenTheirFaces) {
  World world(twoCubes());
  EXPECT_NEAR(world.distance("object/a", "object/b"), 0.10, 0.003);
  EXPECT_NEAR(world.distance("object/b", "object/a"), 0.10, 0.003);
  // Farther than max_distance gives max_distance.
  EXPECT_DOUBLE_EQ(world.distance("object/a", "object/b", 0.05), 0.05);
  // Overlapping by 1 cm gives a negative distance.
  world.setObjectPose("b", makePose({0.30, -0.26, kCubeRestZ}));
  const double d = world.distance("object/a", "object/b");
  EXPECT_LT(d, 0.0);
  EXPECT_NEAR(d, -0.01, 0.003);
}

TEST(WorldTest, DistanceOfARestingCubeToItsSupportIsAboutZero) {
  const World world(tandem_test::tableScene());
  EXPECT_NEAR(world.distance("object/cube", "support/table"), 0.0, 0.003);
  EXPECT_NEAR(world.distance("object/cube", "floor"), kTableTopZ, 0.003);
}

}  // namespace
}  // namespace tandem::twin
