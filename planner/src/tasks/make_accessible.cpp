// make_accessible (Pandey et al. 2012, §IV and Fig. 6): place the object on a
// support where the human can see it and reach it with the least effort,
// its top kept upright. Searched with the constraint hierarchy
// (constraint_hierarchy.hpp): the levels are the human's reach effort levels,
// least first ("arm" to "displacement"), and a place belongs to level e when
// max(least see effort, least reach effort) of its centre-of-mass cell in the
// human's Mightability map is e. Cheap stages first: the grid over every
// support top, the places PL the map keeps at the level, the orientations PO,
// the upright test, the placement poses (footprint and clearance, at most
// max_triplets per level); then the grasps GL with IK at the pick, IK and the
// carry path at the placement, the physics settle, and the other paths last
// (expensive, Fig. 6 block 7). Places run
// outermost (nearest the human's shoulder first), so the first feasible plan
// is the least-effort, least-stretch one.
#include "human_maps.hpp"
#include "placement_search.hpp"
#include "settle_verdict.hpp"
#include "support_places.hpp"
#include "task_search.hpp"
#include "tasks.hpp"

#include <tandem/planner/human/mightability_map.hpp>
#include <tandem/planner/object/stable_placements.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/world.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace tandem::planner::detail {

namespace {

/// A candidate: indices into the places, orientations and grasps (-1 = not chosen yet).
struct AccessCandidate {
  int place{-1};
  int orientation{-1};
  int grasp{-1};
};

using Orientation = PlacementOrientation;

/// A grid point on a support top and what the human's map says of it.
struct Place {
  const twin::SupportTop* top;
  Eigen::Vector3d point;                               // on the top plane, world
  double reach;                                        // m, nearest shoulder to the point raised by the COM height
  Rejection excluded;                                  // at every level: near the edge, out of reach or hidden
  EffortLevel effort{EffortLevel::displacement};       // max(see, reach): the level it belongs to
  EffortLevel see{EffortLevel::displacement};          // least level at which the human sees the COM
  EffortLevel reach_level{EffortLevel::displacement};  // least level at which the human reaches it
};

double nearestShoulder(const twin::HumanFrames& f, const Eigen::Vector3d& p) {
  return std::min((f.shoulders[0] - p).norm(), (f.shoulders[1] - p).norm());
}

/// The search state the stages share: the fixed candidate sets and the
/// memoized results of the checks (each computed once per key, so the stages
/// stay functions of their arguments, as the Stage contract asks).
class AccessSearch {
 public:
  explicit AccessSearch(TaskContext& ctx)
      : ctx_(ctx),
        P_(ctx.request.make_accessible),
        world_(ctx.motion.checker.world()),
        human_(twin::humanFrames(ctx.human)),
        levels_(levelsOf(Ability::reach)),
        X_start_(world_.objectPose(ctx.object.name)),
        robot_bodies_(world_.robotBodyNames()),
        tops_(world_.supportTops()),
        checks_(ctx.motion, ctx.knowledge, P_.motion.max_grasps) {
    const int yaw_count = std::max(1, static_cast<int>(std::lround(2 * M_PI / P_.yaw_step)));
    for (const auto& sp : ctx.knowledge.placements) {
      const double err = uprightError(sp, ctx.object.top);
      for (int k = 0; k < yaw_count; ++k) orientations_.push_back({&sp, k * 2 * M_PI / yaw_count, err});
    }
    buildPlaces();
  }

