// pregrasp_rotate (Chang & Pollard, ../shared/papers/chang-pollard-pregrasp-
// posture-optimization.txt): the grasping posture (object angle, redundancy,
// handle grasp) from the optimizer's global selection and local refinement,
// then the motion: reach the handle at the object's current angle, pivot the
// object on its support about the vertical through its centre of mass to the
// chosen angle (each IK point exact, the branch continuous), check the
// lift-off there, set it down, let go and withdraw.
#include "pregrasp_turning.hpp"

#include <tandem/planner/kinematics/dynamics.hpp>
#include <tandem/planner/pregrasp/pivot_path.hpp>
#include <tandem/planner/pregrasp/pivot_reach.hpp>
#include <tandem/planner/pregrasp/pregrasp_posture.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace tandem::planner::detail {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double degrees(double rad) { return rad * 180.0 / M_PI; }

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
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

/// The motion of one grasping posture, when every part of it is feasible.
struct PivotMotion {
  std::vector<Eigen::VectorXd> approach;  ///< free path to the pre-grasp, then the straight approach
  std::vector<Eigen::VectorXd> pivot;     ///< IK points, angle 0 → the posture's angle
  std::vector<Eigen::VectorXd> lift;      ///< the lift-off, held
  std::vector<Eigen::VectorXd> retreat;   ///< back along the approach, released
  std::vector<Eigen::VectorXd> home;      ///< free path back to the start
};

/// The stages every candidate posture goes through, in order.
struct MotionStages {
  StageReport pivot{"pivot_path"};
  StageReport reach{"reach_handle"};
  StageReport approach_path{"path_approach"};
  StageReport lift{"lift_off"};
  StageReport retreat{"retreat"};
  StageReport home{"path_return"};
};

