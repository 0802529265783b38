// Expectations measured on the world after a run: faces_eye and
// hidden_from from a human's eye (alignment and a render with everything
// drawn, the Mightability see map), the top's tilt, the hold and the grasp
// offset. Small worlds built directly from tableScene(); numbers with
// tolerances, independently computed where the geometry allows.
#include <tandem/behaviors/expectations.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace tandem::behaviors {
namespace {

using tandem_test::kCubeSize;
using tandem_test::kTableTopZ;
using twin::makePose;

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector3d kCubeCentre{0.45, 0.0, kTableTopZ + 0.5 * kCubeSize};

Eigen::Quaterniond yaw(double rad) { return Eigen::Quaterniond(Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ())); }

/// One object expectation on the cube.
twin::Expectations expect(const twin::ObjectExpectation& e) {
  twin::Expectations all;
  all.objects.push_back(e);
  all.objects.back().object = "cube";
  return all;
}

/// The single result of checking `e` on `world` (no steps ran).
ExpectationResult checkOne(const twin::ObjectExpectation& e, const twin::World& world) {
  const std::vector<ExpectationResult> r = checkExpectations(expect(e), world, RunReport{});
  EXPECT_EQ(r.size(), 1u);
  if (r.empty()) return {};
  std::printf("  %s %s: %s\n", r.front().check.c_str(), r.front().passed ? "passed" : "failed",
              r.front().detail.c_str());
  return r.front();
}

/// Φ by hand: the angle between the cube's front (+x turned by `yaw_rad`)
/// and the line from its centre to alice's eye.
double frontAngleByHand(const twin::Scene& scene, double yaw_rad) {
  const Eigen::Vector3d eye = twin::humanFrames(*scene.findHuman("alice")).X_W_eye.translation();
  const Eigen::Vector3d front(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  return std::acos(front.dot((eye - kCubeCentre).normalized()));
}

bool mentions(const std::string& text, const std::string& fragment) { return text.find(fragment) != std::string::npos; }

// --- faces_eye ----------------------------------------------------------------

TEST(FacesEyeExpectation, CubeInPlainViewFacingTheEyePasses) {
  const twin::Scene scene = tandem_test::tableScene();
  const twin::World world(scene);
  twin::ObjectExpectation e;
  e.faces_eye = "alice";
  const ExpectationResult r = checkOne(e, world);
  EXPECT_EQ(r.check, "faces_eye");
  EXPECT_TRUE(r.passed) << r.detail;
  // The front looks up the line of sight but for the eye's height above the
  // cube: Φ is that elevation angle.
  const double phi = frontAngleByHand(scene, 0.0);
  EXPECT_GT(phi, 10.0 * kDeg);
  EXPECT_LT(phi, 40.0 * kDeg);
  char front[32];
  std::snprintf(front, sizeof front, "front %.1f deg", phi / kDeg);
  EXPECT_TRUE(mentions(r.detail, front)) << r.detail << " vs " << front;
  EXPECT_TRUE(mentions(r.detail, "from alice's eye, limits 60/60")) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "min 0.90")) << r.detail;
}

TEST(FacesEyeExpectation, CubeTurnedAwayFailsNamingTheFrontAngle) {
  twin::Scene scene = tandem_test::tableScene();
  scene.objects[0].pose = makePose(kCubeCentre, yaw(120.0 * kDeg));
  const twin::World world(scene);
  twin::ObjectExpectation e;
  e.faces_eye = "alice";
  const ExpectationResult r = checkOne(e, world);
  EXPECT_FALSE(r.passed) << r.detail;
  const double phi = frontAngleByHand(scene, 120.0 * kDeg);
  EXPECT_GT(phi, 100.0 * kDeg);
  char front[32];
  std::snprintf(front, sizeof front, "front %.1f deg", phi / kDeg);
  EXPECT_TRUE(mentions(r.detail, front)) << r.detail << " vs " << front;
  // Still in plain view: only the angle fails.
  EXPECT_TRUE(mentions(r.detail, "visible 1.000") || mentions(r.detail, "visible 0.9")) << r.detail;
}

