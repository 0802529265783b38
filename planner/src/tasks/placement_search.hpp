#pragma once
// The pieces the constraint-hierarchy tasks that put an object down share
// (place, hide): an orientation of a stable placement, the words of their
// rejections, the clearance test of a placement pose and the memoized
// expensive motion checks (IK at the pick and the placement, the approach
// and return paths), each computed once per key so the stages stay pure
// functions of their candidates (hierarchy_stage.hpp). Private to the planner.
#include "pick_place_motion.hpp"
#include "stage_text.hpp"

#include <tandem/planner/object/object_knowledge.hpp>
#include <tandem/planner/object/stable_placements.hpp>
#include <tandem/planner/search/hierarchy_stage.hpp>

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>

namespace tandem::planner::detail {

/// A stable placement turned about the vertical.
struct PlacementOrientation {
  const StablePlacement* placement;
  double yaw;            ///< rad about the vertical
  double upright_error;  ///< rad, top vector vs world up
};

/// A stage with its name and kind, the rest to be filled in.
template <class C>
Stage<C> namedStage(const std::string& name, StageKind kind) {
  Stage<C> s;
  s.name = name;
  s.kind = kind;
  return s;
}

/// The upright test: keep `o` when its top tilts at most max_error (rad) from up.
inline Rejection uprightRejection(const PlacementOrientation& o, double max_error) {
  if (o.upright_error <= max_error) return keep;
  return "tilts its top more than " + degreesText(max_error) + " from upright";
}

/// orientations_PO: each parent once per orientation, 0..count-1 in order
/// (C::orientation set to the index). `subject` names the parents.
template <class C>
Stage<C> orientationsStage(std::size_t count, const std::string& subject) {
  Stage<C> po = namedStage<C>("orientations_PO", StageKind::generator);
  po.expand = [count](const C& parent, std::size_t) {
    std::vector<C> out(count, parent);
    for (std::size_t k = 0; k < count; ++k) out[k].orientation = static_cast<int>(k);
    return out;
  };
  po.subject = subject;
  po.when_empty = "finds no stable placement of the object";
  return po;
}

/// upright: uprightRejection of C::orientation in `orientations` (which must
/// outlive the stage); relaxable under `relaxable` ("" = never).
template <class C>
Stage<C> uprightStage(const std::vector<PlacementOrientation>& orientations, double max_error,
                      const std::string& relaxable, const std::string& subject) {
  Stage<C> up = namedStage<C>("upright", StageKind::filter);
  up.check = [&orientations, max_error](const C& c, std::size_t) {
    return uprightRejection(orientations[static_cast<std::size_t>(c.orientation)], max_error);
  };
  up.relaxable = relaxable;
  up.subject = subject;
  return up;
}

/// grasps_GL: each parent once per gripper grasp of the object, the
/// full-depth ones (knowledge.grasps) first, then the fingertip ones
/// (knowledge.fingertip_grasps), each list in its own order (C::grasp set to
/// the graspForPick index). A fingertip grasp holds the object less deeply,
/// so it is tried only after every full-depth grasp of the same candidate.
/// `subject` names the parents for the failure sentence.
template <class C>
Stage<C> graspsStage(const ObjectKnowledge& knowledge, const std::string& subject) {
  Stage<C> gl = namedStage<C>("grasps_GL", StageKind::generator);
  const std::size_t count = pickGraspCount(knowledge);
  gl.expand = [count](const C& parent, std::size_t) {
    std::vector<C> out(count, parent);
    for (std::size_t k = 0; k < count; ++k) out[k].grasp = static_cast<int>(k);
    return out;
  };
  gl.subject = subject;
  gl.when_empty = "has no gripper grasp of the object";
  return gl;
}

/// Whether `object` at X_W (world) keeps `min_clearance` (m) from every body
/// but the robot (it moves away), `support_body` and the floor: the object is
/// put there and back to X_W_start. Rejection: "is too close to <body> (under N cm)".
inline Rejection clearanceAt(twin::World& world, const std::string& object, const twin::Pose& X_W,
                             const twin::Pose& X_W_start, const std::string& support_body,
                             const std::set<std::string>& robot_bodies, double min_clearance) {
  world.setObjectPose(object, X_W);
  std::set<std::string> ignore = robot_bodies;
  ignore.insert(support_body);
  ignore.insert("floor");
  const std::vector<twin::Contact> near = world.objectContacts(object, min_clearance, ignore);
  world.setObjectPose(object, X_W_start);
  if (near.empty()) return keep;
  const std::string self = twin::objectBody(object);
  const std::string& other = near.front().body_a == self ? near.front().body_b : near.front().body_a;
  return "is too close to " + bodyLabel(other) + " (under " + centimetresText(min_clearance) + ")";
}

/// The expensive motion checks of a pick-and-place, memoized: a pick per
/// grasp (graspForPick index), a placement and its return path per
/// candidate key (the task's indices, e.g. orientation, place, grasp). A
/// placement or return check needs its grasp's pick to have passed, and a
/// return check its placement (the stages' order guarantees it).
class PickPlaceChecks {
 public:
  using Key = std::tuple<int, int, int>;

