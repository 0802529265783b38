#pragma once
// Fingertip grasps: parallel-jaw grasps of an object lower than the fingers
// are long (a flat box, a slab, a toy lying down). A full-depth grasp puts
// the TCP at its contacts, so on a low object the fingers reach through the
// support it stands on. A fingertip grasp is the same grasp with the TCP
// backed off along the approach until the hand's lowest point is a clearance
// above the plane of one resting facet: the pads then hold the object only
// partly, near the fingertips.
//
// The grasps are generated in the object frame, where no support is known,
// so each variant is made for one stable placement (the facet the object
// would rest on) and records that facet's normal. The planner ranks all of
// them after the full-depth grasps, and its pick and placement checks (with
// the robot's own collision geometry against the world) decide which fits
// the support the object actually stands on.
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/planner/object/stable_placements.hpp>
#include <tandem/twin/mesh.hpp>

#include <vector>

namespace tandem::planner {

/// The fingertip grasps of `mesh` (object frame, m) with centre of mass
/// `com` (object frame, m), from its full-depth `grasps`
/// (computeGripperGrasps with the same gripper and options) and its stable
/// `placements` (computeStablePlacements), best score first, at most
/// options.max_grasps. For each grasp and placement whose facet the grasp
/// approaches (the approach has a component into the facet's outward normal)
/// and whose hand, at full depth, reaches below the facet's plane plus
/// options.fingertip_clearance: the TCP is moved back along the approach
/// until the hand's lowest point (palm and finger boxes, opened to the grasp
/// width plus options.clearance) is exactly options.fingertip_clearance above
/// that plane. The variant is kept when the hand misses the object there,
/// the pads still close on it from both sides within the friction cone
/// (antipodal), the closed width fits the gripper and at least
/// options.fingertip_min_depth (m) of pad lies alongside the object. Its
/// width and antipodal_quality are those of the pads' new touches (closing
/// from the full-depth grasp's opening), com_distance is from its new TCP,
/// and its score follows from both as for a full-depth grasp; fingertip =
/// true, support_normal = the facet's normal.
/// Variants that nearly repeat a full-depth grasp or a better variant
/// (options.dedup_distance, dedup_angle) are dropped. Deterministic.
/// Throws std::invalid_argument on bad options (as computeGripperGrasps).
[[nodiscard]] std::vector<GripperGrasp> computeFingertipGrasps(
    const twin::TriangleMesh& mesh, const Eigen::Vector3d& com, const std::vector<GripperGrasp>& grasps,
    const std::vector<StablePlacement>& placements, const GripperGeometry& gripper, const GraspOptions& options = {});

/// m: how far the lowest point of the hand at X_object_tool, opened to
/// `opening` (m), lies above the plane of `placement`'s facet, the object's
/// lowest point when it rests on that facet (negative: below it, through the
/// support). `mesh` gives the plane (its farthest vertex along the facet's
/// outward normal).
[[nodiscard]] double handHeightAboveFacet(const twin::TriangleMesh& mesh, const StablePlacement& placement,
                                          const GripperGeometry& gripper, const twin::Pose& X_object_tool,
                                          double opening);

}  // namespace tandem::planner
