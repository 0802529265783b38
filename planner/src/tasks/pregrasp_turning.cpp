// The turning grasp of pregrasp_rotate: which grasps may turn the object and
// the turns themselves (reach, turning pivot on the support, release and
// withdraw), see pregrasp_turning.hpp.
#include "pregrasp_turning.hpp"
#include "elapsed.hpp"

#include <tandem/planner/kinematics/ik_sweep.hpp>
#include <tandem/planner/pregrasp/handle_grasps.hpp>
#include <tandem/planner/pregrasp/pivot_path.hpp>
#include <tandem/planner/pregrasp/pivot_reach.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

namespace tandem::planner::detail {

namespace {

/// q7 spacing of the IK starts tried for one turning grasp (rad), and how
/// many of them (nearest the previous configuration first).
constexpr double kStartStep = 0.2;
constexpr std::size_t kMaxStarts = 16;

/// The straight approaches at angle 0 already checked, by (grasp id,
/// opening index, IK start index): the first turn of every split and target
/// starts there.
using ReachMemo = std::map<std::tuple<std::size_t, int, std::size_t>, PoseTrackResult>;

/// The IK starts of a turning grasp's tool pose, nearest q_prev first.
std::vector<Eigen::VectorXd> turnStarts(const PandaIk& ik, const twin::Pose& X_base_tool,
                                        const Eigen::VectorXd& q_prev) {
  SweepOptions so;
  so.step = kStartStep;
  std::vector<Eigen::VectorXd> starts = sweepRedundancy(ik, X_base_tool, so);
  std::stable_sort(starts.begin(), starts.end(), [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return (x - q_prev).norm() < (y - q_prev).norm();
  });
  return starts;
}

/// The straight approach to a turning grasp at q0, gripper at `opening`, the
/// object at X_W_object and not held (memoized at angle 0 when memo is set).
PoseTrackResult turnApproach(PregraspContext& ctx, const twin::Pose& X_W_object, const twin::Pose& X_base_tool,
                             double opening, const Eigen::VectorXd& q0, TurningStages& st) {
  MotionContext& motion = ctx.motion;
  ArmChecker& chk = motion.checker;
  twin::World& world = chk.world();
  const auto t0 = Clock::now();
  ++st.reach.in;
  PoseTrackResult approach;
  {
    WorldGuard guard(world);
    world.detachObject();
    world.setObjectPose(ctx.object.name, X_W_object);
    chk.setGripperWidth(opening);
    chk.setIgnored({});
    chk.setMargin(motion.params.grasp_margin);
    approach = approachToGrasp(*ctx.ik, X_base_tool, motion.params.approach_distance, q0, validity(chk));
  }
  st.reach.ms += msSince(t0);
  if (approach.solved()) {
    ++st.reach.out;
  } else {
    st.reach.reject(std::string("approach ") + toString(approach.status));
  }
  return approach;
}

/// Why the last turn failed, by stage, for the failure reason.
struct TurnFailure {
  std::string stage;  ///< empty: nothing tried
  std::string detail;
};

/// One turn, or why not.
struct OneTurnResult {
  std::optional<TurnMotion> turn;
  TurnFailure failure;  ///< when !turn: the furthest stage any grasp reached
};

/// One turn a0 → a1 from q_prev.
OneTurnResult planOneTurn(PregraspContext& ctx, const PivotFrames& f, const std::vector<std::size_t>& grasp_ids,
                          double a0, double a1, const Eigen::VectorXd& q_prev, TurningStages& st, ReachMemo* memo) {
  OneTurnResult result;
  TurnFailure& fail = result.failure;
  const PregraspRotateParams& P = ctx.request.pregrasp_rotate;
  MotionContext& motion = ctx.motion;
  ArmChecker& chk = motion.checker;
  twin::World& world = chk.world();
  const twin::GripperSpec& gripper = world.scene().robot.gripper;
  const std::string object_body = twin::objectBody(ctx.object.name);
  const twin::Pose X_base_obj0 = rotatedAboutPivot(f.X_base_object0, f.pivot_base, a0);
  const twin::Pose X_base_obj1 = rotatedAboutPivot(f.X_base_object0, f.pivot_base, a1);
  const twin::Pose X_W_obj0 = f.X_W_base * X_base_obj0;
  const twin::Pose X_W_obj1 = f.X_W_base * X_base_obj1;
  const double d = motion.params.approach_distance;
  int depth = 0;  // the furthest stage reached: 1 reach, 2 pivot, 3 retreat, 4 path
  auto note = [&](int stage_depth, const std::string& stage, const std::string& detail) {
    if (stage_depth >= depth) {
      depth = stage_depth;
      fail = {stage, detail};
    }
  };
  const std::size_t n_grasps = std::min(grasp_ids.size(), P.max_turning_grasps);
  for (std::size_t gi = 0; gi < n_grasps; ++gi) {
    const GripperGrasp& grasp = ctx.knowledge.grasps.at(grasp_ids[gi]);
    const twin::Pose X_base_tool0 = X_base_obj0 * grasp.X_object_tool;
    // The fingers open fully, else only as far as the grasp generator
    // checked the hand (width plus its clearance): the object's collision
    // shape is its convex hull, which a wide hand may straddle where a
    // narrow one would strike it, and the other way round.
    const double narrow = std::min(grasp.width + HandleGraspOptions{}.opening_clearance, gripper.max_width);
    const double openings[2] = {gripper.max_width, narrow};
    const std::vector<Eigen::VectorXd> starts = turnStarts(*ctx.ik, X_base_tool0, q_prev);
    for (int oi = 0; oi < 2; ++oi) {
      const double opening = openings[oi];
      std::size_t tried = 0;
      for (std::size_t si = 0; si < starts.size(); ++si) {
        const Eigen::VectorXd& q0 = starts[si];
        // Cheap screen first: the turning pivot by IK alone.
        if (!turningPivot(*ctx.ik, f.X_base_object0, f.pivot_base, grasp.X_object_tool, a0, a1, q0, P.pivot_step)
                 .track.solved()) {
          continue;
        }
        if (++tried > kMaxStarts) break;
        // Reach: the straight approach, the object where it stands.
        const auto key = std::make_tuple(grasp_ids[gi], oi, si);
        PoseTrackResult approach;
        if (memo && memo->count(key)) {
          approach = memo->at(key);
        } else {
          approach = turnApproach(ctx, X_W_obj0, X_base_tool0, opening, q0, st);
          if (memo) memo->emplace(key, approach);
        }
        if (!approach.solved()) {
          note(1, "no turning grasp reachable", "the straight approach fails: " + approach.reason);
          continue;
        }
        // The turning pivot, held, the object sliding on its support.
        auto t0 = Clock::now();
        ++st.pivot.in;
        PivotPath pivot;
        {
          WorldGuard guard(world);
          holdAt(chk, ctx.object.name, X_W_obj0, q0, grasp.width, f.support);
          pivot = turningPivot(*ctx.ik, f.X_base_object0, f.pivot_base, grasp.X_object_tool, a0, a1, q0, P.pivot_step,
                               validity(chk));
          chk.setIgnored({});
        }
        st.pivot.ms += msSince(t0);
        if (!pivot.track.solved()) {
          const double at = pivot.angles.empty() ? a0 : pivot.angles.back();
          st.pivot.reject(std::string("turning pivot broken: ") + toString(pivot.track.status));
          note(2, "turning pivot broken at " + degreesFixed(at) + " deg", pivot.track.reason);
          continue;
        }
        ++st.pivot.out;
        // Released at a1: straight back along the approach axis.
        t0 = Clock::now();
        ++st.retreat.in;
        PoseTrackResult retreat;
        {
          WorldGuard guard(world);
          world.detachObject();
          world.setObjectPose(ctx.object.name, X_W_obj1);
          chk.setGripperWidth(opening);
          chk.setIgnored({object_body});
          chk.setMargin(0.0);
          retreat = approachToGrasp(*ctx.ik, X_base_obj1 * grasp.X_object_tool, d, pivot.track.waypoints.back(),
                                    validity(chk));
          chk.setIgnored({});
        }
        st.retreat.ms += msSince(t0);
        if (!retreat.solved()) {
          st.retreat.reject(std::string("no retreat: ") + toString(retreat.status));
          note(3, "no retreat from the turning grasp at " + degreesFixed(a1) + " deg", retreat.reason);
          continue;
        }
        ++st.retreat.out;
        // The free path to the pre-grasp, the object where it stands.
        const std::vector<Eigen::VectorXd> straight = reversed(approach.waypoints);
        auto path = planFreeArmPath(motion, q_prev, straight.front(), X_W_obj0,
                                    31 + grasp_ids[gi] * 7 + static_cast<std::uint64_t>(std::lround(a0 * 1000.0)),
                                    st.path, "no path to the turning grasp");
        if (!path) {
          note(4, "no free path to the turning grasp", "RRTConnect found none");
          continue;
        }
        TurnMotion t;
        t.grasp_id = grasp_ids[gi];
        t.width = grasp.width;
        t.opening = opening;
        t.angle_from = a0;
        t.angle_to = a1;
        t.approach = joined(std::move(*path), straight);
        t.pivot = pivot.track.waypoints;
        t.retreat = retreat.waypoints;
        result.turn = std::move(t);
        return result;
      }
    }
  }
  if (depth == 0)
    fail = {"no turning grasp reachable",
            "no IK solution can turn the object " + degreesFixed(a0) + " → " + degreesFixed(a1) + " deg"};
  return result;
}

}  // namespace

void holdAt(ArmChecker& chk, const std::string& object, const twin::Pose& X_W_object, const Eigen::VectorXd& q,
            double width, const std::string& support) {
  twin::World& world = chk.world();
  world.setObjectPose(object, X_W_object);
  chk.setArm(q);
  chk.setGripperWidth(width);
  world.attachObject(object, world.scene().robot.arm_tip_link);
  chk.setIgnored({support});  // it slides on (and lifts off) its support
  chk.setMargin(0.0);
}

std::vector<std::size_t> turningGrasps(const PregraspContext& ctx, const std::vector<const GripperGrasp*>& handle,
                                       StageReport& stage) {
  const auto t0 = Clock::now();
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < ctx.knowledge.grasps.size(); ++i) {
    const GripperGrasp& g = ctx.knowledge.grasps[i];
    ++stage.in;
    if (std::find(handle.begin(), handle.end(), &g) != handle.end()) {
      stage.reject("a handle grasp (the lifting grasp)");
      continue;
    }
    if (!handClearsSupport(ctx.object, g, ctx.gripper)) {
      stage.reject("the hand would reach below the support");
      continue;
    }
    out.push_back(i);
  }
  stage.out = out.size();
  stage.ms += msSince(t0);
  return out;
}

