#include "pick_place_motion.hpp"

#include <tandem/planner/collision/collision_aware_ik.hpp>
#include <tandem/planner/motion/cartesian_path.hpp>
#include <tandem/planner/motion/motion_planner.hpp>
#include <tandem/planner/motion/time_parametrization.hpp>

#include <algorithm>
#include <chrono>

namespace tandem::planner::detail {

namespace {

twin::Pose offsetAlongApproach(const twin::Pose& X_W_tool, double distance) {
  // The tool's z axis is the approach direction: backing off is along −z.
  return X_W_tool * Eigen::Translation3d(0.0, 0.0, -distance);
}

twin::Pose raised(const twin::Pose& X_W_tool, double height) {
  return Eigen::Translation3d(0.0, 0.0, height) * X_W_tool;
}

/// Collision-aware IK at X_W_tool with the checker's current state (held
/// object, gripper, ignores, margin): numeric IK from `seed`, then from
/// seeded random restarts, until a solution is collision-free.
CollisionAwareIkResult solveFree(MotionContext& ctx, const twin::Pose& X_W_tool, const Eigen::VectorXd& seed,
                                 std::uint64_t salt) {
  IkOptions o = ctx.ik;
  o.time_budget_s = 0.0;  // no wall-clock cut-off: the same seed gives the same plan
  o.seed = ctx.seed ^ (salt * 0x9E3779B97F4A7C15ULL);
  const IkSolverFn solver = numericIkSolver(ctx.checker.chain(), o);
  CollisionAwareIkOptions ca;
  ca.max_attempts = ctx.params.collision_free_ik_attempts;
  return solveCollisionFreeIk(solver, validity(ctx.checker), ctx.checker.baseInWorld().inverse() * X_W_tool, seed, ca);
}

/// The straight tool motion from q_from to X_W_goal with the checker's state.
CartesianPathResult segment(MotionContext& ctx, const Eigen::VectorXd& q_from, const twin::Pose& X_W_goal) {
  CartesianPathOptions o;
  o.ik = ctx.ik;
  o.check_resolution = ctx.path.max_check_step;
  return planCartesianPath(ctx.checker.chain(), validity(ctx.checker), q_from,
                           ctx.checker.baseInWorld().inverse() * X_W_goal, o);
}

/// Why a collision-aware IK failed, as a stage rejection.
std::string ikFailure(const CollisionAwareIkResult& r, const std::string& where) {
  return (r.solutions == 0 ? "no IK at the " : "collision at the ") + where;
}

/// Puts the arm at q with the gripper closed to `width` on the object, and
/// attaches it: from here on the object moves with the tool.
void holdObject(MotionContext& ctx, const Eigen::VectorXd& q, double width) {
  ctx.checker.setArm(q);
  ctx.checker.setGripperWidth(width);
  twin::World& world = ctx.checker.world();
  world.attachObject(ctx.object, world.scene().robot.arm_tip_link);
  ctx.checker.setMargin(0.0);
}

std::uint64_t poseSalt(const twin::Pose& X) {
  // Deterministic salt from a pose, so each IK query has its own seed stream.
  const Eigen::Vector3d t = X.translation() * 1e4;
  return static_cast<std::uint64_t>(std::llround(t.x()) * 73856093LL ^ std::llround(t.y()) * 19349663LL ^
                                    std::llround(t.z()) * 83492791LL);
}

/// RRTConnect from → to with the checker's current state, at the path
/// clearance (or at contact when an end is closer than that), counted and
/// timed in `stage`.
std::optional<std::vector<Eigen::VectorXd>> freeSpacePath(MotionContext& ctx, const Eigen::VectorXd& from,
                                                          const Eigen::VectorXd& to, std::uint64_t salt,
                                                          StageReport& stage, const std::string& failure) {
  ArmChecker& chk = ctx.checker;
  const auto t0 = std::chrono::steady_clock::now();
  ++stage.in;
  MotionPlanOptions o;
  o.resolution = ctx.path.max_check_step;
  o.max_iterations = ctx.params.path_max_iterations;
  o.seed = ctx.seed ^ (salt * 0xD1B54A32D192ED03ULL);
  o.explain = [&chk](const Eigen::VectorXd& q) {
    const auto pair = chk.firstCollision(q);
    return pair ? pair->first + " touches " + pair->second : std::string();
  };
  const double margin = chk.margin();
  chk.setMargin(ctx.params.path_clearance);
  const StateValidity valid = validity(chk);
  MotionPlanResult r = planMotion(valid, chk.chain().lowerLimits(), chk.chain().upperLimits(), from, to, o);
  if (r.status == MotionPlanStatus::invalid_start || r.status == MotionPlanStatus::invalid_goal) {
    chk.setMargin(0.0);
    r = planMotion(valid, chk.chain().lowerLimits(), chk.chain().upperLimits(), from, to, o);
  }
  chk.setMargin(margin);
  stage.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!r.solved()) {
    stage.reject(failure + " (" + toString(r.status) + ")");
    return std::nullopt;
  }
  ++stage.out;
  return std::move(r.path);
}

/// A free-arm path (gripper open, nothing held, with the object at `X_W_object`).
std::optional<std::vector<Eigen::VectorXd>> freeArmPath(MotionContext& ctx, const Eigen::VectorXd& from,
                                                        const Eigen::VectorXd& to, const twin::Pose& X_W_object,
                                                        std::uint64_t salt, StageReport& stage,
                                                        const std::string& failure) {
  ArmChecker& chk = ctx.checker;
  twin::World& world = chk.world();
  WorldGuard guard(world);
  world.detachObject();
  world.setObjectPose(ctx.object, X_W_object);
  chk.setGripperWidth(world.scene().robot.gripper.max_width);
  chk.setIgnored({});
  chk.setMargin(0.0);
  return freeSpacePath(ctx, from, to, salt, stage, failure);
}

}  // namespace

