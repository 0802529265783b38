#pragma once
// Private to the object module: the score and the near-duplicate test that
// the full-depth and the fingertip gripper grasps share, so both lists rank
// and thin out by one rule.
#include <tandem/planner/object/gripper_grasps.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tandem::planner::detail {

/// In [0, 1]: antipodal quality (in [0, 1]) against closeness of the TCP to
/// the centre of mass (com_distance, m), weighted by options.antipodal_weight.
[[nodiscard]] inline double graspScore(double quality, double com_distance, const GraspOptions& options) {
  return options.antipodal_weight * quality +
         (1.0 - options.antipodal_weight) / (1.0 + com_distance / options.com_distance_scale);
}

/// Whether `g` nearly repeats `k`: TCPs within options.dedup_distance (m),
/// closing axes within options.dedup_angle (rad, sign-free: the hand is
/// symmetric) and approaches within it too (the approach has a sign).
[[nodiscard]] inline bool nearDuplicate(const GripperGrasp& k, const GripperGrasp& g, const GraspOptions& options) {
  const double cos_dedup = std::cos(options.dedup_angle);
  return (k.X_object_tool.translation() - g.X_object_tool.translation()).norm() < options.dedup_distance &&
         std::abs(k.X_object_tool.linear().col(1).dot(g.X_object_tool.linear().col(1))) > cos_dedup &&
         k.X_object_tool.linear().col(2).dot(g.X_object_tool.linear().col(2)) > cos_dedup;
}

/// `candidates` best score first (stable), without the near-duplicates of a
/// better one or of any grasp in `already_kept`, at most options.max_grasps.
[[nodiscard]] inline std::vector<GripperGrasp> bestDistinct(std::vector<GripperGrasp> candidates,
                                                            const std::vector<GripperGrasp>& already_kept,
                                                            const GraspOptions& options) {
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const GripperGrasp& l, const GripperGrasp& r) { return l.score > r.score; });
  std::vector<GripperGrasp> kept;
  auto repeats = [&](const GripperGrasp& g) {
    auto near = [&](const GripperGrasp& k) { return nearDuplicate(k, g, options); };
    return std::any_of(kept.begin(), kept.end(), near) || std::any_of(already_kept.begin(), already_kept.end(), near);
  };
  for (const auto& g : candidates) {
    if (static_cast<int>(kept.size()) >= options.max_grasps) break;
    if (!repeats(g)) kept.push_back(g);
  }
  return kept;
}

}  // namespace tandem::planner::detail
