#pragma once
// Test doubles of hw::Driver for the sequencer tests. Each wraps a real
// TwinDriver (the simulated robot) and changes one thing a real robot can
// do: fail an execution, drop the connection, let an object slip on
// release, or report joints that are off the plan.
#include <tandem/behaviors/dry_run.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/twin/loaders.hpp>

#include <memory>
#include <string>
#include <vector>

namespace tandem_test {

/// The demo scenario cut to its first step (make_accessible mug for alice),
/// with no expectations.
inline tandem::twin::Scenario demoFirstStep() {
  tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/make_accessible_three.yaml", {});
  s.sequence.resize(1);
  s.expectations = {};
  return s;
}

/// Forwards to a TwinDriver it owns, and counts what it was asked to do.
class ForwardingDriver : public tandem::hw::Driver {
 public:
  explicit ForwardingDriver(const tandem::twin::Scene& scene)
      : inner_(std::make_unique<tandem::hw::TwinDriver>(scene)) {}

  [[nodiscard]] tandem::hw::DriverInfo info() const override { return inner_->info(); }
  [[nodiscard]] tandem::hw::ObserveResult observe() override { return inner_->observe(); }
  [[nodiscard]] tandem::hw::Status execute(const tandem::twin::JointTrajectory& t,
                                           const tandem::hw::FeedbackFn& feedback = {},
                                           const tandem::hw::CancelToken* cancel = nullptr) override {
    ++executes;
    return inner_->execute(t, feedback, cancel);
  }
  [[nodiscard]] tandem::hw::Status gripper(const tandem::twin::GripperCommand& command) override {
    if (command.kind == tandem::twin::GripperCommand::Kind::close) closed_on.push_back(command.object);
    return inner_->gripper(command);
  }

  [[nodiscard]] const tandem::twin::World& simulatedWorld() const { return inner_->simulatedWorld(); }

  int executes{0};                     ///< execute() calls, failed ones included
  std::vector<std::string> closed_on;  ///< the object of every close command

 protected:
  std::unique_ptr<tandem::hw::TwinDriver> inner_;
};

/// Rejects the first `failures` executions with `aborted`, without moving.
class FailingExecuteDriver : public ForwardingDriver {
 public:
  FailingExecuteDriver(const tandem::twin::Scene& scene, int failures) : ForwardingDriver(scene), failures_(failures) {}

  [[nodiscard]] tandem::hw::Status execute(const tandem::twin::JointTrajectory& t,
                                           const tandem::hw::FeedbackFn& feedback = {},
                                           const tandem::hw::CancelToken* cancel = nullptr) override {
    if (failures_ > 0) {
      --failures_;
      ++executes;
      return tandem::hw::Status::failure(tandem::hw::ErrorCode::aborted, "test double: protective stop");
    }
    return ForwardingDriver::execute(t, feedback, cancel);
  }

 private:
  int failures_;
};

/// After disconnectOnNextExecute(), the next execute() and every call after
/// it return `disconnected` (the robot does not move) until reconnect().
class DisconnectingDriver : public ForwardingDriver {
 public:
  using ForwardingDriver::ForwardingDriver;

  void disconnectOnNextExecute() { armed_ = true; }
  void reconnect() {
    armed_ = false;
    connected_ = true;
  }

  [[nodiscard]] tandem::hw::ObserveResult observe() override {
    if (!connected_) return {lost(), {}};
    return ForwardingDriver::observe();
  }
  [[nodiscard]] tandem::hw::Status execute(const tandem::twin::JointTrajectory& t,
                                           const tandem::hw::FeedbackFn& feedback = {},
                                           const tandem::hw::CancelToken* cancel = nullptr) override {
    if (armed_) connected_ = false;
    if (!connected_) return lost();
    return ForwardingDriver::execute(t, feedback, cancel);
  }
  [[nodiscard]] tandem::hw::Status gripper(const tandem::twin::GripperCommand& command) override {
    if (!connected_) return lost();
    return ForwardingDriver::gripper(command);
  }

 private:
  static tandem::hw::Status lost() {
    return tandem::hw::Status::failure(tandem::hw::ErrorCode::disconnected, "test double: connection lost");
  }
  bool armed_{false};
  bool connected_{true};
};

/// The first `slips` times the gripper releases an object, the object slips
/// by `shift` (m, world frame) as it lands. The simulated world is rebuilt
/// with the object moved, so later grasps find it where it really is; that
/// happens once the arm has moved on (after the next execute, or before the
/// next observe), so the moved object never lands inside the open fingers.
class SlipOnReleaseDriver : public ForwardingDriver {
 public:
  SlipOnReleaseDriver(const tandem::twin::Scene& scene, Eigen::Vector3d shift, int slips = 1)
      : ForwardingDriver(scene), shift_(std::move(shift)), slips_(slips) {}

  [[nodiscard]] tandem::hw::ObserveResult observe() override {
    applyPendingSlip();
    return ForwardingDriver::observe();
  }
  [[nodiscard]] tandem::hw::Status execute(const tandem::twin::JointTrajectory& t,
                                           const tandem::hw::FeedbackFn& feedback = {},
                                           const tandem::hw::CancelToken* cancel = nullptr) override {
    tandem::hw::Status s = ForwardingDriver::execute(t, feedback, cancel);
    applyPendingSlip();
    return s;
  }
  [[nodiscard]] tandem::hw::Status gripper(const tandem::twin::GripperCommand& command) override {
    const auto held = inner_->simulatedWorld().heldObject();
    tandem::hw::Status s = ForwardingDriver::gripper(command);
    if (s.ok() && held && command.kind == tandem::twin::GripperCommand::Kind::open && slips_ > 0) {
      --slips_;
      pending_ = *held;
    }
    return s;
  }

  int slipped{0};

 private:
  void applyPendingSlip() {
    if (pending_.empty()) return;
    tandem::twin::Scene moved = tandem::behaviors::sceneAsBelieved(inner_->simulatedWorld());
    for (auto& o : moved.objects) {
      if (o.name == pending_) o.pose.translation() += shift_;
    }
    inner_ = std::make_unique<tandem::hw::TwinDriver>(moved);
    pending_.clear();
    ++slipped;
  }

  Eigen::Vector3d shift_;
  int slips_;
  std::string pending_;  ///< the released object that has yet to slip
};

/// Reports `joint` offset by `offset` (rad) in every execution feedback, as
/// a robot that lags or is miscalibrated would.
class FeedbackOffsetDriver : public ForwardingDriver {
 public:
  FeedbackOffsetDriver(const tandem::twin::Scene& scene, std::string joint, double offset)
      : ForwardingDriver(scene), joint_(std::move(joint)), offset_(offset) {}

  [[nodiscard]] tandem::hw::Status execute(const tandem::twin::JointTrajectory& t,
                                           const tandem::hw::FeedbackFn& feedback = {},
                                           const tandem::hw::CancelToken* cancel = nullptr) override {
    auto shifted = [&](const tandem::hw::ExecutionFeedback& fb) {
      tandem::hw::ExecutionFeedback out = fb;
      if (auto it = out.positions.find(joint_); it != out.positions.end()) it->second += offset_;
      if (feedback) feedback(out);
    };
    return ForwardingDriver::execute(t, shifted, cancel);
  }

 private:
  std::string joint_;
  double offset_;
};

}  // namespace tandem_test
