// Every malformed request the twin server must refuse with INVALID_ARGUMENT,
// one test each, and the robot does not move. GrpcDriver forwards requests
// as they are, so these are the server's checks (the message carries the
// gRPC code); the conformance suite checks the same outcomes as a Driver.
#include <tandem_test/served_twin.hpp>
#include "driver_fixtures.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace tandem::hw {
namespace {

using tandem_test::configurations;
using tandem_test::through;
using twin::JointTrajectory;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class GrpcValidationTest : public ::testing::Test {
 protected:
  // One server for the suite: nothing here may move it.
  static void SetUpTestSuite() { twin_ = new tandem_test::ServedTwin(); }
  static void TearDownTestSuite() {
    delete twin_;
    twin_ = nullptr;
  }

  void SetUp() override {
    const ObserveResult r = twin_->observe();
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    before_ = r.observation;
  }

  /// The server refused the call with INVALID_ARGUMENT and a message holding
  /// `why`; nothing moved.
  void expectInvalid(const Status& s, const std::string& call, const std::string& why) {
    EXPECT_EQ(s.code, ErrorCode::rejected) << toString(s.code) << ": " << s.message;
    EXPECT_EQ(s.message.rfind(call + ": INVALID_ARGUMENT: ", 0), 0u) << s.message;
    EXPECT_NE(s.message.find(why), std::string::npos) << s.message;
    const twin::Observation after = twin_->observe().observation;
    EXPECT_EQ(after.joints, before_.joints);
    EXPECT_NEAR(after.gripper_width, before_.gripper_width, 1e-12);
    EXPECT_LT((after.objects.at("cube").matrix() - before_.objects.at("cube").matrix()).norm(), 1e-12);
  }

  void expectTrajectoryInvalid(const JointTrajectory& t, const std::string& why, GrpcDriverOptions options = {}) {
    GrpcDriver client(tandem_test::urlOf(twin_->server()), options);
    int feedback = 0;
    const Status s = client.execute(t, [&](const ExecutionFeedback&) { ++feedback; });
    EXPECT_EQ(feedback, 0);
    expectInvalid(s, "ExecuteTrajectory", why);
  }

  static JointTrajectory valid() {
    const tandem_test::Configurations& c = configurations();
    return through({c.ready, c.pregrasp, c.grasp});
  }

  static tandem_test::ServedTwin* twin_;
  twin::Observation before_;
};

tandem_test::ServedTwin* GrpcValidationTest::twin_ = nullptr;

TEST_F(GrpcValidationTest, UnknownJointName) {
  JointTrajectory t = valid();
  t.joint_names[2] = "panda_joint9";
  expectTrajectoryInvalid(t, "unknown joint 'panda_joint9'");
}

TEST_F(GrpcValidationTest, FingerJointInATrajectory) {
  JointTrajectory t = valid();
  t.joint_names[6] = "panda_finger_joint1";
  for (auto& p : t.positions) p[6] = 0.02;
  expectTrajectoryInvalid(t, "unknown joint 'panda_finger_joint1'");
}

TEST_F(GrpcValidationTest, JointNamedTwice) {
  JointTrajectory t = valid();
  t.joint_names[6] = "panda_joint1";
  expectTrajectoryInvalid(t, "joint 'panda_joint1' is named twice");
}

TEST_F(GrpcValidationTest, NoJointNames) {
  JointTrajectory t = valid();
  t.joint_names.clear();
  for (auto& p : t.positions) p.resize(0);
  expectTrajectoryInvalid(t, "names no joints");
}

TEST_F(GrpcValidationTest, NoPoints) {
  JointTrajectory t;
  t.joint_names = tandem_test::pandaArmJoints();
  expectTrajectoryInvalid(t, "no points");
}

TEST_F(GrpcValidationTest, PointWithTooFewValues) {
  JointTrajectory t = valid();
  t.positions[1].conservativeResize(6);
  expectTrajectoryInvalid(t, "point 1 has 6 values for 7 joints");
}

TEST_F(GrpcValidationTest, PointWithTooManyValues) {
  JointTrajectory t = valid();
  t.positions[2].conservativeResize(8);
  t.positions[2][7] = 0.0;
  expectTrajectoryInvalid(t, "point 2 has 8 values for 7 joints");
}

TEST_F(GrpcValidationTest, NaNPosition) {
  JointTrajectory t = valid();
  t.positions[1][3] = kNaN;
  expectTrajectoryInvalid(t, "point 1: panda_joint4 is not finite");
}

TEST_F(GrpcValidationTest, InfinitePosition) {
  JointTrajectory t = valid();
  t.positions[2][0] = -std::numeric_limits<double>::infinity();
  expectTrajectoryInvalid(t, "point 2: panda_joint1 is not finite");
}

TEST_F(GrpcValidationTest, PositionAboveTheUpperLimit) {
  JointTrajectory t = valid();
  t.positions[1][3] = 0.0;  // panda_joint4's upper limit is −0.0698 rad
  expectTrajectoryInvalid(t, "panda_joint4 = 0 is outside [-3.0718, -0.0698]");
}

TEST_F(GrpcValidationTest, PositionBelowTheLowerLimit) {
  JointTrajectory t = valid();
  t.positions[1][0] = -2.8973 - 0.01;
  expectTrajectoryInvalid(t, "panda_joint1 = -2.9073 is outside [-2.8973, 2.8973]");
}

TEST_F(GrpcValidationTest, RepeatedTime) {
  JointTrajectory t = valid();
  t.time_from_start = {0.0, 1.0, 1.0};
  expectTrajectoryInvalid(t, "times are not strictly increasing at point 2");
}

TEST_F(GrpcValidationTest, DecreasingTime) {
  JointTrajectory t = valid();
  t.time_from_start = {0.0, 2.0, 1.0};
  expectTrajectoryInvalid(t, "times are not strictly increasing at point 2");
}

TEST_F(GrpcValidationTest, NaNTime) {
  JointTrajectory t = valid();
  t.time_from_start = {0.0, kNaN, 2.0};
  expectTrajectoryInvalid(t, "time 1 is not finite");
}

TEST_F(GrpcValidationTest, NegativePathTolerance) {
  GrpcDriverOptions o;
  o.path_tolerance = -0.01;
  expectTrajectoryInvalid(valid(), "path_tolerance of panda_joint1 must be finite and >= 0", o);
}

TEST_F(GrpcValidationTest, NaNGoalTolerance) {
  GrpcDriverOptions o;
  o.goal_tolerance = kNaN;
  expectTrajectoryInvalid(valid(), "goal_tolerance of panda_joint1 must be finite and >= 0", o);
}

TEST_F(GrpcValidationTest, GripperWidthNaN) {
  expectInvalid(twin_->gripper({twin::GripperCommand::Kind::open, kNaN, ""}), "Gripper", "finite, non-negative");
}

TEST_F(GrpcValidationTest, GripperWidthNegative) {
  expectInvalid(twin_->gripper({twin::GripperCommand::Kind::close, -0.01, "cube"}), "Gripper", "finite, non-negative");
}

TEST_F(GrpcValidationTest, StreamStateRateZero) {
  expectInvalid(twin_->client().streamState(0.0, 3, {}), "StreamState", "rate_hz must be in (0, 1000]");
}

TEST_F(GrpcValidationTest, StreamStateRateTooHigh) {
  expectInvalid(twin_->client().streamState(5000.0, 3, {}), "StreamState", "rate_hz must be in (0, 1000]");
}

TEST_F(GrpcValidationTest, StreamStateRateNaN) {
  expectInvalid(twin_->client().streamState(kNaN, 3, {}), "StreamState", "rate_hz must be in (0, 1000]");
}

// The one shape the protocol cannot carry is refused by the client itself.
TEST_F(GrpcValidationTest, TimesOfTheWrongCountAreRefusedBeforeSending) {
  JointTrajectory t = valid();
  t.time_from_start.pop_back();
  const Status s = twin_->execute(t);
  EXPECT_EQ(s.code, ErrorCode::rejected);
  EXPECT_NE(s.message.find("3 points but 2 times"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace tandem::hw
