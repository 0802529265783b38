#include <tandem/behaviors/sequencer.hpp>

#include <tandem/behaviors/divergence.hpp>
#include <tandem/behaviors/expectations.hpp>
#include <tandem/behaviors/plan_execution.hpp>
#include <tandem/behaviors/task_config.hpp>
#include <tandem/twin/human_body.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tandem::behaviors {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::map<std::string, twin::Pose> objectPoses(const twin::World& w) {
  std::map<std::string, twin::Pose> poses;
  for (const auto& o : w.scene().objects) poses[o.name] = w.objectPose(o.name);
  return poses;
}

// A retry draws from its own random stream (same step, other via points);
// attempt 0 keeps the step's stream, so runs without failures are unchanged.
constexpr std::uint64_t kRetryStream = 1000003;

// An inserted pre-grasp rotation draws from its own stream.
constexpr std::uint64_t kPregraspStream = 7000001;

/// The observed turn of `object` between two observations, with the plan's pivot.
PivotOutcome measurePivot(const twin::World& after_world, const planner::Plan& plan, const twin::Pose& before) {
  PivotOutcome o;
  const twin::Pose after = after_world.objectPose(plan.object);
  const Eigen::Matrix3d R = after.linear() * before.linear().transpose();
  o.planned_angle = plan.object_angle;
  o.observed_angle = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Vector3d pivot_in_object = before.inverse() * plan.pivot_point;
  o.pivot_motion = ((after * pivot_in_object) - plan.pivot_point).head<2>().norm();
  const twin::ObjectSpec* spec = after_world.scene().findObject(plan.object);
  const Eigen::Vector3d top = after.linear() * (spec ? spec->top : Eigen::Vector3d::UnitZ());
  o.tilt = std::acos(std::clamp(top.z(), -1.0, 1.0));
  return o;
}

std::string kilograms(double kg) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f kg", kg);
  return buf;
}

SequencerOptions withPlanner(planner::PlannerOptions planner) {
  SequencerOptions o;
  o.planner = std::move(planner);
  return o;
}

}  // namespace

const char* toString(StepStatus s) {
  switch (s) {
    case StepStatus::succeeded: return "succeeded";
    case StepStatus::failed: return "failed";
    case StepStatus::skipped: return "skipped";
  }
  return "unknown";
}

Sequencer::Sequencer(const twin::Scenario& scenario, hw::Driver& driver, SequencerOptions options)
    : scenario_(scenario),
      driver_(driver),
      options_(std::move(options)),
      planner_(scenario.scene, options_.planner),
      requests_(makeTaskRequests(scenario)),
      belief_(std::make_unique<twin::World>(scenario.scene)) {
  for (std::size_t i = 0; i < scenario.sequence.size(); ++i)
    fallback_requests_.push_back(makeFallbackRequests(scenario, i));
}

Sequencer::Sequencer(const twin::Scenario& scenario, hw::Driver& driver, planner::PlannerOptions options)
    : Sequencer(scenario, driver, withPlanner(std::move(options))) {}

hw::Status Sequencer::observeAndSync() {
  hw::ObserveResult obs = driver_.observe();
  if (!obs.status.ok()) {
    return hw::Status::failure(
        obs.status.code, std::string("observe failed (") + hw::toString(obs.status.code) + "): " + obs.status.message);
  }
  belief_->sync(obs.observation);
  return hw::Status::success();
}

std::string Sequencer::pregraspNeeded(const twin::StepSpec& spec, const planner::PlanResult& direct,
                                      const StepReport& r) const {
  if (!spec.pregrasp || !spec.pregrasp->automatic || r.pregrasp_inserted) return "";  // at most one per step
  if (!direct.ok()) return "direct grasping failed: " + direct.reason;
  const double min = spec.pregrasp->min_payload_margin_kg;
  const std::optional<double>& margin = direct.plan->payload_margin_kg;
  if (min > 0.0 && margin && *margin < min) {
    return "direct payload margin " + kilograms(*margin) + " < min_payload_margin_kg " + kilograms(min) +
           (direct.plan->limiting_joint.empty() ? "" : " (limited by " + direct.plan->limiting_joint + ")");
  }
  return "";
}

