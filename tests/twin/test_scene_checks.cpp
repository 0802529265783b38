// checkScene on tandem_test::tableScene() (the Panda on a table, a 5 cm cube,
// alice) and on the UR5 and the small test arm: each error and warning with
// its bodies and its number (depth, gap, displacement, angle).
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/scene_checks.hpp>
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "scene_check_helpers.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

namespace tandem::twin {
namespace {

using tandem_test::boxObject;
using tandem_test::boxSupport;
using tandem_test::kCubeSize;
using tandem_test::kTableTopZ;
using tandem_test::tableScene;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kCubeRestZ = kTableTopZ + 0.5 * kCubeSize;  // m, the cube's centre on the table

using scene_check_test::messages;
using scene_check_test::ofKind;

SceneCheckReport check(const Scene& scene, const SceneCheckOptions& options = {}) {
  const World world(scene);
  return checkScene(world, options);
}

Scene cubeAt(const Eigen::Vector3d& p_W) {
  Scene scene = tableScene();
  scene.objects.front().pose = makePose(p_W);
  return scene;
}

TEST(SceneChecks, TableSceneHasNoErrorAndNoWarning) {
  const SceneCheckReport report = check(tableScene());
  EXPECT_TRUE(report.errors.empty()) << messages(report.errors);
  EXPECT_TRUE(report.warnings.empty()) << messages(report.warnings);
}

// The cube's mesh hull carries the twin's 1 mm collision margin, so its depth
// into the box table reads 1 mm more than its placement, and 2 mm more into
// another mesh (SceneCheckOptions::penetration_tolerance).
constexpr double kHullMargin = 0.001;  // m

TEST(SceneChecks, ObjectSunkIntoTheTableIsAnErrorWithItsDepth) {
  const SceneCheckReport report = check(cubeAt({0.45, 0.0, kCubeRestZ - 0.012}));
  ASSERT_EQ(report.errors.size(), 1u);
  const SceneIssue& e = report.errors.front();
  EXPECT_EQ(e.kind, SceneIssueKind::penetration);
  EXPECT_EQ(e.body_a, "object/cube");
  EXPECT_EQ(e.body_b, "support/table");
  EXPECT_EQ(e.key, "objects[0].pose");
  EXPECT_NEAR(e.value, 0.012 + kHullMargin, 0.0005);
  EXPECT_EQ(e.message, "object \"cube\" penetrates support \"table\" by 1.3 cm");
}

TEST(SceneChecks, PenetrationWithinTheThreeMillimetreToleranceIsTouching) {
  const SceneCheckReport report = check(cubeAt({0.45, 0.0, kCubeRestZ - 0.0015}));
  EXPECT_TRUE(report.errors.empty()) << messages(report.errors);
}

TEST(SceneChecks, ObjectInsideAnotherObjectIsAnError) {
  Scene scene = tableScene();
  scene.objects.push_back(boxObject("block", Eigen::Vector3d::Constant(kCubeSize), 0.1,
                                    makePose({0.45 + kCubeSize - 0.02, 0.0, kCubeRestZ})));
  const SceneCheckReport report = check(scene);
  ASSERT_EQ(report.errors.size(), 1u) << messages(report.errors);
  EXPECT_EQ(report.errors.front().body_a, "object/cube");
  EXPECT_EQ(report.errors.front().body_b, "object/block");
  EXPECT_NEAR(report.errors.front().value, 0.02 + 2 * kHullMargin, 0.0005);
}

TEST(SceneChecks, SupportsOnEachOtherAndOnTheFloorAreFineWhileOverlappingOnesAreErrors) {
  Scene scene = tableScene();
  // A 20 cm box standing on the table, clear of the robot and the cube.
  scene.supports.push_back(boxSupport("box", Eigen::Vector3d::Constant(0.2), makePose({0.65, 0.35, kTableTopZ + 0.1})));
  EXPECT_TRUE(check(scene).errors.empty());

  scene.supports.back().pose = makePose({0.65, 0.35, kTableTopZ + 0.1 - 0.025});  // 2.5 cm into the table
  const SceneCheckReport sunk = check(scene);
  ASSERT_EQ(sunk.errors.size(), 1u) << messages(sunk.errors);
  EXPECT_EQ(sunk.errors.front().body_a, "support/table");
  EXPECT_EQ(sunk.errors.front().body_b, "support/box");
  EXPECT_NEAR(sunk.errors.front().value, 0.025, 0.001);
  EXPECT_EQ(sunk.errors.front().message, "support \"table\" penetrates support \"box\" by 2.5 cm");

  Scene low = tableScene();
  low.supports.front().pose = makePose({0.35, 0.0, 0.5 * kTableTopZ - 0.03});  // 3 cm into the floor
  const auto floor = ofKind(check(low).errors, SceneIssueKind::penetration);
  ASSERT_FALSE(floor.empty());
  EXPECT_EQ(floor.front().body_a, "support/table");
  EXPECT_EQ(floor.front().body_b, "floor");
  EXPECT_NEAR(floor.front().value, 0.03, 0.001);
  EXPECT_EQ(floor.front().message, "support \"table\" penetrates the floor by 3.0 cm");
}

TEST(SceneChecks, SupportInsideAPersonIsAnErrorButLegsUnderATableAreNot) {
  // alice sits at x = 1.5 facing −x: a 30 cm box where her chest is.
  Scene scene = tableScene();
  scene.supports.push_back(boxSupport("crate", Eigen::Vector3d::Constant(0.3), makePose({1.5, 0.0, 0.8})));
  const SceneCheckReport report = check(scene);
  ASSERT_EQ(report.errors.size(), 1u) << messages(report.errors);
  EXPECT_EQ(report.errors.front().body_a, "support/crate");
  EXPECT_EQ(report.errors.front().body_b, "human/alice");
  EXPECT_GT(report.errors.front().value, 0.1);  // m: the chest is 20 cm deep

  // Moved to 1.2 m, her thighs and shins go under the table's edge (0.85 m),
  // which the twin models as a solid block: that is not a mistake.
  Scene closer = tableScene();
  closer.humans.front().pose.translation().x() = 1.2;
  EXPECT_TRUE(check(closer).errors.empty()) << messages(check(closer).errors);
  EXPECT_LT(World(closer).distance("support/table", "human/alice", 0.0), -0.05);
}

TEST(SceneChecks, RobotInsideASupportIsAnErrorAtItsInitialConfiguration) {
  Scene scene = tableScene();
  const Pose X_W_tcp = World(scene).linkPose("panda_hand_tcp");
  scene.supports.push_back(boxSupport("shelf", Eigen::Vector3d::Constant(0.12), makePose(X_W_tcp.translation())));
  const SceneCheckReport report = check(scene);
  ASSERT_FALSE(report.errors.empty());
  for (const SceneIssue& e : report.errors) {
    EXPECT_EQ(e.body_a.rfind("robot/panda_", 0), 0u) << e.message;
    EXPECT_EQ(e.body_b, "support/shelf");
    EXPECT_EQ(e.key, "robot.joints");
    EXPECT_GT(e.value, 0.002);
    EXPECT_NE(e.message.find(" penetrates support \"shelf\" by "), std::string::npos) << e.message;
  }
}

TEST(SceneChecks, ObjectAboveTheTableRestsOnNothingAndFallsWhenTheSceneSettles) {
  const SceneCheckReport report = check(cubeAt({0.45, 0.0, kCubeRestZ + 0.03}));
  EXPECT_TRUE(report.errors.empty());
  const auto floating = ofKind(report.warnings, SceneIssueKind::rests_on_nothing);
  ASSERT_EQ(floating.size(), 1u);
  EXPECT_EQ(floating.front().body_a, "object/cube");
  EXPECT_EQ(floating.front().body_b, "support/table");
  EXPECT_NEAR(floating.front().value, 0.03, 0.001);
  EXPECT_EQ(floating.front().message, "object \"cube\" rests on nothing: 3.0 cm above support \"table\"");
  const auto fell = ofKind(report.warnings, SceneIssueKind::settle_motion);
  ASSERT_EQ(fell.size(), 1u);
  EXPECT_EQ(fell.front().body_a, "object/cube");
  EXPECT_NEAR(fell.front().value, 0.03, 0.005);
}

TEST(SceneChecks, ObjectInTheAirBesideTheTableRestsOnNothingAboveTheFloor) {
  const auto floating =
      ofKind(check(cubeAt({0.45, 0.9, 0.30})).warnings, SceneIssueKind::rests_on_nothing);  // table ends at y = 0.6
  ASSERT_EQ(floating.size(), 1u);
  EXPECT_EQ(floating.front().body_b, "floor");
  EXPECT_NEAR(floating.front().value, 0.30 - 0.5 * kCubeSize, 0.001);
  EXPECT_EQ(floating.front().message, "object \"cube\" rests on nothing: 27.5 cm above the floor");
}

TEST(SceneChecks, ObjectStackedOnAnotherRests) {
  Scene scene = tableScene();
  scene.objects.push_back(
      boxObject("block", Eigen::Vector3d::Constant(kCubeSize), 0.1, makePose({0.45, 0.0, kCubeRestZ + kCubeSize})));
  const SceneCheckReport report = check(scene);
  EXPECT_TRUE(report.errors.empty()) << messages(report.errors);
  EXPECT_TRUE(report.warnings.empty()) << messages(report.warnings);
}

TEST(SceneChecks, ObjectOverTheTableEdgeDoesNotStayWhereItIsPut) {
  // The cube's centre 1.5 cm beyond the table's edge at y = 0.60: it tips off.
  const Eigen::Vector3d p_W{0.45, 0.60 + 0.015, kCubeRestZ};
  const auto moved = ofKind(check(cubeAt(p_W)).warnings, SceneIssueKind::settle_motion);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved.front().body_a, "object/cube");
  EXPECT_GT(moved.front().value, 0.5);  // m: down to the floor
  EXPECT_NE(moved.front().message.find("object \"cube\" does not stay where it is put"), std::string::npos);

