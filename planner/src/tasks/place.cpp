// place (Pandey et al. 2012, §IV: "place: on a named support or region"):
// put the object on the support the step names, optionally inside a region
// of its top, its top kept upright. Searched with the constraint hierarchy
// (constraint_hierarchy.hpp) at one level, "none", since no human is
// involved: orientations PO, the upright test (relaxable as "upright"),
// places PL on the named top, the placement poses (footprint and clearance),
// grasps GL with IK at the pick, then IK and collision at the placement and
// the paths last (expensive, Fig. 6).
#include "placement_search.hpp"
#include "support_places.hpp"
#include "task_search.hpp"
#include "tasks.hpp"

#include <tandem/planner/object/stable_placements.hpp>

#include <algorithm>
#include <cmath>

namespace tandem::planner::detail {

namespace {

/// A candidate: indices into the orientations, places and grasps (-1 = not chosen yet).
struct PlaceCandidate {
  int orientation{-1};
  int place{-1};
  int grasp{-1};
};

using Orientation = PlacementOrientation;

bool insideRegion(const PlaceParams& P, const Eigen::Vector2d& p) {
  return p.x() >= P.region_min_x && p.x() <= P.region_max_x && p.y() >= P.region_min_y && p.y() <= P.region_max_y;
}

bool hasRegion(const PlaceParams& P) {
  return std::isfinite(P.region_min_x) || std::isfinite(P.region_min_y) || std::isfinite(P.region_max_x) ||
         std::isfinite(P.region_max_y);
}

/// The search state the stages share: the fixed candidate sets and the
/// memoized results of the expensive motion checks (each computed once per
/// key, so the stages stay functions of their arguments).
class PlaceSearch {
 public:
  PlaceSearch(PlaceContext& ctx, const twin::SupportTop& top)
      : ctx_(ctx),
        P_(ctx.request.place),
        top_(top),
        world_(ctx.motion.checker.world()),
        X_start_(world_.objectPose(ctx.object.name)),
        robot_bodies_(world_.robotBodyNames()),
        checks_(ctx.motion, ctx.knowledge, P_.motion.max_grasps) {
    const int yaw_count = std::max(1, static_cast<int>(std::lround(2 * M_PI / P_.yaw_step)));
    for (const auto& sp : ctx.knowledge.placements) {
      const double err = uprightError(sp, ctx.object.top);
      for (int k = 0; k < yaw_count; ++k) orientations_.push_back({&sp, k * 2 * M_PI / yaw_count, err});
    }
    // The most upright first (matters once `upright` is relaxed).
    std::stable_sort(orientations_.begin(), orientations_.end(),
                     [](const Orientation& a, const Orientation& b) { return a.upright_error < b.upright_error; });
    for (const Eigen::Vector2d& xy : gridOverTop(top_, P_.grid_step)) {
      if (insidePolygon(top_.polygon, xy, P_.edge_margin) && insideRegion(P_, xy)) places_.push_back(xy);
    }
    // Nearest the arm's base first: the arm stretches least there.
    const Eigen::Vector2d base = world_.scene().robot.base_pose.translation().head<2>();
    std::stable_sort(places_.begin(), places_.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (a - base).norm() < (b - base).norm();
    });
  }

  [[nodiscard]] Task<PlaceCandidate> task() {
    const std::string& obj = ctx_.object.name;
    const std::string support = top_.body.substr(top_.body.find('/') + 1);
    Task<PlaceCandidate> t;
    t.levels = {"none"};
    if (P_.relax_upright) t.relax_order = {"upright"};

    t.stages.push_back(orientationsStage<PlaceCandidate>(orientations_.size(), "search for the " + obj));
    t.stages.push_back(uprightStage<PlaceCandidate>(orientations_, P_.max_upright_error,
                                                    P_.relax_upright ? "upright" : "", "orientation of the " + obj));

    Stage<PlaceCandidate> pl = namedStage<PlaceCandidate>("places_PL", StageKind::generator);
    pl.expand = [this](const PlaceCandidate& parent, std::size_t) {
      std::vector<PlaceCandidate> out;
      for (std::size_t k = 0; k < places_.size(); ++k)
        out.push_back({parent.orientation, static_cast<int>(k), parent.grasp});
      return out;
    };
    pl.subject = "orientation of the " + obj;
    pl.when_empty = "has no place on " + support + "'s top" + (hasRegion(P_) ? " inside the region" : "") + " (grid " +
                    centimetresText(P_.grid_step) + ", edge margin " + centimetresText(P_.edge_margin) + ")";
    t.stages.push_back(pl);

    Stage<PlaceCandidate> poses = namedStage<PlaceCandidate>("placement_poses", StageKind::filter);
    poses.check = [this](const PlaceCandidate& c, std::size_t) { return checkPose(c); };
    poses.subject = "place on " + support;
    t.stages.push_back(poses);

    t.stages.push_back(graspsStage<PlaceCandidate>(ctx_.knowledge, "placement pose of the " + obj));
    t.stages.push_back(pickStage<PlaceCandidate>(checks_, obj));

    Stage<PlaceCandidate> ik = namedStage<PlaceCandidate>("ik_place", StageKind::filter);
    ik.check = [this](const PlaceCandidate& c, std::size_t) { return checkPlace(c); };
    ik.expensive = true;
    ik.subject = "grasp of the " + obj + " at its placement on " + support;
    t.stages.push_back(ik);

    t.stages.push_back(approachStage<PlaceCandidate>(checks_, obj));

    Stage<PlaceCandidate> back = namedStage<PlaceCandidate>("path_return", StageKind::filter);
    back.check = [this](const PlaceCandidate& c, std::size_t) { return checkReturn(c); };
    back.expensive = true;
    back.subject = "placement of the " + obj + " on " + support;
    t.stages.push_back(back);
    return t;
  }

