#pragma once
// Runs a scenario's steps through a driver: observe, sync the belief world,
// plan, [dry-run on a clone of the twin], execute, observe again, check the
// postconditions, record. The belief world is only ever updated from
// observations, on the twin and on hardware alike.
#include <tandem/behaviors/dry_run.hpp>
#include <tandem/behaviors/postconditions.hpp>
#include <tandem/behaviors/run_report.hpp>
#include <tandem/hw/driver.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/scenario.hpp>
#include <tandem/twin/world.hpp>

#include <functional>
#include <memory>

namespace tandem::behaviors {

struct SequencerOptions {
  planner::PlannerOptions planner;
  /// Execute each plan on a clone of the twin first (dry_run.hpp); the real
  /// target moves only when the clone's postconditions hold.
  bool twin_first{false};
  DryRunOptions dry_run;
  /// Postconditions checked on the belief after real execution.
  PlacementTolerances tolerances;
  /// rad (m for prismatic joints): feedback farther than this from the
  /// planned trajectory at the same time becomes a StepReport warning.
  double divergence_tolerance{0.05};
};

struct SequencerCallbacks {
  /// Before a step first observes: (1-based index, step).
  std::function<void(int, const twin::StepSpec&)> on_step_start;
  /// After each attempt's plan (and dry run, with twin-first): the report so far.
  std::function<void(const StepReport&)> on_step_planned;
  /// After each attempt's real execution, before the world is re-observed.
  std::function<void(const StepReport&)> on_step_executed;
  /// After a step ends, with the belief world as synced after it.
  std::function<void(StepReport&, const twin::World&)> on_step_done;
};

/// Where a run starts: from the first step, or after the steps an earlier,
/// interrupted run completed (journal.hpp, resumePoint()).
struct ResumePoint {
  std::size_t first_step{0};          ///< 0-based index of the first step to run
  std::vector<StepReport> completed;  ///< reports of steps 0 .. first_step-1, as recorded
};

class Sequencer {
 public:
  /// Validates every step's request (fallbacks included) up front: throws
  /// twin::InputError for a bad parameter. `driver` must outlive the sequencer.
  Sequencer(const twin::Scenario& scenario, hw::Driver& driver, SequencerOptions options);
  Sequencer(const twin::Scenario& scenario, hw::Driver& driver, planner::PlannerOptions options = {});

  /// Runs the sequence from `resume.first_step` (the world is observed first
  /// either way). A failed step's policy decides: abort ends the run (later
  /// steps are recorded as skipped), skip goes on, retry re-observes and
  /// replans, fallback tries the fallback steps in order.
  /// Throws std::invalid_argument when `resume` does not fit the scenario.
  [[nodiscard]] RunReport run(const SequencerCallbacks& callbacks = {}, const ResumePoint& resume = {});

  [[nodiscard]] const twin::World& belief() const { return *belief_; }

 private:
  StepReport runStep(std::size_t index, const SequencerCallbacks& callbacks);
  /// One step spec with its retries; `report` accumulates attempts.
  bool runWithRetries(const twin::StepSpec& spec, const planner::TaskRequest& request, StepReport& report,
                      const SequencerCallbacks& callbacks);
  bool attempt(const twin::StepSpec& spec, const planner::TaskRequest& request, StepReport& report,
               const SequencerCallbacks& callbacks);
  /// Why `spec`'s pregrasp option asks for a rotation before the transport
  /// planned as `direct` (empty: none needed, or none allowed).
  [[nodiscard]] std::string pregraspNeeded(const twin::StepSpec& spec, const planner::PlanResult& direct,
                                           const StepReport& report) const;
  /// Plans, [dry-runs,] executes and checks a pregrasp_rotate of the
  /// transport's object; what happened, for report.pregrasp_inserted
  /// (succeeded, or the reason it failed).
  [[nodiscard]] PregraspInsertionReport runInsertedRotation(const planner::TaskRequest& transport,
                                                            const std::string& why, const planner::PlanResult& direct);
  /// Observes through the driver and syncs the belief: ok, or the driver's
  /// failure with the message "observe failed (<code>): <driver's message>".
  [[nodiscard]] hw::Status observeAndSync();

  const twin::Scenario& scenario_;
  hw::Driver& driver_;
  SequencerOptions options_;
  planner::Planner planner_;
  std::vector<planner::TaskRequest> requests_;
  std::vector<std::vector<planner::TaskRequest>> fallback_requests_;  ///< [step][fallback]
  std::unique_ptr<twin::World> belief_;
};

}  // namespace tandem::behaviors
