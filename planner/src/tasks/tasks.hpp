#pragma once
// Entry points of the individual tasks, called by Planner::plan. Private.
#include <tandem/planner/tasks/planner.hpp>

#include "pick_place_motion.hpp"

#include <tandem/planner/human/mightability_map.hpp>
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/planner/kinematics/panda_ik.hpp>
#include <tandem/planner/kinematics/robot_model.hpp>

#include <map>
#include <memory>
#include <string>
#include <utility>

namespace tandem::planner::detail {

/// The human's Mightability maps a Planner keeps between make_accessible
/// and hide plans, one per (human, object) since a map ignores the object it moves.
struct KeptMaps {
  struct Entry {
    MightabilityMap map;
    std::string statics;  ///< staticsSignature() of the scene it was built in
  };
  std::map<std::pair<std::string, std::string>, Entry> entries;
};

struct TaskContext {
  const TaskRequest& request;
  const twin::ObjectSpec& object;
  const twin::HumanSpec& human;  ///< with its pose as currently believed
  const ObjectKnowledge& knowledge;
  MotionContext& motion;
  KeptMaps* kept_maps{nullptr};  ///< null: every plan builds its maps afresh
  SearchMode search{SearchMode::hierarchy};
};

/// make_accessible: the object on a support top where ctx.human sees and
/// reaches it with the least effort, searched with the constraint hierarchy
/// (levels: the human's reach efforts, least first); the result's stages are
/// the hierarchy report's, a failure's reason its failure sentence.
[[nodiscard]] PlanResult planMakeAccessible(TaskContext& ctx);

/// What place needs: no human; the support is request.support.
struct PlaceContext {
  const TaskRequest& request;
  const twin::ObjectSpec& object;
  const ObjectKnowledge& knowledge;
  MotionContext& motion;
  SearchMode search{SearchMode::hierarchy};
};

/// place: the object on the support named by request.support, inside
/// request.place's region, searched with the constraint hierarchy; the
/// result's stages are the hierarchy report's, the plan's `relaxed` its
/// relaxed constraints, a failure's reason its failure sentence.
[[nodiscard]] PlanResult planPlaceTask(PlaceContext& ctx);

/// What hide needs: the human it hides the object from (pose as currently
/// believed) and the Planner's kept Mightability maps (null: built afresh).
struct HideContext {
  const TaskRequest& request;
  const twin::ObjectSpec& object;
  const twin::HumanSpec& human;
  const ObjectKnowledge& knowledge;
  MotionContext& motion;
  KeptMaps* kept_maps{nullptr};
  SearchMode search{SearchMode::hierarchy};
  /// The Planner's render of the human's view (its EGL context is made once
  /// per Planner); the plan sets its scene. Not null.
  VisibilityScorer* scorer{nullptr};
};

/// hide: the object on a support top where request.hide.effort does not let
/// the human see it (the Mightability see map at its centre of mass, then a
/// render from the eye), upright when one hides it, searched with the
/// constraint hierarchy; reported as planPlaceTask's.
[[nodiscard]] PlanResult planHideTask(HideContext& ctx);

/// What pregrasp_rotate needs besides the motion context: no human, the
/// arm's model and its analytic IK (null for an arm that is not Panda-class).
struct PregraspContext {
  const TaskRequest& request;
  const twin::ObjectSpec& object;
  const ObjectKnowledge& knowledge;
  MotionContext& motion;
  const RobotModel& model;
  const PandaIk* ik;
  std::string ik_missing;     ///< why ik is null
  GripperGeometry gripper{};  ///< the hand's box model (turning grasps must clear the support with it)
};

[[nodiscard]] PlanResult planPregraspRotate(PregraspContext& ctx);

/// What show and give need: the human (pose as believed), the kept maps and
/// the search mode; the task's params are request.show or request.give.
struct HoldContext {
  const TaskRequest& request;
  const twin::ObjectSpec& object;
  const twin::HumanSpec& human;
  const ObjectKnowledge& knowledge;
  MotionContext& motion;
  KeptMaps* kept_maps{nullptr};  ///< null: every plan builds its map afresh
  SearchMode search{SearchMode::hierarchy};
  /// The render of the human's view (its EGL context is made once per
  /// Planner); the scene is set for each candidate. Not null.
  VisibilityScorer* scorer{nullptr};
};

/// show: the object held up in front of the human (hold_in_space.hpp).
[[nodiscard]] PlanResult planShow(HoldContext& ctx);
/// give: show's hold, reachable by the human, with room for the human's hand.
[[nodiscard]] PlanResult planGive(HoldContext& ctx);

/// The payload margin (kg) and its limiting joint at q with `object` held at
/// X_object_tool (Chang & Pollard §IV-B), into plan.payload_margin_kg and
/// plan.limiting_joint.
void setPayloadMargin(const RobotModel& model, const twin::ObjectSpec& object, const twin::Pose& X_object_tool,
                      const Eigen::VectorXd& q, Plan& plan);

}  // namespace tandem::planner::detail
