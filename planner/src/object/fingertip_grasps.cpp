// Fingertip grasps: full-depth grasps backed off along their approach so the
// hand clears the plane of a resting facet, kept where the pads still close
// on the object.
#include <tandem/planner/object/fingertip_grasps.hpp>

#include "grasp_ranking.hpp"
#include "mesh_queries.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tandem::planner {

namespace {

/// m: rounding allowed when re-checking the clearance computed by construction.
constexpr double kPlaneTolerance = 1e-9;

/// The facet plane's offset along its outward normal n (object frame, m):
/// the object's farthest point along n, where the support touches it.
double facetOffset(const twin::TriangleMesh& mesh, const Eigen::Vector3d& n) {
  double d = -std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices) d = std::max(d, n.dot(v));
  return d;
}

/// m: the deepest point of the hand boxes along n (object frame).
double handDepthAlong(const GripperGeometry& gripper, const twin::Pose& X_object_tool, double opening,
                      const Eigen::Vector3d& n) {
  double deepest = -std::numeric_limits<double>::infinity();
  for (const OrientedBox& b : gripperBoxes(gripper, X_object_tool, opening)) {
    // A box's farthest corner along n: the centre plus |n · axis_i| h_i.
    const Eigen::Vector3d n_box = b.X_object_box.linear().transpose() * n;
    deepest = std::max(deepest, n.dot(b.X_object_box.translation()) + n_box.cwiseAbs().dot(b.half_size));
  }
  return deepest;
}

bool handHits(const detail::TriangleBvh& bvh, const GripperGeometry& gripper, const twin::Pose& X, double opening) {
  for (const OrientedBox& b : gripperBoxes(gripper, X, opening)) {
    if (bvh.overlaps(b)) return true;
  }
  return false;
}

}  // namespace

double handHeightAboveFacet(const twin::TriangleMesh& mesh, const StablePlacement& placement,
                            const GripperGeometry& gripper, const twin::Pose& X_object_tool, double opening) {
  const Eigen::Vector3d& n = placement.contact_normal;
  return facetOffset(mesh, n) - handDepthAlong(gripper, X_object_tool, opening, n);
}

std::vector<GripperGrasp> computeFingertipGrasps(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                                                 const std::vector<GripperGrasp>& grasps,
                                                 const std::vector<StablePlacement>& placements,
                                                 const GripperGeometry& gripper, const GraspOptions& options) {
  if (!(options.fingertip_clearance >= 0.0) || !(options.fingertip_min_depth >= 0.0) || !(options.depth_step > 0.0) ||
      !(options.friction > 0.0) || options.clearance < 0.0) {
    throw std::invalid_argument(
        "computeFingertipGrasps: fingertip_clearance, fingertip_min_depth and clearance must be >= 0, depth_step and "
        "friction > 0");
  }
  if (mesh.empty() || grasps.empty() || placements.empty() || options.max_grasps <= 0) return {};
  const detail::TriangleBvh bvh(mesh);
  const double max_width = gripper.max_opening - options.clearance;

  std::vector<GripperGrasp> candidates;
  for (const StablePlacement& p : placements) {
    const Eigen::Vector3d& n = p.contact_normal;
    const double plane = facetOffset(mesh, n);
    for (const GripperGrasp& g : grasps) {
      // Backing off by s along −z_T raises every point of the hand by
      // s (z_T · n) off the facet's plane: only an approach into the facet helps.
      const double into = g.X_object_tool.linear().col(2).dot(n);
      if (!(into > 0.0)) continue;
      const double opening = g.width + options.clearance;
      const double below = handDepthAlong(gripper, g.X_object_tool, opening, n) - (plane - options.fingertip_clearance);
      if (!(below > 0.0)) continue;  // the full-depth grasp already clears this support
      const twin::Pose X = g.X_object_tool * Eigen::Translation3d(0.0, 0.0, -below / into);
      // The pads close from the opening the full-depth grasp was checked at.
      const detail::PadContact pads =
          detail::padContact(bvh, gripper, X, opening, options.friction, options.depth_step);
      if (!pads.on_object || !pads.antipodal || pads.depth < options.fingertip_min_depth) continue;
      if (pads.width < gripper.min_opening || pads.width > max_width) continue;
      // Opened to the new width, a finger may sit lower along n than it did at the old one.
      const double new_opening = pads.width + options.clearance;
      if (plane - handDepthAlong(gripper, X, new_opening, n) < options.fingertip_clearance - kPlaneTolerance) continue;
      if (handHits(bvh, gripper, X, new_opening)) continue;
      GripperGrasp f;
      f.X_object_tool = X;
      f.width = pads.width;
      f.com_distance = (X.translation() - com).norm();
      f.antipodal_quality = pads.quality;
      f.score = detail::graspScore(pads.quality, f.com_distance, options);
      f.depth = pads.depth;
      f.fingertip = true;
      f.support_normal = n;
      candidates.push_back(f);
    }
  }
  return detail::bestDistinct(std::move(candidates), grasps, options);
}

}  // namespace tandem::planner
