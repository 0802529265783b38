// GrpcDriver against TwinServer over loopback: URLs, the bearer token,
// reconnection with backoff, TLS and the state stream. The Driver contract
// itself is the conformance suite in driver_conformance.cpp.
#include <tandem_test/served_twin.hpp>
#include "driver_fixtures.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

namespace tandem::hw {
namespace {

using Clock = std::chrono::steady_clock;
using tandem_test::configurations;
using tandem_test::servedTwinOptions;
using tandem_test::through;
using tandem_test::urlOf;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// A port nothing listens on (a server bound it, then went away).
int closedPort() {
  TwinServer server(tandem_test::tableScene(), servedTwinOptions());
  return server.boundPort();
}

TEST(GrpcUrlTest, ParsesPlaintextAndTlsUrls) {
  const GrpcEndpoint a = parseGrpcUrl("grpc://127.0.0.1:50051");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 50051);
  EXPECT_FALSE(a.tls);
  EXPECT_EQ(a.target(), "127.0.0.1:50051");
  const GrpcEndpoint b = parseGrpcUrl("grpcs://robot.lab:443");
  EXPECT_EQ(b.host, "robot.lab");
  EXPECT_EQ(b.port, 443);
  EXPECT_TRUE(b.tls);
  const GrpcEndpoint c = parseGrpcUrl("grpc://[::1]:7000");
  EXPECT_EQ(c.host, "[::1]");
  EXPECT_EQ(c.port, 7000);
}

TEST(GrpcUrlTest, MalformedUrlsThrowNamingTheUrlAndTheExpectedForm) {
  for (const std::string url : {"127.0.0.1:50051", "http://127.0.0.1:50051", "grpc://127.0.0.1", "grpc://:50051",
                                "grpc://127.0.0.1:0", "grpc://127.0.0.1:65536", "grpc://127.0.0.1:50x51",
                                "grpc://127.0.0.1:50051/robot", "grpc://::1:50051", "grpc://[::1:50051", ""}) {
    try {
      (void)connectGrpcDriver(url);
      ADD_FAILURE() << "no exception for '" << url << "'";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + url + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("expected grpc://HOST:PORT or grpcs://HOST:PORT"), std::string::npos) << what;
    }
  }
}

TEST(GrpcUrlTest, ARootCertificateNeedsGrpcsAndMustBeReadable) {
  GrpcDriverOptions o;
  o.root_cert_file = "/nonexistent/ca.pem";
  EXPECT_THROW((void)connectGrpcDriver("grpc://127.0.0.1:1234", o), std::invalid_argument);
  try {
    (void)connectGrpcDriver("grpcs://127.0.0.1:1234", o);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ca.pem"), std::string::npos) << e.what();
  }
}

// --- the bearer token ---------------------------------------------------------

class GrpcTokenTest : public ::testing::Test {
 protected:
  GrpcTokenTest() {
    TwinServerOptions o = servedTwinOptions();
    o.token = "s3cret";
    server_ = std::make_unique<TwinServer>(tandem_test::tableScene(), o);
  }
  GrpcDriver client(const std::string& token) {
    GrpcDriverOptions o;
    o.token = token;
    return GrpcDriver(urlOf(*server_), o);
  }
  std::unique_ptr<TwinServer> server_;
};

TEST_F(GrpcTokenTest, CallsWithoutTheTokenAreRefusedAndNothingMoves) {
  GrpcDriver anonymous(urlOf(*server_));
  const ObserveResult o = anonymous.observe();
  EXPECT_EQ(o.status.code, ErrorCode::rejected);
  EXPECT_NE(o.status.message.find("UNAUTHENTICATED"), std::string::npos) << o.status.message;
  EXPECT_TRUE(anonymous.info().joints.empty());
  EXPECT_EQ(anonymous.infoStatus().code, ErrorCode::rejected);
  const tandem_test::Configurations& c = configurations();
  EXPECT_EQ(anonymous.execute(through({c.ready, c.pregrasp})).code, ErrorCode::rejected);
  EXPECT_EQ(anonymous.gripper({twin::GripperCommand::Kind::open, 0.02, ""}).code, ErrorCode::rejected);
  GrpcDriver owner = client("s3cret");
  const ObserveResult seen = owner.observe();
  ASSERT_TRUE(seen.status.ok()) << seen.status.message;
  EXPECT_LT(tandem_test::maxJointError(seen.observation.joints, c.ready), 1e-9);
  EXPECT_NEAR(seen.observation.gripper_width, 0.08, 1e-9);
}

TEST_F(GrpcTokenTest, AWrongTokenIsRefused) {
  GrpcDriver intruder = client("guess");
  const ObserveResult o = intruder.observe();
  EXPECT_EQ(o.status.code, ErrorCode::rejected);
  EXPECT_NE(o.status.message.find("the bearer token is wrong"), std::string::npos) << o.status.message;
}