  [[nodiscard]] Task<AccessCandidate> task() {
    const std::string& obj = ctx_.object.name;
    Task<AccessCandidate> t;
    for (const EffortLevel l : levels_) t.levels.emplace_back(effortName(Ability::reach, l));

    Stage<AccessCandidate> grid = namedStage<AccessCandidate>("support_grid", StageKind::generator);
    grid.expand = [this](const AccessCandidate& parent, std::size_t) {
      std::vector<AccessCandidate> out;
      for (std::size_t k = 0; k < places_.size(); ++k)
        out.push_back({static_cast<int>(k), parent.orientation, parent.grasp});
      return out;
    };
    grid.subject = "search for the " + obj;
    grid.when_empty = "finds no support top (grid " + centimetresText(P_.grid_step) + ")";
    t.stages.push_back(grid);

    Stage<AccessCandidate> pl = namedStage<AccessCandidate>("places_PL", StageKind::filter);
    pl.check = [this](const AccessCandidate& c, std::size_t level) { return checkLevel(c.place, level); };
    pl.subject = "place on a support top at effort '{level}'";
    t.stages.push_back(pl);

    const std::string accessible = " accessible with '{level}' effort";
    t.stages.push_back(orientationsStage<AccessCandidate>(orientations_.size(), "place" + accessible));
    t.stages.push_back(uprightStage<AccessCandidate>(orientations_, P_.max_upright_error, "",
                                                     "orientation of the " + obj + " at a place" + accessible));

    Stage<AccessCandidate> poses = namedStage<AccessCandidate>("placement_poses", StageKind::filter);
    poses.check = [this](const AccessCandidate& c, std::size_t level) { return checkPose(c, level); };
    poses.subject = "upright pose of the " + obj + " at a place accessible with '{level}' effort";
    t.stages.push_back(poses);

    t.stages.push_back(graspsStage<AccessCandidate>(ctx_.knowledge, "placement pose of the " + obj));
    t.stages.push_back(pickStage<AccessCandidate>(checks_, obj));

    // ik_place and path_carry share one planPlace call per candidate
    // (memoized): ik_place passes when the placement's IK and Cartesian
    // segments are found, path_carry when the carry path is too. The call's
    // time is counted in ik_place.
    Stage<AccessCandidate> ik = namedStage<AccessCandidate>("ik_place", StageKind::filter);
    ik.check = [this](const AccessCandidate& c, std::size_t) { return checks_.placeIk(key(c), c.grasp, pose(c)); };
    ik.expensive = true;
    ik.subject = "grasp of the " + obj + " at a place accessible with '{level}' effort";
    t.stages.push_back(ik);

    Stage<AccessCandidate> carry = namedStage<AccessCandidate>("path_carry", StageKind::filter);
    carry.check = [this](const AccessCandidate& c, std::size_t) { return checks_.carry(key(c), c.grasp, pose(c)); };
    carry.expensive = true;
    carry.subject = "carry of the " + obj + " to a place accessible with '{level}' effort";
    t.stages.push_back(carry);

    // Physics (Pandey et al. 2012, §IV: the placement "verified by
    // physics"): released at its pose, the object must come to rest within
    // max_settle_motion. After the IK, before the remaining paths (Fig. 6).
    Stage<AccessCandidate> settle = namedStage<AccessCandidate>("settle", StageKind::filter);
    settle.check = [this](const AccessCandidate& c, std::size_t) { return checkSettle(c); };
    settle.shared_cause = [this]() { return restlessWhereItStands(world_, ctx_.object.name); };
    settle.expensive = true;
    settle.subject = "placement of the " + obj + " accessible with '{level}' effort";
    t.stages.push_back(settle);

    t.stages.push_back(approachStage<AccessCandidate>(checks_, obj));

    Stage<AccessCandidate> back = namedStage<AccessCandidate>("path_return", StageKind::filter);
    back.check = [this](const AccessCandidate& c, std::size_t) { return checks_.back(key(c), pose(c)); };
    back.expensive = true;
    back.subject = "placement of the " + obj + " accessible with '{level}' effort";
    t.stages.push_back(back);
    return t;
  }

  /// The object's pose for c's orientation and place (world).
  [[nodiscard]] twin::Pose pose(const AccessCandidate& c) const {
    const Orientation& o = orientations_[static_cast<std::size_t>(c.orientation)];
    const Place& p = places_[static_cast<std::size_t>(c.place)];
    twin::Pose X = rotatedAboutVertical(*o.placement, o.yaw);
    X.translation() += Eigen::Vector3d(p.point.x(), p.point.y(), p.top->z + P_.drop_height);
    return X;
  }