TurnsResult planTurns(PregraspContext& ctx, const PivotFrames& f, const std::vector<std::size_t>& grasp_ids,
                      double target, TurningStages& st) {
  const PregraspRotateParams& P = ctx.request.pregrasp_rotate;
  TurnsResult result;
  if (grasp_ids.empty()) {
    result.no_turning_grasp_reachable = true;
    result.why = "no turning grasp: the object has no gripper grasp besides the handle that clears the support";
    return result;
  }
  TurnFailure fail;
  std::size_t failed_turn = 0;
  ReachMemo memo;
  for (std::size_t n = 1; n <= std::max<std::size_t>(P.max_turns, 1); ++n) {
    std::vector<TurnMotion> turns;
    Eigen::VectorXd q_prev = ctx.motion.q_start;
    for (std::size_t i = 0; i < n; ++i) {
      const double a0 = target * static_cast<double>(i) / static_cast<double>(n);
      const double a1 = target * static_cast<double>(i + 1) / static_cast<double>(n);
      OneTurnResult t = planOneTurn(ctx, f, grasp_ids, a0, a1, q_prev, st, i == 0 ? &memo : nullptr);
      if (!t.turn) {
        fail = std::move(t.failure);
        failed_turn = i + 1;
        break;
      }
      q_prev = t.turn->retreat.back();
      turns.push_back(std::move(*t.turn));
    }
    if (turns.size() == n) {
      result.turns = std::move(turns);
      return result;
    }
    const bool last = n == std::max<std::size_t>(P.max_turns, 1);
    if (last) {
      result.why = fail.stage + " (turning " + degreesFixed(target) + " deg in " + std::to_string(n) + " turn" +
                   (n == 1 ? "" : "s") + ", turn " + std::to_string(failed_turn) + "): " + fail.detail;
    }
  }
  // Every target's first turn starts where the object stands: when no
  // turning grasp can be approached there at all, no target can be turned to.
  bool unreachable = true;
  const std::size_t n_grasps = std::min(grasp_ids.size(), P.max_turning_grasps);
  const twin::GripperSpec& gripper = ctx.motion.checker.world().scene().robot.gripper;
  for (std::size_t gi = 0; gi < n_grasps && unreachable; ++gi) {
    const GripperGrasp& grasp = ctx.knowledge.grasps.at(grasp_ids[gi]);
    const twin::Pose X_base_tool0 = f.X_base_object0 * grasp.X_object_tool;
    const double openings[2] = {gripper.max_width,
                                std::min(grasp.width + HandleGraspOptions{}.opening_clearance, gripper.max_width)};
    const std::vector<Eigen::VectorXd> starts = turnStarts(*ctx.ik, X_base_tool0, ctx.motion.q_start);
    for (int oi = 0; oi < 2 && unreachable; ++oi) {
      for (std::size_t si = 0; si < starts.size() && unreachable; ++si) {
        const auto key = std::make_tuple(grasp_ids[gi], oi, si);
        if (!memo.count(key))
          memo.emplace(key, turnApproach(ctx, f.X_W_object0, X_base_tool0, openings[oi], starts[si], st));
        unreachable = !memo.at(key).solved();
      }
    }
  }
  result.no_turning_grasp_reachable = unreachable;
  return result;
}

}  // namespace tandem::planner::detail