TEST_F(GrpcTokenTest, TheRightTokenIsAccepted) {
  GrpcDriver owner = client("s3cret");
  ASSERT_TRUE(owner.connect().ok()) << owner.infoStatus().message;
  EXPECT_EQ(owner.info().joints.size(), 7u);
  const tandem_test::Configurations& c = configurations();
  const Status s = owner.execute(through({c.ready, c.pregrasp}));
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_LT(tandem_test::maxJointError(owner.observe().observation.joints, c.pregrasp), 1e-9);
}

// --- connection loss and reconnection -------------------------------------------

TEST(GrpcConnectionTest, AnUnreachableRobotIsDisconnectedWithinTheCallDeadline) {
  GrpcDriverOptions o;
  o.call_deadline = 0.3;
  GrpcDriver driver("grpc://127.0.0.1:" + std::to_string(closedPort()), o);
  const Clock::time_point start = Clock::now();
  const ObserveResult r = driver.observe();
  const double elapsed = secondsSince(start);
  EXPECT_EQ(r.status.code, ErrorCode::disconnected) << r.status.message;
  EXPECT_LT(elapsed, o.call_deadline + 0.5);
  EXPECT_EQ(driver.gripper({twin::GripperCommand::Kind::open, 0.02, ""}).code, ErrorCode::disconnected);
  const tandem_test::Configurations& c = configurations();
  EXPECT_EQ(driver.execute(through({c.ready, c.pregrasp})).code, ErrorCode::disconnected);
}

TEST(GrpcConnectionTest, ReconnectsWithBackoffWhenTheServerComesBack) {
  auto server = std::make_unique<TwinServer>(tandem_test::tableScene(), servedTwinOptions());
  const int port = server->boundPort();
  GrpcDriverOptions o;
  o.call_deadline = 3.0;
  GrpcDriver driver(urlOf(*server), o);
  ASSERT_TRUE(driver.observe().status.ok());
  server.reset();  // the robot goes away ...

  TwinServerOptions again = servedTwinOptions();
  again.listen = "127.0.0.1:" + std::to_string(port);
  std::string restart_error;
  std::thread restart([&] {  // ... and comes back 0.3 s later on the same port
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    try {
      server = std::make_unique<TwinServer>(tandem_test::tableScene(), again);
    } catch (const std::exception& e) { restart_error = e.what(); }
  });
  const ObserveResult r = driver.observe();  // retried with backoff meanwhile
  restart.join();
  ASSERT_TRUE(restart_error.empty()) << restart_error;
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.observation.objects.count("cube"), 1u);
}

// --- TLS ------------------------------------------------------------------------

