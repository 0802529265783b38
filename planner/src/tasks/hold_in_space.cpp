// Holding an object in space (hold_in_space.hpp): the hierarchy's stages,
// the best-of-K ranking and the plan; the candidate sets and the memoized
// checks they call are in hold_candidates.cpp and hold_checks.cpp.
#include "hold_in_space.hpp"

#include "hold_search.hpp"
#include "stage_text.hpp"
#include "task_search.hpp"

#include <tandem/planner/human/alignment.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tandem::planner::detail {

namespace {

Stage<HoldCandidate> stage(const std::string& name, StageKind kind, const std::string& subject) {
  Stage<HoldCandidate> s;
  s.name = name;
  s.kind = kind;
  s.subject = subject;
  return s;
}

}  // namespace

Task<HoldCandidate> HoldSearch::task() {
  const std::string& obj = ctx_.object.name;
  Task<HoldCandidate> t;
  for (EffortLevel l : levels_) t.levels.emplace_back(effortName(ability_, l));

  auto pl = stage("places_PL", StageKind::generator,
                  "search for a point to hold the " + obj + " at the human's '{level}' effort");
  pl.expand = [this](const HoldCandidate&, std::size_t level) {
    std::vector<HoldCandidate> out;
    for (int k : level_points_[level]) out.push_back({k, -1, -1});
    return out;
  };
  pl.when_empty = std::string("finds no point the human ") + (task_.reach ? "sees and reaches" : "sees") +
                  " at that effort within the robot's reach (" + centimetresText(P_.grid_step) + " grid, " +
                  centimetresText(P_.min_distance) + " to " + centimetresText(P_.max_distance) +
                  " in front of the eye)";
  t.stages.push_back(pl);

  auto po = stage("orientations_PO", StageKind::generator, "hold point of the " + obj);
  po.expand = [this](const HoldCandidate& parent, std::size_t) {
    std::vector<HoldCandidate> out;
    for (int o : orientationsAt(parent.place)) out.push_back({parent.place, o, -1});
    return out;
  };
  po.when_empty = "has no orientation in space of the object";
  t.stages.push_back(po);

  auto align = stage("object_alignment", StageKind::filter, "orientation of the " + obj + " at its hold point");
  align.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
    const AlignmentAngles a = objectAlignment(ctx_.object, pose(c), frames_.X_W_eye);
    if (a.front_angle > P_.max_front_angle)
      return "turns its front more than " + degreesText(P_.max_front_angle) + " from the eye";
    if (a.top_angle > P_.max_top_angle)
      return "tilts its top more than " + degreesText(P_.max_top_angle) + " from the eye's up";
    return keep;
  };
  t.stages.push_back(align);

  auto gl = stage("grasps_GL", StageKind::generator, "aligned hold pose of the " + obj);
  gl.expand = [this](const HoldCandidate& parent, std::size_t) {
    std::vector<HoldCandidate> out;
    for (int g : grasp_order_) out.push_back({parent.place, parent.orientation, g});
    return out;
  };
  gl.when_empty = task_.simultaneous ? "has no gripper grasp that leaves room for a human hand grasp"
                                     : "has no gripper grasp of the object";
  t.stages.push_back(gl);

  if (task_.simultaneous) {
    auto sc = stage("simultaneous_grasp", StageKind::filter, "grasp of the " + obj + " at its hold pose");
    sc.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
      if (hasHandGraspFromPerson(c)) return keep;
      return "leaves no human hand grasp from the person's side (within " + degreesText(task_.max_hand_approach_angle) +
             ")";
    };
    t.stages.push_back(sc);
  }

  auto wrist = stage("wrist_alignment", StageKind::filter, "grasp of the " + obj + " at its hold pose");
  wrist.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
    const twin::Pose X_W_tool = pose(c) * grasp(c).X_object_tool;
    if (wristAlignment(X_W_tool, frames_.X_W_eye).within({P_.max_wrist_angle, P_.max_wrist_angle})) return keep;
    return "turns the robot's wrist more than " + degreesText(P_.max_wrist_angle) + " from the eye";
  };
  t.stages.push_back(wrist);

  auto ik = stage("ik_hold", StageKind::filter, "wrist-aligned grasp of the " + obj + " at its hold pose");
  ik.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
    if (holdIk(c).solutions == 0) return "has no IK at the hold pose";
    return keep;
  };
  ik.expensive = true;
  t.stages.push_back(ik);

  auto col = stage("collision_hold", StageKind::filter, "reachable hold of the " + obj);
  col.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
    if (!holdIk(c).solved()) return "collides at the hold pose (every IK solution)";
    return keep;
  };
  col.expensive = true;
  t.stages.push_back(col);

  // IK and collision at the pick (memoized per grasp, about 0.4 ms each)
  // before the render (about 3 ms each), as DESIGN.md orders IK and
  // collision before the expensive checks.
  auto pick = stage("ik_pick", StageKind::filter, "collision-free hold of the " + obj);
  pick.check = [this](const HoldCandidate& c, std::size_t) { return pickMemo(c.grasp).why; };
  pick.expensive = true;
  t.stages.push_back(pick);

  if (P_.use_visibility) {
    auto vis = stage("visibility", StageKind::filter, "hold of the " + obj + " whose grasp can be picked");
    vis.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
      if (visibility(c).visible_fraction >= P_.min_visible_fraction) return keep;
      return "shows the human less than " + std::to_string(std::lround(P_.min_visible_fraction * 100)) +
             "% of the object with the robot drawn (the arm or another body hides it)";
    };
    vis.expensive = true;
    t.stages.push_back(vis);
  }

  auto approach =
      stage("path_approach", StageKind::filter, "hold of the " + obj + " that passed every check at the hold pose");
  approach.check = [this](const HoldCandidate& c, std::size_t) { return approachPath(c.grasp); };
  approach.expensive = true;
  t.stages.push_back(approach);

  auto carry = stage("path_carry", StageKind::filter, "pick of the " + obj);
  carry.check = [this](const HoldCandidate& c, std::size_t) { return carryMemo(c).why; };
  carry.expensive = true;
  t.stages.push_back(carry);
  return t;
}