  [[nodiscard]] Plan plan(const AccessCandidate& c, const std::string& level) {
    const Place& p = places_[static_cast<std::size_t>(c.place)];
    const twin::Pose X = pose(c);
    Plan plan = pickPlacePlan("make_accessible", ctx_.motion, p.top->body, X,
                              orientations_[static_cast<std::size_t>(c.orientation)], checks_.pickMotion(c.grasp),
                              checks_.placeMotion(key(c)));
    plan.effort = level;
    plan.effort_see = effortName(Ability::see, p.see);
    plan.effort_reach = effortName(Ability::reach, p.reach_level);
    plan.reach_distance = nearestShoulder(human_, X * ctx_.object.com);
    return plan;
  }

 private:
  using Key = PickPlaceChecks::Key;
  static Key key(const AccessCandidate& c) { return {c.place, c.orientation, c.grasp}; }

  // Every grid point of every support top with the human's map at its
  // centre-of-mass cell; nearest a shoulder first (the arm stretches least),
  // ties in grid order. The map ignores the object itself (it is about to
  // move) and the robot.
  void buildPlaces() {
    MightabilityOptions map_options;
    map_options.ignore = {twin::objectBody(ctx_.object.name)};
    const MightabilityMap& map =
        humanMap(ctx_.kept_maps, ctx_.human.name, ctx_.object.name, world_, map_options, fresh_map_);
    const double com_height = ctx_.knowledge.placements.empty() ? 0.0 : ctx_.knowledge.placements.front().com_height;
    for (const auto& top : tops_) {
      for (const Eigen::Vector2d& xy : gridOverTop(top, P_.grid_step)) {
        Place p{&top, Eigen::Vector3d(xy.x(), xy.y(), top.z), 0.0, keep};
        const Eigen::Vector3d com = p.point + Eigen::Vector3d(0, 0, com_height);
        p.reach = nearestShoulder(human_, com);
        const std::optional<EffortLevel> reach = map.leastAt(Ability::reach, com);
        const std::optional<EffortLevel> see = map.leastAt(Ability::see, com);
        if (!insidePolygon(top.polygon, xy, P_.edge_margin)) {
          p.excluded = "is too near the support's edge";
        } else if (!reach) {
          p.excluded = "is out of the human's reach";
        } else if (!see) {
          p.excluded = "is hidden from the human";
        } else {
          p.see = *see;
          p.reach_level = *reach;
          p.effort = std::max(*see, *reach);
        }
        places_.push_back(p);
      }
    }
    std::stable_sort(places_.begin(), places_.end(), [](const Place& a, const Place& b) { return a.reach < b.reach; });
  }

  Rejection checkLevel(int place, std::size_t level) const {
    const Place& p = places_[static_cast<std::size_t>(place)];
    if (p.excluded) return p.excluded;
    const EffortLevel at = levels_[level];
    const std::string name(effortName(Ability::reach, at));
    if (p.effort > at) return "needs more than " + name + " effort";
    if (p.effort < at) return "is accessible with less effort than " + name;
    return keep;
  }

  Rejection checkUpright(int orientation) const {
    return uprightRejection(orientations_[static_cast<std::size_t>(orientation)], P_.max_upright_error);
  }

  // Footprint on the top and clearance from every other body, memoized per
  // ⟨place, orientation⟩.
  const Rejection& poseMemo(int place, int orientation) {
    const std::pair<int, int> k{place, orientation};
    auto it = poses_.find(k);
    if (it != poses_.end()) return it->second;
    Rejection why;
    const Orientation& o = orientations_[static_cast<std::size_t>(orientation)];
    const Place& p = places_[static_cast<std::size_t>(place)];
    const std::vector<Eigen::Vector2d> fp = footprintAt(*o.placement, o.yaw, p.point.head<2>());
    if (!footprintInside(fp, p.top->polygon, P_.edge_margin)) {
      why = "puts the footprint over the support's edge";
    } else {
      // The robot will move away; everything else must stay min_clearance off.
      why = clearanceAt(world_, ctx_.object.name, pose({place, orientation, -1}), X_start_, p.top->body, robot_bodies_,
                        P_.min_clearance);
    }
    return poses_.emplace(k, std::move(why)).first->second;
  }

