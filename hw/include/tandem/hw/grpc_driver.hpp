#pragma once
// A Driver that talks tandem.hw.v1 (hw/proto/tandem/hw/v1/robot.proto) over
// gRPC to a robot bridge or to `tandem serve-twin`. gRPC types stay in the
// implementation.
#include <tandem/hw/driver.hpp>

#include <functional>
#include <memory>
#include <string>

namespace tandem::hw {

/// Where a GrpcDriver connects: parsed from grpc://HOST:PORT (plaintext) or
/// grpcs://HOST:PORT (TLS). HOST is a name, an IPv4 address or [IPv6].
struct GrpcEndpoint {
  std::string host;
  int port{0};      ///< 1..65535
  bool tls{false};  ///< grpcs://
  /// "host:port" as gRPC expects it.
  [[nodiscard]] std::string target() const;
};

/// Parses a driver URL. Throws std::invalid_argument naming the URL and what
/// was expected for anything else (no scheme, another scheme, no port, a port
/// out of range, a path, an empty host).
[[nodiscard]] GrpcEndpoint parseGrpcUrl(const std::string& url);

struct GrpcDriverOptions {
  /// s: the deadline of each GetInfo, Observe and Gripper call, including the
  /// reconnection attempts made inside it.
  double call_deadline{2.0};
  /// s: ExecuteTrajectory's deadline is the trajectory's duration plus this.
  double execute_margin{5.0};
  /// s without a feedback event while executing before the call is given up
  /// as timeout (a stalled controller). The robot is told to stop.
  double feedback_timeout{1.0};
  /// s: reconnection backoff, doubling from initial to max between attempts.
  double initial_backoff{0.05};
  double max_backoff{1.0};
  /// s: HTTP/2 keepalive pings while a call is open, and how long to wait for
  /// the answer; the server stops the robot when they stop coming.
  double keepalive_interval{1.0};
  double keepalive_timeout{1.0};
  /// Sent as "authorization: Bearer <token>" on every call when not empty.
  std::string token;
  /// grpcs:// only: PEM file of the root certificates to trust; empty uses the
  /// system's roots.
  std::string root_cert_file;
  /// grpcs:// only: the name the server certificate must carry, when it is not
  /// the URL's host.
  std::string tls_server_name;
  /// rad or m, sent with every trajectory for each joint; 0 leaves it
  /// unchecked. path: at every control step; goal: at the end.
  double path_tolerance{0.0};
  double goal_tolerance{0.0};
};

/// One StreamState message.
struct JointStateSample {
  double stamp{0.0};                ///< s, robot clock
  twin::JointPositions positions;   ///< rad or m
  twin::JointPositions velocities;  ///< rad/s or m/s
};

class GrpcDriver final : public Driver {
 public:
  /// Does not block: connection happens on the first call, and again with
  /// backoff whenever it is lost. Throws std::invalid_argument for a
  /// malformed URL, a root_cert_file that cannot be read, or root_cert_file
  /// given for grpc://.
  GrpcDriver(const std::string& url, GrpcDriverOptions options = {});
  ~GrpcDriver() override;
  GrpcDriver(const GrpcDriver&) = delete;
  GrpcDriver& operator=(const GrpcDriver&) = delete;

  /// The robot's info, fetched once and cached. While the robot has never
  /// been reached it is empty (no joints) and infoStatus() says why.
  [[nodiscard]] DriverInfo info() const override;
  [[nodiscard]] ObserveResult observe() override;
  /// Sends the trajectory as it is: the robot validates it. Only a shape the
  /// protocol cannot carry (a time count that differs from the point count)
  /// is rejected here.
  [[nodiscard]] Status execute(const twin::JointTrajectory& trajectory, const FeedbackFn& feedback = {},
                               const CancelToken* cancel = nullptr) override;
  [[nodiscard]] Status gripper(const twin::GripperCommand& command) override;

  /// Fetches the info now (GetInfo) and caches it.
  [[nodiscard]] Status connect();
  /// The status of the last GetInfo.
  [[nodiscard]] Status infoStatus() const;
  /// Receives `count` (> 0) joint states at `rate_hz`, calling `on_sample`
  /// for each. Deadline: call_deadline plus count / rate_hz.
  [[nodiscard]] Status streamState(double rate_hz, unsigned count,
                                   const std::function<void(const JointStateSample&)>& on_sample);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A GrpcDriver for `url` (grpc://HOST:PORT or grpcs://HOST:PORT); throws
/// std::invalid_argument as GrpcDriver's constructor does.
[[nodiscard]] std::unique_ptr<Driver> connectGrpcDriver(const std::string& url, GrpcDriverOptions options = {});

}  // namespace tandem::hw
