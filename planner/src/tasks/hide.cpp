// hide (Pandey et al. 2012, §IV "Hide an object from the human": "place the
// object somewhere on a support plane, so that the human cannot see it, with
// a particular effort level. There will be no constraint about maintaining
// the object upright or reachability by the human"; §V, Fig. 10). Searched
// with the constraint hierarchy (constraint_hierarchy.hpp) at one level, the
// effort the human must not see it at: orientations PO (every stable
// placement turned about the vertical, upright ones first), the upright
// test, relaxed only when no upright placement hides the object (Fig. 10:
// "no orientation is allowing the object to put upright to hide"), places
// PL on every support top, the human's Mightability see map at the object's
// centre of mass, the placement poses (footprint and clearance), then a
// render from the eye (expensive: the map checks only the centre-of-mass
// cell, the render the whole object, drawn among everything else), grasps
// GL with IK at the pick, IK and collision at the placement, and the paths
// last (Fig. 6).
//
// Ranking: the first feasible candidate in search order, and that order
// puts the most robust hiding first: upright before lying, then the places
// the human needs the most effort to see (never seen first, DESIGN.md's
// levels otherwise), nearest the arm's base within a level (it stretches
// least there), then the grasps in ObjectKnowledge's order.
#include "human_maps.hpp"
#include "placement_search.hpp"
#include "support_places.hpp"
#include "task_search.hpp"
#include "tasks.hpp"

