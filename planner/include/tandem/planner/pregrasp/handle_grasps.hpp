#pragma once
// Which of an object's gripper grasps (ObjectKnowledge::grasps) hold its
// handle, for pre-grasp rotation (Chang & Pollard, §III: objects with a single
// asymmetric handle, such as mugs, pitchers, kettles and pans).
//
// The handle is found from the mesh and the object's symbolic vectors, with no
// extra annotation: it is the part that sticks out on the object's back, the
// side opposite its front V_F (a kettle's spout is its front, the handle is
// behind; scenarios/assets/objects/kettle.obj). A grasp is on the handle when
// its TCP, measured horizontally (perpendicular to V_T) from the vertical
// axis through the centre of mass, lies towards −V_F by at least
// min_back_fraction of the mesh's own extent that way. A grasp is kept only
// when the whole hand (palm and both fingers, gripperBoxes, opened to the
// grasp width plus the clearance) stays above the support plane, the
// object's lowest point along V_T; since the object only turns about the
// vertical, this holds at every rotation angle.
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/twin/scene.hpp>

#include <cstddef>
#include <vector>

namespace tandem::planner {

struct HandleGraspOptions {
  /// In (0, 1]: how far out on the back side the TCP must lie, as a fraction
  /// of the mesh's horizontal extent towards −V_F from the COM's vertical.
  double min_back_fraction{0.8};
  /// m: every hand corner stays at least this far above the support plane.
  double support_clearance{0.005};
  /// m: the fingers are checked opened this much wider than the grasp width
  /// (capped at GripperGeometry::max_opening), as GraspOptions::clearance.
  double opening_clearance{0.005};
};

/// Indices into `grasps` of the handle grasps of `object`, in the given order
/// (best first when `grasps` is). Empty when the object has no handle on
/// its back or no grasp reaches it. Throws std::invalid_argument when the
/// object has no mesh, when V_F is parallel to V_T, or on options out of range.
[[nodiscard]] std::vector<std::size_t> handleGraspIndices(const twin::ObjectSpec& object,
                                                          const std::vector<GripperGrasp>& grasps,
                                                          const GripperGeometry& gripper,
                                                          const HandleGraspOptions& options = {});

/// Whether the whole hand of `grasp` (palm and both fingers, gripperBoxes,
/// opened to its width plus options.opening_clearance, capped at the
/// gripper's max_opening) stays options.support_clearance above the support
/// plane, the object's lowest point along V_T. Turning about the vertical
/// keeps it so at every angle. Throws std::invalid_argument when the object
/// has no mesh.
[[nodiscard]] bool handClearsSupport(const twin::ObjectSpec& object, const GripperGrasp& grasp,
                                     const GripperGeometry& gripper, const HandleGraspOptions& options = {});

}  // namespace tandem::planner