  SceneCheckOptions brief;
  brief.settle.max_time = 0.3;  // s: still falling then
  const auto falling = ofKind(check(cubeAt(p_W), brief).warnings, SceneIssueKind::settle_motion);
  ASSERT_EQ(falling.size(), 1u);
  EXPECT_NE(falling.front().message.find("object \"cube\" does not come to rest when the initial scene settles"),
            std::string::npos)
      << falling.front().message;
}

TEST(SceneChecks, ToolFrameTurnedAwayFromTheFlangeGivesTheAngleAndTheFix) {
  Scene scene = tableScene();
  scene.robot.tool_offset =
      makePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(90.0 * kDeg, Eigen::Vector3d::UnitX())));
  const auto tool = ofKind(check(scene).warnings, SceneIssueKind::tool_frame_axis);
  ASSERT_EQ(tool.size(), 1u);
  EXPECT_NEAR(tool.front().value, 90.0 * kDeg, 0.5 * kDeg);
  EXPECT_EQ(tool.front().key, "robot.tool");
  EXPECT_EQ(tool.front().message,
            "the tool frame (link \"panda_hand_tcp\" with robot.tool) has its z axis 90° from the flange's outward "
            "direction (the axis of joint \"panda_joint7\"): rotate the tool frame by -90° about its x axis");

  scene.robot.tool_offset =
      makePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(30.0 * kDeg, Eigen::Vector3d::UnitY())));
  EXPECT_TRUE(ofKind(check(scene).warnings, SceneIssueKind::tool_frame_axis).empty());
}

}  // namespace
}  // namespace tandem::twin
