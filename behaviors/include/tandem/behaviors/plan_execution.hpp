#pragma once
// Executes a plan's actions in order on any driver: the real target or a
// twin-first clone. A grasp is confirmed by observation, never assumed.
#include <tandem/hw/driver.hpp>
#include <tandem/planner/tasks/plan.hpp>

#include <functional>
#include <optional>
#include <string>

namespace tandem::behaviors {

struct PlanExecution {
  hw::Status status;          ///< the first failing action's status, or ok
  std::string failed_action;  ///< its name; empty when every action succeeded
  /// X_W_object observed just before the plan's release (the gripper opening
  /// while it holds the plan's object); unset when there was none, or the
  /// observation failed.
  std::optional<twin::Pose> before_release;

  [[nodiscard]] bool ok() const { return status.ok(); }
  /// "action 'NAME' CODE: MESSAGE" for a failure; empty on success.
  [[nodiscard]] std::string reason() const;
};

/// Returns the feedback callback for one trajectory action (may be empty).
using FeedbackFactory = std::function<hw::FeedbackFn(const twin::JointTrajectory&, const std::string& action)>;

/// Runs `plan.actions` on `driver`, stopping at the first failure.
[[nodiscard]] PlanExecution executePlan(hw::Driver& driver, const planner::Plan& plan,
                                        const FeedbackFactory& feedback = {});

}  // namespace tandem::behaviors
