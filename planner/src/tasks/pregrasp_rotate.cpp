// pregrasp_rotate (Chang & Pollard, ../shared/papers/chang-pollard-pregrasp-
// posture-optimization.txt): the grasping posture (object angle, redundancy,
// handle grasp) from the optimizer's global selection and local refinement,
// then the motion (pregrasp_rotate_motion.hpp): reach the handle at the
// object's current angle, pivot the object on its support about the vertical
// through its centre of mass to the chosen angle, check the lift-off there,
// set it down, let go and withdraw. When no handle grasp can start the pivot
// where the object stands, a turning grasp turns it first
// (pregrasp_turning.hpp).
#include "elapsed.hpp"
#include "pregrasp_rotate_motion.hpp"
#include "pregrasp_turning.hpp"

#include <tandem/planner/pregrasp/pivot_path.hpp>
#include <tandem/planner/pregrasp/pivot_reach.hpp>
#include <tandem/planner/pregrasp/pregrasp_posture.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace tandem::planner::detail {

namespace {

std::string describe(const StageReport& s) {
  std::ostringstream out;
  out << "stage '" << s.name << "' kept " << s.out << " of " << s.in;
  if (!s.rejections.empty()) {
    out << " (";
    bool first = true;
    for (const auto& [why, n] : s.rejections) {
      out << (first ? "" : "; ") << why << ": " << n;
      first = false;
    }
    out << ")";
  }
  return out.str();
}

/// The frames of the pivot: the object where it stands on `top`, its pivot
/// the vertical through its centre of mass, on the support.
PivotFrames pivotFrames(PregraspContext& ctx, const twin::SupportTop& top) {
  ArmChecker& chk = ctx.motion.checker;
  PivotFrames f;
  f.X_W_object0 = chk.world().objectPose(ctx.object.name);
  const Eigen::Vector3d com_W = f.X_W_object0 * ctx.object.com;
  f.pivot_W = Eigen::Vector3d(com_W.x(), com_W.y(), top.z);
  f.X_W_base = chk.baseInWorld();
  f.X_base_W = f.X_W_base.inverse();
  f.X_base_object0 = f.X_base_W * f.X_W_object0;
  f.pivot_base = f.X_base_W * f.pivot_W;
  f.support = top.body;
  return f;
}

/// The object's gripper grasps on its handle (see PregraspRotateParams).
struct HandleGrasps {
  std::vector<twin::Pose> X_object_tool;
  std::vector<const GripperGrasp*> grasps;
};

HandleGrasps handleGrasps(const PregraspContext& ctx, StageReport& stage) {
  const PregraspRotateParams& P = ctx.request.pregrasp_rotate;
  const Eigen::Vector2d com = ctx.object.com.head<2>();
  Eigen::Vector2d away = -ctx.object.front.head<2>();
  const bool sided = away.norm() > 1e-6;  // a front along the vertical names no side
  if (sided) away.normalize();
  HandleGrasps h;
  for (const auto& g : ctx.knowledge.grasps) {
    ++stage.in;
    const Eigen::Vector2d r = g.X_object_tool.translation().head<2>() - com;
    if (r.norm() < P.handle_min_radius) {
      stage.reject("nearer the pivot axis than handle_min_radius");
      continue;
    }
    if (sided && std::acos(std::clamp(r.normalized().dot(away), -1.0, 1.0)) > P.handle_half_angle) {
      stage.reject("not on the side opposite the front");
      continue;
    }
    h.X_object_tool.push_back(g.X_object_tool);
    h.grasps.push_back(&g);
  }
  stage.out = h.grasps.size();
  return h;
}

/// The optimizer's options from the task's parameters.
PregraspOptions postureOptions(const PregraspRotateParams& P) {
  PregraspOptions po;
  po.angle_step = P.angle_step;
  po.angle_min = P.angle_min;
  po.angle_max = P.angle_max;
  if (P.cost_joint > 0) {
    po.cost.kind = PostureCostKind::joint_torque;
    po.cost.joint = P.cost_joint - 1;
  }
  return po;
}

/// Postures are admissible when the arm clears everything but the object,
/// which turns with the angle (its own clearance is checked along the pivot).
PostureFilter admissibleArm(ArmChecker& chk) {
  return [&chk](const Eigen::VectorXd& q) { return chk.valid(q); };
}

/// The grasping postures: the global selection's best per object angle,
/// best first (Chang & Pollard's earlier method).
std::vector<GraspingPosture> selectPostures(PregraspContext& ctx, const PivotSetup& setup, const PregraspOptions& po,
                                            std::size_t handle_count, StageReport& stage) {
  ArmChecker& chk = ctx.motion.checker;
  twin::World& world = chk.world();
  const auto t0 = Clock::now();
  std::vector<GraspingPosture> candidates;
  {
    WorldGuard guard(world);
    chk.setGripperWidth(world.scene().robot.gripper.max_width);
    chk.setIgnored({twin::objectBody(ctx.object.name)});
    chk.setMargin(0.0);
    candidates = selectGraspingPostures(*ctx.ik, setup, po, admissibleArm(chk));
    chk.setIgnored({});
  }
  stage.in = handle_count;
  stage.out = candidates.size();
  stage.ms = msSince(t0);
  if (candidates.empty()) stage.reject("no handle grasp reachable and collision-free at any sampled angle");
  return candidates;
}

/// Only postures the arm can pivot into from the current angle: the
/// backward pivot of each (analytic IK only, no collision yet) must reach
/// angle 0 while holding its grasp. Cheap (one IK per degree); screened
/// best first until max_candidates pass, and the posture where the object
/// stands (tried last, without a pivot).
std::vector<GraspingPosture> pivotReachable(PregraspContext& ctx, const PivotSetup& setup,
                                            const std::vector<GraspingPosture>& selected, StageReport& stage) {
  const PregraspRotateParams& P = ctx.request.pregrasp_rotate;
  const auto t0 = Clock::now();
  std::vector<GraspingPosture> connected;
  for (const auto& c : selected) {
    if (connected.size() >= P.max_candidates && std::abs(c.object_angle) > 1e-9) continue;
    ++stage.in;
    const PivotPath back = pivotFromCurrentAngle(*ctx.ik, setup, c, P.pivot_step);
    if (!back.track.solved()) {
      stage.reject(std::string("no pivot from the current angle: ") + toString(back.track.status));
      continue;
    }
    connected.push_back(c);
  }
  stage.out = connected.size();
  stage.ms = msSince(t0);
  return connected;
}

/// Refines candidate postures (§IV-A) and plans their motion, best first;
/// the first that moves wins. Keeps the refinement's and the motion's stages
/// and the last motion failure.
class HandleMotionSearch {
 public:
  HandleMotionSearch(PregraspContext& ctx, const HandleGrasps& handles) : ctx_(ctx), handles_(handles) {}

