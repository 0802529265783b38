#pragma once
// Pieces of a step's JSON shared by report.json and the run journal
// (private to tandem_behaviors). Formats in docs/report.md.
#include <tandem/behaviors/run_report.hpp>

#include <nlohmann/json.hpp>

namespace tandem::behaviors::json_io {

/// The plan summary: status (toString(PlanStatus)), then, with a plan,
/// support, place_pose, grasp, q_grasp, q_place, effort, reach_distance,
/// upright_error, payload_margin_kg, limiting_joint, object_angle_deg,
/// initial_object_angle_deg, refinement_steps, turning_grasps,
/// turned_angle_deg, pivot_point, relaxed (the constraints the hierarchy
/// dropped, e.g. "upright"), actions. Null when nothing was planned.
[[nodiscard]] nlohmann::json planJson(const std::optional<planner::PlanStatus>& status,
                                      const std::optional<planner::Plan>& plan);
[[nodiscard]] nlohmann::json planJson(const StepReport& step);
/// {passed, violation, ms, settle_motion, position_error, rested_on}
[[nodiscard]] nlohmann::json dryRunJson(const DryRunReport& dry_run);
/// {planned_angle_deg, observed_angle_deg, pivot_motion, tilt_deg}
[[nodiscard]] nlohmann::json pivotJson(const PivotOutcome& outcome);
/// {max_divergence, joint, action, time, tolerance}
[[nodiscard]] nlohmann::json divergenceJson(const DivergenceWarning& warning);

}  // namespace tandem::behaviors::json_io
