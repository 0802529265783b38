// make_accessible (Pandey et al. 2012, §IV and Fig. 6): place the object on a
// support where the human can see it and reach it with the least effort,
// its top kept upright. The outer loop is over the human's effort level,
// least first (DESIGN.md "Constraint hierarchy"): places PL come from the
// human's Mightability map (a place is kept at effort e when the human sees
// AND reaches its centre-of-mass cell at e or less). Within a level, cheap set
// filters run first (orientations PO, places PL, then their pairs), then the
// grasps GL with IK at the pick, then IK and collision at the placement, and
// the paths last. Stage reports add up over the levels tried.
#include "human_maps.hpp"
#include "support_places.hpp"
#include "tasks.hpp"

#include <tandem/planner/mightability_map.hpp>
#include <tandem/planner/stable_placements.hpp>
#include <tandem/twin/human_body.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace tandem::planner::detail {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Orientation {
  const StablePlacement* placement;
  double yaw;
  double upright_error;
};

struct Place {
  const twin::SupportTop* top;
  Eigen::Vector3d point;  // on the top plane, world
  double reach;           // m, nearest shoulder to the point raised by the COM height
  EffortLevel effort;     // least level at which the human sees and reaches the COM
  EffortLevel see;        // least level at which the human sees it
  EffortLevel reach_level;  // least level at which the human reaches it
};

struct Triplet {
  twin::Pose X_W_object;
  const Place* place;
  const Orientation* orientation;
  double reach;  // m, nearest shoulder to the COM
};

double nearestShoulder(const twin::HumanFrames& f, const Eigen::Vector3d& p) {
  return std::min((f.shoulders[0] - p).norm(), (f.shoulders[1] - p).norm());
}

std::string describeFailure(const StageReport& s) {
  std::ostringstream out;
  out << "stage '" << s.name << "' left no candidate (" << s.in << " in)";
  if (!s.rejections.empty()) {
    std::vector<std::pair<std::size_t, std::string>> top;
    for (const auto& [why, n] : s.rejections) top.emplace_back(n, why);
    std::sort(top.rbegin(), top.rend());
    out << ": ";
    for (std::size_t k = 0; k < top.size() && k < 3; ++k) {
      out << (k ? ", " : "") << top[k].second << " ×" << top[k].first;
    }
  }
  return out.str();
}

}  // namespace