  /// Refine `start` and plan its motion. `frames` and `setup` are those of
  /// the handle grasp: the object where it stands, or where a turning grasp
  /// left it; `from` is where the free path to the handle starts (null: the
  /// plan's start).
  void tryPosture(const PivotFrames& frames, const PivotSetup& setup, const PregraspOptions& o,
                  const GraspingPosture& start, const Eigen::VectorXd* from) {
    ArmChecker& chk = ctx_.motion.checker;
    twin::World& world = chk.world();
    const auto t = Clock::now();
    ++refinement.in;
    PregraspResult refined;
    {
      WorldGuard guard(world);
      world.setObjectPose(ctx_.object.name, frames.X_W_object0);
      chk.setGripperWidth(world.scene().robot.gripper.max_width);
      chk.setIgnored({twin::objectBody(ctx_.object.name)});
      chk.setMargin(0.0);
      refined = refinePregraspPosture(*ctx_.ik, setup, o, start, admissibleArm(chk));
      chk.setIgnored({});
    }
    refinement.ms += msSince(t);
    if (!refined.refined) {
      refinement.reject(refined.reason.empty() ? "refinement found no posture" : refined.reason);
      return;
    }
    ++refinement.out;
    const GraspingPosture& target = *refined.refined;
    WorldGuard guard(world);
    world.setObjectPose(ctx_.object.name, frames.X_W_object0);
    PivotMotionResult r = planPivotMotion(ctx_, frames, target, handles_.X_object_tool.at(target.grasp_index),
                                          handles_.grasps.at(target.grasp_index)->width, motion, from);
    if (r.motion) {
      found_ = std::move(r.motion);
      chosen_ = std::move(refined);
    } else {
      last_failure_ = std::move(r.failure);
    }
  }

