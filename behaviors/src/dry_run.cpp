#include <tandem/behaviors/dry_run.hpp>

#include <tandem/behaviors/plan_execution.hpp>

#include <chrono>

namespace tandem::behaviors {

twin::Scene sceneAsBelieved(const twin::World& belief) {
  twin::Scene scene = belief.scene();
  scene.robot.initial_joints = belief.jointPositions();
  for (auto& o : scene.objects) o.pose = belief.objectPose(o.name);
  for (auto& h : scene.humans) h.pose = belief.humanPose(h.name);
  return scene;
}

DryRunReport dryRun(const twin::World& belief, const planner::Plan& plan, const DryRunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  DryRunReport r;
  auto finish = [&]() {
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  hw::TwinDriver clone(sceneAsBelieved(belief), options.twin);
  const PlanExecution executed = executePlan(clone, plan);
  if (!executed.ok()) {
    const bool collision =
        executed.status.code == hw::ErrorCode::aborted && executed.status.cause == hw::AbortCause::collision;
    r.violation = std::string(collision ? "collision: " : "execution: ") + executed.reason();
    return finish();
  }
  // The clone's own world stands in for what a perception pass over the
  // clone would report: it is the twin, not the real scene.
  const PlacementCheck check =
      checkPlacement(clone.simulatedWorld(), plan, executed.before_release, options.tolerances);
  r.settle_motion = check.settle_motion;
  r.position_error = check.position_error;
  r.rested_on = check.rested_on;
  r.violation = check.violation;
  r.passed = check.ok();
  return finish();
}

}  // namespace tandem::behaviors
