// The Driver conformance suite, run against every implementation (STYLE.md
// item 10): TwinDriver, and GrpcDriver against an in-process TwinServer over
// loopback TCP (tandem_test/served_twin.hpp). To add a driver, add a
// DriverUnderTest to the instantiation at the end, with a factory that
// returns a fresh driver whose world is tandem_test::tableScene() (the Panda
// in its ready pose on a table, a 5 cm cube at (0.45, 0, 0.765), a seated
// person): every test builds its own driver and assumes that scene.
#include "driver_fixtures.hpp"

#include <tandem/hw/twin_driver.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>
#include <tandem_test/served_twin.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace tandem::hw {
namespace {

using tandem_test::kCubeSize;
using tandem_test::kTableTopZ;
using twin::JointPositions;
using twin::JointTrajectory;
using twin::Pose;

using tandem_test::configurations;
using tandem_test::Configurations;
using tandem_test::kCubeRestZ;
using tandem_test::maxJointError;
using tandem_test::through;

using DriverFactory = std::function<std::unique_ptr<Driver>()>;

struct DriverUnderTest {
  std::string name;  ///< the instantiation's name in test output
  DriverFactory make;
};

// gtest prints the parameter in test listings and failures.
void PrintTo(const DriverUnderTest& d, std::ostream* os) { *os << d.name; }

// --- the conformance suite -------------------------------------------------

class DriverConformanceTest : public ::testing::TestWithParam<DriverUnderTest> {
 protected:
  void SetUp() override {
    driver_ = GetParam().make();
    ASSERT_NE(driver_, nullptr);
  }

  twin::Observation observe() {
    const ObserveResult r = driver_->observe();
    EXPECT_TRUE(r.status.ok()) << r.status.message;
    return r.observation;
  }

  /// execute() must reject `t` with a message and leave the robot and the
  /// objects exactly where they were.
  void expectRejectedWithoutMotion(const JointTrajectory& t) {
    const twin::Observation before = observe();
    int feedback_calls = 0;
    const Status s = driver_->execute(t, [&](const ExecutionFeedback&) { ++feedback_calls; });
    EXPECT_EQ(s.code, ErrorCode::rejected) << toString(s.code) << ": " << s.message;
    EXPECT_FALSE(s.message.empty());
    EXPECT_EQ(feedback_calls, 0);
    const twin::Observation after = observe();
    EXPECT_EQ(after.joints, before.joints);
    EXPECT_LT((after.objects.at("cube").matrix() - before.objects.at("cube").matrix()).norm(), 1e-12);
  }

  /// Runs the trajectory and requires success.
  void run(const JointTrajectory& t) {
    const Status s = driver_->execute(t);
    ASSERT_TRUE(s.ok()) << toString(s.code) << ": " << s.message;
  }

  /// Ready → pregrasp → grasp, then close on the cube.
  void graspCube() {
    const Configurations& c = configurations();
    ASSERT_NO_FATAL_FAILURE(run(through({c.ready, c.pregrasp, c.grasp})));
    const Status s = driver_->gripper({twin::GripperCommand::Kind::close, kCubeSize, "cube"});
    ASSERT_TRUE(s.ok()) << s.message;
  }

  std::unique_ptr<Driver> driver_;
  const twin::Scene scene_ = tandem_test::tableScene();
};

TEST_P(DriverConformanceTest, InfoListsTheSevenArmJointsWithTheirLimits) {
  const DriverInfo info = driver_->info();
  EXPECT_FALSE(info.name.empty());
  EXPECT_EQ(info.protocol_version, "tandem.hw.v1");
  ASSERT_EQ(info.joints.size(), 7u);
  const auto names = tandem_test::pandaArmJoints();
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(info.joints[i].name, names[i]);
    const twin::Joint* j = scene_.robot.description->findJoint(names[i]);
    ASSERT_NE(j, nullptr);
    EXPECT_DOUBLE_EQ(info.joints[i].lower, j->limits.lower) << names[i];
    EXPECT_DOUBLE_EQ(info.joints[i].upper, j->limits.upper) << names[i];
    EXPECT_GT(info.joints[i].max_velocity, 0.0) << names[i];
  }
  // Spot checks against the Panda datasheet values in the URDF (rad).
  EXPECT_DOUBLE_EQ(info.joints[0].lower, -2.8973);
  EXPECT_DOUBLE_EQ(info.joints[3].upper, -0.0698);
  EXPECT_DOUBLE_EQ(info.joints[5].upper, 3.7525);
  EXPECT_DOUBLE_EQ(info.gripper.max_width, 0.08);
  EXPECT_EQ(info.gripper.finger_joints, std::vector<std::string>{"panda_finger_joint1"});
}