std::optional<PickMotion> planPick(MotionContext& ctx, const GripperGrasp& grasp, StageReport& ik_stage) {
  ArmChecker& chk = ctx.checker;
  twin::World& world = chk.world();
  WorldGuard guard(world);
  const twin::GripperSpec& gripper = world.scene().robot.gripper;
  const twin::Pose X_W_object = world.objectPose(ctx.object);
  const twin::Pose X_W_tool = X_W_object * grasp.X_object_tool;
  if (X_W_tool.linear().col(2).z() > 0.5) {
    ik_stage.reject("approach from below");
    return std::nullopt;
  }
  chk.setGripperWidth(gripper.max_width);
  chk.setIgnored({});
  chk.setMargin(ctx.params.grasp_margin);

  PickMotion m;
  m.grasp = &grasp;
  const CollisionAwareIkResult at_grasp = solveFree(ctx, X_W_tool, ctx.q_start, poseSalt(X_W_tool));
  if (!at_grasp.solved()) {
    ik_stage.reject(ikFailure(at_grasp, "grasp"));
    return std::nullopt;
  }
  const CollisionAwareIkResult pre =
      solveFree(ctx, offsetAlongApproach(X_W_tool, ctx.params.approach_distance), *at_grasp.q, 1);
  if (!pre.solved()) {
    ik_stage.reject(ikFailure(pre, "pre-grasp"));
    return std::nullopt;
  }
  m.q_pregrasp = *pre.q;
  const CartesianPathResult approach = segment(ctx, m.q_pregrasp, X_W_tool);
  if (!approach.solved()) {
    ik_stage.reject(approach.status == CartesianStatus::collision ? "collision on the grasp approach"
                                                                  : "no straight grasp approach");
    return std::nullopt;
  }
  m.approach_segment = approach.waypoints;
  m.q_grasp = approach.waypoints.back();

  // Lift with the object held; it leaves the support it stood on.
  holdObject(ctx, m.q_grasp, grasp.width);
  if (!ctx.start_support.empty()) chk.setIgnored({ctx.start_support});
  const CartesianPathResult lift = segment(ctx, m.q_grasp, raised(X_W_tool, ctx.params.lift_height));
  chk.setIgnored({});
  world.detachObject();
  world.setObjectPose(ctx.object, X_W_object);
  if (!lift.solved()) {
    ik_stage.reject(lift.status == CartesianStatus::collision ? "collision on the lift" : "no IK at the lift");
    return std::nullopt;
  }
  m.lift_segment = lift.waypoints;
  m.q_lift = lift.waypoints.back();
  return m;
}