/// A self-signed certificate for 127.0.0.1 made with the openssl CLI, in a
/// fresh directory; empty paths if openssl is missing.
struct SelfSigned {
  std::string dir, cert, key;
};
SelfSigned makeSelfSigned() {
  SelfSigned s;
  s.dir = (std::filesystem::temp_directory_path() / ("tandem_tls_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(s.dir);
  s.cert = s.dir + "/cert.pem";
  s.key = s.dir + "/key.pem";
  const std::string cmd =
      "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost"
      " -addext subjectAltName=IP:127.0.0.1,DNS:localhost -keyout " +
      s.key + " -out " + s.cert + " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return {};
  return s;
}

TEST(GrpcTlsTest, RoundTripWithASelfSignedCertificate) {
  const SelfSigned tls = makeSelfSigned();
  ASSERT_FALSE(tls.cert.empty()) << "openssl could not make a certificate";
  TwinServerOptions so = servedTwinOptions();
  so.tls_cert_file = tls.cert;
  so.tls_key_file = tls.key;
  TwinServer server(tandem_test::tableScene(), so);
  const std::string port = std::to_string(server.boundPort());

  GrpcDriverOptions co;
  co.root_cert_file = tls.cert;
  GrpcDriver secure("grpcs://127.0.0.1:" + port, co);
  const ObserveResult r = secure.observe();
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_NEAR(r.observation.objects.at("cube").translation().x(), 0.45, 0.003);
  const tandem_test::Configurations& c = configurations();
  const Status s = secure.execute(through({c.ready, c.pregrasp}));
  EXPECT_TRUE(s.ok()) << s.message;

  // Plaintext cannot talk to it, and neither can TLS that does not trust it.
  GrpcDriverOptions quick;
  quick.call_deadline = 0.5;
  EXPECT_EQ(GrpcDriver("grpc://127.0.0.1:" + port, quick).observe().status.code, ErrorCode::disconnected);
  EXPECT_EQ(GrpcDriver("grpcs://127.0.0.1:" + port, quick).observe().status.code, ErrorCode::disconnected);
  std::filesystem::remove_all(tls.dir);
}

TEST(GrpcTlsTest, AServerWithOnlyACertificateOrAnUnreadableOneRefusesToStart) {
  TwinServerOptions so = servedTwinOptions();
  so.tls_cert_file = "/nonexistent/cert.pem";
  EXPECT_THROW({ TwinServer s(tandem_test::tableScene(), so); }, std::invalid_argument);
  so.tls_key_file = "/nonexistent/key.pem";
  EXPECT_THROW({ TwinServer s(tandem_test::tableScene(), so); }, std::runtime_error);
}

// --- the server's own checks ----------------------------------------------------

TEST(TwinServerTest, MalformedListenAddressesThrowNamingTheAddress) {
  for (const std::string listen : {"127.0.0.1", "127.0.0.1:", ":0", "127.0.0.1:99999", "127.0.0.1:x", "::1:0"}) {
    TwinServerOptions so = servedTwinOptions();
    so.listen = listen;
    try {
      TwinServer server(tandem_test::tableScene(), so);
      ADD_FAILURE() << "no exception for '" << listen << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + listen + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(TwinServerTest, APortInUseIsAnError) {
  TwinServer first(tandem_test::tableScene(), servedTwinOptions());
  TwinServerOptions so = servedTwinOptions();
  so.listen = first.address();
  EXPECT_THROW({ TwinServer s(tandem_test::tableScene(), so); }, std::runtime_error);
}

TEST(TwinServerTest, PortZeroPicksAFreePortAndReportsIt) {
  TwinServer a(tandem_test::tableScene(), servedTwinOptions());
  TwinServer b(tandem_test::tableScene(), servedTwinOptions());
  EXPECT_GT(a.boundPort(), 0);
  EXPECT_GT(b.boundPort(), 0);
  EXPECT_NE(a.boundPort(), b.boundPort());
  EXPECT_EQ(a.address(), "127.0.0.1:" + std::to_string(a.boundPort()));
}

TEST(TwinServerTest, ASecondTrajectoryWhileOneExecutesIsAborted) {
  TwinServerOptions so = servedTwinOptions();
  so.time_scale = 2.0;
  tandem_test::ServedTwin twin(tandem_test::tableScene(), so);
  GrpcDriver second(urlOf(twin.server()));
  const tandem_test::Configurations& c = configurations();
  Status other;
  const Status first = twin.execute(through({c.ready, c.pregrasp, c.grasp}), [&](const ExecutionFeedback& f) {
    if (f.time_from_start >= 0.2 && other.message.empty()) {
      other = second.execute(through({c.ready, c.pregrasp}));
      if (other.message.empty()) other.message = "(accepted)";
    }
  });
  EXPECT_TRUE(first.ok()) << first.message;
  EXPECT_EQ(other.code, ErrorCode::aborted) << other.message;
  EXPECT_NE(other.message.find("another trajectory is executing"), std::string::npos) << other.message;
  EXPECT_LT(tandem_test::maxJointError(twin.observe().observation.joints, c.grasp), 1e-9);
}

// --- StreamState ----------------------------------------------------------------

TEST(GrpcStreamStateTest, SendsTheRequestedCountOfJointStates) {
  tandem_test::ServedTwin twin;
  std::vector<JointStateSample> samples;
  const Status s = twin.client().streamState(200.0, 10, [&](const JointStateSample& x) { samples.push_back(x); });
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(samples.size(), 10u);
  for (const auto& x : samples) {
    EXPECT_LT(tandem_test::maxJointError(x.positions, configurations().ready), 1e-9);
    EXPECT_EQ(x.velocities.size(), x.positions.size());
    for (const auto& [name, v] : x.velocities) EXPECT_EQ(v, 0.0) << name;
  }
}

TEST(GrpcStreamStateTest, ReportsTheMotionOfAnExecutingTrajectory) {
  TwinServerOptions so = servedTwinOptions();
  so.time_scale = 2.0;  // 1 s of trajectory in 0.5 s
  tandem_test::ServedTwin twin(tandem_test::tableScene(), so);
  GrpcDriver watcher(urlOf(twin.server()));
  const tandem_test::Configurations& c = configurations();
  Status moved;
  std::thread mover([&] { moved = twin.execute(through({c.ready, c.pregrasp})); });
  double fastest = 0.0;
  const Status s = watcher.streamState(50.0, 50, [&](const JointStateSample& x) {  // 1 s, the whole motion
    for (const auto& [name, v] : x.velocities) fastest = std::max(fastest, std::abs(v));
  });
  mover.join();
  ASSERT_TRUE(moved.ok()) << moved.message;
  ASSERT_TRUE(s.ok()) << s.message;
  // The largest joint change over the 1 s segment, as a velocity (rad/s).
  double expected = 0.0;
  for (const auto& [name, q] : c.pregrasp) expected = std::max(expected, std::abs(q - c.ready.at(name)));
  EXPECT_NEAR(fastest, expected, 0.05 * expected);
}

}  // namespace
}  // namespace tandem::hw