  [[nodiscard]] bool found() const { return found_.has_value(); }
  [[nodiscard]] const PivotMotion& pivotMotion() const { return *found_; }
  [[nodiscard]] const PregraspResult& chosen() const { return chosen_; }
  /// The last posture's motion failure, if any posture got that far.
  [[nodiscard]] const std::optional<MotionFailure>& lastFailure() const { return last_failure_; }

  StageReport refinement{"posture_refinement"};
  MotionStages motion;

 private:
  PregraspContext& ctx_;
  const HandleGrasps& handles_;
  std::optional<PivotMotion> found_;
  PregraspResult chosen_;
  std::optional<MotionFailure> last_failure_;
};

/// The handle grasped where the object stands: the best max_candidates
/// pivotable postures, then the posture at the current angle (no pivot)
/// even when its margin ranks it below them. Returns why none moved (the
/// sentence after "unreachable handle: "), empty when one did.
std::string graspWhereItStands(PregraspContext& ctx, HandleMotionSearch& search, const PivotFrames& f,
                               const PivotSetup& setup, const PregraspOptions& po,
                               const std::vector<GraspingPosture>& candidates, const StageReport& reachable) {
  const std::size_t tries = std::min(candidates.size(), ctx.request.pregrasp_rotate.max_candidates);
  for (std::size_t k = 0; k < tries && !search.found(); ++k) search.tryPosture(f, setup, po, candidates[k], nullptr);
  for (std::size_t k = tries; k < candidates.size() && !search.found(); ++k) {
    if (std::abs(candidates[k].object_angle) < 1e-9) search.tryPosture(f, setup, po, candidates[k], nullptr);
  }
  if (search.found()) return {};
  if (candidates.empty()) return "no grasping posture can be pivoted into; " + describe(reachable);
  if (!search.lastFailure()) return describe(search.refinement);
  return search.lastFailure()->detail + " (best of " + std::to_string(tries) + " grasping postures tried)";
}

/// The turning route's outcome: the turns of the posture that moved after
/// them, or why none did.
struct TurningRoute {
  std::vector<TurnMotion> turns;
  double turned{0.0};  ///< rad, the angle the turns turned the object
  std::string why;     ///< the first failure; empty when nothing was tried
  TurningStages stages;
};

/// No handle grasp can start the pivot where the object stands: a turning
/// grasp turns it first to an angle θ* at which a handle posture of the
/// global selection is reachable and liftable (margin ≥ 0), best posture
/// first, the fewest degrees turned on a tie.
TurningRoute turnFirst(PregraspContext& ctx, HandleMotionSearch& search, const PivotFrames& f, const PivotSetup& setup,
                       const PregraspOptions& po, const HandleGrasps& handles,
                       const std::vector<GraspingPosture>& selected) {
  TurningRoute route;
  const std::vector<std::size_t> turning_ids = turningGrasps(ctx, handles.grasps, route.stages.grasps);
  std::vector<GraspingPosture> targets;
  for (const auto& c : selected) {
    if (c.payload_margin_kg >= 0.0 && std::abs(c.object_angle) > 1e-9) targets.push_back(c);
  }
  std::stable_sort(targets.begin(), targets.end(), [](const GraspingPosture& x, const GraspingPosture& y) {
    if (x.cost != y.cost) return x.cost < y.cost;
    return std::abs(x.object_angle) < std::abs(y.object_angle);
  });
  if (targets.empty()) route.why = "no liftable handle posture at any sampled angle to turn to";
  const std::size_t turn_tries = std::min(targets.size(), ctx.request.pregrasp_rotate.max_candidates);
  for (std::size_t k = 0; k < turn_tries && !search.found(); ++k) {
    const double theta = targets[k].object_angle;
    TurnsResult t = planTurns(ctx, f, turning_ids, theta, route.stages);
    if (!t.turns) {
      if (route.why.empty()) route.why = t.why;
      if (t.no_turning_grasp_reachable) break;  // no turning grasp can even be taken where the object stands
      continue;
    }
    // The handle grasp where the turns leave the object.
    PivotFrames f2 = f;
    f2.X_base_object0 = rotatedAboutPivot(f.X_base_object0, f.pivot_base, theta);
    f2.X_W_object0 = f.X_W_base * f2.X_base_object0;
    PivotSetup s2 = setup;
    s2.X_base_object = f2.X_base_object0;
    PregraspOptions o2 = po;
    o2.angle_min = po.angle_min - theta;
    o2.angle_max = po.angle_max - theta;
    GraspingPosture start = targets[k];
    start.object_angle = 0.0;
    const Eigen::VectorXd from = t.turns->back().retreat.back();
    search.tryPosture(f2, s2, o2, start, &from);
    if (search.found()) {
      route.turns = std::move(*t.turns);
      route.turned = theta;
    } else if (route.why.empty()) {
      route.why = "after turning " + degreesFixed(theta) +
                  " deg: " + (search.lastFailure() ? search.lastFailure()->sentence() : std::string());
    }
  }
  return route;
}

}  // namespace