TEST(FacesEyeExpectation, WiderFrontLimitAcceptsTheTurnedCube) {
  twin::Scene scene = tandem_test::tableScene();
  scene.objects[0].pose = makePose(kCubeCentre, yaw(120.0 * kDeg));
  const twin::World world(scene);
  twin::ObjectExpectation e;
  e.faces_eye = "alice";
  e.max_front_angle = std::min(std::numbers::pi, frontAngleByHand(scene, 120.0 * kDeg) + 2.0 * kDeg);
  e.max_top_angle = std::numbers::pi;
  EXPECT_TRUE(checkOne(e, world).passed) << checkOne(e, world).detail;
}

/// tableScene() with a box `screen` standing on the table between alice and
/// the cube: 4 cm thick, 40 cm wide, 30 cm tall, at x = 0.70 m.
twin::Scene screenedScene(double height = 0.30) {
  twin::Scene scene = tandem_test::tableScene();
  scene.supports.push_back(
      tandem_test::boxSupport("screen", {0.04, 0.40, height}, makePose({0.70, 0.0, kTableTopZ + 0.5 * height})));
  return scene;
}

TEST(FacesEyeExpectation, CubeBehindAScreenFailsOnTheVisibleFraction) {
  const twin::World world(screenedScene());
  twin::ObjectExpectation e;
  e.faces_eye = "alice";
  const ExpectationResult r = checkOne(e, world);
  EXPECT_FALSE(r.passed) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "visible 0.000")) << r.detail;
}

TEST(FacesEyeExpectation, TheRobotsArmOccludesToo) {
  twin::Scene scene = tandem_test::tableScene();
  // The TCP 12 cm in front of the cube, on alice's side, at its height: the
  // hand sits in the line of sight.
  scene.robot.initial_joints =
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp(kCubeCentre + Eigen::Vector3d(0.12, 0.0, 0.08)));
  const twin::World world(scene);
  twin::ObjectExpectation e;
  e.faces_eye = "alice";
  e.min_visible_fraction = 0.99;
  const ExpectationResult r = checkOne(e, world);
  EXPECT_FALSE(r.passed) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "min 0.99")) << r.detail;
  // Partly hidden by the hand (the same cube without the arm there is 1.000).
  const std::size_t at = r.detail.find("visible ");
  ASSERT_NE(at, std::string::npos) << r.detail;
  const double visible = std::stod(r.detail.substr(at + 8));
  EXPECT_GT(visible, 0.3) << r.detail;
  EXPECT_LT(visible, 0.95) << r.detail;
}

// --- hidden_from ----------------------------------------------------------------

TEST(HiddenFromExpectation, CubeBehindAScreenPasses) {
  const twin::World world(screenedScene());
  twin::ObjectExpectation e;
  e.hidden_from = "alice";
  const ExpectationResult r = checkOne(e, world);
  EXPECT_EQ(r.check, "hidden_from");
  EXPECT_TRUE(r.passed) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "visible 0.000 from alice's eye, max 0.05")) << r.detail;
}

TEST(HiddenFromExpectation, CubeInPlainViewFails) {
  const twin::World world(tandem_test::tableScene());
  twin::ObjectExpectation e;
  e.hidden_from = "alice";
  const ExpectationResult r = checkOne(e, world);
  EXPECT_FALSE(r.passed) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "max 0.05")) << r.detail;
}

TEST(HiddenFromExpectation, CubeBehindTheHumanIsOutsideTheFieldOfView) {
  twin::Scene scene = tandem_test::tableScene();
  scene.objects[0].pose = makePose({2.2, 0.0, 0.025});  // on the floor, 70 cm behind alice's back
  const twin::World world(scene);
  twin::ObjectExpectation e;
  e.hidden_from = "alice";
  const ExpectationResult r = checkOne(e, world);
  EXPECT_TRUE(r.passed) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "outside the field of view")) << r.detail;
}

