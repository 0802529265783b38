// Pre-grasp pivot benchmarks on scenarios/pregrasp_kettle.yaml:
//   BM_PivotPath      plan a 60° pivot of the kettle held by its handle
//                     (one analytic IK point per degree, no collision checks)
//   BM_TwinPivot      execute that pivot in the twin with physics (the
//                     force-limited grasp spring and the table's friction),
//                     from a fresh TwinDriver with the handle grasped
// Report medians (--benchmark_repetitions=N --benchmark_report_aggregates_only).
#include <tandem/hw/twin_driver.hpp>
#include <tandem/planner/motion/time_parametrization.hpp>
#include <tandem_test/pivot_fixtures.hpp>

#include <benchmark/benchmark.h>

namespace {

constexpr double kAngle = -60.0 * M_PI / 180.0;

void BM_PivotPath(benchmark::State& state) {
  tandem_test::KettlePivot k;
  tandem::twin::World world(k.scenario.scene);
  const auto found = k.findPivot(world, kAngle);
  if (!found) {
    state.SkipWithError("no pivot of the kettle");
    return;
  }
  const Eigen::VectorXd q0 = found->path.track.waypoints.front();
  for (auto _ : state) {
    auto path = tandem::planner::planPivotPath(k.ik, k.X_base_object0, k.pivot_base, found->grasp.X_object_tool, 0.0,
                                               kAngle, q0[6], q0[6], q0, [](const Eigen::VectorXd&) { return true; });
    benchmark::DoNotOptimize(path);
  }
}
BENCHMARK(BM_PivotPath)->Unit(benchmark::kMicrosecond);

void BM_TwinPivot(benchmark::State& state) {
  tandem_test::KettlePivot k;
  tandem::twin::World world(k.scenario.scene);
  const auto found = k.findPivot(world, kAngle);
  if (!found) {
    state.SkipWithError("no pivot of the kettle");
    return;
  }
  const Eigen::VectorXd q0 = found->path.track.waypoints.front();
  tandem::twin::Scene scene = k.scenario.scene;
  for (int j = 0; j < 7; ++j) scene.robot.initial_joints[k.model.jointNames()[static_cast<std::size_t>(j)]] = q0[j];
  const Eigen::VectorXd accel =
      tandem::planner::defaultAccelerationLimits(*scene.robot.description, k.model.jointNames());
  tandem::planner::TimeParametrizationOptions o;
  o.velocity_scale = 0.2;
  tandem::twin::JointTrajectory pivot = tandem::planner::timeParametrizeTrapezoidal(
      found->path.track.waypoints, k.model.jointNames(), k.model.velocityLimits(), accel, o);
  pivot.held_object_on_support = true;
  for (auto _ : state) {
    state.PauseTiming();
    tandem::hw::TwinDriver driver(scene);
    (void)driver.gripper({tandem::twin::GripperCommand::Kind::close, found->grasp.width, "kettle"});
    state.ResumeTiming();
    const tandem::hw::Status s = driver.execute(pivot);
    if (!s.ok()) state.SkipWithError(s.message.c_str());
  }
  state.counters["sim_s"] = pivot.duration();
}
BENCHMARK(BM_TwinPivot)->Unit(benchmark::kMillisecond);

}  // namespace
