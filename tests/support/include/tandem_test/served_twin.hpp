#pragma once
// Test fixtures for the gRPC driver: a TwinServer on 127.0.0.1 with port 0,
// and a Driver that owns one together with the GrpcDriver talking to it, so
// that the conformance suite can build either driver in one line.
#include <tandem/hw/grpc_driver.hpp>
#include <tandem/hw/twin_server.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <memory>
#include <string>

namespace tandem_test {

/// Plays trajectories 10× faster than real time, so the suite stays quick
/// while cancellation still has wall-clock time to act in (0.1 s of
/// trajectory is 10 ms).
inline constexpr double kTestTimeScale = 10.0;

inline tandem::hw::TwinServerOptions servedTwinOptions() {
  tandem::hw::TwinServerOptions o;
  o.listen = "127.0.0.1:0";
  o.time_scale = kTestTimeScale;
  return o;
}

/// "grpc://127.0.0.1:PORT" of a running server.
inline std::string urlOf(const tandem::hw::TwinServer& server) {
  return "grpc://127.0.0.1:" + std::to_string(server.boundPort());
}

/// A GrpcDriver connected to its own TwinServer of `scene`.
class ServedTwin final : public tandem::hw::Driver {
 public:
  explicit ServedTwin(const tandem::twin::Scene& scene = tableScene(),
                      tandem::hw::TwinServerOptions server_options = servedTwinOptions(),
                      tandem::hw::GrpcDriverOptions client_options = {})
      : server_(std::make_unique<tandem::hw::TwinServer>(scene, server_options)),
        client_(std::make_unique<tandem::hw::GrpcDriver>(urlOf(*server_), client_options)) {}

  [[nodiscard]] tandem::hw::DriverInfo info() const override { return client_->info(); }
  [[nodiscard]] tandem::hw::ObserveResult observe() override { return client_->observe(); }
  [[nodiscard]] tandem::hw::Status execute(const tandem::twin::JointTrajectory& t,
                                           const tandem::hw::FeedbackFn& feedback = {},
                                           const tandem::hw::CancelToken* cancel = nullptr) override {
    return client_->execute(t, feedback, cancel);
  }
  [[nodiscard]] tandem::hw::Status gripper(const tandem::twin::GripperCommand& command) override {
    return client_->gripper(command);
  }

  [[nodiscard]] tandem::hw::TwinServer& server() { return *server_; }
  [[nodiscard]] tandem::hw::GrpcDriver& client() { return *client_; }

 private:
  std::unique_ptr<tandem::hw::TwinServer> server_;
  std::unique_ptr<tandem::hw::GrpcDriver> client_;
};

}  // namespace tandem_test
