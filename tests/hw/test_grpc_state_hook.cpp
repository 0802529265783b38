// TwinServerOptions::on_state: the server reports the simulated world after
// every call that changed it (what `tandem serve-twin --state` persists), the
// true world rather than the noisy perception, and never for a call that did
// not reach the robot.
#include <tandem_test/served_twin.hpp>
#include "driver_fixtures.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace tandem::hw {
namespace {

using tandem_test::configurations;
using tandem_test::maxJointError;
using tandem_test::ServedTwin;
using tandem_test::servedTwinOptions;
using tandem_test::through;

/// The observations handed to on_state, collected from the gRPC threads.
struct StateLog {
  std::mutex mutex;
  std::vector<twin::Observation> states;

  void attach(TwinServerOptions& o) {
    o.on_state = [this](const twin::Observation& s) {
      const std::lock_guard lock(mutex);
      states.push_back(s);
    };
  }
  std::vector<twin::Observation> snapshot() {
    const std::lock_guard lock(mutex);
    return states;
  }
};

TEST(GrpcStateHookTest, EachCompletedCallReportsTheTrueWorldAfterIt) {
  StateLog log;
  TwinServerOptions so = servedTwinOptions();
  so.faults.noise_sigma = 0.02;  // perception is noisy; the hook must not be
  log.attach(so);
  ServedTwin twin(tandem_test::tableScene(), so);
  const tandem_test::Configurations& c = configurations();

  ASSERT_TRUE(twin.execute(through({c.ready, c.pregrasp, c.grasp})).ok());
  ASSERT_TRUE(twin.gripper({twin::GripperCommand::Kind::close, tandem_test::kCubeSize, "cube"}).ok());
  ASSERT_TRUE(twin.execute(through({c.grasp, c.lift, c.place_above, c.place})).ok());
  ASSERT_TRUE(twin.gripper({twin::GripperCommand::Kind::open, 0.08, ""}).ok());
  (void)twin.observe();  // reads do not report
  const std::vector<twin::Observation> states = log.snapshot();
  ASSERT_EQ(states.size(), 4u);

  EXPECT_LT(maxJointError(states[0].joints, c.grasp), 1e-9);
  EXPECT_FALSE(states[0].held_object.has_value());
  EXPECT_EQ(states[1].held_object.value_or("(none)"), "cube");
  EXPECT_NEAR(states[1].gripper_width, tandem_test::kCubeSize, 1e-12);
  EXPECT_LT(maxJointError(states[2].joints, c.place), 1e-9);
  EXPECT_FALSE(states[3].held_object.has_value());
  EXPECT_NEAR(states[3].gripper_width, 0.08, 1e-12);
  for (std::size_t k = 1; k < states.size(); ++k) EXPECT_GE(states[k].stamp, states[k - 1].stamp);

  // Released 5 mm above the table at (0.45, −0.25): the true pose has settled
  // there; the observed one carries noise of σ = 2 cm.
  const Eigen::Vector3d truth = states[3].objects.at("cube").translation();
  EXPECT_NEAR(truth.x(), 0.45, 0.005);
  EXPECT_NEAR(truth.y(), -0.25, 0.005);
  EXPECT_NEAR(truth.z(), tandem_test::kCubeRestZ, 0.002);
  const Eigen::Vector3d seen = twin.observe().observation.objects.at("cube").translation();
  EXPECT_GT((seen - truth).norm(), 1e-4);
}

TEST(GrpcStateHookTest, ACancelledTrajectoryReportsWhereTheRobotStopped) {
  StateLog log;
  TwinServerOptions so = servedTwinOptions();
  so.time_scale = 2.0;
  log.attach(so);
  ServedTwin twin(tandem_test::tableScene(), so);
  CancelToken cancel;
  const Status s = twin.execute(
      through({configurations().ready, configurations().pregrasp, configurations().grasp}),
      [&](const ExecutionFeedback& f) {
        if (f.time_from_start >= 0.5) cancel.cancel();
      },
      &cancel);
  EXPECT_EQ(s.code, ErrorCode::aborted) << s.message;
  const twin::JointPositions stopped = twin.observe().observation.joints;
  const std::vector<twin::Observation> states = log.snapshot();
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].joints, stopped);
  EXPECT_GT(maxJointError(stopped, configurations().pregrasp), 1e-3);  // on the way, not at the end
}

TEST(GrpcStateHookTest, ARejectedRequestDoesNotReport) {
  StateLog log;
  TwinServerOptions so = servedTwinOptions();
  log.attach(so);
  ServedTwin twin(tandem_test::tableScene(), so);
  twin::JointTrajectory nan = through({configurations().ready, configurations().pregrasp});
  nan.positions[1][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(twin.execute(nan).code, ErrorCode::rejected);
  EXPECT_EQ(twin.gripper({twin::GripperCommand::Kind::open, -1.0, ""}).code, ErrorCode::rejected);
  EXPECT_TRUE(log.snapshot().empty());
}

TEST(GrpcStateHookTest, AThrowingHookEndsTheCallWithItsMessage) {
  TwinServerOptions so = servedTwinOptions();
  so.on_state = [](const twin::Observation&) { throw std::runtime_error("disk full"); };
  ServedTwin twin(tandem_test::tableScene(), so);
  const Status s = twin.gripper({twin::GripperCommand::Kind::open, 0.08, ""});
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("the state hook failed: disk full"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace tandem::hw
