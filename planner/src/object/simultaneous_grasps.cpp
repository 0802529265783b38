// Simultaneous compatible grasps: every gripper grasp against every hand
// grasp, the two envelopes separated by the separating-axis theorem.
#include <tandem/planner/object/simultaneous_grasps.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tandem::planner {

namespace {

// Cross products of nearly parallel edges are dropped as axes below this
// squared norm: they separate nothing the face axes do not.
constexpr double kMinAxisNorm2 = 1e-12;

}  // namespace

double boxSeparation(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Matrix3d Ra = a.X_object_box.linear();
  const Eigen::Matrix3d Rb = b.X_object_box.linear();
  const Eigen::Vector3d d = b.X_object_box.translation() - a.X_object_box.translation();
  double best = -std::numeric_limits<double>::infinity();
  auto gap = [&](const Eigen::Vector3d& axis) {  // axis is a unit vector
    const double ra = a.half_size.dot((Ra.transpose() * axis).cwiseAbs());
    const double rb = b.half_size.dot((Rb.transpose() * axis).cwiseAbs());
    best = std::max(best, std::abs(d.dot(axis)) - ra - rb);
  };
  for (int i = 0; i < 3; ++i) {
    gap(Ra.col(i));
    gap(Rb.col(i));
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d axis = Ra.col(i).cross(Rb.col(j));
      const double n2 = axis.squaredNorm();
      if (n2 > kMinAxisNorm2) gap(axis / std::sqrt(n2));
    }
  }
  return best;
}

std::vector<SimultaneousPair> computeSimultaneousGrasps(const std::vector<GripperGrasp>& gripper_grasps,
                                                        const GripperGeometry& gripper,
                                                        const std::vector<HandGrasp>& hand_grasps,
                                                        const HumanHandGeometry& hand,
                                                        const SimultaneousOptions& options) {
  if (options.min_clearance < 0.0 || options.gripper_clearance < 0.0 || options.hand_clearance < 0.0 ||
      !(options.room_scale > 0.0)) {
    throw std::invalid_argument("computeSimultaneousGrasps: clearances must be >= 0 and room_scale > 0");
  }
  if (options.max_pairs == 0) return {};
  // Envelopes once per grasp, not once per pair.
  std::vector<std::vector<OrientedBox>> g_boxes;
  g_boxes.reserve(gripper_grasps.size());
  for (const auto& g : gripper_grasps) {
    // computeGripperGrasps keeps width + clearance <= max_opening; the clamp
    // only matters for grasps made with a larger clearance.
    const double opening = std::min(g.width + options.gripper_clearance, gripper.max_opening);
    g_boxes.push_back(gripperBoxes(gripper, g.X_object_tool, opening));
  }
  std::vector<std::vector<OrientedBox>> h_boxes;
  h_boxes.reserve(hand_grasps.size());
  for (const auto& h : hand_grasps) h_boxes.push_back(handBoxes(hand, h, options.hand_clearance));

  std::vector<SimultaneousPair> pairs;
  for (std::size_t gi = 0; gi < gripper_grasps.size(); ++gi) {
    for (std::size_t hi = 0; hi < hand_grasps.size(); ++hi) {
      double clearance = std::numeric_limits<double>::infinity();
      for (const auto& gb : g_boxes[gi]) {
        for (const auto& hb : h_boxes[hi]) {
          clearance = std::min(clearance, boxSeparation(gb, hb));
          if (clearance < options.min_clearance) break;
        }
        if (clearance < options.min_clearance) break;
      }
      if (clearance < options.min_clearance) continue;
      const double room = clearance / (clearance + options.room_scale);
      pairs.push_back({gi, hi, clearance, gripper_grasps[gi].score * hand_grasps[hi].score * room});
    }
  }
  // Stable: equal scores keep (gripper, hand) order, so the result is deterministic.
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const SimultaneousPair& l, const SimultaneousPair& r) { return l.score > r.score; });
  if (pairs.size() > options.max_pairs) pairs.resize(options.max_pairs);
  return pairs;
}

}  // namespace tandem::planner
