// The twin executes a pivot with physics: the kettle, held by its handle, is
// pushed round on the table by a force-limited grasp, with its weight and
// friction simulated; it ends resting on the table, turned as planned, and a
// grasp that cannot hold it is reported as a slip.
#include <tandem/hw/twin_driver.hpp>
#include <tandem/planner/motion/time_parametrization.hpp>
#include <tandem_test/pivot_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace tandem::hw {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// The signed turn (rad) about world z from orientation A to B.
double yawChange(const twin::Pose& A, const twin::Pose& B) {
  const Eigen::Matrix3d R = B.linear() * A.linear().transpose();
  return std::atan2(R(1, 0), R(0, 0));
}

twin::JointTrajectory timed(const tandem_test::KettlePivot& k, const std::vector<Eigen::VectorXd>& waypoints) {
  const auto& names = k.model.jointNames();
  const Eigen::VectorXd accel = planner::defaultAccelerationLimits(*k.scenario.scene.robot.description, names);
  planner::TimeParametrizationOptions o;
  o.velocity_scale = 0.2;
  return planner::timeParametrizeTrapezoidal(waypoints, names, k.model.velocityLimits(), accel, o);
}

/// A twin whose arm starts at q0 with the gripper open around the handle,
/// then closes on the kettle.
std::unique_ptr<TwinDriver> graspedAt(tandem_test::KettlePivot& k, const Eigen::VectorXd& q0, double width) {
  twin::Scene scene = k.scenario.scene;
  for (int j = 0; j < 7; ++j) scene.robot.initial_joints[k.model.jointNames()[static_cast<std::size_t>(j)]] = q0[j];
  auto driver = std::make_unique<TwinDriver>(scene);
  EXPECT_TRUE(driver->gripper({twin::GripperCommand::Kind::close, width, "kettle"}).ok());
  EXPECT_EQ(driver->observe().observation.held_object, std::optional<std::string>("kettle"));
  return driver;
}

struct PivotOutcome {
  double turn{0.0};          ///< rad about the vertical
  double pivot_motion{0.0};  ///< m, horizontal, of the COM's vertical
  double tilt{0.0};          ///< rad, the top vector from the vertical
};

PivotOutcome outcome(const tandem_test::KettlePivot& k, const twin::Pose& before, const twin::Pose& after) {
  PivotOutcome o;
  o.turn = yawChange(before, after);
  const Eigen::Vector3d a = before * k.kettle.com, b = after * k.kettle.com;
  o.pivot_motion = (b - a).head<2>().norm();
  o.tilt = std::acos(std::min(1.0, (after.linear() * k.kettle.top).z()));
  return o;
}

TEST(TwinPivot, HeldKettleEndsOnTheTableTurnedByThePlannedAngle) {
  tandem_test::KettlePivot k;
  twin::World scratch(k.scenario.scene);
  const double angle = -60.0 * kDeg;
  const auto found = k.findPivot(scratch, angle);
  ASSERT_TRUE(found.has_value());
  auto driver = graspedAt(k, found->path.track.waypoints.front(), found->grasp.width);
  const twin::Pose before = driver->observe().observation.objects.at("kettle");

  twin::JointTrajectory pivot = timed(k, found->path.track.waypoints);
  pivot.held_object_on_support = true;
  const Status s = driver->execute(pivot);
  ASSERT_TRUE(s.ok()) << s.message;
  const twin::Pose held = driver->observe().observation.objects.at("kettle");
  const PivotOutcome during = outcome(k, before, held);
  // Tolerance: the grasp spring lags the moving grasp by about 2v/ω (≈ 1 mm at
  // the pivot's speed) and table friction adds F/(mω²) ≈ 1 mm: at the 16 cm
  // handle radius a few mm are well under 3°.
  EXPECT_NEAR(during.turn, angle, 3.0 * kDeg);
  EXPECT_LE(during.pivot_motion, 0.01);
  EXPECT_LE(during.tilt, 2.0 * kDeg);
  EXPECT_TRUE(driver->simulatedWorld().restingOn("kettle").has_value()) << "lifted off or sunk during the pivot";

  // Let go: it stays where the pivot left it.
  ASSERT_TRUE(driver->gripper({twin::GripperCommand::Kind::open, 0.08, "kettle"}).ok());
  const twin::Pose rest = driver->observe().observation.objects.at("kettle");
  const PivotOutcome after = outcome(k, before, rest);
  EXPECT_NEAR(after.turn, angle, 3.0 * kDeg);
  EXPECT_LE(after.pivot_motion, 0.01);
  EXPECT_LE(after.tilt, 2.0 * kDeg);
  const auto on = driver->simulatedWorld().restingOn("kettle");
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(on->body, "support/table");
}

