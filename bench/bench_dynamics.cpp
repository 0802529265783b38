// Static dynamics on the shipped Panda URDF (panda_link0 -> panda_hand_tcp):
// RobotModel FK of every body, gravity torques (RNEA with q̇ = q̈ = 0), their
// analytic derivative, the payload margin, and one payload-margin gradient
// step (margin, analytic gradient and the projected step). Random in-limit
// configurations from a fixed seed.
#include <tandem/planner/kinematics/dynamics.hpp>
#include <tandem/twin/loaders.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using namespace tandem::planner;

constexpr int kConfigurations = 256;
constexpr std::uint64_t kSeed = 20241214;

struct DynamicsSetup {
  tandem::twin::RobotDescription robot = tandem::twin::loadUrdf(
      std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/robots/panda/panda.urdf", tandem::twin::AssetResolver{});
  RobotModel model{robot, "panda_link0", "panda_hand_tcp"};
  std::vector<Eigen::VectorXd> q;

  DynamicsSetup() {
    std::mt19937_64 rng(kSeed);
    for (int k = 0; k < kConfigurations; ++k) {
      Eigen::VectorXd x(model.dof());
      for (int i = 0; i < model.dof(); ++i) {
        std::uniform_real_distribution<double> d(model.lowerLimits()(i), model.upperLimits()(i));
        x(i) = d(rng);
      }
      q.push_back(x);
    }
  }
};

const DynamicsSetup& setup() {
  static const DynamicsSetup s;  // read-only after construction
  return s;
}

void BM_RobotModelForwardKinematics(benchmark::State& state) {
  const DynamicsSetup& s = setup();
  RobotData data = s.model.makeData();
  std::size_t k = 0;
  for (auto _ : state) {
    s.model.forwardKinematics(s.q[k], data, /*jacobian=*/false);
    benchmark::DoNotOptimize(data.X_base_tool);
    k = (k + 1) % s.q.size();
  }
}
BENCHMARK(BM_RobotModelForwardKinematics);

void BM_GravityTorques(benchmark::State& state) {
  const DynamicsSetup& s = setup();
  RobotData data = s.model.makeData();
  std::size_t k = 0;
  for (auto _ : state) {
    Eigen::VectorXd tau = gravityTorques(s.model, data, s.q[k]);
    benchmark::DoNotOptimize(tau.data());
    k = (k + 1) % s.q.size();
  }
}
BENCHMARK(BM_GravityTorques);

void BM_GravityTorqueDerivative(benchmark::State& state) {
  const DynamicsSetup& s = setup();
  RobotData data = s.model.makeData();
  std::size_t k = 0;
  for (auto _ : state) {
    Eigen::MatrixXd H = gravityTorqueDerivative(s.model, data, s.q[k]);
    benchmark::DoNotOptimize(H.data());
    k = (k + 1) % s.q.size();
  }
}
BENCHMARK(BM_GravityTorqueDerivative);

void BM_PayloadMargin(benchmark::State& state) {
  const DynamicsSetup& s = setup();
  RobotData data = s.model.makeData();
  std::size_t k = 0;
  for (auto _ : state) {
    PayloadMargin m = payloadMargin(s.model, data, s.q[k]);
    benchmark::DoNotOptimize(m.mass);
    k = (k + 1) % s.q.size();
  }
}
BENCHMARK(BM_PayloadMargin);

/// One step of payload-margin ascent: margin + analytic gradient + clamp.
void BM_PayloadMarginGradientStep(benchmark::State& state) {
  const DynamicsSetup& s = setup();
  RobotData data = s.model.makeData();
  std::size_t k = 0;
  for (auto _ : state) {
    Eigen::VectorXd next = payloadMarginStep(s.model, data, s.q[k], 1e-3);
    benchmark::DoNotOptimize(next.data());
    k = (k + 1) % s.q.size();
  }
}
BENCHMARK(BM_PayloadMarginGradientStep);

}  // namespace