  // The pose check, then the per-level cap: only the first max_triplets
  // poses that pass, in search order (places, then orientations), go on to
  // the motion checks. The rank is found by walking the level's pairs in that
  // order up to c, each pose check memoized, so the answer depends on c and
  // the level only.
  Rejection checkPose(const AccessCandidate& c, std::size_t level) {
    const Rejection& why = poseMemo(c.place, c.orientation);
    if (why) return why;
    LevelCap& cap = caps_[level];
    const std::size_t n_o = orientations_.size();
    const std::size_t target = static_cast<std::size_t>(c.place) * n_o + static_cast<std::size_t>(c.orientation);
    for (; cap.next <= target; ++cap.next) {
      const int p = static_cast<int>(cap.next / n_o);
      const int o = static_cast<int>(cap.next % n_o);
      if (checkLevel(p, level) || checkUpright(o) || poseMemo(p, o)) continue;
      cap.within.emplace(std::make_pair(p, o), cap.kept < P_.max_triplets);
      ++cap.kept;
    }
    if (cap.within.at({c.place, c.orientation})) return keep;
    return "is beyond max_triplets (" + std::to_string(P_.max_triplets) + " poses kept at this effort)";
  }

  // The object released at its pose (the robot where the plan starts, every
  // other object where it is), settled with the bodies it touches;
  // memoized per <place, orientation>, the world restored after.
  Rejection checkSettle(const AccessCandidate& c) {
    const std::pair<int, int> k{c.place, c.orientation};
    auto it = settles_.find(k);
    if (it == settles_.end()) {
      it = settles_.emplace(k, settleRejection(world_, ctx_.object.name, pose(c), P_.max_settle_motion)).first;
    }
    return it->second;
  }

  struct LevelCap {
    std::size_t next{0};                         // next ⟨place, orientation⟩ pair to rank, place-major
    std::size_t kept{0};                         // pairs that passed so far
    std::map<std::pair<int, int>, bool> within;  // passing pair → among the first max_triplets
  };

  TaskContext& ctx_;
  const MakeAccessibleParams& P_;
  twin::World& world_;
  const twin::HumanFrames human_;
  const std::vector<EffortLevel> levels_;
  const twin::Pose X_start_;
  const std::set<std::string> robot_bodies_;
  const std::vector<twin::SupportTop> tops_;
  std::optional<MightabilityMap> fresh_map_;
  std::vector<Orientation> orientations_;
  std::vector<Place> places_;
  std::map<std::pair<int, int>, Rejection> poses_;
  std::map<std::size_t, LevelCap> caps_;
  std::map<std::pair<int, int>, Rejection> settles_;
  PickPlaceChecks checks_;
};

}  // namespace

PlanResult planMakeAccessible(TaskContext& ctx) {
  const auto t_start = std::chrono::steady_clock::now();
  PlanResult result;
  if (ctx.knowledge.placements.empty()) {
    // No candidate can exist: infeasible, though no stage ran.
    result.reason = "make_accessible: the " + ctx.object.name + " has no stable placement to put it down in";
    return result;
  }
  AccessSearch search(ctx);
  const Task<AccessCandidate> task = search.task();
  SearchResult<AccessCandidate> found = runSearch(task, SearchOptions<AccessCandidate>{}, ctx.search);
  copyReport(found, result);
  // The whole plan's time: the human's map and the candidate sets too.
  result.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  if (!found.found()) return result;
  result.plan = search.plan(*found.answer, found.report.level);
  result.status = PlanStatus::success;
  return result;
}

}  // namespace tandem::planner::detail