/// Every motion for `target` held by `X_object_tool`, or nullopt with the
/// failing stage's rejection counted. The free path to the handle starts at
/// `approach_from` when given (after a turning grasp), else at the plan's
/// start; the path home always ends there.
std::optional<PivotMotion> planMotion(PregraspContext& ctx, const PivotFrames& f, const GraspingPosture& target,
                                      const twin::Pose& X_object_tool, double width, MotionStages& st, std::string& why,
                                      const Eigen::VectorXd* approach_from = nullptr) {
  const PregraspRotateParams& P = ctx.request.pregrasp_rotate;
  MotionContext& motion = ctx.motion;
  ArmChecker& chk = motion.checker;
  twin::World& world = chk.world();
  const twin::GripperSpec& gripper = world.scene().robot.gripper;
  const std::string object_body = twin::objectBody(ctx.object.name);
  const twin::Pose X_W_end = f.X_W_base * rotatedAboutPivot(f.X_base_object0, f.pivot_base, target.object_angle);
  PivotMotion m;
  auto timed = [](StageReport& s, Clock::time_point t0) { s.ms += msSince(t0); };

  // The pivot, planned backwards from the posture to the current angle so
  // that it ends exactly in it, the redundancy held at the posture's.
  auto t0 = Clock::now();
  ++st.pivot.in;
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
  timed(st.pivot, t0);
  if (!pivot.track.solved()) {
    const double at = pivot.angles.empty() ? target.object_angle : pivot.angles.back();
    st.pivot.reject(std::string("pivot path broken: ") + toString(pivot.track.status));
    why = "pivot path broken: " + pivot.track.reason + " (near " + fixed(degrees(at), 1) + " deg of a " +
          fixed(degrees(target.object_angle), 1) + " deg pivot)";
    return std::nullopt;
  }
  ++st.pivot.out;
  m.pivot = reversed(pivot.track.waypoints);

  // Reach the handle at angle 0: the straight approach along the tool's z
  // (gripper open), then the free-space path to its start.
  t0 = Clock::now();
  ++st.reach.in;
  const twin::Pose X_base_tool0 = f.X_base_object0 * X_object_tool;
  PoseTrackResult approach;
  {
    WorldGuard guard(world);
    chk.setGripperWidth(gripper.max_width);
    chk.setIgnored({});
    chk.setMargin(motion.params.grasp_margin);
    approach = approachToGrasp(*ctx.ik, X_base_tool0, motion.params.approach_distance, m.pivot.front(), validity(chk));
  }
  timed(st.reach, t0);
  if (!approach.solved()) {
    st.reach.reject(std::string("unreachable handle: approach ") + toString(approach.status));
    why = "unreachable handle: the straight approach to it fails (" + approach.reason + ")";
    return std::nullopt;
  }
  ++st.reach.out;
  PickMotion pick;
  pick.approach_segment = reversed(approach.waypoints);
  pick.q_pregrasp = pick.approach_segment.front();
  const Eigen::VectorXd q_start = motion.q_start;
  if (approach_from) motion.q_start = *approach_from;
  const bool path_found = planApproachPath(motion, pick, st.approach_path);
  motion.q_start = q_start;
  if (!path_found) {
    why = "unreachable handle: no free path to its pre-grasp";
    return std::nullopt;
  }
  m.approach = joined(pick.approach_path, pick.approach_segment);

  // Lift-off at the grasping posture, held.
  t0 = Clock::now();
  ++st.lift.in;
  const twin::Pose X_base_end_tool = f.X_base_W * X_W_end * X_object_tool;
  PoseTrackResult lift;
  {
    WorldGuard guard(world);
    holdAt(chk, ctx.object.name, X_W_end, target.q, width, f.support);
    const twin::Pose X_up = Eigen::Translation3d(0.0, 0.0, P.lift_off_height) * X_base_end_tool;
    lift = trackStraightLine(*ctx.ik, X_base_end_tool, X_up, m.pivot.back(), validity(chk));
    chk.setIgnored({});
  }
  timed(st.lift, t0);
  if (!lift.solved()) {
    st.lift.reject(std::string("no lift-off: ") + toString(lift.status));
    why = "no lift-off at the grasping posture: " + lift.reason;
    return std::nullopt;
  }
  ++st.lift.out;
  m.lift = lift.waypoints;

  // Released: back along the approach, then home.
  t0 = Clock::now();
  ++st.retreat.in;
  PoseTrackResult retreat;
  {
    WorldGuard guard(world);
    world.setObjectPose(ctx.object.name, X_W_end);
    chk.setGripperWidth(gripper.max_width);
    chk.setIgnored({object_body});
    chk.setMargin(0.0);
    retreat = trackStraightLine(*ctx.ik, X_base_end_tool,
                                X_base_end_tool * Eigen::Translation3d(0.0, 0.0, -motion.params.approach_distance),
                                m.pivot.back(), validity(chk));
    chk.setIgnored({});
  }
  timed(st.retreat, t0);
  if (!retreat.solved()) {
    st.retreat.reject(std::string("no retreat: ") + toString(retreat.status));
    why = "no retreat from the handle: " + retreat.reason;
    return std::nullopt;
  }
  ++st.retreat.out;
  m.retreat = retreat.waypoints;
  PlaceMotion place;
  place.q_retreat = m.retreat.back();
  if (!planReturnPath(motion, place, X_W_end, st.home)) {
    why = "no free path back to the start after the pivot";
    return std::nullopt;
  }
  m.home = place.return_path;
  return m;
}

}  // namespace

