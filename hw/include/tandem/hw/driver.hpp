#pragma once
// The one interface the sequencer executes through, for the twin and for a
// real robot alike. Errors are values with codes; no call throws for a
// runtime failure of the robot.
#include <tandem/twin/observation.hpp>
#include <tandem/twin/scene.hpp>
#include <tandem/twin/trajectory.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace tandem::hw {

enum class ErrorCode { ok, rejected, timeout, disconnected, aborted };

[[nodiscard]] const char* toString(ErrorCode code);

/// What stopped a motion that ended `aborted`, for a caller that acts on the
/// cause without reading the message.
enum class AbortCause {
  unspecified,  ///< the driver did not say (every code but aborted; a driver that cannot tell)
  collision,    ///< the robot touched something it must not (TwinDriver's contact check)
};

struct Status {
  ErrorCode code{ErrorCode::ok};
  std::string message;  ///< why, for anything but ok
  /// With code aborted: what stopped the motion. The gRPC protocol does not
  /// carry it (tandem.hw.v1 ExecuteResult has a code and a message), so a
  /// GrpcDriver reports unspecified.
  AbortCause cause{AbortCause::unspecified};

  [[nodiscard]] bool ok() const { return code == ErrorCode::ok; }
  static Status success() { return {}; }
  static Status failure(ErrorCode c, std::string why) { return {c, std::move(why), AbortCause::unspecified}; }
  /// aborted, by `stopped_by`.
  static Status aborted(AbortCause stopped_by, std::string why) {
    return {ErrorCode::aborted, std::move(why), stopped_by};
  }
};

struct JointInfo {
  std::string name;
  double lower{0.0}, upper{0.0};  ///< rad or m
  double max_velocity{0.0};       ///< rad/s or m/s
};

struct DriverInfo {
  std::string name;               ///< "twin", or the robot's identifier
  std::string protocol_version;   ///< "tandem.hw.v1"
  std::vector<JointInfo> joints;  ///< the arm joints the driver accepts in trajectories
  twin::GripperSpec gripper;
};

struct ObserveResult {
  Status status;
  twin::Observation observation;
};

/// Feedback during execute(): the trajectory time reached and the measured joints.
struct ExecutionFeedback {
  double time_from_start{0.0};  ///< s
  twin::JointPositions positions;
};
using FeedbackFn = std::function<void(const ExecutionFeedback&)>;

/// Set from another thread to stop a running execute(); it returns aborted.
class CancelToken {
 public:
  void cancel() { cancelled_.store(true); }
  [[nodiscard]] bool cancelled() const { return cancelled_.load(); }

 private:
  std::atomic<bool> cancelled_{false};
};

class Driver {
 public:
  virtual ~Driver() = default;

  [[nodiscard]] virtual DriverInfo info() const = 0;
  /// Joint state, gripper, object and human poses as perceived now.
  [[nodiscard]] virtual ObserveResult observe() = 0;
  /// Follows the trajectory. Rejects (and does not move) on no, unknown or
  /// repeated joints, wrong sizes, non-finite or out-of-limit positions, or
  /// times that are not strictly increasing.
  [[nodiscard]] virtual Status execute(const twin::JointTrajectory& trajectory, const FeedbackFn& feedback = {},
                                       const CancelToken* cancel = nullptr) = 0;
  [[nodiscard]] virtual Status gripper(const twin::GripperCommand& command) = 0;
};

/// Checks a trajectory against `info` as every driver must before moving.
/// Returns ok or rejected with the first problem found.
[[nodiscard]] Status validateTrajectory(const twin::JointTrajectory& trajectory, const DriverInfo& info);

}  // namespace tandem::hw