  /// The object's pose for c's orientation and place (world).
  [[nodiscard]] twin::Pose pose(const PlaceCandidate& c) const {
    const Orientation& o = orientations_[static_cast<std::size_t>(c.orientation)];
    const Eigen::Vector2d& xy = places_[static_cast<std::size_t>(c.place)];
    twin::Pose X = rotatedAboutVertical(*o.placement, o.yaw);
    X.translation() += Eigen::Vector3d(xy.x(), xy.y(), top_.z + P_.drop_height);
    return X;
  }

  [[nodiscard]] Plan plan(const PlaceCandidate& c) {
    const Orientation& o = orientations_[static_cast<std::size_t>(c.orientation)];
    return pickPlacePlan("place", ctx_.motion, top_.body, pose(c), o, checks_.pickMotion(c.grasp),
                         checks_.placeMotion(key(c)));
  }

 private:
  static PickPlaceChecks::Key key(const PlaceCandidate& c) { return {c.orientation, c.place, c.grasp}; }

  Rejection checkPose(const PlaceCandidate& c) {
    const Orientation& o = orientations_[static_cast<std::size_t>(c.orientation)];
    const Eigen::Vector2d& xy = places_[static_cast<std::size_t>(c.place)];
    const std::vector<Eigen::Vector2d> fp = footprintAt(*o.placement, o.yaw, xy);
    if (!footprintInside(fp, top_.polygon, P_.edge_margin)) return "puts the footprint over the support's edge";
    for (const auto& v : fp) {
      if (!insideRegion(P_, v)) return "puts the footprint outside the region";
    }
    // The robot moves away; everything else must stay min_clearance off.
    return clearanceAt(world_, ctx_.object.name, pose(c), X_start_, top_.body, robot_bodies_, P_.min_clearance);
  }

  Rejection checkPlace(const PlaceCandidate& c) { return checks_.place(key(c), c.grasp, pose(c)); }
  Rejection checkReturn(const PlaceCandidate& c) { return checks_.back(key(c), pose(c)); }

  PlaceContext& ctx_;
  const PlaceParams& P_;
  const twin::SupportTop& top_;
  twin::World& world_;
  const twin::Pose X_start_;
  const std::set<std::string> robot_bodies_;
  std::vector<Orientation> orientations_;
  std::vector<Eigen::Vector2d> places_;
  PickPlaceChecks checks_;
};

}  // namespace

PlanResult planPlaceTask(PlaceContext& ctx) {
  PlanResult result;
  twin::World& world = ctx.motion.checker.world();
  const std::string body = twin::supportBody(ctx.request.support);
  const std::vector<twin::SupportTop> tops = world.supportTops();
  const auto top = std::find_if(tops.begin(), tops.end(), [&](const twin::SupportTop& t) { return t.body == body; });
  if (top == tops.end()) {
    // The scenario loader accepts an object as the support; its top is not planned on yet.
    result.status = PlanStatus::precondition;
    result.reason = "place: '" + ctx.request.support + "' has no support top to place on (only supports are planned)";
    return result;
  }
  PlaceSearch search(ctx, *top);
  const Task<PlaceCandidate> task = search.task();
  SearchResult<PlaceCandidate> found = runSearch(task, SearchOptions<PlaceCandidate>{}, ctx.search);
  copyReport(found, result);
  if (!found.found()) return result;
  result.plan = search.plan(*found.answer);
  result.plan->relaxed = found.report.relaxed;
  result.status = PlanStatus::success;
  return result;
}

}  // namespace tandem::planner::detail