TEST_P(DriverConformanceTest, ObserveReturnsJointsObjectsAndHumans) {
  const twin::Observation o = observe();
  EXPECT_LT(maxJointError(o.joints, configurations().ready), 1e-9);
  ASSERT_EQ(o.objects.count("cube"), 1u);
  const Pose& cube = o.objects.at("cube");
  EXPECT_NEAR(cube.translation().x(), 0.45, 0.003);
  EXPECT_NEAR(cube.translation().y(), 0.0, 0.003);
  EXPECT_NEAR(cube.translation().z(), kCubeRestZ, 0.003);
  ASSERT_EQ(o.humans.count("alice"), 1u);
  EXPECT_LT((o.humans.at("alice").translation() - Eigen::Vector3d(1.50, 0.0, 0.0)).norm(), 1e-9);
  EXPECT_FALSE(o.held_object.has_value());
}

TEST_P(DriverConformanceTest, ObserveStampDoesNotGoBackwards) {
  const double t0 = observe().stamp;
  const Configurations& c = configurations();
  ASSERT_NO_FATAL_FAILURE(run(through({c.ready, c.pregrasp})));
  EXPECT_GE(observe().stamp, t0);
}

TEST_P(DriverConformanceTest, RejectsUnknownJointName) {
  JointTrajectory t = through({configurations().ready, configurations().pregrasp});
  t.joint_names[2] = "panda_joint9";
  expectRejectedWithoutMotion(t);
}

TEST_P(DriverConformanceTest, RejectsAJointNotListedInInfo) {
  // The finger joint is moved by gripper(), not by trajectories.
  JointTrajectory t = through({configurations().ready, configurations().pregrasp});
  t.joint_names[6] = "panda_finger_joint1";
  for (auto& p : t.positions) p[6] = 0.02;
  expectRejectedWithoutMotion(t);
}

TEST_P(DriverConformanceTest, RejectsAPointOfTheWrongSize) {
  JointTrajectory t = through({configurations().ready, configurations().pregrasp, configurations().grasp});
  t.positions[1].conservativeResize(6);
  expectRejectedWithoutMotion(t);
}

TEST_P(DriverConformanceTest, RejectsNaNPositions) {
  JointTrajectory t = through({configurations().ready, configurations().pregrasp});
  t.positions[1][3] = std::numeric_limits<double>::quiet_NaN();
  expectRejectedWithoutMotion(t);
  t.positions[1][3] = std::numeric_limits<double>::infinity();
  expectRejectedWithoutMotion(t);
}

TEST_P(DriverConformanceTest, RejectsOutOfLimitPositions) {
  JointTrajectory t = through({configurations().ready, configurations().pregrasp});
  t.positions[1][3] = 0.0;  // panda_joint4's upper limit is −0.0698 rad
  expectRejectedWithoutMotion(t);
  t.positions[1][3] = configurations().pregrasp.at("panda_joint4");
  t.positions[1][0] = -2.8973 - 0.01;  // panda_joint1 below its lower limit
  expectRejectedWithoutMotion(t);
}