PregraspInsertionReport Sequencer::runInsertedRotation(const planner::TaskRequest& transport, const std::string& why,
                                                       const planner::PlanResult& direct) {
  PregraspInsertionReport ins;
  ins.why = why;
  if (direct.ok()) ins.direct_payload_margin_kg = direct.plan->payload_margin_kg;
  planner::TaskRequest req;
  req.task = "pregrasp_rotate";
  req.object = transport.object;
  req.seed = transport.seed + kPregraspStream;
  auto finish = [&](bool ok, std::string reason) {
    ins.succeeded = ok;
    ins.reason = std::move(reason);
    return ins;
  };
  const twin::Pose before = belief_->objectPose(req.object);
  const planner::PlanResult planned = planner_.plan(req, *belief_);
  ins.plan_status = planned.status;
  ins.stages = planned.stages;
  if (!planned.ok()) return finish(false, "no plan: " + planned.reason);
  ins.plan = planned.plan;
  const planner::Plan& plan = *planned.plan;
  if (options_.twin_first) {
    const DryRunReport dry = dryRun(*belief_, plan, options_.dry_run);
    if (!dry.passed) return finish(false, "twin-first dry run: " + dry.violation);
  }
  const PlanExecution executed = executePlan(driver_, plan);
  const hw::Status observed = observeAndSync();
  if (!executed.ok()) return finish(false, executed.reason());
  if (!observed.ok()) return finish(false, observed.message);
  ins.outcome = measurePivot(*belief_, plan, before);
  const PlacementCheck check = checkPlacement(*belief_, plan, executed.before_release, options_.tolerances);
  if (!check.ok()) return finish(false, "postcondition " + check.violation);
  return finish(true, "");
}

bool Sequencer::attempt(const twin::StepSpec& spec, const planner::TaskRequest& request, StepReport& r,
                        const SequencerCallbacks& callbacks) {
  ++r.attempts;
  r.plan_status.reset();
  r.plan.reset();
  r.dry_run.reset();
  r.divergence.reset();
  r.settle_motion.reset();
  r.pivot.reset();
  r.execute_ms = 0.0;
  if (const hw::Status observed = observeAndSync(); !observed.ok()) {
    r.reason = observed.message;
    return false;
  }
  const auto t_plan = Clock::now();
  planner::PlanResult planned = planner_.plan(request, *belief_);
  // A transport step may first turn its object into a better grasping
  // posture (pre-grasp rotation), then plan again from what is observed.
  if (const std::string why = pregraspNeeded(spec, planned, r); !why.empty()) {
    r.pregrasp_inserted = runInsertedRotation(request, why, planned);
    if (!r.pregrasp_inserted->succeeded) {
      r.plan_ms = msSince(t_plan);
      r.plan_status = planned.status;
      r.stages = planned.stages;
      r.reason = "inserted pregrasp_rotate (" + why + ") failed: " + r.pregrasp_inserted->reason;
      r.world_after = objectPoses(*belief_);
      if (callbacks.on_step_planned) callbacks.on_step_planned(r);
      return false;
    }
    planned = planner_.plan(request, *belief_);
  }
  const twin::Pose object_before = belief_->objectPose(request.object);
  r.plan_ms = msSince(t_plan);
  r.plan_status = planned.status;
  r.stages = planned.stages;
  if (!planned.ok()) {
    r.reason = "no plan: " + planned.reason;
    r.world_after = objectPoses(*belief_);
    if (callbacks.on_step_planned) callbacks.on_step_planned(r);
    return false;
  }
  r.plan = planned.plan;
  const planner::Plan& plan = *r.plan;
  if (options_.twin_first) {
    r.dry_run = dryRun(*belief_, plan, options_.dry_run);
    if (!r.dry_run->passed) {
      // The real target never moved: the world is as last observed.
      r.reason = "twin-first dry run: " + r.dry_run->violation;
      r.world_after = objectPoses(*belief_);
      if (callbacks.on_step_planned) callbacks.on_step_planned(r);
      return false;
    }
  }
  r.reason.clear();
  if (callbacks.on_step_planned) callbacks.on_step_planned(r);

  DivergenceMonitor monitor(options_.divergence_tolerance);
  const auto t_exec = Clock::now();
  const PlanExecution executed =
      executePlan(driver_, plan,
                  [&](const twin::JointTrajectory& t, const std::string& action) { return monitor.watch(t, action); });
  r.execute_ms = msSince(t_exec);
  r.divergence = monitor.warning();
  r.reason = executed.reason();
  if (callbacks.on_step_executed) callbacks.on_step_executed(r);

  // Never assume the planned pose: the world after the step is what is observed.
  const hw::Status observed = observeAndSync();
  r.world_after = objectPoses(*belief_);
  r.settle_motion = (r.world_after.at(plan.object).translation() - plan.X_W_place.translation()).norm();
  if (!executed.ok()) return false;
  if (!observed.ok()) {
    r.reason = observed.message;
    return false;
  }
  if (plan.task == "pregrasp_rotate") r.pivot = measurePivot(*belief_, plan, object_before);
  const PlacementCheck check = checkPlacement(*belief_, plan, executed.before_release, options_.tolerances);
  if (!check.ok()) {
    r.reason = "postcondition " + check.violation;
    return false;
  }
  return true;
}

