#include <tandem/planner/pregrasp/handle_grasps.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace tandem::planner {

namespace {

bool handAbove(const GripperGeometry& gripper, const GripperGrasp& g, const HandleGraspOptions& options,
               const Eigen::Vector3d& up, double floor) {
  const double opening = std::min(g.width + options.opening_clearance, gripper.max_opening);
  for (const OrientedBox& box : gripperBoxes(gripper, g.X_object_tool, opening)) {
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d c((corner & 1) ? box.half_size.x() : -box.half_size.x(),
                              (corner & 2) ? box.half_size.y() : -box.half_size.y(),
                              (corner & 4) ? box.half_size.z() : -box.half_size.z());
      if ((box.X_object_box * c).dot(up) < floor + options.support_clearance) return false;
    }
  }
  return true;
}

}  // namespace

bool handClearsSupport(const twin::ObjectSpec& object, const GripperGrasp& grasp, const GripperGeometry& gripper,
                       const HandleGraspOptions& options) {
  if (!object.mesh || object.mesh->empty()) {
    throw std::invalid_argument("handClearsSupport: object '" + object.name + "' has no mesh");
  }
  const Eigen::Vector3d up = object.top.normalized();
  double floor = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : object.mesh->vertices) floor = std::min(floor, v.dot(up));
  return handAbove(gripper, grasp, options, up, floor);
}

std::vector<std::size_t> handleGraspIndices(const twin::ObjectSpec& object, const std::vector<GripperGrasp>& grasps,
                                            const GripperGeometry& gripper, const HandleGraspOptions& options) {
  if (!object.mesh || object.mesh->empty()) {
    throw std::invalid_argument("handleGraspIndices: object '" + object.name + "' has no mesh");
  }
  if (!(options.min_back_fraction > 0.0 && options.min_back_fraction <= 1.0)) {
    throw std::invalid_argument("handleGraspIndices: min_back_fraction must be in (0, 1], got " +
                                std::to_string(options.min_back_fraction));
  }
  if (!(options.support_clearance >= 0.0) || !(options.opening_clearance >= 0.0)) {
    throw std::invalid_argument("handleGraspIndices: clearances must be >= 0 m");
  }
  const Eigen::Vector3d up = object.top.normalized();
  Eigen::Vector3d back = -(object.front - object.front.dot(up) * up);
  if (!(back.norm() > 1e-9)) {
    throw std::invalid_argument("handleGraspIndices: object '" + object.name +
                                "' has its front parallel to its top; the handle side is undefined");
  }
  back.normalize();
  // Horizontal offsets towards the back, from the COM's vertical, and the
  // support plane (the lowest point along up).
  double back_extent = -std::numeric_limits<double>::infinity();
  double floor = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : object.mesh->vertices) {
    back_extent = std::max(back_extent, (v - object.com).dot(back));
    floor = std::min(floor, v.dot(up));
  }
  std::vector<std::size_t> out;
  if (!(back_extent > 0.0)) return out;
  const double min_offset = options.min_back_fraction * back_extent;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const GripperGrasp& g = grasps[i];
    if ((g.X_object_tool.translation() - object.com).dot(back) < min_offset) continue;
    const bool above = handAbove(gripper, g, options, up, floor);
    if (above) out.push_back(i);
  }
  return out;
}

}  // namespace tandem::planner