  PickPlaceChecks(MotionContext& motion, const ObjectKnowledge& knowledge, std::size_t max_grasps)
      : motion_(motion), knowledge_(knowledge), max_grasps_(max_grasps) {}

  /// IK and collision at the grasp where the object stands; at most
  /// max_grasps picks pass (the first ones asked for).
  Rejection pick(int grasp) {
    auto it = picks_.find(grasp);
    if (it == picks_.end()) {
      Memo<PickMotion> m;
      if (picked_ >= max_grasps_) {
        m.why = "is beyond max_grasps (" + std::to_string(max_grasps_) + " grasps kept)";
      } else {
        StageReport scratch;
        m.motion = planPick(motion_, graspForPick(knowledge_, static_cast<std::size_t>(grasp)), scratch);
        if (m.motion) {
          ++picked_;
        } else {
          m.why = "has " + firstReason(scratch, "no IK at the grasp");
        }
      }
      it = picks_.emplace(grasp, std::move(m)).first;
    }
    return it->second.why;
  }

  /// IK and collision at the placement X_W_place with the grasp's pick, and the carry path.
  Rejection place(const Key& key, int grasp, const twin::Pose& X_W_place) {
    const PlaceMemo& m = placeMemo(key, grasp, X_W_place);
    return m.ik_why ? m.ik_why : m.carry_why;
  }
  /// place()'s two halves, for tasks that report them as two stages: the IK
  /// and Cartesian segments at the placement, then the carry path.
  Rejection placeIk(const Key& key, int grasp, const twin::Pose& X_W_place) {
    return placeMemo(key, grasp, X_W_place).ik_why;
  }
  Rejection carry(const Key& key, int grasp, const twin::Pose& X_W_place) {
    return placeMemo(key, grasp, X_W_place).carry_why;
  }

  /// The free-space path from the start to the grasp's pre-grasp.
  Rejection approach(int grasp) {
    auto it = approach_.find(grasp);
    if (it == approach_.end()) {
      StageReport scratch;
      Rejection why;
      if (!planApproachPath(motion_, *picks_.at(grasp).motion, scratch)) {
        why = "has " + firstReason(scratch, "no path to the pre-grasp");
      }
      it = approach_.emplace(grasp, why).first;
    }
    return it->second;
  }

  /// The free-space path from the placement's retreat back to the start.
  Rejection back(const Key& key, const twin::Pose& X_W_place) {
    auto it = return_.find(key);
    if (it == return_.end()) {
      StageReport scratch;
      Rejection why;
      if (!planReturnPath(motion_, *places_.at(key).motion, X_W_place, scratch)) {
        why = "has " + firstReason(scratch, "no path back to the start");
      }
      it = return_.emplace(key, why).first;
    }
    return it->second;
  }

