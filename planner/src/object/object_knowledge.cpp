#include <tandem/planner/object/object_knowledge.hpp>

#include <chrono>
#include <stdexcept>

namespace tandem::planner {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

ObjectKnowledge computeObjectKnowledge(const twin::ObjectSpec& object, const KnowledgeParams& params,
                                       KnowledgeTimings* timings) {
  if (!object.mesh) throw std::invalid_argument("computeObjectKnowledge: object '" + object.name + "' has no mesh");
  KnowledgeTimings local;
  KnowledgeTimings& t = timings ? *timings : local;
  ObjectKnowledge k;
  auto t0 = std::chrono::steady_clock::now();
  k.grasps = computeGripperGrasps(*object.mesh, object.com, params.gripper, params.grasps);
  t.gripper_grasps_ms = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  k.placements = computeStablePlacements(*object.mesh, object.com, params.placements);
  t.placements_ms = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  k.fingertip_grasps =
      computeFingertipGrasps(*object.mesh, object.com, k.grasps, k.placements, params.gripper, params.grasps);
  t.gripper_grasps_ms += msSince(t0);
  t0 = std::chrono::steady_clock::now();
  k.hand_grasps = computeHumanHandGrasps(*object.mesh, object.com, params.hand, params.hand_grasps);
  t.hand_grasps_ms = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  k.simultaneous = computeSimultaneousGrasps(k.grasps, params.gripper, k.hand_grasps, params.hand, params.simultaneous);
  t.simultaneous_ms = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  k.space_orientations = sampleSpaceOrientations(params.space_orientation_resolution);
  t.space_orientations_ms = msSince(t0);
  return k;
}

ObjectKnowledge computeObjectKnowledge(const twin::ObjectSpec& object, const GripperGeometry& gripper,
                                       const GraspOptions& grasp_options,
                                       const StablePlacementOptions& placement_options) {
  KnowledgeParams params;
  params.gripper = gripper;
  params.grasps = grasp_options;
  params.placements = placement_options;
  return computeObjectKnowledge(object, params);
}

}  // namespace tandem::planner
