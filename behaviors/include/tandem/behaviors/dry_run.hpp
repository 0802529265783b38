#pragma once
// Twin-first dry run: a plan is first executed on a clone of the twin, a
// hw::TwinDriver built from the scene as the belief sees it, and may go to
// the real target only if the clone's postconditions hold.
#include <tandem/behaviors/postconditions.hpp>
#include <tandem/behaviors/run_report.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/planner/tasks/plan.hpp>
#include <tandem/twin/world.hpp>

namespace tandem::behaviors {

struct DryRunOptions {
  PlacementTolerances tolerances;
  hw::TwinDriverOptions twin;  ///< physics and collision reflex of the clone
};

/// The belief's scene with its current state as the initial state: joints,
/// object and human poses as last synced. The held object, if any, is not
/// carried over (a step starts with an open gripper).
[[nodiscard]] twin::Scene sceneAsBelieved(const twin::World& belief);

/// Executes `plan` on a fresh TwinDriver built from sceneAsBelieved(belief)
/// and checks the postconditions: every action succeeds (no collision
/// abort), the object is released, rests on the planned support, settles
/// less than the tolerance after release, and lies within the tolerances of
/// the planned pose. `belief` is not changed.
[[nodiscard]] DryRunReport dryRun(const twin::World& belief, const planner::Plan& plan,
                                  const DryRunOptions& options = {});

}  // namespace tandem::behaviors