TEST(HiddenFromExpectation, EffortLevelsOfTheSeeMap) {
  // Behind a low screen the cube is hidden where alice sits, but standing up
  // (whole_body) she looks over it.
  const twin::World world(screenedScene(0.15));
  twin::ObjectExpectation e;
  e.hidden_from = "alice";
  e.hidden_effort = twin::SeeEffort::none;
  const ExpectationResult seated = checkOne(e, world);
  EXPECT_TRUE(seated.passed) << seated.detail;
  e.hidden_effort = twin::SeeEffort::whole_body;
  const ExpectationResult standing = checkOne(e, world);
  EXPECT_FALSE(standing.passed) << standing.detail;
  EXPECT_TRUE(mentions(standing.detail, "must stay unseen up to whole_body")) << standing.detail;
}

// --- top tilt ---------------------------------------------------------------------

TEST(TopTiltExpectation, UprightAndLyingCube) {
  twin::Scene scene = tandem_test::tableScene();
  const twin::World upright(scene);
  twin::ObjectExpectation e;
  e.max_top_tilt = 5.0 * kDeg;
  ExpectationResult r = checkOne(e, upright);
  EXPECT_TRUE(r.passed) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "top 0.0 deg from world up, max 5.0 deg")) << r.detail;

  // Tilted 30° about y, then laid on its side (90° about x).
  scene.objects[0].pose =
      makePose(kCubeCentre, Eigen::Quaterniond(Eigen::AngleAxisd(30.0 * kDeg, Eigen::Vector3d::UnitY())));
  const twin::World tilted(scene);
  r = checkOne(e, tilted);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(mentions(r.detail, "top 30.0 deg")) << r.detail;

  scene.objects[0].pose =
      makePose(kCubeCentre, Eigen::Quaterniond(Eigen::AngleAxisd(90.0 * kDeg, Eigen::Vector3d::UnitX())));
  const twin::World lying(scene);
  twin::ObjectExpectation side;
  side.min_top_tilt = 80.0 * kDeg;
  r = checkOne(side, lying);
  EXPECT_EQ(r.check, "min_top_tilt");
  EXPECT_TRUE(r.passed) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "top 90.0 deg from world up, min 80.0 deg")) << r.detail;
  EXPECT_FALSE(checkOne(side, upright).passed);
}

// --- held and grasp offset ------------------------------------------------------------

/// The belief after the twin closed its gripper with the TCP `above` m over
/// the cube's centre (top-down), as the sequencer would sync it.
std::unique_ptr<twin::World> afterGrasp(double above) {
  twin::Scene scene = tandem_test::tableScene();
  scene.robot.initial_joints =
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp(kCubeCentre + Eigen::Vector3d(0, 0, above)));
  scene.robot.initial_joints["panda_finger_joint1"] = 0.04;
  hw::TwinDriver driver(scene);
  twin::GripperCommand close;
  close.kind = twin::GripperCommand::Kind::close;
  close.width = kCubeSize;
  close.object = "cube";
  EXPECT_TRUE(driver.gripper(close).ok());
  const hw::ObserveResult seen = driver.observe();
  EXPECT_TRUE(seen.status.ok());
  auto belief = std::make_unique<twin::World>(scene);
  belief->sync(seen.observation);
  return belief;
}

TEST(HeldExpectation, HeldAfterAGraspInTheTwinAndNotBefore) {
  const auto grasped = afterGrasp(0.01);
  twin::ObjectExpectation e;
  e.held = true;
  ExpectationResult r = checkOne(e, *grasped);
  EXPECT_EQ(r.check, "held");
  EXPECT_TRUE(r.passed) << r.detail;
  EXPECT_TRUE(mentions(r.detail, "the gripper holds cube, expected held")) << r.detail;
  e.held = false;
  EXPECT_FALSE(checkOne(e, *grasped).passed);

  const twin::World untouched(tandem_test::tableScene());
  r = checkOne(e, untouched);
  EXPECT_TRUE(r.passed) << r.detail;
  e.held = true;
  r = checkOne(e, untouched);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(mentions(r.detail, "the gripper holds nothing, expected held")) << r.detail;
}

/// The number after "TCP " in a grasp-offset message (m).
double reportedOffset(const std::string& detail) {
  const std::size_t at = detail.find("TCP ");
  return at == std::string::npos ? -1.0 : std::stod(detail.substr(at + 4));
}

