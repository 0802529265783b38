#pragma once
// Configurations and motions of a pick-and-place, shared by the tasks that
// move an object: collision-aware IK at the grasp and the placement,
// straight-line Cartesian segments for the approach, lift, place and
// retreat, and RRTConnect paths through free space between them. Private to
// the planner.
#include <tandem/planner/collision/arm_checker.hpp>
#include <tandem/planner/collision/collision_aware_ik.hpp>
#include <tandem/planner/kinematics/numeric_ik.hpp>
#include <tandem/planner/motion/joint_path.hpp>
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/planner/tasks/plan.hpp>
#include <tandem/planner/tasks/task_params.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tandem::planner::detail {

/// Restores the world's mutable state when a check leaves scope.
class WorldGuard {
 public:
  explicit WorldGuard(twin::World& w) : world_(w), saved_(w.snapshot()) {}
  ~WorldGuard() { world_.restore(saved_); }
  WorldGuard(const WorldGuard&) = delete;
  WorldGuard& operator=(const WorldGuard&) = delete;

 private:
  twin::World& world_;
  twin::Snapshot saved_;
};

/// The checker's validity test as a StateValidity (the checker must outlive it).
inline StateValidity validity(ArmChecker& chk) {
  return [&chk](const Eigen::VectorXd& q) { return chk.valid(q); };
}

/// Everything the motion stages need; references outlive the call.
struct MotionContext {
  ArmChecker& checker;
  const IkOptions& ik;
  const JointPathOptions& path;  ///< max_check_step: the collision-check resolution of every motion
  const MotionParams& params;
  Eigen::VectorXd velocity_limits;  ///< per chain joint
  Eigen::VectorXd q_start;          ///< the arm where the plan starts
  std::string object;               ///< the object being moved
  std::string start_support;        ///< body it rests on at the start ("" if none)
  std::uint64_t seed{0};
  /// Per chain joint (rad/s²); empty = defaultAccelerationLimits for the robot.
  Eigen::VectorXd acceleration_limits{};
};

/// The pick half: grasp at the object's current pose.
struct PickMotion {
  const GripperGrasp* grasp{nullptr};
  Eigen::VectorXd q_pregrasp, q_grasp, q_lift;
  std::vector<Eigen::VectorXd> approach_segment;  ///< Cartesian: q_pregrasp … q_grasp
  std::vector<Eigen::VectorXd> lift_segment;      ///< Cartesian, held: q_grasp … q_lift
  std::vector<Eigen::VectorXd> approach_path;     ///< RRTConnect: q_start … q_pregrasp; empty until planned
};

/// The place half: release at X_W_place.
struct PlaceMotion {
  Eigen::VectorXd q_preplace, q_place, q_retreat;
  std::vector<Eigen::VectorXd> place_segment;    ///< Cartesian, held: q_preplace … q_place
  std::vector<Eigen::VectorXd> retreat_segment;  ///< Cartesian: q_place … q_retreat
  std::vector<Eigen::VectorXd> carry_path;       ///< RRTConnect, held: q_lift … q_preplace
  std::vector<Eigen::VectorXd> return_path;      ///< RRTConnect: q_retreat … q_start; empty until planned
};

/// Collision-aware IK and the Cartesian approach and lift for the pick with
/// `grasp` (no free-space path yet); rejections are counted in the stage
/// report. The world is left as found.
[[nodiscard]] std::optional<PickMotion> planPick(MotionContext& ctx, const GripperGrasp& grasp, StageReport& ik_stage);

/// The RRTConnect path from the start to the pick's pre-grasp, gripper open;
/// found once per pick and kept in it. Costly, so it runs only for a pick
/// that has a feasible placement.
[[nodiscard]] bool planApproachPath(MotionContext& ctx, PickMotion& pick, StageReport& path_stage);

/// Collision-aware IK, the Cartesian place and retreat segments, and the
/// carry path (RRTConnect, object held) for placing with the pick's grasp.
[[nodiscard]] std::optional<PlaceMotion> planPlace(MotionContext& ctx, const PickMotion& pick,
                                                   const twin::Pose& X_W_place, StageReport& ik_stage,
                                                   StageReport& path_stage);

/// The path from the retreat back to the start configuration, so the arm
/// withdraws and leaves the object to the human. The object stays placed.
[[nodiscard]] bool planReturnPath(MotionContext& ctx, PlaceMotion& place, const twin::Pose& X_W_place,
                                  StageReport& path_stage);

/// A free-space path (RRTConnect) from → to with the gripper open, nothing
/// held and the object at X_W_object, counted and timed in `stage`
/// (`failure` names a rejection); `salt` varies the random stream.
[[nodiscard]] std::optional<std::vector<Eigen::VectorXd>> planFreeArmPath(
    MotionContext& ctx, const Eigen::VectorXd& from, const Eigen::VectorXd& to, const twin::Pose& X_W_object,
    std::uint64_t salt, StageReport& stage, const std::string& failure);

/// `waypoints` timed within the velocity and acceleration limits
/// (timeParametrizeTrapezoidal), at `velocity_scale` of the velocity limits.
[[nodiscard]] twin::JointTrajectory timedTrajectory(const MotionContext& ctx,
                                                    const std::vector<Eigen::VectorXd>& waypoints,
                                                    double velocity_scale);

/// The executable actions: open, approach, grasp, lift, carry, place, release, retreat,
/// and return (when a return path was planned), each trajectory timed within
/// the velocity and acceleration limits (timeParametrizeTrapezoidal).
[[nodiscard]] std::vector<twin::PlanAction> buildActions(const MotionContext& ctx, const PickMotion& pick,
                                                         const PlaceMotion& place);

/// A joint path backwards (the retreat along an approach's waypoints).
[[nodiscard]] std::vector<Eigen::VectorXd> reversed(std::vector<Eigen::VectorXd> path);

/// `path` followed by `next`, which starts where `path` ends (that
/// configuration is kept once).
[[nodiscard]] std::vector<Eigen::VectorXd> joined(std::vector<Eigen::VectorXd> path,
                                                  const std::vector<Eigen::VectorXd>& next);

/// Collision-aware IK at X_W_tool (world) with the checker's current state
/// (held object, gripper, ignores, margin): numeric IK from `seed`, then
/// seeded restarts, until a solution is collision-free; `salt` varies the
/// seed stream. result.solutions == 0: no IK; solutions > 0 but unsolved:
/// every solution collides.
[[nodiscard]] CollisionAwareIkResult solveArmIk(MotionContext& ctx, const twin::Pose& X_W_tool,
                                                const Eigen::VectorXd& seed, std::uint64_t salt);

/// A free-space path (RRTConnect) from → to with the object held: it is
/// attached to the tool with the arm at q_attach, the gripper at `width` and
/// the object at X_W_object_at_attach. Counted and timed in `stage`
/// (`failure` names a rejection); the world is left as found.
[[nodiscard]] std::optional<std::vector<Eigen::VectorXd>> planHeldArmPath(
    MotionContext& ctx, const Eigen::VectorXd& from, const Eigen::VectorXd& to, const Eigen::VectorXd& q_attach,
    const twin::Pose& X_W_object_at_attach, double width, std::uint64_t salt, StageReport& stage,
    const std::string& failure);

}  // namespace tandem::planner::detail
