// Direct grasping: a liftable handle posture at the object's current angle
// with a collision-free straight approach, see direct_grasp.hpp.
#include <tandem/planner/pregrasp/direct_grasp.hpp>
#include <tandem/planner/pregrasp/pivot_reach.hpp>

#include <set>

namespace tandem::planner {

namespace {

/// Whether the straight approach to the refined posture, else to the global
/// selection's pick, is collision-free with the checker set up for it (see
/// checkDirectGrasp); `why` says why the last one tried failed.
bool approachFree(const PandaIk& ik, const PivotSetup& setup, const PregraspResult& r, const Eigen::Vector3d& gravity,
                  ArmChecker& arm, double approach_distance, std::string& why) {
  for (const GraspingPosture* p : {&*r.refined, r.initial ? &*r.initial : nullptr}) {
    if (!p || p->payload_margin_kg < 0.0) continue;
    const twin::Pose X_base_tool = graspTarget(setup, p->object_angle, p->grasp_index, gravity);
    const PoseTrackResult a = approachToGrasp(ik, X_base_tool, approach_distance, p->q,
                                              [&](const Eigen::VectorXd& q) { return arm.valid(q); });
    if (a.solved()) return true;
    why = "the straight approach to the handle fails (" + a.reason + ")";
  }
  return false;
}

}  // namespace

DirectGraspResult checkDirectGrasp(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& options,
                                   CollisionChecker& checker, const std::string& object, const twin::Pose& X_W_object,
                                   const DirectGraspApproach& approach) {
  DirectGraspResult r;
  PregraspOptions direct = options;
  direct.angle_min = direct.angle_max = 0.0;
  r.posture = optimizePregraspPosture(ik, setup, direct, [&](const Eigen::VectorXd& q) { return checker.valid(q); });
  const PregraspResult& p = r.posture;
  if (!p.refined || p.refined->payload_margin_kg < 0.0) {
    r.failure = p.refined ? "payload margin below zero" : (p.reason.empty() ? "no handle posture" : p.reason);
    return r;
  }
  ArmChecker& arm = checker.arm();
  twin::World& world = checker.world();
  const twin::Pose saved = world.objectPose(object);
  const std::set<std::string> ignored = arm.ignored();
  const double margin = arm.margin();
  world.setObjectPose(object, X_W_object);
  arm.setIgnored({});
  arm.setMargin(approach.grasp_margin);
  std::string why;
  r.success = approachFree(ik, setup, p, options.gravity, arm, approach.approach_distance, why);
  if (!r.success) r.failure = why;
  arm.setIgnored(ignored);
  arm.setMargin(margin);
  world.setObjectPose(object, saved);
  return r;
}

}  // namespace tandem::planner
