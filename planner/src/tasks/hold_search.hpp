#pragma once
// The search state of holding an object in space (hold_in_space.hpp), shared
// by its three parts: the stages and the plan (hold_in_space.cpp), the
// candidate sets (hold_candidates.cpp: the hold points, the orientations,
// the grasps) and the memoized expensive checks (hold_checks.cpp: IK and
// collision at the hold, the render, the pick, approach and carry paths).
// Private to the planner.
#include "hold_in_space.hpp"

#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/planner/search/constraint_hierarchy.hpp>
#include <tandem/twin/human_body.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace tandem::planner::detail {

/// A candidate: indices into the hold points, the orientations in space and
/// the gripper grasps (-1 = not chosen yet).
struct HoldCandidate {
  int place{-1};
  int orientation{-1};
  int grasp{-1};
};

struct HoldPoint {
  Eigen::Vector3d com;               // world, m: where the object's centre of mass is held
  EffortLevel effort;                // the level the point belongs to
  EffortLevel see;                   // the human's least effort to see it
  std::optional<EffortLevel> reach;  // and to reach it (nullopt: never)
  double rank;                       // lower is tried first
  double shoulder;                   // m, nearest shoulder to the point
};

/// The search state the stages share: the fixed candidate sets and the
/// memoized expensive checks (each computed once per key, so the stages stay
/// functions of their arguments, as the flat baseline needs). Lives for one
/// planHoldInSpace call; ctx and task must outlive it.
class HoldSearch {
 public:
  /// Builds the hold points (the human's map) and the grasp order.
  HoldSearch(HoldContext& ctx, const HoldTask& task);

  /// The hierarchy's levels and stages, cheap first.
  [[nodiscard]] Task<HoldCandidate> task();

  /// Best of K: the higher visibility score (empty without the render).
  [[nodiscard]] SearchOptions<HoldCandidate> options();

  /// The plan of a candidate that passed every stage, at effort `level`.
  [[nodiscard]] Plan plan(const HoldCandidate& c, const std::string& level);

  /// The object's pose for c's point and orientation: its centre of mass at the point (world).
  [[nodiscard]] twin::Pose pose(const HoldCandidate& c) const;

 private:
  template <class M>
  struct Memo {
    std::optional<M> motion;
    Rejection why;
  };
  using PickMemo = Memo<PickMotion>;
  struct CarryMemo {
    std::vector<Eigen::VectorXd> path;
    Rejection why;
  };
  using Key = std::tuple<int, int, int>;
  static Key key(const HoldCandidate& c) { return {c.place, c.orientation, c.grasp}; }
  static std::uint64_t salt(const HoldCandidate& c) {
    return static_cast<std::uint64_t>(c.place) * 1000003ULL + static_cast<std::uint64_t>(c.orientation) * 1009ULL +
           static_cast<std::uint64_t>(c.grasp);
  }
  static std::string firstReason(const StageReport& r, const std::string& fallback) {
    return r.rejections.empty() ? fallback : r.rejections.begin()->first;
  }

  const GripperGrasp& grasp(const HoldCandidate& c) const {
    return ctx_.knowledge.grasps[static_cast<std::size_t>(c.grasp)];
  }

  // The candidate sets (hold_candidates.cpp).
  void buildGraspOrder();
  void buildPoints();
  const std::vector<int>& orientationsAt(int place);
  bool hasHandGraspFromPerson(const HoldCandidate& c) const;

  // The memoized checks (hold_checks.cpp).
  const CollisionAwareIkResult& holdIk(const HoldCandidate& c);
  VisibilityScorer& scorer();
  twin::Camera eyeFor(const HoldCandidate& c) const;
  const VisibilityScore& visibility(const HoldCandidate& c);
  PickMemo& pickMemo(int g);
  Rejection approachPath(int g);
  const CarryMemo& carryMemo(const HoldCandidate& c);

  HoldContext& ctx_;
  const HoldTask& task_;
  const ShowParams& P_;
  twin::World& world_;
  const twin::HumanFrames frames_;
  const Ability ability_;
  const std::vector<EffortLevel> levels_;
  std::vector<HoldPoint> points_;
  std::vector<std::vector<int>> level_points_;  // per level: indices into points_, best ranked first
  std::vector<int> grasp_order_;
  std::map<int, std::vector<int>> orientation_order_;
  std::map<Key, CollisionAwareIkResult> hold_ik_;
  VisibilityTarget target_;
  std::map<Key, VisibilityScore> visibility_;
  std::map<int, PickMemo> picks_;
  std::map<int, Rejection> approach_;
  std::map<Key, CarryMemo> carry_;
};

}  // namespace tandem::planner::detail