PlanResult planPregraspRotate(PregraspContext& ctx) {
  const PregraspRotateParams& P = ctx.request.pregrasp_rotate;
  MotionContext& motion = ctx.motion;
  ArmChecker& chk = motion.checker;
  twin::World& world = chk.world();
  const std::string object_body = twin::objectBody(ctx.object.name);
  const twin::GripperSpec& gripper = world.scene().robot.gripper;
  PlanResult result;
  const auto t_start = Clock::now();
  auto fail = [&](const std::string& why) {
    result.reason = why;
    result.total_ms = msSince(t_start);
    return result;
  };
  if (!ctx.ik) return fail(ctx.ik_missing);

  // The object stands on a support; its pivot is the vertical through its COM.
  const std::optional<twin::SupportTop> top = world.restingOn(ctx.object.name);
  if (!top) return fail("'" + ctx.object.name + "' does not rest on a support, so it cannot be pivoted");
  PivotFrames f;
  f.X_W_object0 = world.objectPose(ctx.object.name);
  const Eigen::Vector3d com_W = f.X_W_object0 * ctx.object.com;
  f.pivot_W = Eigen::Vector3d(com_W.x(), com_W.y(), top->z);
  f.X_W_base = chk.baseInWorld();
  f.X_base_W = f.X_W_base.inverse();
  f.X_base_object0 = f.X_base_W * f.X_W_object0;
  f.pivot_base = f.X_base_W * f.pivot_W;
  f.support = top->body;

  StageReport hs{"handle_grasps"};
  auto t0 = Clock::now();
  const HandleGrasps handles = handleGrasps(ctx, hs);
  hs.ms = msSince(t0);
  result.stages.push_back(hs);
  if (handles.grasps.empty()) return fail("unreachable handle: no handle grasp; " + describe(hs));

  // The grasping postures: the global selection's best per object angle,
  // best first (Chang & Pollard's earlier method). The arm must clear
  // everything but the object, which turns with the angle; its own
  // clearance is checked along the pivot.
  StageReport gs{"posture_selection"};
  t0 = Clock::now();
  PivotSetup setup;
  setup.X_base_object = f.X_base_object0;
  setup.pivot_base = f.pivot_base;
  setup.handle_grasps = handles.X_object_tool;
  setup.object_mass = ctx.object.mass;
  setup.com_object = ctx.object.com;
  PregraspOptions po;
  po.angle_step = P.angle_step;
  po.angle_min = P.angle_min;
  po.angle_max = P.angle_max;
  if (P.cost_joint > 0) {
    po.cost.kind = PostureCostKind::joint_torque;
    po.cost.joint = P.cost_joint - 1;
  }
  auto admissible = [&](const Eigen::VectorXd& q) { return chk.valid(q); };
  std::vector<GraspingPosture> candidates;
  {
    WorldGuard guard(world);
    chk.setGripperWidth(gripper.max_width);
    chk.setIgnored({object_body});
    chk.setMargin(0.0);
    candidates = selectGraspingPostures(*ctx.ik, setup, po, admissible);
    chk.setIgnored({});
  }
  gs.in = handles.grasps.size();
  gs.out = candidates.size();
  gs.ms = msSince(t0);
  if (candidates.empty()) gs.reject("no handle grasp reachable and collision-free at any sampled angle");
  result.stages.push_back(gs);
  if (candidates.empty()) return fail("unreachable handle: " + describe(gs));

  // Only postures the arm can pivot into from the current angle: the
  // backward pivot of each (analytic IK only, no collision yet) must reach
  // angle 0 while holding its grasp. Cheap (one IK per degree); screened
  // best first until max_candidates pass.
  const std::vector<GraspingPosture> selected = candidates;
  StageReport cs{"pivot_reachable"};
  t0 = Clock::now();
  {
    std::vector<GraspingPosture> connected;
    for (const auto& c : candidates) {
      // Only as many as the motion stage tries, and the posture where the
      // object stands (tried last, without a pivot).
      if (connected.size() >= P.max_candidates && std::abs(c.object_angle) > 1e-9) continue;
      ++cs.in;
      const PivotPath back = pivotFromCurrentAngle(*ctx.ik, setup, c, P.pivot_step);
      if (!back.track.solved()) {
        cs.reject(std::string("no pivot from the current angle: ") + toString(back.track.status));
        continue;
      }
      connected.push_back(c);
    }
    candidates = std::move(connected);
  }
  cs.out = candidates.size();
  cs.ms = msSince(t0);
  result.stages.push_back(cs);

  // Best first: refine (§IV-A), then the motion; the first that moves wins.
  // `frames` and `setup` are those of the handle grasp: the object where it
  // stands, or where a turning grasp left it (turned by `turned`).
  StageReport rs{"posture_refinement"};
  MotionStages st;
  std::optional<PivotMotion> found;
  PregraspResult chosen;
  std::string last_why;
  auto refineAndMove = [&](const PivotFrames& frames, const PivotSetup& s, const PregraspOptions& o,
                           const GraspingPosture& start, const Eigen::VectorXd* from) {
    auto t = Clock::now();
    ++rs.in;
    PregraspResult refined;
    {
      WorldGuard guard(world);
      world.setObjectPose(ctx.object.name, frames.X_W_object0);
      chk.setGripperWidth(gripper.max_width);
      chk.setIgnored({object_body});
      chk.setMargin(0.0);
      refined = refinePregraspPosture(*ctx.ik, s, o, start, admissible);
      chk.setIgnored({});
    }
    rs.ms += msSince(t);
    if (!refined.refined) {
      rs.reject(refined.reason.empty() ? "refinement found no posture" : refined.reason);
      return;
    }
    ++rs.out;
    const GraspingPosture& target = *refined.refined;
    const GripperGrasp& grasp = *handles.grasps.at(target.grasp_index);
    WorldGuard guard(world);
    world.setObjectPose(ctx.object.name, frames.X_W_object0);
    found =
        planMotion(ctx, frames, target, handles.X_object_tool.at(target.grasp_index), grasp.width, st, last_why, from);
    if (found) chosen = std::move(refined);
  };
  const std::size_t tries = std::min(candidates.size(), P.max_candidates);
  for (std::size_t k = 0; k < tries && !found; ++k) refineAndMove(f, setup, po, candidates[k], nullptr);
  // Grasping the handle where it stands (no pivot) before any turning grasp,
  // even when its margin ranks it below the postures tried.
  for (std::size_t k = tries; k < candidates.size() && !found; ++k) {
    if (std::abs(candidates[k].object_angle) < 1e-9) refineAndMove(f, setup, po, candidates[k], nullptr);
  }
  std::string direct_why;
  if (!found) {
    direct_why = candidates.empty() ? "no grasping posture can be pivoted into; " + describe(cs)
                 : last_why.empty() ? describe(rs)
                                    : last_why + " (best of " + std::to_string(tries) + " grasping postures tried)";
  }

  // No handle grasp can start the pivot where the object stands: a turning
  // grasp turns it first to an angle θ* at which a handle posture of the
  // global selection is reachable and liftable (margin ≥ 0), best posture
  // first, the fewest degrees turned on a tie.
  std::vector<TurnMotion> turns;
  double turned = 0.0;
  TurningStages ts;
  std::string turning_why;
  if (!found) {
    const std::vector<std::size_t> turning_ids = turningGrasps(ctx, handles.grasps, ts.grasps);
    std::vector<GraspingPosture> targets;
    for (const auto& c : selected) {
      if (c.payload_margin_kg >= 0.0 && std::abs(c.object_angle) > 1e-9) targets.push_back(c);
    }
    std::stable_sort(targets.begin(), targets.end(), [](const GraspingPosture& x, const GraspingPosture& y) {
      if (x.cost != y.cost) return x.cost < y.cost;
      return std::abs(x.object_angle) < std::abs(y.object_angle);
    });
    if (targets.empty()) turning_why = "no liftable handle posture at any sampled angle to turn to";
    const std::size_t turn_tries = std::min(targets.size(), P.max_candidates);
    for (std::size_t k = 0; k < turn_tries && !found; ++k) {
      const double theta = targets[k].object_angle;
      std::string why;
      bool unreachable = false;
      std::optional<std::vector<TurnMotion>> t = planTurns(ctx, f, turning_ids, theta, ts, why, unreachable);
      if (!t) {
        if (turning_why.empty()) turning_why = why;
        if (unreachable) break;  // no turning grasp can even be taken where the object stands
        continue;
      }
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
      const Eigen::VectorXd from = t->back().retreat.back();
      refineAndMove(f2, s2, o2, start, &from);
      if (found) {
        turns = std::move(*t);
        turned = theta;
      } else if (turning_why.empty()) {
        turning_why = "after turning " + fixed(degrees(theta), 1) + " deg: " + last_why;
      }
    }
  }
  for (StageReport* s : {&ts.grasps, &ts.reach, &ts.pivot, &ts.retreat, &ts.path}) {
    if (s->in > 0) result.stages.push_back(*s);
  }
  for (StageReport* s : {&rs, &st.pivot, &st.reach, &st.approach_path, &st.lift, &st.retreat, &st.home}) {
    if (s->in > 0) result.stages.push_back(*s);
  }
  if (!found) {
    if (direct_why.rfind("unreachable handle: ", 0) == 0) direct_why.erase(0, 20);
    return fail("unreachable handle: " + direct_why +
                "; turning grasp: " + (turning_why.empty() ? std::string("none tried") : turning_why));
  }

  const GraspingPosture& target = *chosen.refined;
  const GripperGrasp& grasp = *handles.grasps.at(target.grasp_index);
  const double end_angle = turned + target.object_angle;
  Plan plan;
  plan.task = "pregrasp_rotate";
  plan.object = ctx.object.name;
  plan.support = top->body;
  plan.X_object_tool = handles.X_object_tool.at(target.grasp_index);
  plan.grasp_width = grasp.width;
  plan.X_W_place = f.X_W_base * rotatedAboutPivot(f.X_base_object0, f.pivot_base, end_angle);
  plan.q_grasp = found->pivot.back();
  plan.q_place = found->pivot.back();
  plan.object_angle = end_angle;
  plan.pivot_point = f.pivot_W;
  plan.initial_object_angle = turned + (chosen.initial ? chosen.initial->object_angle : target.object_angle);
  plan.refinement_steps = static_cast<int>(chosen.steps.size());
  plan.turned_angle = turned;
  for (const TurnMotion& t : turns) plan.turning_grasps.push_back(t.grasp_id);
  setPayloadMargin(ctx.model, ctx.object, plan.X_object_tool, plan.q_grasp, plan);
  const double v = motion.params.velocity_scale;
  plan.actions.push_back({"open", twin::GripperCommand{twin::GripperCommand::Kind::open, gripper.max_width, ""}});
  for (const TurnMotion& t : turns) {
    plan.actions.push_back({"turn_preshape", twin::GripperCommand{twin::GripperCommand::Kind::open, t.opening, ""}});
    plan.actions.push_back({"turn_approach", timedTrajectory(motion, t.approach, v)});
    plan.actions.push_back(
        {"turn_grasp", twin::GripperCommand{twin::GripperCommand::Kind::close, t.width, ctx.object.name}});
    twin::JointTrajectory turn = timedTrajectory(motion, t.pivot, P.pivot_velocity_scale);
    turn.held_object_on_support = true;
    plan.actions.push_back({"turn", std::move(turn)});
    plan.actions.push_back(
        {"turn_release", twin::GripperCommand{twin::GripperCommand::Kind::open, t.opening, ctx.object.name}});
    plan.actions.push_back({"turn_retreat", timedTrajectory(motion, t.retreat, v)});
    plan.actions.push_back(
        {"turn_open", twin::GripperCommand{twin::GripperCommand::Kind::open, gripper.max_width, ""}});
  }
  plan.actions.push_back({"approach", timedTrajectory(motion, found->approach, v)});
  plan.actions.push_back(
      {"grasp", twin::GripperCommand{twin::GripperCommand::Kind::close, grasp.width, ctx.object.name}});
  twin::JointTrajectory turn = timedTrajectory(motion, found->pivot, P.pivot_velocity_scale);
  turn.held_object_on_support = true;
  plan.actions.push_back({"pivot", std::move(turn)});
  plan.actions.push_back({"lift_off", timedTrajectory(motion, found->lift, P.pivot_velocity_scale)});
  plan.actions.push_back({"set_down", timedTrajectory(motion, reversed(found->lift), P.pivot_velocity_scale)});
  plan.actions.push_back(
      {"release", twin::GripperCommand{twin::GripperCommand::Kind::open, gripper.max_width, ctx.object.name}});
  plan.actions.push_back({"retreat", timedTrajectory(motion, found->retreat, v)});
  plan.actions.push_back({"return", timedTrajectory(motion, found->home, v)});
  result.plan = std::move(plan);
  result.status = PlanStatus::success;
  result.total_ms = msSince(t_start);
  return result;
}

}  // namespace tandem::planner::detail
