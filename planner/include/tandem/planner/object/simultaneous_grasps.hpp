#pragma once
// Simultaneous compatible grasps (Pandey et al. 2012, §III-D, Fig. 3(c)):
// pairs ⟨robot gripper grasp, human hand grasp⟩ on the same object where both
// hands fit at once without touching, so the robot can hand the object over
// (give) while still holding it.
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/planner/object/human_hand_grasps.hpp>

#include <cstddef>
#include <vector>

namespace tandem::planner {

struct SimultaneousOptions {
  /// m: the two hands' envelopes are at least this far apart.
  double min_clearance{0.01};
  std::size_t max_pairs{500};  ///< the best this many pairs are kept
  /// m: the gripper is checked opened to its grasp width plus this (clamped
  /// to max_opening), as computeGripperGrasps checks it (GraspOptions::clearance).
  double gripper_clearance{0.005};
  /// m: the hand is checked opened to aperture plus this (HandGraspOptions::clearance).
  double hand_clearance{0.004};
  /// m: the score's room factor is clearance / (clearance + room_scale),
  /// preferring pairs that leave the person's hand room.
  double room_scale{0.02};
};

struct SimultaneousPair {
  std::size_t gripper{0};  ///< index into the gripper grasps
  std::size_t hand{0};     ///< index into the hand grasps
  /// m: a lower bound on the distance between the gripper's boxes and the
  /// hand's boxes (the largest separating-axis gap, minimised over box pairs).
  double clearance{0.0};
  double score{0.0};  ///< gripper score × hand score × room factor, in [0, 1]
};

/// A lower bound (m) on the distance between two oriented boxes: the largest
/// gap between their projections over the 15 separating-axis candidates.
/// ≤ 0 exactly when the boxes overlap (touching counts as overlap).
[[nodiscard]] double boxSeparation(const OrientedBox& a, const OrientedBox& b);

/// Every ⟨gripper grasp, hand grasp⟩ pair whose envelopes (all in the object
/// frame) are at least options.min_clearance apart, sorted by score
/// descending (ties by gripper, then hand index), at most max_pairs. Throws
/// std::invalid_argument on a negative clearance, scale or margins.
[[nodiscard]] std::vector<SimultaneousPair> computeSimultaneousGrasps(const std::vector<GripperGrasp>& gripper_grasps,
                                                                      const GripperGeometry& gripper,
                                                                      const std::vector<HandGrasp>& hand_grasps,
                                                                      const HumanHandGeometry& hand,
                                                                      const SimultaneousOptions& options = {});

}  // namespace tandem::planner
