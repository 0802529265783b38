// The candidate sets of holding an object in space (hold_search.hpp): the
// hold points in front of the human's eye, the object's orientations in
// space at a point, and the gripper grasps in the order they are tried.
#include "hold_search.hpp"

#include "human_maps.hpp"

#include <tandem/planner/human/alignment.hpp>

#include <algorithm>
#include <cmath>

namespace tandem::planner::detail {

namespace {

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

}  // namespace

HoldSearch::HoldSearch(HoldContext& ctx, const HoldTask& task)
    : ctx_(ctx),
      task_(task),
      P_(*task.params),
      world_(ctx.motion.checker.world()),
      frames_(twin::humanFrames(ctx.human)),
      ability_(task.reach ? Ability::reach : Ability::see),
      levels_(levelsOf(ability_)) {
  buildPoints();
  buildGraspOrder();
}

// The gripper grasps in the order the grasps_GL stage tries them.
void HoldSearch::buildGraspOrder() {
  grasp_order_.reserve(ctx_.knowledge.grasps.size());
  if (task_.simultaneous) {
    // The grasps with a compatible hand grasp, the best pair's first
    // (pairs are sorted by score: room for the hand counts in it).
    std::vector<bool> seen(ctx_.knowledge.grasps.size(), false);
    for (const SimultaneousPair& pair : ctx_.knowledge.simultaneous) {
      if (pair.gripper < seen.size() && !seen[pair.gripper]) {
        seen[pair.gripper] = true;
        grasp_order_.push_back(static_cast<int>(pair.gripper));
      }
    }
  } else {
    for (std::size_t g = 0; g < ctx_.knowledge.grasps.size(); ++g) grasp_order_.push_back(static_cast<int>(g));
  }
}

// The hold points: a grid in a box in front of the eye (x forward and y to
// the side in the horizontal, z up), each kept when the robot may reach it
// and the human sees it (give: and reaches it) at some level.
void HoldSearch::buildPoints() {
  MightabilityOptions map_options;
  map_options.ignore = {twin::objectBody(ctx_.object.name)};
  std::optional<MightabilityMap> fresh;
  const MightabilityMap& map = humanMap(ctx_.kept_maps, ctx_.human.name, ctx_.object.name, world_, map_options, fresh);
  const twin::Pose& X_W_eye = frames_.X_W_eye;
  const Eigen::Vector3d eye = X_W_eye.translation();
  Eigen::Vector3d forward = X_W_eye.linear().col(0);
  forward.z() = 0.0;
  forward = forward.norm() > 1e-9 ? forward.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d side = up.cross(forward);
  const Eigen::Vector3d base = ctx_.motion.checker.baseInWorld().translation();
  const double step = P_.grid_step;
  const auto count = [step](double lo, double hi) { return static_cast<int>(std::floor((hi - lo) / step + 1e-9)); };
  for (int i = 0; i <= count(P_.min_distance, P_.max_distance); ++i) {
    for (int j = 0; j <= count(-P_.half_width, P_.half_width); ++j) {
      for (int k = 0; k <= count(-P_.below_eye, P_.above_eye); ++k) {
        const Eigen::Vector3d p = eye + (P_.min_distance + i * step) * forward + (-P_.half_width + j * step) * side +
                                  (-P_.below_eye + k * step) * up;
        if ((p - base).norm() > P_.robot_reach) continue;
        const std::optional<EffortLevel> see = map.leastAt(Ability::see, p);
        if (!see) continue;
        const std::optional<EffortLevel> reach = map.leastAt(Ability::reach, p);
        if (task_.reach && !reach) continue;
        const double d = (p - eye).norm();
        const double rank = angleBetween(p - eye, X_W_eye.linear().col(0)) + std::abs(d - P_.hold_distance);
        const double shoulder = std::min((frames_.shoulders[0] - p).norm(), (frames_.shoulders[1] - p).norm());
        const EffortLevel effort = task_.reach ? std::max(*see, *reach) : *see;
        points_.push_back({p, effort, *see, reach, rank, shoulder});
      }
    }
  }
  level_points_.assign(levels_.size(), {});
  std::vector<int> order(points_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return points_[static_cast<std::size_t>(a)].rank < points_[static_cast<std::size_t>(b)].rank;
  });
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    for (int k : order) {
      if (level_points_[l].size() >= P_.max_places) break;
      if (points_[static_cast<std::size_t>(k)].effort == levels_[l]) level_points_[l].push_back(k);
    }
  }
}

// Every orientation in space at a point, the best aligned (Φ + θ) first.
const std::vector<int>& HoldSearch::orientationsAt(int place) {
  auto it = orientation_order_.find(place);
  if (it != orientation_order_.end()) return it->second;
  const auto& qs = ctx_.knowledge.space_orientations;
  std::vector<std::pair<double, int>> keyed;
  keyed.reserve(qs.size());
  for (std::size_t o = 0; o < qs.size(); ++o) {
    const AlignmentAngles a = objectAlignment(ctx_.object, pose({place, static_cast<int>(o), -1}), frames_.X_W_eye);
    keyed.emplace_back(a.front_angle + a.top_angle, static_cast<int>(o));
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> order;
  for (const auto& [cost, o] : keyed) {
    if (order.size() >= P_.max_orientations) break;
    order.push_back(o);
  }
  return orientation_order_.emplace(place, std::move(order)).first->second;
}

twin::Pose HoldSearch::pose(const HoldCandidate& c) const {
  const Eigen::Matrix3d R =
      ctx_.knowledge.space_orientations[static_cast<std::size_t>(c.orientation)].toRotationMatrix();
  twin::Pose X = twin::Pose::Identity();
  X.linear() = R;
  X.translation() = points_[static_cast<std::size_t>(c.place)].com - R * ctx_.object.com;
  return X;
}

bool HoldSearch::hasHandGraspFromPerson(const HoldCandidate& c) const {
  const twin::Pose X = pose(c);
  const Eigen::Vector3d com = X * ctx_.object.com;
  const Eigen::Vector3d& s0 = frames_.shoulders[0];
  const Eigen::Vector3d& s1 = frames_.shoulders[1];
  const Eigen::Vector3d shoulder = (s0 - com).norm() < (s1 - com).norm() ? s0 : s1;
  const Eigen::Vector3d from_person = com - shoulder;
  for (const SimultaneousPair& pair : ctx_.knowledge.simultaneous) {
    if (pair.gripper != static_cast<std::size_t>(c.grasp) || pair.hand >= ctx_.knowledge.hand_grasps.size()) continue;
    const Eigen::Vector3d approach = X.linear() * ctx_.knowledge.hand_grasps[pair.hand].X_object_hand.linear().col(2);
    if (angleBetween(approach, from_person) <= task_.max_hand_approach_angle) return true;
  }
  return false;
}

}  // namespace tandem::planner::detail