PlanResult planPregraspRotate(PregraspContext& ctx) {
  PlanResult result;
  const auto t_start = Clock::now();
  auto fail = [&](const std::string& why, PlanStatus status = PlanStatus::infeasible) {
    result.status = status;
    result.reason = why;
    result.total_ms = msSince(t_start);
    return result;
  };
  if (!ctx.ik) return fail(ctx.ik_missing, PlanStatus::unavailable);

  // The object stands on a support; its pivot is the vertical through its COM.
  const std::optional<twin::SupportTop> top = ctx.motion.checker.world().restingOn(ctx.object.name);
  if (!top) {
    return fail("'" + ctx.object.name + "' does not rest on a support, so it cannot be pivoted",
                PlanStatus::precondition);
  }
  const PivotFrames f = pivotFrames(ctx, *top);

  StageReport hs{"handle_grasps"};
  auto t0 = Clock::now();
  const HandleGrasps handles = handleGrasps(ctx, hs);
  hs.ms = msSince(t0);
  result.stages.push_back(hs);
  if (handles.grasps.empty()) return fail("unreachable handle: no handle grasp; " + describe(hs));

  PivotSetup setup;
  setup.X_base_object = f.X_base_object0;
  setup.pivot_base = f.pivot_base;
  setup.handle_grasps = handles.X_object_tool;
  setup.object_mass = ctx.object.mass;
  setup.com_object = ctx.object.com;
  const PregraspOptions po = postureOptions(ctx.request.pregrasp_rotate);
  StageReport gs{"posture_selection"};
  const std::vector<GraspingPosture> selected = selectPostures(ctx, setup, po, handles.grasps.size(), gs);
  result.stages.push_back(gs);
  if (selected.empty()) return fail("unreachable handle: " + describe(gs));

  StageReport cs{"pivot_reachable"};
  const std::vector<GraspingPosture> candidates = pivotReachable(ctx, setup, selected, cs);
  result.stages.push_back(cs);

  HandleMotionSearch search(ctx, handles);
  const std::string direct_why = graspWhereItStands(ctx, search, f, setup, po, candidates, cs);
  TurningRoute turning;
  if (!search.found()) turning = turnFirst(ctx, search, f, setup, po, handles, selected);
  TurningStages& ts = turning.stages;
  for (StageReport* s : {&ts.grasps, &ts.reach, &ts.pivot, &ts.retreat, &ts.path}) {
    if (s->in > 0) result.stages.push_back(*s);
  }
  MotionStages& st = search.motion;
  for (StageReport* s :
       {&search.refinement, &st.pivot, &st.reach, &st.approach_path, &st.lift, &st.retreat, &st.home}) {
    if (s->in > 0) result.stages.push_back(*s);
  }
  if (!search.found()) {
    return fail("unreachable handle: " + direct_why +
                "; turning grasp: " + (turning.why.empty() ? std::string("none tried") : turning.why));
  }

  const std::size_t grasp_index = search.chosen().refined->grasp_index;
  PregraspPlanParts parts;
  parts.frames = &f;
  parts.X_object_tool = handles.X_object_tool.at(grasp_index);
  parts.grasp_width = handles.grasps.at(grasp_index)->width;
  parts.chosen = &search.chosen();
  parts.motion = &search.pivotMotion();
  parts.turns = &turning.turns;
  parts.turned = turning.turned;
  result.plan = pregraspPlan(ctx, parts);
  result.status = PlanStatus::success;
  result.total_ms = msSince(t_start);
  return result;
}

}  // namespace tandem::planner::detail