PlanResult planMakeAccessible(TaskContext& ctx) {
  const auto t_start = Clock::now();
  const MakeAccessibleParams& P = ctx.request.make_accessible;
  twin::World& world = ctx.motion.checker.world();
  const twin::HumanFrames human = twin::humanFrames(ctx.human);
  const std::string object_body = twin::objectBody(ctx.object.name);

  PlanResult result;
  std::vector<std::string> levels_tried;
  auto triedText = [&]() {
    std::string t;
    for (const auto& l : levels_tried) t += (t.empty() ? "'" : ", '") + l + "'";
    return t;
  };
  auto finish = [&](StageReport& failed, const std::string& where) {
    result.reason = describeFailure(failed) + where;
    result.total_ms = msSince(t_start);
    return result;
  };
  const std::string every_level = " at every effort level of the human ('arm' to 'displacement')";

  // Orientations PO: stable placements turned about the vertical, top upright.
  StageReport po{"orientations_PO"};
  auto t0 = Clock::now();
  std::vector<Orientation> orientations;
  const int yaw_count = std::max(1, static_cast<int>(std::lround(2 * M_PI / P.yaw_step)));
  for (const auto& sp : ctx.knowledge.placements) {
    const double err = uprightError(sp, ctx.object.top);
    for (int k = 0; k < yaw_count; ++k) {
      ++po.in;
      if (err > P.max_upright_error) {
        po.reject("top not upright");
        continue;
      }
      orientations.push_back({&sp, k * 2 * M_PI / yaw_count, err});
    }
  }
  po.out = orientations.size();
  po.ms = msSince(t0);
  result.stages.push_back(po);
  if (orientations.empty()) return finish(result.stages.back(), every_level);

  // Places PL: grid points on support tops whose centre-of-mass cell the
  // human sees and reaches, each with the least effort that does both. The
  // map ignores the object itself (it is about to move) and the robot.
  StageReport pl{"places_PL"};
  t0 = Clock::now();
  MightabilityOptions map_options;
  map_options.ignore = {object_body};
  std::optional<MightabilityMap> fresh_map;
  const MightabilityMap& map = humanMap(ctx.kept_maps, ctx.human.name, ctx.object.name, world, map_options, fresh_map);
  const std::vector<twin::SupportTop> tops = world.supportTops();
  const double com_height = ctx.knowledge.placements.front().com_height;
  std::vector<Place> places;
  for (const auto& top : tops) {
    for (const Eigen::Vector2d& xy : gridOverTop(top, P.grid_step)) {
      const double x = xy.x();
      const double y = xy.y();
      ++pl.in;
      if (!insidePolygon(top.polygon, {x, y}, P.edge_margin)) {
        pl.reject("too near the support's edge");
        continue;
      }
      const Eigen::Vector3d point(x, y, top.z);
      const Eigen::Vector3d com = point + Eigen::Vector3d(0, 0, com_height);
      const std::optional<EffortLevel> reach = map.leastAt(Ability::reach, com);
      if (!reach) {
        pl.reject("out of the human's reach");
        continue;
      }
      const std::optional<EffortLevel> see = map.leastAt(Ability::see, com);
      if (!see) {
        pl.reject("hidden from the human");
        continue;
      }
      places.push_back({&top, point, nearestShoulder(human, com), std::max(*see, *reach), *see, *reach});
    }
  }
  // Least effort first; within a level, the nearer a place is to a shoulder,
  // the less the arm stretches.
  std::stable_sort(places.begin(), places.end(), [](const Place& a, const Place& b) {
    return a.effort != b.effort ? a.effort < b.effort : a.reach < b.reach;
  });
  pl.out = places.size();
  pl.ms = msSince(t0);
  result.stages.push_back(pl);
  if (places.empty()) return finish(result.stages.back(), every_level);

  StageReport tr{"placement_poses"};
  StageReport gl{"grasps_GL"};
  StageReport ik{"ik_place"};
  StageReport approach_path{"path_approach"};
  StageReport carry{"path_carry"};
  StageReport back{"path_return"};
  const twin::Pose X_W_object_start = world.objectPose(ctx.object.name);
  const std::set<std::string> robot_bodies = world.robotBodyNames();
  std::vector<PickMotion> picks;
  bool picks_planned = false;
  double ik_ms = 0.0;
  auto record = [&]() {
    result.stages.push_back(tr);
    if (!picks_planned) return;
    result.stages.push_back(gl);
    if (picks.empty()) return;
    ik.ms = ik_ms - approach_path.ms - carry.ms - back.ms;
    result.stages.push_back(ik);
    result.stages.push_back(approach_path);
    result.stages.push_back(carry);
    result.stages.push_back(back);
  };

  // The outer loop: one effort level at a time, least first.
  for (const EffortLevel level : levelsOf(Ability::reach)) {
    const auto first = std::find_if(places.begin(), places.end(), [&](const Place& p) { return p.effort >= level; });
    // Places needing no more than `level` but more than the previous levels.
    std::vector<const Place*> level_places;
    for (auto it = first; it != places.end() && it->effort <= level; ++it) level_places.push_back(&*it);
    if (level_places.empty()) continue;
    const std::string level_name(effortName(Ability::reach, level));
    levels_tried.push_back(level_name);

    // Triplet stage: ⟨place, orientation⟩ on the top, clear of other bodies.
    t0 = Clock::now();
    std::vector<Triplet> triplets;
    for (const Place* place : level_places) {
      if (triplets.size() >= P.max_triplets) break;
      for (const auto& o : orientations) {
        if (triplets.size() >= P.max_triplets) break;
        ++tr.in;
        const std::vector<Eigen::Vector2d> fp = footprintAt(*o.placement, o.yaw, place->point.head<2>());
        if (!footprintInside(fp, place->top->polygon, P.edge_margin)) {
          tr.reject("footprint off the support");
          continue;
        }
        twin::Pose X = rotatedAboutVertical(*o.placement, o.yaw);
        X.translation() += Eigen::Vector3d(place->point.x(), place->point.y(), place->top->z + P.drop_height);
        world.setObjectPose(ctx.object.name, X);
        // The robot will move away; everything else must stay min_clearance off.
        std::set<std::string> ignore = robot_bodies;
        ignore.insert(place->top->body);
        ignore.insert("floor");
        if (!world.objectContacts(ctx.object.name, P.min_clearance, ignore).empty()) {
          tr.reject("closer than min_clearance to another body");
          continue;
        }
        const Eigen::Vector3d com = X * ctx.object.com;
        triplets.push_back({X, place, &o, nearestShoulder(human, com)});
      }
    }
    world.setObjectPose(ctx.object.name, X_W_object_start);
    tr.out += triplets.size();
    tr.ms += msSince(t0);
    if (triplets.empty()) continue;

    // Grasps GL with IK and collision at the pick (Fig. 6 block 2): they do
    // not depend on the level, so they are planned once.
    if (!picks_planned) {
      picks_planned = true;
      t0 = Clock::now();
      for (const auto& g : ctx.knowledge.grasps) {
        if (picks.size() >= P.motion.max_grasps) break;
        ++gl.in;
        if (auto pick = planPick(ctx.motion, g, gl)) picks.push_back(std::move(*pick));
      }
      gl.out = picks.size();
      gl.ms = msSince(t0);
      if (picks.empty()) break;
    }

    // IK and collision at the placement for each pair; the paths come last
    // (Fig. 6 block 7), only for pairs that passed everything else.
    t0 = Clock::now();
    for (const auto& t : triplets) {
      for (auto& pick : picks) {
        ++ik.in;
        auto place = planPlace(ctx.motion, pick, t.X_W_object, ik, carry);
        if (!place) continue;
        ++ik.out;
        if (!planApproachPath(ctx.motion, pick, approach_path)) continue;
        if (!planReturnPath(ctx.motion, *place, t.X_W_object, back)) continue;
        Plan plan;
        plan.task = "make_accessible";
        plan.object = ctx.object.name;
        plan.support = t.place->top->body;
        plan.X_object_tool = pick.grasp->X_object_tool;
        plan.grasp_width = pick.grasp->width;
        plan.X_W_place = t.X_W_object;
        plan.q_grasp = pick.q_grasp;
        plan.q_place = place->q_place;
        plan.actions = buildActions(ctx.motion, pick, *place);
        plan.effort = level_name;
        plan.effort_see = effortName(Ability::see, t.place->see);
        plan.effort_reach = effortName(Ability::reach, t.place->reach_level);
        plan.reach_distance = t.reach;
        plan.upright_error = t.orientation->upright_error;
        ik_ms += msSince(t0);
        record();
        result.status = PlanStatus::success;
        result.plan = std::move(plan);
        result.total_ms = msSince(t_start);
        return result;
      }
    }
    ik_ms += msSince(t0);
  }
  record();
  const std::string where = " at the human's effort level" + std::string(levels_tried.size() > 1 ? "s " : " ") +
                            triedText() + " (tried least first)";
  if (!picks_planned || picks.empty()) return finish(result.stages.back(), where);
  // Name the last stage that had candidates and lost them all.
  const std::size_t n = result.stages.size();
  const std::size_t failed = back.in > 0 ? n - 1 : approach_path.in > 0 ? n - 3 : carry.in > 0 ? n - 2 : n - 4;
  return finish(result.stages[failed], where);
}

}  // namespace tandem::planner::detail