TEST_P(DriverConformanceTest, RejectsTimesThatDoNotStrictlyIncrease) {
  JointTrajectory t = through({configurations().ready, configurations().pregrasp, configurations().grasp});
  t.time_from_start = {0.0, 1.0, 1.0};
  expectRejectedWithoutMotion(t);
  t.time_from_start = {0.0, 2.0, 1.0};
  expectRejectedWithoutMotion(t);
  t.time_from_start = {0.0, std::numeric_limits<double>::quiet_NaN(), 2.0};
  expectRejectedWithoutMotion(t);
}

TEST_P(DriverConformanceTest, RejectsTimesOfTheWrongCount) {
  JointTrajectory t = through({configurations().ready, configurations().pregrasp});
  t.time_from_start.pop_back();
  expectRejectedWithoutMotion(t);
}

TEST_P(DriverConformanceTest, RejectsAnEmptyTrajectory) {
  JointTrajectory t;
  t.joint_names = tandem_test::pandaArmJoints();
  expectRejectedWithoutMotion(t);
}

TEST_P(DriverConformanceTest, ValidTrajectoryEndsAtItsLastPointWithIncreasingFeedback) {
  const Configurations& c = configurations();
  const JointTrajectory t = through({c.ready, c.pregrasp, c.grasp});
  std::vector<ExecutionFeedback> feedback;
  const Status s = driver_->execute(t, [&](const ExecutionFeedback& f) { feedback.push_back(f); });
  ASSERT_TRUE(s.ok()) << toString(s.code) << ": " << s.message;
  EXPECT_LT(maxJointError(observe().joints, c.grasp), 1e-9);

  ASSERT_GE(feedback.size(), 2u);
  for (std::size_t k = 1; k < feedback.size(); ++k) {
    EXPECT_GT(feedback[k].time_from_start, feedback[k - 1].time_from_start) << "at feedback " << k;
  }
  EXPECT_GE(feedback.front().time_from_start, t.time_from_start.front());
  EXPECT_NEAR(feedback.back().time_from_start, t.duration(), 1e-9);
  EXPECT_LT(maxJointError(feedback.back().positions, c.grasp), 1e-9);
  // Feedback at the middle waypoint's time reports (about) that waypoint.
  for (const auto& f : feedback) {
    if (std::abs(f.time_from_start - 1.0) < 1e-9) { EXPECT_LT(maxJointError(f.positions, c.pregrasp), 1e-6); }
  }
}

TEST_P(DriverConformanceTest, CancelBeforeStartAbortsWithoutMoving) {
  const Configurations& c = configurations();
  const twin::Observation before = observe();
  CancelToken cancel;
  cancel.cancel();
  const Status s = driver_->execute(through({c.ready, c.pregrasp}), {}, &cancel);
  EXPECT_EQ(s.code, ErrorCode::aborted) << s.message;
  EXPECT_EQ(observe().joints, before.joints);
}

TEST_P(DriverConformanceTest, CancelDuringExecutionStopsShortOfTheEnd) {
  const Configurations& c = configurations();
  CancelToken cancel;
  double last_feedback = -1.0;
  const Status s = driver_->execute(
      through({c.ready, c.pregrasp, c.grasp}),
      [&](const ExecutionFeedback& f) {
        last_feedback = f.time_from_start;
        if (f.time_from_start >= 0.5) cancel.cancel();
      },
      &cancel);
  EXPECT_EQ(s.code, ErrorCode::aborted) << s.message;
  EXPECT_GE(last_feedback, 0.5);
  EXPECT_LT(last_feedback, 1.0);
  EXPECT_GT(maxJointError(observe().joints, c.grasp), 0.01);
}