#include <tandem/planner/human/mightability_map.hpp>
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/planner/object/stable_placements.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace tandem::planner::detail {

namespace {

/// A candidate: indices into the orientations, places and grasps (-1 = not chosen yet).
struct HideCandidate {
  int orientation{-1};
  int place{-1};
  int grasp{-1};
};

/// A grid point on one support top.
struct TopPlace {
  std::size_t top;     // index into the tops
  Eigen::Vector2d xy;  // world, m
};

/// The see level stored for a place, as the map's byte: an EffortLevel value or kNever.
std::uint8_t seeByte(const std::optional<EffortLevel>& level) {
  return level ? static_cast<std::uint8_t>(*level) : MightabilityMap::kNever;
}

std::string fraction(double f) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << f;
  return out.str();
}

class HideSearch {
 public:
  HideSearch(HideContext& ctx, const MightabilityMap& map)
      : ctx_(ctx),
        P_(ctx.request.hide),
        world_(ctx.motion.checker.world()),
        X_start_(world_.objectPose(ctx.object.name)),
        robot_bodies_(world_.robotBodyNames()),
        tops_(world_.supportTops()),
        scene_(world_.drawList()),
        eye_(eyeCamera(ctx.human)),
        target_(visibilityTarget(world_.scene(), ctx.object.name)),
        checks_(ctx.motion, ctx.knowledge, P_.motion.max_grasps) {
    const int yaw_count = std::max(1, static_cast<int>(std::lround(2 * M_PI / P_.yaw_step)));
    for (const auto& sp : ctx.knowledge.placements) {
      const double err = uprightError(sp, ctx.object.top);
      for (int k = 0; k < yaw_count; ++k) orientations_.push_back({&sp, k * 2 * M_PI / yaw_count, err});
    }
    // Upright ones first, each group in ObjectKnowledge's order (most stable first).
    std::stable_partition(orientations_.begin(), orientations_.end(),
                          [&](const PlacementOrientation& o) { return o.upright_error <= P_.max_upright_error; });
    for (std::size_t t = 0; t < tops_.size(); ++t) {
      for (const Eigen::Vector2d& xy : gridOverTop(tops_[t], P_.grid_step)) {
        if (insidePolygon(tops_[t].polygon, xy, P_.edge_margin)) places_.push_back({t, xy});
      }
    }
    // Per stable placement: the human's least see level at the centre of
    // mass over each place (it does not depend on the yaw: the COM is above
    // the place), and the places in search order.
    const Eigen::Vector2d base = world_.scene().robot.base_pose.translation().head<2>();
    const auto& placements = ctx.knowledge.placements;
    see_.resize(placements.size());
    order_.resize(placements.size());
    for (std::size_t p = 0; p < placements.size(); ++p) {
      for (const TopPlace& pl : places_) {
        const Eigen::Vector3d com(pl.xy.x(), pl.xy.y(), tops_[pl.top].z + P_.drop_height + placements[p].com_height);
        see_[p].push_back(seeByte(map.leastAt(Ability::see, com)));
      }
      std::vector<int>& order = order_[p];
      order.resize(places_.size());
      std::iota(order.begin(), order.end(), 0);
      const std::vector<std::uint8_t>& see = see_[p];
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const auto sa = see[static_cast<std::size_t>(a)], sb = see[static_cast<std::size_t>(b)];
        if (sa != sb) return sa > sb;  // kNever (0xFF) first
        return (places_[static_cast<std::size_t>(a)].xy - base).norm() <
               (places_[static_cast<std::size_t>(b)].xy - base).norm();
      });
    }
  }

  [[nodiscard]] Task<HideCandidate> task() {
    const std::string& obj = ctx_.object.name;
    const std::string& human = ctx_.human.name;
    std::string supports;
    for (std::size_t t = 0; t < tops_.size(); ++t) {
      supports += (t == 0 ? "" : t + 1 == tops_.size() ? " or " : ", ") + bodyLabel(tops_[t].body);
    }
    Task<HideCandidate> t;
    t.levels = {std::string(effortName(Ability::see, P_.effort))};
    t.relax_order = {"upright"};

    t.stages.push_back(orientationsStage<HideCandidate>(orientations_.size(), "search for the " + obj));
    t.stages.push_back(
        uprightStage<HideCandidate>(orientations_, P_.max_upright_error, "upright", "orientation of the " + obj));

    Stage<HideCandidate> pl = namedStage<HideCandidate>("places_PL", StageKind::generator);
    pl.expand = [this](const HideCandidate& parent, std::size_t) {
      std::vector<HideCandidate> out;
      for (const int k : order_[placementIndex(parent)]) out.push_back({parent.orientation, k, parent.grasp});
      return out;
    };
    pl.subject = "orientation of the " + obj;
    pl.when_empty = "has no place on a support's top (grid " + centimetresText(P_.grid_step) + ", edge margin " +
                    centimetresText(P_.edge_margin) + ")";
    t.stages.push_back(pl);

    Stage<HideCandidate> hidden = namedStage<HideCandidate>("unseen_PL", StageKind::filter);
    hidden.check = [this, human](const HideCandidate& c, std::size_t) -> Rejection {
      if (unseen(c)) return keep;
      const std::uint8_t see = see_[placementIndex(c)][static_cast<std::size_t>(c.place)];
      return "is seen by " + human + " at effort " +
             std::string(effortName(Ability::see, static_cast<EffortLevel>(see)));
    };
    hidden.subject = "place on " + supports;
    t.stages.push_back(hidden);

    Stage<HideCandidate> poses = namedStage<HideCandidate>("placement_poses", StageKind::filter);
    poses.check = [this](const HideCandidate& c, std::size_t) { return checkPose(c); };
    poses.subject = "place hidden from " + human + " at effort {level}";
    t.stages.push_back(poses);

    Stage<HideCandidate> render = namedStage<HideCandidate>("visibility_render", StageKind::filter);
    render.check = [this, human](const HideCandidate& c, std::size_t) -> Rejection {
      if (visibility(c).visible_fraction <= P_.max_visible_fraction) return keep;
      return "shows more than " + fraction(P_.max_visible_fraction) + " of the object to " + human + "'s eye";
    };
    render.expensive = true;
    render.subject = "placement pose of the " + obj + " the map hides from " + human;
    t.stages.push_back(render);

    t.stages.push_back(graspsStage<HideCandidate>(ctx_.knowledge, "hidden placement pose of the " + obj));
    t.stages.push_back(pickStage<HideCandidate>(checks_, obj));

    Stage<HideCandidate> ik = namedStage<HideCandidate>("ik_place", StageKind::filter);
    ik.check = [this](const HideCandidate& c, std::size_t) { return checks_.place(key(c), c.grasp, pose(c)); };
    ik.expensive = true;
    ik.subject = "grasp of the " + obj + " at a hidden placement";
    t.stages.push_back(ik);

    t.stages.push_back(approachStage<HideCandidate>(checks_, obj));

    Stage<HideCandidate> back = namedStage<HideCandidate>("path_return", StageKind::filter);
    back.check = [this](const HideCandidate& c, std::size_t) { return checks_.back(key(c), pose(c)); };
    back.expensive = true;
    back.subject = "hidden placement of the " + obj;
    t.stages.push_back(back);
    return t;
  }

  /// The object's pose for c's orientation and place (world).
  [[nodiscard]] twin::Pose pose(const HideCandidate& c) const {
    const PlacementOrientation& o = orientation(c);
    const TopPlace& p = places_[static_cast<std::size_t>(c.place)];
    twin::Pose X = rotatedAboutVertical(*o.placement, o.yaw);
    X.translation() += Eigen::Vector3d(p.xy.x(), p.xy.y(), tops_[p.top].z + P_.drop_height);
    return X;
  }

  [[nodiscard]] Plan plan(const HideCandidate& c) {
    Plan plan = pickPlacePlan("hide", ctx_.motion, tops_[places_[static_cast<std::size_t>(c.place)].top].body, pose(c),
                              orientation(c), checks_.pickMotion(c.grasp), checks_.placeMotion(key(c)));
    const std::uint8_t see = see_[placementIndex(c)][static_cast<std::size_t>(c.place)];
    if (see != MightabilityMap::kNever) plan.effort_see = effortName(Ability::see, static_cast<EffortLevel>(see));
    const VisibilityScore& vs = visibility(c);
    plan.visibility_score = vs.score;
    plan.visible_fraction = vs.visible_fraction;
    return plan;
  }

 private:
  using Key = PickPlaceChecks::Key;
  static Key key(const HideCandidate& c) { return {c.orientation, c.place, c.grasp}; }

  [[nodiscard]] const PlacementOrientation& orientation(const HideCandidate& c) const {
    return orientations_[static_cast<std::size_t>(c.orientation)];
  }
  [[nodiscard]] std::size_t placementIndex(const HideCandidate& c) const {
    return static_cast<std::size_t>(orientation(c).placement - ctx_.knowledge.placements.data());
  }

  Rejection checkPose(const HideCandidate& c) {
    const std::pair<int, int> k{c.orientation, c.place};
    auto it = poses_.find(k);
    if (it == poses_.end()) {
      const PlacementOrientation& o = orientation(c);
      const TopPlace& p = places_[static_cast<std::size_t>(c.place)];
      const twin::SupportTop& top = tops_[p.top];
      Rejection why;
      if (!footprintInside(footprintAt(*o.placement, o.yaw, p.xy), top.polygon, P_.edge_margin)) {
        why = "puts the footprint over the support's edge";
      } else {
        why = clearanceAt(world_, ctx_.object.name, pose(c), X_start_, top.body, robot_bodies_, P_.min_clearance);
      }
      it = poses_.emplace(k, why).first;
    }
    return it->second;
  }

  /// The render from the eye of the object at c's pose among everything else
  /// as the search found the world (the robot where the plan returns it),
  /// once per orientation and place. Renders come in batches (one
  /// framebuffer and readback each): c's place and the next places of its
  /// orientation, in search order, that pass the cheaper stages before this
  /// one. The EGL context is made on first use, or kept by the Planner.
  const VisibilityScore& visibility(const HideCandidate& c) {
    const std::pair<int, int> k{c.orientation, c.place};
    auto it = renders_.find(k);
    if (it != renders_.end()) return it->second;
    std::vector<int> batch{c.place};
    const std::vector<int>& order = order_[placementIndex(c)];
    auto at = std::find(order.begin(), order.end(), c.place);
    for (++at; at != order.end() && batch.size() < kRenderBatch; ++at) {
      const HideCandidate next{c.orientation, *at, -1};
      if (renders_.contains({c.orientation, *at}) || !unseen(next) || checkPose(next)) continue;
      batch.push_back(*at);
    }
    std::vector<twin::Pose> poses;
    for (const int p : batch) poses.push_back(pose({c.orientation, p, -1}));
    const std::vector<VisibilityScore> scores = scorer().score(target_, poses, eye_);
    for (std::size_t i = 0; i < batch.size(); ++i)
      renders_.emplace(std::pair<int, int>{c.orientation, batch[i]}, scores[i]);
    return renders_.at(k);
  }

  // The Planner's eye renderer, on this plan's scene from the first render on.
  VisibilityScorer& scorer() {
    if (!scene_set_) {
      ctx_.scorer->setScene(scene_);
      scene_set_ = true;
    }
    return *ctx_.scorer;
  }

  /// The map's verdict on c's place for c's orientation: unseen at the task's effort.
  [[nodiscard]] bool unseen(const HideCandidate& c) const {
    const std::uint8_t see = see_[placementIndex(c)][static_cast<std::size_t>(c.place)];
    return see == MightabilityMap::kNever || see > static_cast<std::uint8_t>(P_.effort);
  }

  static constexpr std::size_t kRenderBatch = 32;

  HideContext& ctx_;
  const HideParams& P_;
  twin::World& world_;
  const twin::Pose X_start_;
  const std::set<std::string> robot_bodies_;
  const std::vector<twin::SupportTop> tops_;
  const twin::DrawList scene_;
  const twin::Camera eye_;
  const VisibilityTarget target_;
  std::vector<PlacementOrientation> orientations_;
  std::vector<TopPlace> places_;
  std::vector<std::vector<std::uint8_t>> see_;  // [placement][place]
  std::vector<std::vector<int>> order_;         // [placement]: places in search order
  std::map<std::pair<int, int>, Rejection> poses_;
  bool scene_set_{false};
  std::map<std::pair<int, int>, VisibilityScore> renders_;
  PickPlaceChecks checks_;
};

}  // namespace

PlanResult planHideTask(HideContext& ctx) {
  PlanResult result;
  twin::World& world = ctx.motion.checker.world();
  // The map ignores the object itself (it is about to move) and the robot (it moves away).
  MightabilityOptions map_options;
  map_options.ignore = {twin::objectBody(ctx.object.name)};
  std::optional<MightabilityMap> fresh_map;
  const MightabilityMap& map = humanMap(ctx.kept_maps, ctx.human.name, ctx.object.name, world, map_options, fresh_map);
  HideSearch search(ctx, map);
  const Task<HideCandidate> task = search.task();
  const SearchResult<HideCandidate> found = runSearch(task, SearchOptions<HideCandidate>{}, ctx.search);
  copyReport(found, result);
  if (!found.found()) return result;
  result.plan = search.plan(*found.answer);
  result.plan->relaxed = found.report.relaxed;
  result.status = PlanStatus::success;
  return result;
}

}  // namespace tandem::planner::detail