SearchOptions<HoldCandidate> HoldSearch::options() {
  SearchOptions<HoldCandidate> o;
  o.max_feasible = std::max<std::size_t>(1, P_.max_feasible);
  if (P_.use_visibility) {
    o.better = [this](const HoldCandidate& a, const HoldCandidate& b) {
      return visibility(a).score > visibility(b).score;
    };
  }
  return o;
}

Plan HoldSearch::plan(const HoldCandidate& c, const std::string& level) {
  PickMemo& pm = pickMemo(c.grasp);
  const PickMotion& pick = *pm.motion;
  const CarryMemo& carry = carryMemo(c);
  const HoldPoint& point = points_[static_cast<std::size_t>(c.place)];
  Plan plan;
  plan.task = task_.name;
  plan.object = ctx_.object.name;
  plan.support.clear();  // held up, placed on nothing
  plan.X_object_tool = pick.grasp->X_object_tool;
  plan.grasp_width = pick.grasp->width;
  plan.X_W_place = pose(c);
  plan.q_grasp = pick.q_grasp;
  plan.q_place = *holdIk(c).q;
  auto traj = [&](const std::vector<Eigen::VectorXd>& waypoints) {
    return timedTrajectory(ctx_.motion, waypoints, ctx_.motion.params.velocity_scale);
  };
  const twin::GripperSpec& gripper = world_.scene().robot.gripper;
  plan.actions.push_back({"open", twin::GripperCommand{twin::GripperCommand::Kind::open, gripper.max_width, ""}});
  plan.actions.push_back({"approach", traj(joined(pick.approach_path, pick.approach_segment))});
  plan.actions.push_back(
      {"grasp", twin::GripperCommand{twin::GripperCommand::Kind::close, pick.grasp->width, ctx_.object.name}});
  plan.actions.push_back({"lift", traj(pick.lift_segment)});
  plan.actions.push_back({"carry", traj(carry.path)});
  plan.effort = level;
  plan.effort_see = effortName(Ability::see, point.see);
  if (point.reach) plan.effort_reach = effortName(Ability::reach, *point.reach);
  plan.reach_distance = point.shoulder;
  // Scored for the report even when the render was not a constraint (Fig. 7(e)).
  const VisibilityScore& v = visibility(c);
  plan.visibility_score = v.score;
  plan.visible_fraction = v.visible_fraction;
  return plan;
}

PlanResult planHoldInSpace(HoldContext& ctx, const HoldTask& task) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  HoldSearch search(ctx, task);
  const Task<HoldCandidate> t = search.task();
  const SearchOptions<HoldCandidate> options = search.options();
  SearchResult<HoldCandidate> found = runSearch(t, options, ctx.search);
  copyReport(found, result);
  if (found.found()) {
    result.plan = search.plan(*found.answer, found.report.level);
    result.plan->relaxed = found.report.relaxed;
    result.status = PlanStatus::success;
  } else {
    result.reason = task.name + ": " + result.reason;
  }
  // With the hold points (the human's map), not only the search.
  result.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tandem::planner::detail