bool planApproachPath(MotionContext& ctx, PickMotion& pick, StageReport& path_stage) {
  if (!pick.approach_path.empty()) return true;  // already found for an earlier placement
  const twin::Pose X_W_object = ctx.checker.world().objectPose(ctx.object);
  auto path = freeArmPath(ctx, ctx.q_start, pick.q_pregrasp, X_W_object, 11, path_stage, "no path to the pre-grasp");
  if (!path) return false;
  pick.approach_path = std::move(*path);
  return true;
}

std::optional<PlaceMotion> planPlace(MotionContext& ctx, const PickMotion& pick, const twin::Pose& X_W_place,
                                     StageReport& ik_stage, StageReport& path_stage) {
  ArmChecker& chk = ctx.checker;
  twin::World& world = chk.world();
  WorldGuard guard(world);
  const GripperGrasp& grasp = *pick.grasp;
  const twin::Pose X_W_tool = X_W_place * grasp.X_object_tool;
  if (X_W_tool.linear().col(2).z() > 0.5) {
    ik_stage.reject("approach from below");
    return std::nullopt;
  }
  PlaceMotion m;
  // Held: the object follows the tool from the grasp pose.
  holdObject(ctx, pick.q_grasp, grasp.width);
  chk.setIgnored({});
  const CollisionAwareIkResult at_place = solveFree(ctx, X_W_tool, pick.q_lift, poseSalt(X_W_tool) + 7);
  if (!at_place.solved()) {
    ik_stage.reject(ikFailure(at_place, "placement"));
    return std::nullopt;
  }
  const CollisionAwareIkResult above = solveFree(ctx, raised(X_W_tool, ctx.params.lift_height), *at_place.q, 3);
  if (!above.solved()) {
    ik_stage.reject(above.solutions == 0 ? "no IK above the placement" : "collision above the placement");
    return std::nullopt;
  }
  m.q_preplace = *above.q;
  const CartesianPathResult down = segment(ctx, m.q_preplace, X_W_tool);
  if (!down.solved()) {
    ik_stage.reject("collision on the placing descent");
    return std::nullopt;
  }
  m.place_segment = down.waypoints;
  m.q_place = down.waypoints.back();

  // Released: the gripper opens and backs off, leaving the object in place.
  chk.setArm(m.q_place);
  world.detachObject();
  world.setObjectPose(ctx.object, X_W_place);
  chk.setGripperWidth(world.scene().robot.gripper.max_width);
  chk.setIgnored({twin::objectBody(ctx.object)});
  const CartesianPathResult retreat =
      segment(ctx, m.q_place, offsetAlongApproach(X_W_tool, ctx.params.approach_distance));
  chk.setIgnored({});
  if (!retreat.solved()) {
    ik_stage.reject(retreat.status == CartesianStatus::collision ? "collision on the retreat" : "no IK at the retreat");
    return std::nullopt;
  }
  m.retreat_segment = retreat.waypoints;
  m.q_retreat = retreat.waypoints.back();

  // The carry, held again (attached at the placement, where the grasp is
  // exact), from the lift to above the placement. Costliest check: last.
  holdObject(ctx, m.q_place, grasp.width);
  auto path = freeSpacePath(ctx, pick.q_lift, m.q_preplace, poseSalt(X_W_place) + 13, path_stage, "no carry path");
  if (!path) return std::nullopt;
  m.carry_path = std::move(*path);
  return m;
}

bool planReturnPath(MotionContext& ctx, PlaceMotion& place, const twin::Pose& X_W_place, StageReport& path_stage) {
  auto path = freeArmPath(ctx, place.q_retreat, ctx.q_start, X_W_place, poseSalt(X_W_place) + 17, path_stage,
                          "no path back to the start");
  if (!path) return false;
  place.return_path = std::move(*path);
  return true;
}

