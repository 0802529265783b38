// World::settle with SettleOptions::judge: only the named objects and the
// objects they touch are simulated and judged, so a body elsewhere that is
// still moving cannot hold the settle to its time cap.
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tandem::twin {
namespace {

using tandem_test::boxObject;
using world_test::kCubeRestZ;
using world_test::kCubeSize;
using world_test::tableSceneWithCubeAt;

// The table scene plus a cube "faller" 10 m above the table's far corner:
// it falls for about 1.4 s, longer than the 1 s cap used here.
Scene sceneWithAFaller() {
  Scene scene = tableSceneWithCubeAt({0.45, 0.0, kCubeRestZ + 0.002});
  scene.objects.push_back(boxObject("faller", Eigen::Vector3d::Constant(kCubeSize), 0.1, makePose({0.0, 0.5, 10.0})));
  return scene;
}

SettleOptions oneSecond(std::vector<std::string> judge = {}) {
  SettleOptions options;
  options.max_time = 1.0;
  options.judge = std::move(judge);
  return options;
}

TEST(WorldSettleJudged, AWholeWorldSettleWaitsForTheFallerAndNamesIt) {
  World world(sceneWithAFaller());
  const SettleReport r = world.settle(oneSecond());
  EXPECT_FALSE(r.at_rest);
  EXPECT_NEAR(r.simulated_time, 1.0, 0.01);
  EXPECT_EQ(r.moving, std::vector<std::string>{"faller"});
  EXPECT_EQ(r.judged, (std::vector<std::string>{"cube", "faller"}));
  EXPECT_GT(r.displacement.at("faller"), 4.0);  // ½ g t² ≈ 4.9 m in 1 s
}

TEST(WorldSettleJudged, JudgingTheCubeIgnoresTheFallerWhichStaysPut) {
  World world(sceneWithAFaller());
  const SettleReport r = world.settle(oneSecond({"cube"}));
  EXPECT_TRUE(r.at_rest);
  EXPECT_NEAR(r.simulated_time, SettleOptions{}.min_time, 0.01);
  EXPECT_EQ(r.judged, std::vector<std::string>{"cube"});
  EXPECT_TRUE(r.moving.empty());
  EXPECT_LT(r.displacement.at("cube"), 0.003);
  EXPECT_EQ(r.displacement.at("faller"), 0.0);
  EXPECT_NEAR(world.objectPose("faller").translation().z(), 10.0, 1e-9);
}

TEST(WorldSettleJudged, ObjectsTouchingTheJudgedOneAreJudgedThroughAChain) {
  // Three cubes stacked on the table, the top one released 2 mm high: the
  // two below touch it (one through the other) and are judged with it; the
  // faller is not.
  Scene scene = sceneWithAFaller();
  for (int k = 1; k <= 2; ++k) {
    scene.objects.push_back(boxObject("stack" + std::to_string(k), Eigen::Vector3d::Constant(kCubeSize), 0.1,
                                      makePose({0.45, 0.0, kCubeRestZ + k * kCubeSize + (k == 2 ? 0.002 : 0.0)})));
  }
  World world(scene);
  const SettleReport r = world.settle(oneSecond({"stack2"}));
  EXPECT_TRUE(r.at_rest);
  EXPECT_EQ(r.judged, (std::vector<std::string>{"cube", "stack1", "stack2"}));
  EXPECT_NEAR(r.displacement.at("stack2"), 0.002, 0.002);
  EXPECT_EQ(r.displacement.at("faller"), 0.0);
}

TEST(WorldSettleJudged, TheJudgedObjectStillFallingIsNamed) {
  World world(sceneWithAFaller());
  const SettleReport r = world.settle(oneSecond({"faller"}));
  EXPECT_FALSE(r.at_rest);
  EXPECT_EQ(r.moving, std::vector<std::string>{"faller"});
  EXPECT_EQ(r.judged, std::vector<std::string>{"faller"});
}

TEST(WorldSettleJudged, AnUnknownNameThrows) {
  World world(sceneWithAFaller());
  EXPECT_THROW(world.settle(oneSecond({"teapot"})), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::twin