TEST_P(DriverConformanceTest, DrivingTheHandIntoTheTableAbortsNamingTheBodies) {
  const Configurations& c = configurations();
  const Status s = driver_->execute(through({c.ready, c.into_table}));
  EXPECT_EQ(s.code, ErrorCode::aborted) << s.message;
  EXPECT_NE(s.message.find("support/table"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("robot/"), std::string::npos) << s.message;
  // It stopped before the end, at the contact.
  EXPECT_GT(maxJointError(observe().joints, c.into_table), 1e-3);
}

TEST_P(DriverConformanceTest, GraspCarryAndReleaseTheCube) {
  const Configurations& c = configurations();
  ASSERT_NO_FATAL_FAILURE(graspCube());
  twin::Observation o = observe();
  ASSERT_EQ(o.held_object, std::optional<std::string>("cube"));
  EXPECT_NEAR(o.gripper_width, kCubeSize, 1e-3);
  const Pose X_tcp_cube = tandem_test::toolPose(scene_, o.joints).inverse() * o.objects.at("cube");

  // Lift 15 cm: the cube moves with the hand.
  ASSERT_NO_FATAL_FAILURE(run(through({c.grasp, c.lift})));
  o = observe();
  ASSERT_EQ(o.held_object, std::optional<std::string>("cube"));
  EXPECT_NEAR(o.objects.at("cube").translation().z(), kCubeRestZ + 0.15, 0.003);
  const Pose X_tcp_cube_lifted = tandem_test::toolPose(scene_, o.joints).inverse() * o.objects.at("cube");
  EXPECT_LT((X_tcp_cube_lifted.matrix() - X_tcp_cube.matrix()).norm(), 1e-6);

  // Carry it over and lower it to 5 mm above the table, then release.
  ASSERT_NO_FATAL_FAILURE(run(through({c.lift, c.place_above, c.place})));
  const Status open = driver_->gripper({twin::GripperCommand::Kind::open, 0.08, ""});
  ASSERT_TRUE(open.ok()) << open.message;
  o = observe();
  EXPECT_FALSE(o.held_object.has_value());
  const Pose& cube = o.objects.at("cube");
  EXPECT_NEAR(cube.translation().x(), 0.45, 0.005);
  EXPECT_NEAR(cube.translation().y(), -0.25, 0.005);
  EXPECT_NEAR(cube.translation().z(), kCubeRestZ, 0.003);  // resting on the table
  EXPECT_GT(cube.linear().col(2).z(), 0.999);              // and upright
  EXPECT_NEAR(o.gripper_width, 0.08, 1e-3);

  // Released, it no longer follows the arm.
  ASSERT_NO_FATAL_FAILURE(run(through({c.place, c.place_above})));
  EXPECT_LT((observe().objects.at("cube").translation() - cube.translation()).norm(), 1e-3);
}

TEST_P(DriverConformanceTest, CloseOnNothingHoldsNothing) {
  const Status s = driver_->gripper({twin::GripperCommand::Kind::close, kCubeSize, "cube"});
  ASSERT_TRUE(s.ok()) << s.message;
  const twin::Observation o = observe();
  EXPECT_FALSE(o.held_object.has_value());
  EXPECT_LT(o.gripper_width, 0.005);
}

TEST_P(DriverConformanceTest, OpenSetsTheRequestedWidth) {
  const Status s = driver_->gripper({twin::GripperCommand::Kind::open, 0.06, ""});
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_NEAR(observe().gripper_width, 0.06, 1e-3);
}

TEST_P(DriverConformanceTest, GripperRejectsANonFiniteOrNegativeWidth) {
  for (const double width : {std::numeric_limits<double>::quiet_NaN(), -0.01}) {
    const twin::Observation before = observe();
    const Status s = driver_->gripper({twin::GripperCommand::Kind::open, width, ""});
    EXPECT_EQ(s.code, ErrorCode::rejected) << width;
    EXPECT_NEAR(observe().gripper_width, before.gripper_width, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Drivers, DriverConformanceTest,
    ::testing::Values(DriverUnderTest{"TwinDriver",
                                      [] { return std::make_unique<TwinDriver>(tandem_test::tableScene()); }},
                      // Over real sockets: a TwinServer on 127.0.0.1, port 0.
                      DriverUnderTest{"GrpcDriver", [] { return std::make_unique<tandem_test::ServedTwin>(); }}),
    [](const ::testing::TestParamInfo<DriverUnderTest>& info) { return info.param.name; });
}  // namespace
}  // namespace tandem::hw