std::optional<std::vector<Eigen::VectorXd>> planFreeArmPath(MotionContext& ctx, const Eigen::VectorXd& from,
                                                            const Eigen::VectorXd& to, const twin::Pose& X_W_object,
                                                            std::uint64_t salt, StageReport& stage,
                                                            const std::string& failure) {
  return freeArmPath(ctx, from, to, X_W_object, salt, stage, failure);
}

CollisionAwareIkResult solveArmIk(MotionContext& ctx, const twin::Pose& X_W_tool, const Eigen::VectorXd& seed,
                                  std::uint64_t salt) {
  return solveFree(ctx, X_W_tool, seed, salt);
}

std::optional<std::vector<Eigen::VectorXd>> planHeldArmPath(MotionContext& ctx, const Eigen::VectorXd& from,
                                                            const Eigen::VectorXd& to, const Eigen::VectorXd& q_attach,
                                                            const twin::Pose& X_W_object_at_attach, double width,
                                                            std::uint64_t salt, StageReport& stage,
                                                            const std::string& failure) {
  twin::World& world = ctx.checker.world();
  WorldGuard guard(world);
  world.detachObject();
  world.setObjectPose(ctx.object, X_W_object_at_attach);
  ctx.checker.setIgnored({});
  holdObject(ctx, q_attach, width);
  return freeSpacePath(ctx, from, to, salt, stage, failure);
}

twin::JointTrajectory timedTrajectory(const MotionContext& ctx, const std::vector<Eigen::VectorXd>& waypoints,
                                      double velocity_scale) {
  const std::vector<std::string>& names = ctx.checker.chain().jointNames();
  const twin::RobotDescription& robot = *ctx.checker.world().scene().robot.description;
  const Eigen::VectorXd accel = ctx.acceleration_limits.size() == ctx.velocity_limits.size()
                                    ? ctx.acceleration_limits
                                    : defaultAccelerationLimits(robot, names);
  Eigen::VectorXd vel = ctx.velocity_limits;
  for (Eigen::Index i = 0; i < vel.size(); ++i) {
    if (!(vel[i] > 0.0)) vel[i] = 1.0;  // URDF without a limit
  }
  TimeParametrizationOptions timing;
  timing.velocity_scale = velocity_scale;
  timing.acceleration_scale = ctx.params.acceleration_scale;
  return timeParametrizeTrapezoidal(waypoints, names, vel, accel, timing);
}

std::vector<twin::PlanAction> buildActions(const MotionContext& ctx, const PickMotion& pick, const PlaceMotion& place) {
  auto traj = [&](const std::vector<Eigen::VectorXd>& waypoints) {
    return timedTrajectory(ctx, waypoints, ctx.params.velocity_scale);
  };
  const twin::GripperSpec& gripper = ctx.checker.world().scene().robot.gripper;
  std::vector<twin::PlanAction> actions;
  actions.push_back({"open", twin::GripperCommand{twin::GripperCommand::Kind::open, gripper.max_width, ""}});
  actions.push_back({"approach", traj(joined(pick.approach_path, pick.approach_segment))});
  actions.push_back({"grasp", twin::GripperCommand{twin::GripperCommand::Kind::close, pick.grasp->width, ctx.object}});
  actions.push_back({"lift", traj(pick.lift_segment)});
  actions.push_back({"carry", traj(place.carry_path)});
  actions.push_back({"place", traj(place.place_segment)});
  actions.push_back({"release", twin::GripperCommand{twin::GripperCommand::Kind::open, gripper.max_width, ctx.object}});
  actions.push_back({"retreat", traj(place.retreat_segment)});
  if (!place.return_path.empty()) actions.push_back({"return", traj(place.return_path)});
  return actions;
}

std::vector<Eigen::VectorXd> reversed(std::vector<Eigen::VectorXd> path) {
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Eigen::VectorXd> joined(std::vector<Eigen::VectorXd> path, const std::vector<Eigen::VectorXd>& next) {
  for (std::size_t k = path.empty() ? 0 : 1; k < next.size(); ++k) path.push_back(next[k]);
  return path;
}

}  // namespace tandem::planner::detail