  /// The pick and placement motions of a candidate that passed every check.
  [[nodiscard]] const PickMotion& pickMotion(int grasp) const { return *picks_.at(grasp).motion; }
  [[nodiscard]] const PlaceMotion& placeMotion(const Key& key) const { return *places_.at(key).motion; }

 private:
  template <class M>
  struct Memo {
    std::optional<M> motion;
    Rejection why;
  };

  struct PlaceMemo {
    std::optional<PlaceMotion> motion;
    Rejection ik_why;     // no IK or no Cartesian segment at the placement
    Rejection carry_why;  // IK found, no carry path
  };

  static std::string firstReason(const StageReport& r, const std::string& fallback) {
    return r.rejections.empty() ? fallback : r.rejections.begin()->first;
  }

  const PlaceMemo& placeMemo(const Key& key, int grasp, const twin::Pose& X_W_place) {
    auto it = places_.find(key);
    if (it == places_.end()) {
      PlaceMemo m;
      StageReport ik, carry;
      m.motion = planPlace(motion_, *picks_.at(grasp).motion, X_W_place, ik, carry);
      if (!m.motion) {
        if (!ik.rejections.empty() || carry.rejections.empty()) {
          m.ik_why = "has " + firstReason(ik, "no IK at the placement");
        } else {
          m.carry_why = "has " + firstReason(carry, "no carry path");
        }
      }
      it = places_.emplace(key, std::move(m)).first;
    }
    return it->second;
  }

  MotionContext& motion_;
  const ObjectKnowledge& knowledge_;
  std::size_t max_grasps_;
  std::map<int, Memo<PickMotion>> picks_;
  std::size_t picked_{0};
  std::map<Key, PlaceMemo> places_;
  std::map<int, Rejection> approach_;
  std::map<Key, Rejection> return_;
};

/// ik_pick: IK and collision at C::grasp where `object` stands (expensive,
/// memoized in `checks`, which must outlive the stage).
template <class C>
Stage<C> pickStage(PickPlaceChecks& checks, const std::string& object) {
  Stage<C> pick = namedStage<C>("ik_pick", StageKind::filter);
  pick.check = [&checks](const C& c, std::size_t) { return checks.pick(c.grasp); };
  pick.expensive = true;
  pick.subject = "grasp of the " + object + " where it stands";
  return pick;
}

/// path_approach: the free-space path from the start to C::grasp's
/// pre-grasp (expensive, memoized in `checks`, which must outlive the stage).
template <class C>
Stage<C> approachStage(PickPlaceChecks& checks, const std::string& object) {
  Stage<C> approach = namedStage<C>("path_approach", StageKind::filter);
  approach.check = [&checks](const C& c, std::size_t) { return checks.approach(c.grasp); };
  approach.expensive = true;
  approach.subject = "pick of the " + object;
  return approach;
}

/// What every pick-and-place plan holds, from a candidate whose checks all
/// passed: task, object (motion.object), the support body, the grasp, the
/// placement pose X_W_place (world) in orientation `o`, the arm at the grasp
/// and at the placement, and the actions. The task adds its own scores;
/// Planner::plan's annotatePlan adds the grasp's index and centre offset.
inline Plan pickPlacePlan(const std::string& task, const MotionContext& motion, const std::string& support_body,
                          const twin::Pose& X_W_place, const PlacementOrientation& o, const PickMotion& pick,
                          const PlaceMotion& place) {
  Plan plan;
  plan.task = task;
  plan.object = motion.object;
  plan.support = support_body;
  plan.X_object_tool = pick.grasp->X_object_tool;
  plan.grasp_width = pick.grasp->width;
  plan.X_W_place = X_W_place;
  plan.q_grasp = pick.q_grasp;
  plan.q_place = place.q_place;
  plan.actions = buildActions(motion, pick, place);
  plan.upright_error = o.upright_error;
  return plan;
}

}  // namespace tandem::planner::detail
