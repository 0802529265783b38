// The motion of one grasping posture of pregrasp_rotate and the plan's
// actions, see pregrasp_rotate_motion.hpp: each IK point of the pivot exact,
// its branch continuous; the lift-off checked at the posture.
#include "pregrasp_rotate_motion.hpp"
#include "elapsed.hpp"

#include <tandem/planner/kinematics/dynamics.hpp>
#include <tandem/planner/pregrasp/pivot_path.hpp>
#include <tandem/planner/pregrasp/pivot_reach.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>

namespace tandem::planner::detail {

namespace {

/// One part of a posture's motion: its waypoints, or why it failed.
struct MotionPart {
  std::vector<Eigen::VectorXd> waypoints;
  std::optional<MotionFailure> failure;
};

MotionPart failed(bool unreachable_handle, std::string detail) {
  MotionPart p;
  p.failure = MotionFailure{unreachable_handle, std::move(detail)};
  return p;
}

/// The pivot, planned backwards from the posture (the object at X_W_end) to
/// the current angle so that it ends exactly in it, the redundancy held at
/// the posture's. Waypoints angle 0 → the posture's angle.
MotionPart planPivot(PregraspContext& ctx, const PivotFrames& f, const GraspingPosture& target,
                     const twin::Pose& X_W_end, const twin::Pose& X_object_tool, double width, StageReport& stage) {
  const PregraspRotateParams& P = ctx.request.pregrasp_rotate;
  MotionContext& motion = ctx.motion;
  ArmChecker& chk = motion.checker;
  twin::World& world = chk.world();
  const auto t0 = Clock::now();
  ++stage.in;
  PivotPath pivot;
  {
    WorldGuard guard(world);
    holdAt(chk, ctx.object.name, X_W_end, target.q, width, f.support);
    PivotPathOptions o;
    o.angle_step = P.pivot_step;
    o.track.check_resolution = motion.path.max_check_step;
    // The optimizer's own branch-continuity bound (PregraspOptions::
    // max_joint_jump), and a fine q7 search where the schedule breaks: the
    // wrist turns fast where the handle swings past the arm's side.
    o.track.max_joint_step = PregraspOptions{}.max_joint_jump;
    o.track.sweep.step = 0.01;
    pivot = planPivotPath(*ctx.ik, f.X_base_object0, f.pivot_base, X_object_tool, target.object_angle, 0.0, target.q[6],
                          target.q[6], target.q, validity(chk), o);
    chk.setIgnored({});
  }
  stage.ms += msSince(t0);
  if (!pivot.track.solved()) {
    const double at = pivot.angles.empty() ? target.object_angle : pivot.angles.back();
    stage.reject(std::string("pivot path broken: ") + toString(pivot.track.status));
    return failed(false, "pivot path broken: " + pivot.track.reason + " (near " + degreesFixed(at) + " deg of a " +
                             degreesFixed(target.object_angle) + " deg pivot)");
  }
  ++stage.out;
  MotionPart out;
  out.waypoints = reversed(pivot.track.waypoints);
  return out;
}

/// Reach the handle at angle 0, grasped at q_grasp: the straight approach
/// along the tool's z (gripper open), then the free-space path to its start
/// from `approach_from` (else the plan's start). Waypoints start → grasp.
MotionPart reachHandle(PregraspContext& ctx, const PivotFrames& f, const twin::Pose& X_object_tool,
                       const Eigen::VectorXd& q_grasp, const Eigen::VectorXd* approach_from, MotionStages& st) {
  MotionContext& motion = ctx.motion;
  ArmChecker& chk = motion.checker;
  twin::World& world = chk.world();
  const auto t0 = Clock::now();
  ++st.reach.in;
  const twin::Pose X_base_tool0 = f.X_base_object0 * X_object_tool;
  PoseTrackResult approach;
  {
    WorldGuard guard(world);
    chk.setGripperWidth(world.scene().robot.gripper.max_width);
    chk.setIgnored({});
    chk.setMargin(motion.params.grasp_margin);
    approach = approachToGrasp(*ctx.ik, X_base_tool0, motion.params.approach_distance, q_grasp, validity(chk));
  }
  st.reach.ms += msSince(t0);
  if (!approach.solved()) {
    st.reach.reject(std::string("unreachable handle: approach ") + toString(approach.status));
    return failed(true, "the straight approach to it fails (" + approach.reason + ")");
  }
  ++st.reach.out;
  PickMotion pick;
  pick.approach_segment = reversed(approach.waypoints);
  pick.q_pregrasp = pick.approach_segment.front();
  const Eigen::VectorXd q_start = motion.q_start;
  if (approach_from) motion.q_start = *approach_from;
  const bool path_found = planApproachPath(motion, pick, st.approach_path);
  motion.q_start = q_start;
  if (!path_found) return failed(true, "no free path to its pre-grasp");
  MotionPart out;
  out.waypoints = joined(pick.approach_path, pick.approach_segment);
  return out;
}

/// One straight-line track as a candidate of `stage`: `track` runs with the
/// world restored after, timed; a failure is rejected as "<what>: <status>"
/// and fails the motion with "<failure>: <reason>".
MotionPart trackedPart(twin::World& world, StageReport& stage, const std::string& what, const std::string& failure,
                       const std::function<PoseTrackResult()>& track) {
  const auto t0 = Clock::now();
  ++stage.in;
  PoseTrackResult result;
  {
    WorldGuard guard(world);
    result = track();
  }
  stage.ms += msSince(t0);
  if (!result.solved()) {
    stage.reject(what + ": " + toString(result.status));
    return failed(false, failure + ": " + result.reason);
  }
  ++stage.out;
  MotionPart out;
  out.waypoints = std::move(result.waypoints);
  return out;
}

/// The lift-off at the grasping posture (the object at X_W_end, the tool at
/// X_base_end_tool, the arm at q_end), held.
MotionPart liftOff(PregraspContext& ctx, const PivotFrames& f, const GraspingPosture& target, const twin::Pose& X_W_end,
                   const twin::Pose& X_base_end_tool, const Eigen::VectorXd& q_end, double width, StageReport& stage) {
  ArmChecker& chk = ctx.motion.checker;
  return trackedPart(chk.world(), stage, "no lift-off", "no lift-off at the grasping posture", [&]() {
    holdAt(chk, ctx.object.name, X_W_end, target.q, width, f.support);
    const twin::Pose X_up =
        Eigen::Translation3d(0.0, 0.0, ctx.request.pregrasp_rotate.lift_off_height) * X_base_end_tool;
    PoseTrackResult lift = trackStraightLine(*ctx.ik, X_base_end_tool, X_up, q_end, validity(chk));
    chk.setIgnored({});
    return lift;
  });
}

/// Released at the posture: back along the approach from q_end.
MotionPart retreatFromHandle(PregraspContext& ctx, const twin::Pose& X_W_end, const twin::Pose& X_base_end_tool,
                             const Eigen::VectorXd& q_end, StageReport& stage) {
  MotionContext& motion = ctx.motion;
  ArmChecker& chk = motion.checker;
  twin::World& world = chk.world();
  return trackedPart(world, stage, "no retreat", "no retreat from the handle", [&]() {
    world.setObjectPose(ctx.object.name, X_W_end);
    chk.setGripperWidth(world.scene().robot.gripper.max_width);
    chk.setIgnored({twin::objectBody(ctx.object.name)});
    chk.setMargin(0.0);
    PoseTrackResult retreat = trackStraightLine(
        *ctx.ik, X_base_end_tool, X_base_end_tool * Eigen::Translation3d(0.0, 0.0, -motion.params.approach_distance),
        q_end, validity(chk));
    chk.setIgnored({});
    return retreat;
  });
}

/// The free path from q_retreat back to the plan's start, the object left at X_W_end.
MotionPart returnHome(PregraspContext& ctx, const Eigen::VectorXd& q_retreat, const twin::Pose& X_W_end,
                      StageReport& stage) {
  PlaceMotion place;
  place.q_retreat = q_retreat;
  if (!planReturnPath(ctx.motion, place, X_W_end, stage)) {
    return failed(false, "no free path back to the start after the pivot");
  }
  MotionPart out;
  out.waypoints = place.return_path;
  return out;
}

}  // namespace

PivotMotionResult planPivotMotion(PregraspContext& ctx, const PivotFrames& f, const GraspingPosture& target,
                                  const twin::Pose& X_object_tool, double width, MotionStages& st,
                                  const Eigen::VectorXd* approach_from) {
  const twin::Pose X_W_end = f.X_W_base * rotatedAboutPivot(f.X_base_object0, f.pivot_base, target.object_angle);
  const twin::Pose X_base_end_tool = f.X_base_W * X_W_end * X_object_tool;
  PivotMotionResult r;
  auto take = [&r](MotionPart part, std::vector<Eigen::VectorXd>& into) {
    if (part.failure) {
      r.failure = std::move(*part.failure);
      return false;
    }
    into = std::move(part.waypoints);
    return true;
  };
  PivotMotion m;
  if (!take(planPivot(ctx, f, target, X_W_end, X_object_tool, width, st.pivot), m.pivot)) return r;
  if (!take(reachHandle(ctx, f, X_object_tool, m.pivot.front(), approach_from, st), m.approach)) return r;
  if (!take(liftOff(ctx, f, target, X_W_end, X_base_end_tool, m.pivot.back(), width, st.lift), m.lift)) return r;
  if (!take(retreatFromHandle(ctx, X_W_end, X_base_end_tool, m.pivot.back(), st.retreat), m.retreat)) return r;
  if (!take(returnHome(ctx, m.retreat.back(), X_W_end, st.home), m.home)) return r;
  r.motion = std::move(m);
  return r;
}

Plan pregraspPlan(PregraspContext& ctx, const PregraspPlanParts& parts) {
  const PregraspRotateParams& P = ctx.request.pregrasp_rotate;
  MotionContext& motion = ctx.motion;
  const twin::GripperSpec& gripper = motion.checker.world().scene().robot.gripper;
  const PivotFrames& f = *parts.frames;
  const PivotMotion& found = *parts.motion;
  const GraspingPosture& target = *parts.chosen->refined;
  const double end_angle = parts.turned + target.object_angle;
  Plan plan;
  plan.task = "pregrasp_rotate";
  plan.object = ctx.object.name;
  plan.support = f.support;
  plan.X_object_tool = parts.X_object_tool;
  plan.grasp_width = parts.grasp_width;
  plan.X_W_place = f.X_W_base * rotatedAboutPivot(f.X_base_object0, f.pivot_base, end_angle);
  plan.q_grasp = found.pivot.back();
  plan.q_place = found.pivot.back();
  plan.object_angle = end_angle;
  plan.pivot_point = f.pivot_W;
  plan.initial_object_angle =
      parts.turned + (parts.chosen->initial ? parts.chosen->initial->object_angle : target.object_angle);
  plan.refinement_steps = static_cast<int>(parts.chosen->steps.size());
  plan.turned_angle = parts.turned;
  for (const TurnMotion& t : *parts.turns) plan.turning_grasps.push_back(t.grasp_id);
  setPayloadMargin(ctx.model, ctx.object, plan.X_object_tool, plan.q_grasp, plan);
  const double v = motion.params.velocity_scale;
  using Kind = twin::GripperCommand::Kind;
  plan.actions.push_back({"open", twin::GripperCommand{Kind::open, gripper.max_width, ""}});
  for (const TurnMotion& t : *parts.turns) {
    plan.actions.push_back({"turn_preshape", twin::GripperCommand{Kind::open, t.opening, ""}});
    plan.actions.push_back({"turn_approach", timedTrajectory(motion, t.approach, v)});
    plan.actions.push_back({"turn_grasp", twin::GripperCommand{Kind::close, t.width, ctx.object.name}});
    twin::JointTrajectory turn = timedTrajectory(motion, t.pivot, P.pivot_velocity_scale);
    turn.held_object_on_support = true;
    plan.actions.push_back({"turn", std::move(turn)});
    plan.actions.push_back({"turn_release", twin::GripperCommand{Kind::open, t.opening, ctx.object.name}});
    plan.actions.push_back({"turn_retreat", timedTrajectory(motion, t.retreat, v)});
    plan.actions.push_back({"turn_open", twin::GripperCommand{Kind::open, gripper.max_width, ""}});
  }
  plan.actions.push_back({"approach", timedTrajectory(motion, found.approach, v)});
  plan.actions.push_back({"grasp", twin::GripperCommand{Kind::close, parts.grasp_width, ctx.object.name}});
  twin::JointTrajectory turn = timedTrajectory(motion, found.pivot, P.pivot_velocity_scale);
  turn.held_object_on_support = true;
  plan.actions.push_back({"pivot", std::move(turn)});
  plan.actions.push_back({"lift_off", timedTrajectory(motion, found.lift, P.pivot_velocity_scale)});
  plan.actions.push_back({"set_down", timedTrajectory(motion, reversed(found.lift), P.pivot_velocity_scale)});
  plan.actions.push_back({"release", twin::GripperCommand{Kind::open, gripper.max_width, ctx.object.name}});
  plan.actions.push_back({"retreat", timedTrajectory(motion, found.retreat, v)});
  plan.actions.push_back({"return", timedTrajectory(motion, found.home, v)});
  return plan;
}

}  // namespace tandem::planner::detail