bool Sequencer::runWithRetries(const twin::StepSpec& spec, const planner::TaskRequest& request, StepReport& r,
                               const SequencerCallbacks& callbacks) {
  const int tries = 1 + (spec.on_failure == twin::FailurePolicy::retry ? spec.retries : 0);
  for (int a = 0; a < tries; ++a) {
    planner::TaskRequest req = request;
    req.seed += kRetryStream * static_cast<std::uint64_t>(a);
    if (attempt(spec, req, r, callbacks)) return true;
    r.attempt_failures.push_back("attempt " + std::to_string(r.attempts) + " (" + spec.task + " " + spec.object +
                                 "): " + r.reason);
  }
  return false;
}

StepReport Sequencer::runStep(std::size_t index, const SequencerCallbacks& callbacks) {
  const twin::StepSpec& step = scenario_.sequence[index];
  StepReport r;
  r.index = static_cast<int>(index) + 1;
  r.task = step.task;
  r.object = step.object;
  r.agent = step.agent;
  r.status = StepStatus::failed;
  if (runWithRetries(step, requests_[index], r, callbacks)) {
    r.status = StepStatus::succeeded;
  } else if (step.on_failure == twin::FailurePolicy::fallback) {
    for (std::size_t k = 0; k < step.fallback.size(); ++k) {
      if (runWithRetries(step.fallback[k], fallback_requests_[index][k], r, callbacks)) {
        r.status = StepStatus::succeeded;
        r.fallback_used = static_cast<int>(k) + 1;
        break;
      }
    }
  }
  if (r.status == StepStatus::succeeded) {
    r.reason.clear();
  } else {
    r.attempt_failures.pop_back();  // the last failure is the step's reason
  }
  return r;
}

RunReport Sequencer::run(const SequencerCallbacks& callbacks, const ResumePoint& resume) {
  if (resume.first_step > scenario_.sequence.size() || resume.completed.size() != resume.first_step) {
    throw std::invalid_argument("resume point: " + std::to_string(resume.completed.size()) +
                                " completed steps for first step " + std::to_string(resume.first_step) + " of " +
                                std::to_string(scenario_.sequence.size()));
  }
  RunReport report;
  report.scenario = scenario_.name;
  report.seed = scenario_.seed;

  const hw::Status observed = observeAndSync();
  report.world_initial = objectPoses(*belief_);
  for (const auto& o : scenario_.scene.objects) report.object_axes[o.name] = {o.front, o.top};
  for (const auto& h : scenario_.scene.humans) {
    twin::HumanSpec spec = h;
    spec.pose = belief_->humanPose(h.name);
    const twin::HumanFrames f = twin::humanFrames(spec);
    report.humans[h.name] = {f.X_W_eye.translation(), f.shoulders, f.arm_length};
  }
  const auto tops = belief_->supportTops();
  for (const auto& s : scenario_.scene.supports) {
    SupportSummary sum;
    sum.pose = s.pose;
    for (const auto& t : tops) {
      if (t.body == twin::supportBody(s.name)) sum.top_z = std::max(sum.top_z, t.z);
    }
    if (s.geometry.shape.kind == twin::Shape::Kind::box) sum.box = s.geometry.shape.box_size;
    report.supports[s.name] = sum;
  }

  report.steps = resume.completed;
  bool aborted = !observed.ok();
  for (std::size_t i = resume.first_step; i < scenario_.sequence.size(); ++i) {
    const twin::StepSpec& step = scenario_.sequence[i];
    StepReport r;
    if (aborted) {
      r.index = static_cast<int>(i) + 1;
      r.task = step.task;
      r.object = step.object;
      r.agent = step.agent;
      r.status = StepStatus::skipped;
      r.reason = observed.ok() ? "not run: an earlier step failed and the run stopped" : observed.message;
      r.world_after = objectPoses(*belief_);
    } else {
      if (callbacks.on_step_start) callbacks.on_step_start(static_cast<int>(i) + 1, step);
      r = runStep(i, callbacks);
      if (r.status == StepStatus::failed) {
        if (step.on_failure == twin::FailurePolicy::skip) {
          r.status = StepStatus::skipped;  // its failure is tolerated; the run goes on
        } else {
          aborted = true;
        }
      }
    }
    if (callbacks.on_step_done) callbacks.on_step_done(r, *belief_);
    report.steps.push_back(std::move(r));
  }

  // A run succeeds when nothing was aborted: skip-policy failures are tolerated.
  report.success = !aborted;
  report.expectations = checkExpectations(scenario_.expectations, *belief_, report);
  for (const auto& e : report.expectations) report.expectations_met = report.expectations_met && e.passed;
  return report;
}

}  // namespace tandem::behaviors
