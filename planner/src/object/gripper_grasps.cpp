// Parallel-jaw grasp synthesis: sampled antipodal pairs, rolls about the
// grasp axis, a three-box hand model checked against the mesh through a
// bounding-volume hierarchy.
#include <tandem/planner/object/gripper_grasps.hpp>

#include "grasp_ranking.hpp"
#include "mesh_queries.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace tandem::planner {

namespace {

using detail::TriangleBvh;

void checkArguments(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com, const GripperGeometry& g,
                    const GraspOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("computeGripperGrasps: " + what); };
  if (!com.allFinite()) fail("the centre of mass is not finite");
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= mesh.vertices.size())
        fail("a triangle indexes a missing vertex");
    }
  }
  if (!(g.max_opening > 0.0) || g.min_opening < 0.0 || g.min_opening > g.max_opening) {
    fail("gripper openings must satisfy 0 <= min_opening <= max_opening, max_opening > 0");
  }
  if (!(g.finger_length > 0.0) || !(g.finger_width > 0.0) || !(g.finger_thickness > 0.0) ||
      !(g.palm_size.minCoeff() > 0.0) || !(g.pad_length > 0.0)) {
    fail("finger, pad and palm sizes must be positive");
  }
  if (!(o.friction > 0.0)) fail("friction must be positive");
  if (o.surface_samples < 0 || o.approaches_per_axis < 1 || o.max_grasps < 0) {
    fail("surface_samples and max_grasps must be >= 0, approaches_per_axis >= 1");
  }
  if (o.clearance < 0.0 || !(o.com_distance_scale > 0.0) || o.antipodal_weight < 0.0 || o.antipodal_weight > 1.0) {
    fail("clearance must be >= 0, com_distance_scale > 0, antipodal_weight in [0, 1]");
  }
  if (!(o.fingertip_clearance >= 0.0) || !(o.fingertip_min_depth >= 0.0) || !(o.depth_step > 0.0)) {
    fail("fingertip_clearance and fingertip_min_depth must be >= 0, depth_step > 0");
  }
}

}  // namespace

namespace {

// gripperBoxes without the allocation, for the per-roll loop:
// [palm, finger at +y_T, finger at −y_T].
std::array<OrientedBox, 3> handBoxes(const GripperGeometry& g, const twin::Pose& X_object_tool, double opening) {
  const double z_back = g.tcp_to_tip - g.finger_length;  // z_T of the fingers' base = the palm's front
  std::array<OrientedBox, 3> boxes;
  auto place = [&](OrientedBox& b, const Eigen::Vector3d& centre_T, const Eigen::Vector3d& size) {
    b.X_object_box = X_object_tool * Eigen::Translation3d(centre_T);
    b.half_size = 0.5 * size;
  };
  place(boxes[0], {0.0, 0.0, z_back - 0.5 * g.palm_size.z()}, g.palm_size);
  const Eigen::Vector3d finger(g.finger_width, g.finger_thickness, g.finger_length);
  const double y = 0.5 * opening + 0.5 * g.finger_thickness;
  const double z = g.tcp_to_tip - 0.5 * g.finger_length;
  place(boxes[1], {0.0, y, z}, finger);
  place(boxes[2], {0.0, -y, z}, finger);
  return boxes;
}

}  // namespace

std::vector<OrientedBox> gripperBoxes(const GripperGeometry& g, const twin::Pose& X_object_tool, double opening) {
  const auto boxes = handBoxes(g, X_object_tool, opening);
  return {boxes.begin(), boxes.end()};
}

bool boxTriangleOverlap(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c) {
  // Work in the box frame, where the box is [-h, h].
  const twin::Pose X_box_object = box.X_object_box.inverse(Eigen::Isometry);
  return detail::boxTriangleOverlapInBoxFrame(box.half_size, X_box_object * a, X_box_object * b, X_box_object * c);
}

std::vector<GripperGrasp> computeGripperGrasps(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                                               const GripperGeometry& gripper, const GraspOptions& options) {
  checkArguments(mesh, com, gripper, options);
  if (mesh.empty() || options.surface_samples == 0 || options.max_grasps == 0) return {};
  const TriangleBvh bvh(mesh);
  const double max_width = gripper.max_opening - options.clearance;

  std::vector<GripperGrasp> candidates;
  for (const auto& contact :
       detail::sampleAntipodalContacts(bvh, mesh, options.surface_samples, options.friction, options.seed)) {
    if (contact.width < gripper.min_opening || contact.width > max_width) continue;
    const double com_distance = (contact.centre - com).norm();
    const double score = detail::graspScore(contact.quality, com_distance, options);
    for (int k = 0; k < options.approaches_per_axis; ++k) {
      const twin::Pose X = detail::rolledFrame(contact, k, options.approaches_per_axis);
      // Fingers first: they reach around the object and collide far more
      // often than the palm, so the test usually stops after one query.
      const auto boxes = handBoxes(gripper, X, contact.width + options.clearance);
      if (bvh.overlaps(boxes[1]) || bvh.overlaps(boxes[2]) || bvh.overlaps(boxes[0])) continue;
      candidates.push_back({X, contact.width, score, com_distance, contact.quality});
    }
  }

  std::vector<GripperGrasp> kept = detail::bestDistinct(std::move(candidates), {}, options);
  for (auto& g : kept) {
    const double opening = g.width + options.clearance;
    g.depth = detail::padContact(bvh, gripper, g.X_object_tool, opening, options.friction, options.depth_step).depth;
  }
  return kept;
}

}  // namespace tandem::planner
