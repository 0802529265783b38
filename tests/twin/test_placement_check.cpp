// Placement verification by settling a cloned twin: a box on its face stays,
// a tilted box or one whose COM overhangs the table falls.
#include <tandem/twin/placement_check.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace {

using tandem::twin::makePose;
using tandem::twin::PlacementCheck;
using tandem::twin::verifyPlacementBySettle;
using tandem::twin::World;

// 6 x 6 x 12 cm, 0.2 kg, parked on the table away from the robot's arm.
constexpr double kHalfX = 0.03, kHalfZ = 0.06;

tandem::twin::Scene sceneWithBlock() {
  auto scene = tandem_test::tableScene();
  scene.objects.push_back(tandem_test::boxObject("block", {2 * kHalfX, 2 * kHalfX, 2 * kHalfZ}, 0.2,
                                                 makePose({0.5, 0.4, tandem_test::kTableTopZ + kHalfZ})));
  return scene;
}

TEST(PlacementCheck, BoxStandingOnItsFaceStays) {
  const World world(sceneWithBlock());
  const auto X = makePose({0.6, 0.3, tandem_test::kTableTopZ + kHalfZ});
  const PlacementCheck check = verifyPlacementBySettle(world, "block", X);
  EXPECT_TRUE(check.at_rest);
  EXPECT_TRUE(check.stayed);
  // It does not slide or tip: under 1 mm across the table. Vertically it
  // may rise by about the collision margin Bullet keeps around every shape
  // (1 mm each, twin/src/world_build.cpp), hence the looser bound there.
  const Eigen::Vector3d moved = check.X_W_settled.translation() - X.translation();
  EXPECT_LT(moved.head<2>().norm(), 1e-3);
  EXPECT_LT(std::abs(moved.z()), 2.5e-3);
  EXPECT_LT(check.rotation, 1e-2);
  // The caller's world did not move.
  EXPECT_NEAR(
      (world.objectPose("block").translation() - Eigen::Vector3d(0.5, 0.4, tandem_test::kTableTopZ + kHalfZ)).norm(),
      0.0, 1e-12);
}

TEST(PlacementCheck, BoxTiltedOntoAnEdgeFalls) {
  // Tilted 60° about x, resting on one bottom edge: that edge is at
  // y = -hy cos60 + hz sin60 = 3.7 cm beside the COM, so the block topples
  // onto its long side (a further 30°).
  const World world(sceneWithBlock());
  const double tilt = 60.0 * std::numbers::pi / 180.0;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()));
  // Height of the lowest corner below the centre: the box's support along -z.
  const double drop = kHalfX * std::sin(tilt) + kHalfZ * std::cos(tilt);
  const auto X = makePose({0.6, 0.3, tandem_test::kTableTopZ + drop}, q);
  const PlacementCheck check = verifyPlacementBySettle(world, "block", X);
  EXPECT_FALSE(check.stayed);
  EXPECT_GT(check.rotation, 0.3);
}

TEST(PlacementCheck, BoxWithItsComBeyondTheTableEdgeFalls) {
  // The table's +x edge is at x = 0.85; the block's centre 2 cm beyond it.
  const World world(sceneWithBlock());
  const auto X = makePose({0.87, 0.3, tandem_test::kTableTopZ + kHalfZ});
  const PlacementCheck check = verifyPlacementBySettle(world, "block", X);
  EXPECT_FALSE(check.stayed);
  EXPECT_GT(check.displacement, 0.05);
}

TEST(PlacementCheck, UnknownObjectOrNegativeThresholdThrows) {
  const World world(sceneWithBlock());
  EXPECT_THROW((void)verifyPlacementBySettle(world, "nope", makePose({0.6, 0.3, 0.8})), std::invalid_argument);
  tandem::twin::PlacementCheckOptions bad;
  bad.max_rotation = -1.0;
  EXPECT_THROW((void)verifyPlacementBySettle(world, "block", makePose({0.6, 0.3, 0.8}), bad), std::invalid_argument);
}

}  // namespace