TEST(TwinPivot, WithoutTheFlagTheHeldObjectIsCarriedRigidly) {
  tandem_test::KettlePivot k;
  twin::World scratch(k.scenario.scene);
  const auto found = k.findPivot(scratch, -30.0 * kDeg);
  ASSERT_TRUE(found.has_value());
  auto driver = graspedAt(k, found->path.track.waypoints.front(), found->grasp.width);
  const twin::World& w = driver->simulatedWorld();
  const twin::Pose X_tool_object0 = w.linkPose("panda_hand_tcp").inverse() * w.objectPose("kettle");
  ASSERT_TRUE(driver->execute(timed(k, found->path.track.waypoints)).ok());
  const twin::Pose X_tool_object = w.linkPose("panda_hand_tcp").inverse() * w.objectPose("kettle");
  // Rigid: exactly the grasp offset it had (a physical hold would drift by mm).
  EXPECT_LE((X_tool_object.translation() - X_tool_object0.translation()).norm(), 1e-9);
}

TEST(TwinPivot, PushingTheHeldKettleIntoTheTableAbortsAsASlip) {
  tandem_test::KettlePivot k;
  twin::World scratch(k.scenario.scene);
  const auto found = k.findPivot(scratch, -10.0 * kDeg);
  ASSERT_TRUE(found.has_value());
  const Eigen::VectorXd q0 = found->path.track.waypoints.front();
  auto driver = graspedAt(k, q0, found->grasp.width);
  // The grasp goes 4 cm straight down: the table stops the kettle, the
  // force-limited grasp gives, and the kettle leaves the grasp.
  const twin::Pose X_tool = k.model.chain().toolPose(q0);
  const twin::Pose X_down = Eigen::Translation3d(0.0, 0.0, -0.04) * X_tool;
  const planner::PoseTrackResult down =
      planner::trackStraightLine(k.ik, X_tool, X_down, q0, [](const Eigen::VectorXd&) { return true; });
  ASSERT_TRUE(down.solved()) << down.reason;
  twin::JointTrajectory push = timed(k, down.waypoints);
  push.held_object_on_support = true;
  const Status s = driver->execute(push);
  EXPECT_EQ(s.code, ErrorCode::aborted);
  EXPECT_NE(s.message.find("slip: 'kettle' moved"), std::string::npos) << s.message;
  // The twin holds it rigidly again where it slipped to, still reporting it held.
  EXPECT_EQ(driver->observe().observation.held_object, std::optional<std::string>("kettle"));
  EXPECT_FALSE(driver->simulatedWorld().inPhysicalHold());
}

TEST(WorldPhysicalHold, NeedsAHeldObject) {
  tandem_test::KettlePivot k;
  twin::World world(k.scenario.scene);
  EXPECT_THROW(world.beginPhysicalHold(), std::logic_error);
  EXPECT_THROW((void)world.stepPhysicalHold(0.01), std::logic_error);
  world.endPhysicalHold();  // a no-op outside a hold
  EXPECT_FALSE(world.inPhysicalHold());
}

}  // namespace
}  // namespace tandem::hw