TEST(GraspOffsetExpectation, MeasuresTheTcpToTheCentreOfMass) {
  const auto grasped = afterGrasp(0.015);
  // By hand: the TCP by forward kinematics of the synced joints, the cube's
  // centre (its centre of mass) where the twin left it.
  const twin::Scene& scene = grasped->scene();
  const double by_hand = (tandem_test::toolPose(scene, grasped->jointPositions()).translation() -
                          grasped->objectPose("cube").translation())
                             .norm();
  EXPECT_NEAR(by_hand, 0.015, 0.002);  // the IK target, less the cube's settling on the table
  twin::ObjectExpectation e;
  e.min_grasp_offset = 0.010;
  e.max_grasp_offset = 0.020;
  const std::vector<ExpectationResult> r = checkExpectations(expect(e), *grasped, RunReport{});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].check, "min_grasp_offset");
  EXPECT_TRUE(r[0].passed) << r[0].detail;
  EXPECT_TRUE(r[1].passed) << r[1].detail;
  EXPECT_NEAR(reportedOffset(r[0].detail), by_hand, 1e-4) << r[0].detail;
  EXPECT_TRUE(mentions(r[0].detail, "m from the centre of mass, min 0.0100 m")) << r[0].detail;
  EXPECT_TRUE(mentions(r[1].detail, "m from the centre of mass, max 0.0200 m")) << r[1].detail;

  e.min_grasp_offset.reset();
  e.max_grasp_offset = 0.005;
  const ExpectationResult tight = checkOne(e, *grasped);
  EXPECT_FALSE(tight.passed);
  EXPECT_NEAR(reportedOffset(tight.detail), by_hand, 1e-4) << tight.detail;
}

TEST(GraspOffsetExpectation, AnObjectNotHeldHasNoOffset) {
  const twin::World untouched(tandem_test::tableScene());
  twin::ObjectExpectation e;
  e.max_grasp_offset = 0.5;
  const ExpectationResult r = checkOne(e, untouched);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(mentions(r.detail, "not held (the gripper holds nothing)")) << r.detail;
}

// --- the file format --------------------------------------------------------------------

TEST(ExpectationKeysFile, ValuesAndDefaults) {
  const twin::Scenario s = twin::loadScenario(std::string(TANDEM_TEST_DATA_DIR) + "/scenarios/expectations_view.yaml",
                                              twin::AssetResolver{});
  ASSERT_EQ(s.expectations.objects.size(), 3u);
  const twin::ObjectExpectation& shown = s.expectations.objects[0];
  EXPECT_EQ(shown.faces_eye, "alice");
  EXPECT_NEAR(shown.max_front_angle, 60.0 * kDeg, 1e-12);  // default
  EXPECT_NEAR(shown.max_top_angle, 45.0 * kDeg, 1e-12);
  EXPECT_NEAR(shown.min_visible_fraction, 0.9, 1e-12);  // default
  ASSERT_TRUE(shown.held.has_value());
  EXPECT_TRUE(*shown.held);
  EXPECT_NEAR(*shown.max_grasp_offset, 0.03, 1e-12);
  EXPECT_FALSE(shown.min_grasp_offset.has_value());
  const twin::ObjectExpectation& hidden = s.expectations.objects[1];
  EXPECT_EQ(hidden.hidden_from, "alice");
  EXPECT_NEAR(hidden.max_visible_fraction, 0.05, 1e-12);  // default
  ASSERT_TRUE(hidden.hidden_effort.has_value());
  EXPECT_EQ(*hidden.hidden_effort, twin::SeeEffort::torso);
  EXPECT_NEAR(*hidden.max_top_tilt, 10.0 * kDeg, 1e-12);
  const twin::ObjectExpectation& lying = s.expectations.objects[2];
  EXPECT_TRUE(lying.faces_eye.empty());
  EXPECT_TRUE(lying.hidden_from.empty());
  EXPECT_FALSE(lying.hidden_effort.has_value());
  EXPECT_NEAR(*lying.min_top_tilt, 80.0 * kDeg, 1e-12);
  EXPECT_FALSE(*lying.held);
}

}  // namespace
}  // namespace tandem::behaviors
