// What the client sees when things go wrong, and the faults the twin server
// injects: a dropped connection, a killed server, a stall, a cancel, a client
// that vanishes or freezes, an object that slips on release, perception noise,
// slow responses.
#include <tandem_test/served_twin.hpp>
#include "child_process.hpp"
#include "driver_fixtures.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

namespace tandem::hw {
namespace {

using Clock = std::chrono::steady_clock;
using tandem_test::configurations;
using tandem_test::maxJointError;
using tandem_test::ServedTwin;
using tandem_test::servedTwinOptions;
using tandem_test::through;
using tandem_test::urlOf;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// ready → pregrasp → grasp, 1 s apart (2 s of trajectory).
twin::JointTrajectory reachForTheCube() {
  const tandem_test::Configurations& c = configurations();
  return through({c.ready, c.pregrasp, c.grasp});
}

/// The joints twice, `gap` apart: a stopped robot gives the same twice.
std::pair<twin::JointPositions, twin::JointPositions> jointsTwice(Driver& d, std::chrono::milliseconds gap) {
  const ObserveResult a = d.observe();
  std::this_thread::sleep_for(gap);
  const ObserveResult b = d.observe();
  EXPECT_TRUE(a.status.ok() && b.status.ok()) << a.status.message << b.status.message;
  return {a.observation.joints, b.observation.joints};
}

TEST(GrpcFaultTest, ADroppedConnectionMidTrajectoryIsDisconnectedWithinTheDeadline) {
  TwinServerOptions so = servedTwinOptions();
  so.faults.drop_at = 0.5;
  GrpcDriverOptions co;
  co.execute_margin = 1.0;
  ServedTwin twin(tandem_test::tableScene(), so, co);
  const twin::JointTrajectory t = reachForTheCube();
  double last_feedback = -1.0;
  const Clock::time_point start = Clock::now();
  const Status s = twin.execute(t, [&](const ExecutionFeedback& f) { last_feedback = f.time_from_start; });
  const double elapsed = secondsSince(start);
  EXPECT_EQ(s.code, ErrorCode::disconnected) << toString(s.code) << ": " << s.message;
  EXPECT_NE(s.message.find("connection dropped"), std::string::npos) << s.message;
  EXPECT_LT(elapsed, t.duration() + co.execute_margin + 0.5);  // the call's own deadline, plus slack
  EXPECT_NEAR(last_feedback, 0.5, 0.011);
  // The robot stopped where the connection dropped, far from the grasp.
  const auto [a, b] = jointsTwice(twin, std::chrono::milliseconds(100));
  EXPECT_EQ(a, b);
  EXPECT_GT(maxJointError(a, configurations().grasp), 0.05);
}

TEST(GrpcFaultTest, AKilledServerProcessIsDisconnectedWithinTheDeadline) {
  tandem_test::ChildProcess server({TANDEM_CLI, "serve-twin",
                                    tandem_test::sourcePath("scenarios/make_accessible_three.yaml"), "--listen",
                                    "127.0.0.1:0"});
  const auto line = server.readLine(std::chrono::seconds(20));
  ASSERT_TRUE(line.has_value()) << "serve-twin printed nothing";
  const std::string prefix = "listening on 127.0.0.1:";
  ASSERT_EQ(line->rfind(prefix, 0), 0u) << *line;
  GrpcDriverOptions co;
  co.execute_margin = 2.0;
  co.call_deadline = 0.5;
  GrpcDriver driver("grpc://127.0.0.1:" + line->substr(prefix.size()), co);
  const ObserveResult o = driver.observe();
  ASSERT_TRUE(o.status.ok()) << o.status.message;

  // Turn the first joint by 0.4 rad over 2 s (real time); kill -9 the server at 0.3 s.
  twin::JointTrajectory t;
  t.joint_names = tandem_test::pandaArmJoints();
  Eigen::VectorXd q0(7);
  for (int j = 0; j < 7; ++j) q0[j] = o.observation.joints.at(t.joint_names[static_cast<std::size_t>(j)]);
  Eigen::VectorXd q1 = q0;
  q1[0] += 0.4;
  t.positions = {q0, q1};
  t.time_from_start = {0.0, 2.0};
  Clock::time_point killed{};
  const Clock::time_point start = Clock::now();
  const Status s = driver.execute(t, [&](const ExecutionFeedback& f) {
    if (f.time_from_start >= 0.3 && killed == Clock::time_point{}) {
      server.signal(SIGKILL);
      killed = Clock::now();
    }
  });
  const double elapsed = secondsSince(start);
  ASSERT_NE(killed, Clock::time_point{}) << "no feedback reached 0.3 s";
  EXPECT_EQ(s.code, ErrorCode::disconnected) << toString(s.code) << ": " << s.message;
  EXPECT_LT(elapsed, t.duration() + co.execute_margin + 0.5);
  EXPECT_LT(secondsSince(killed), co.feedback_timeout + 0.5);  // noticed by the transport, not the deadline
  // Later calls fail the same way, within their deadline.
  const Clock::time_point again = Clock::now();
  EXPECT_EQ(driver.observe().status.code, ErrorCode::disconnected);
  EXPECT_LT(secondsSince(again), co.call_deadline + 0.5);
}

TEST(GrpcFaultTest, AServerShutdownMidTrajectoryIsDisconnected) {
  ServedTwin twin;
  std::thread stopper;
  const Status s = twin.execute(reachForTheCube(), [&](const ExecutionFeedback& f) {
    if (f.time_from_start >= 0.5 && !stopper.joinable()) stopper = std::thread([&] { twin.server().shutdown(); });
  });
  ASSERT_TRUE(stopper.joinable());
  stopper.join();
  EXPECT_EQ(s.code, ErrorCode::disconnected) << toString(s.code) << ": " << s.message;
}

TEST(GrpcFaultTest, AStallIsATimeoutAndTheRobotStaysStopped) {
  TwinServerOptions so = servedTwinOptions();
  so.faults.stall_at = 0.5;
  GrpcDriverOptions co;
  co.feedback_timeout = 0.3;
  ServedTwin twin(tandem_test::tableScene(), so, co);
  double last_feedback = -1.0;
  const Clock::time_point start = Clock::now();
  const Status s =
      twin.execute(reachForTheCube(), [&](const ExecutionFeedback& f) { last_feedback = f.time_from_start; });
  const double elapsed = secondsSince(start);
  EXPECT_EQ(s.code, ErrorCode::timeout) << toString(s.code) << ": " << s.message;
  EXPECT_LT(last_feedback, 0.5);
  EXPECT_GE(elapsed, co.feedback_timeout);
  EXPECT_LT(elapsed, co.feedback_timeout + 1.0);
  const auto [a, b] = jointsTwice(twin, std::chrono::milliseconds(100));
  EXPECT_EQ(a, b);
  EXPECT_GT(maxJointError(a, configurations().grasp), 0.05);
}

TEST(GrpcFaultTest, CancelIsAbortedAndTheRobotStops) {
  TwinServerOptions so = servedTwinOptions();
  so.time_scale = 2.0;  // 0.5 s of trajectory between the cancel and the pregrasp is 0.25 s
  ServedTwin twin(tandem_test::tableScene(), so);
  CancelToken cancel;
  const Status s = twin.execute(
      reachForTheCube(),
      [&](const ExecutionFeedback& f) {
        if (f.time_from_start >= 0.5) cancel.cancel();
      },
      &cancel);
  EXPECT_EQ(s.code, ErrorCode::aborted) << s.message;
  const auto [a, b] = jointsTwice(twin, std::chrono::milliseconds(100));
  EXPECT_EQ(a, b);
  // Stopped shortly after 0.5 s, on the way to the pregrasp (reached at 1 s).
  EXPECT_GT(maxJointError(a, configurations().pregrasp), 1e-3);
  EXPECT_GT(maxJointError(a, configurations().ready), 1e-3);
}

/// A trajectory sent by tandem_vanishing_client turns joint 1 by +0.6 rad over
/// 3 s; returns how far it turned once the robot stopped.
double turnAfterTheClientVanishes(const std::string& mode, TwinServerOptions so) {
  so.time_scale = 1.0;
  tandem_test::ServedTwin twin(tandem_test::tableScene(), so);
  const double q0 = twin.observe().observation.joints.at("panda_joint1");
  tandem_test::ChildProcess client({TANDEM_VANISHING_CLIENT, urlOf(twin.server()), mode, "0.3"});
  const auto line = client.readLine(std::chrono::seconds(10));
  EXPECT_TRUE(line.has_value() && line->rfind("vanishing at", 0) == 0) << line.value_or("(nothing)");
  if (mode == "freeze") {
    EXPECT_TRUE(client.waitStopped());
  } else {
    const int status = client.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  // Observe waits for an executing trajectory to end, so these see the robot at rest.
  GrpcDriverOptions patient;
  patient.call_deadline = 5.0;
  GrpcDriver observer(urlOf(twin.server()), patient);
  const auto [a, b] = jointsTwice(observer, std::chrono::milliseconds(200));
  EXPECT_EQ(a, b);
  return a.at("panda_joint1") - q0;
}

TEST(GrpcFaultTest, AClientThatExitsMidTrajectoryStopsTheRobot) {
  const double turned = turnAfterTheClientVanishes("exit", servedTwinOptions());
  EXPECT_GT(turned, 0.3 / 3.0 * 0.6 - 0.01);  // it had moved until 0.3 s ...
  EXPECT_LT(turned, 0.3);                     // ... and stopped well before the end (0.6)
}

TEST(GrpcFaultTest, AFrozenClientMissingItsKeepaliveStopsTheRobot) {
  TwinServerOptions so = servedTwinOptions();
  so.keepalive_interval = 0.2;
  so.keepalive_timeout = 0.2;
  const double turned = turnAfterTheClientVanishes("freeze", so);
  EXPECT_GT(turned, 0.3 / 3.0 * 0.6 - 0.01);
  EXPECT_LT(turned, 0.5);  // stopped before the 3 s end (0.6 rad)
}

// --- world faults -----------------------------------------------------------------

/// Grasps the cube, carries it to (0.45, −0.25) and releases it 5 mm above
/// the table; the cube's observed position afterwards.
Eigen::Vector3d carryAndRelease(Driver& d) {
  const tandem_test::Configurations& c = configurations();
  EXPECT_TRUE(d.execute(through({c.ready, c.pregrasp, c.grasp})).ok());
  EXPECT_TRUE(d.gripper({twin::GripperCommand::Kind::close, tandem_test::kCubeSize, "cube"}).ok());
  EXPECT_TRUE(d.execute(through({c.grasp, c.lift, c.place_above, c.place})).ok());
  EXPECT_TRUE(d.gripper({twin::GripperCommand::Kind::open, 0.08, ""}).ok());
  return d.observe().observation.objects.at("cube").translation();
}

TEST(GrpcFaultTest, ASlipMovesTheReleasedObjectByTheGivenDistance) {
  ServedTwin steady;
  TwinServerOptions so = servedTwinOptions();
  so.faults.slip_distance = 0.03;
  // Towards −x: between the open fingers (they close along world y here),
  // away from the robot.
  so.faults.slip_azimuth = std::numbers::pi;
  ServedTwin slippery(tandem_test::tableScene(), so);
  const Eigen::Vector3d placed = carryAndRelease(steady);
  const Eigen::Vector3d slipped = carryAndRelease(slippery);
  EXPECT_NEAR((slipped - placed).norm(), 0.03, 0.001);
  EXPECT_NEAR(slipped.x() - placed.x(), -0.03, 0.001);
  EXPECT_NEAR(slipped.z(), placed.z(), 0.001);  // still on the table
}

TEST(GrpcFaultTest, NoisePerturbsObservedObjectPositionsWithTheGivenSigma) {
  constexpr double kSigma = 0.01;  // m
  constexpr int kSamples = 200;
  ServedTwin truth;
  const Eigen::Vector3d at = truth.observe().observation.objects.at("cube").translation();
  TwinServerOptions so = servedTwinOptions();
  so.faults.noise_sigma = kSigma;
  so.faults.noise_seed = 42;
  ServedTwin noisy(tandem_test::tableScene(), so);
  double sum = 0.0, sum_sq = 0.0;
  std::vector<double> first_errors;
  for (int i = 0; i < kSamples; ++i) {
    const twin::Observation o = noisy.observe().observation;
    const Eigen::Vector3d e = o.objects.at("cube").translation() - at;
    if (i == 0) first_errors = {e.x(), e.y(), e.z()};
    for (int k = 0; k < 3; ++k) {
      sum += e[k];
      sum_sq += e[k] * e[k];
    }
    EXPECT_LT(maxJointError(o.joints, configurations().ready), 1e-9);  // joints are not perturbed
  }
  const double n = 3.0 * kSamples;
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_sq / n - mean * mean);
  // 600 draws: the sample σ is within ±15 % (5 standard errors), the mean within 5 σ/√n.
  EXPECT_NEAR(sigma, kSigma, 0.15 * kSigma);
  EXPECT_LT(std::abs(mean), 5.0 * kSigma / std::sqrt(n));
  // The same seed draws the same noise.
  ServedTwin again(tandem_test::tableScene(), so);
  const Eigen::Vector3d e = again.observe().observation.objects.at("cube").translation() - at;
  EXPECT_NEAR(e.x(), first_errors[0], 1e-12);
  EXPECT_NEAR(e.y(), first_errors[1], 1e-12);
  EXPECT_NEAR(e.z(), first_errors[2], 1e-12);
}

TEST(GrpcFaultTest, ASlowResponseBeyondTheCallDeadlineIsATimeout) {
  TwinServerOptions so = servedTwinOptions();
  so.faults.latency_ms = 300.0;
  ServedTwin twin(tandem_test::tableScene(), so);
  GrpcDriverOptions hurried;
  hurried.call_deadline = 0.1;
  GrpcDriver impatient(urlOf(twin.server()), hurried);
  EXPECT_EQ(impatient.observe().status.code, ErrorCode::timeout);
  const Clock::time_point start = Clock::now();
  const ObserveResult r = twin.observe();  // default deadline, 2 s
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GE(secondsSince(start), 0.3);
}

}  // namespace
}  // namespace tandem::hw
