#include "hold_in_space.hpp"

#include "human_maps.hpp"
#include "stage_text.hpp"
#include "task_search.hpp"

#include <tandem/planner/human/alignment.hpp>
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/twin/human_body.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace tandem::planner::detail {

namespace {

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

Stage<HoldCandidate> stage(const std::string& name, StageKind kind, const std::string& subject) {
  Stage<HoldCandidate> s;
  s.name = name;
  s.kind = kind;
  s.subject = subject;
  return s;
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

/// The search state the stages share: the fixed candidate sets and the
/// memoized expensive checks (each computed once per key, so the stages stay
/// functions of their arguments, as the flat baseline needs).
class HoldSearch {
 public:
  HoldSearch(HoldContext& ctx, const HoldTask& task)
      : ctx_(ctx),
        task_(task),
        P_(*task.params),
        world_(ctx.motion.checker.world()),
        frames_(twin::humanFrames(ctx.human)),
        ability_(task.reach ? Ability::reach : Ability::see),
        levels_(levelsOf(ability_)) {
    buildPoints();
    grasp_order_.reserve(ctx.knowledge.grasps.size());
    if (task_.simultaneous) {
      // The grasps with a compatible hand grasp, the best pair's first
      // (pairs are sorted by score: room for the hand counts in it).
      std::vector<bool> seen(ctx.knowledge.grasps.size(), false);
      for (const SimultaneousPair& pair : ctx.knowledge.simultaneous) {
        if (pair.gripper < seen.size() && !seen[pair.gripper]) {
          seen[pair.gripper] = true;
          grasp_order_.push_back(static_cast<int>(pair.gripper));
        }
      }
    } else {
      for (std::size_t g = 0; g < ctx.knowledge.grasps.size(); ++g) grasp_order_.push_back(static_cast<int>(g));
    }
  }

  [[nodiscard]] Task<HoldCandidate> task() {
    const std::string& obj = ctx_.object.name;
    Task<HoldCandidate> t;
    for (EffortLevel l : levels_) t.levels.emplace_back(effortName(ability_, l));

    auto pl = stage("places_PL", StageKind::generator,
                    "search for a point to hold the " + obj + " at the human's '{level}' effort");
    pl.expand = [this](const HoldCandidate&, std::size_t level) {
      std::vector<HoldCandidate> out;
      for (int k : level_points_[level]) out.push_back({k, -1, -1});
      return out;
    };
    pl.when_empty = std::string("finds no point the human ") + (task_.reach ? "sees and reaches" : "sees") +
                    " at that effort within the robot's reach (" + centimetresText(P_.grid_step) + " grid, " +
                    centimetresText(P_.min_distance) + " to " + centimetresText(P_.max_distance) +
                    " in front of the eye)";
    t.stages.push_back(pl);

    auto po = stage("orientations_PO", StageKind::generator, "hold point of the " + obj);
    po.expand = [this](const HoldCandidate& parent, std::size_t) {
      std::vector<HoldCandidate> out;
      for (int o : orientationsAt(parent.place)) out.push_back({parent.place, o, -1});
      return out;
    };
    po.when_empty = "has no orientation in space of the object";
    t.stages.push_back(po);

    auto align = stage("object_alignment", StageKind::filter, "orientation of the " + obj + " at its hold point");
    align.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
      const AlignmentAngles a = objectAlignment(ctx_.object, pose(c), frames_.X_W_eye);
      if (a.front_angle > P_.max_front_angle)
        return "turns its front more than " + degreesText(P_.max_front_angle) + " from the eye";
      if (a.top_angle > P_.max_top_angle)
        return "tilts its top more than " + degreesText(P_.max_top_angle) + " from the eye's up";
      return keep;
    };
    t.stages.push_back(align);

    auto gl = stage("grasps_GL", StageKind::generator, "aligned hold pose of the " + obj);
    gl.expand = [this](const HoldCandidate& parent, std::size_t) {
      std::vector<HoldCandidate> out;
      for (int g : grasp_order_) out.push_back({parent.place, parent.orientation, g});
      return out;
    };
    gl.when_empty = task_.simultaneous ? "has no gripper grasp that leaves room for a human hand grasp"
                                       : "has no gripper grasp of the object";
    t.stages.push_back(gl);

    if (task_.simultaneous) {
      auto sc = stage("simultaneous_grasp", StageKind::filter, "grasp of the " + obj + " at its hold pose");
      sc.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
        if (hasHandGraspFromPerson(c)) return keep;
        return "leaves no human hand grasp from the person's side (within " +
               degreesText(task_.max_hand_approach_angle) + ")";
      };
      t.stages.push_back(sc);
    }

    auto wrist = stage("wrist_alignment", StageKind::filter, "grasp of the " + obj + " at its hold pose");
    wrist.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
      const twin::Pose X_W_tool = pose(c) * grasp(c).X_object_tool;
      if (wristAlignment(X_W_tool, frames_.X_W_eye).within({P_.max_wrist_angle, P_.max_wrist_angle})) return keep;
      return "turns the robot's wrist more than " + degreesText(P_.max_wrist_angle) + " from the eye";
    };
    t.stages.push_back(wrist);

    auto ik = stage("ik_hold", StageKind::filter, "wrist-aligned grasp of the " + obj + " at its hold pose");
    ik.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
      if (holdIk(c).solutions == 0) return "has no IK at the hold pose";
      return keep;
    };
    ik.expensive = true;
    t.stages.push_back(ik);

    auto col = stage("collision_hold", StageKind::filter, "reachable hold of the " + obj);
    col.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
      if (!holdIk(c).solved()) return "collides at the hold pose (every IK solution)";
      return keep;
    };
    col.expensive = true;
    t.stages.push_back(col);

    // IK and collision at the pick (memoized per grasp, about 0.4 ms each)
    // before the render (about 3 ms each), as DESIGN.md orders IK and
    // collision before the expensive checks.
    auto pick = stage("ik_pick", StageKind::filter, "collision-free hold of the " + obj);
    pick.check = [this](const HoldCandidate& c, std::size_t) { return pickMemo(c.grasp).why; };
    pick.expensive = true;
    t.stages.push_back(pick);

    if (P_.use_visibility) {
      auto vis = stage("visibility", StageKind::filter, "hold of the " + obj + " whose grasp can be picked");
      vis.check = [this](const HoldCandidate& c, std::size_t) -> Rejection {
        if (visibility(c).visible_fraction >= P_.min_visible_fraction) return keep;
        return "shows the human less than " + std::to_string(std::lround(P_.min_visible_fraction * 100)) +
               "% of the object with the robot drawn (the arm or another body hides it)";
      };
      vis.expensive = true;
      t.stages.push_back(vis);
    }

    auto approach =
        stage("path_approach", StageKind::filter, "hold of the " + obj + " that passed every check at the hold pose");
    approach.check = [this](const HoldCandidate& c, std::size_t) { return approachPath(c.grasp); };
    approach.expensive = true;
    t.stages.push_back(approach);

    auto carry = stage("path_carry", StageKind::filter, "pick of the " + obj);
    carry.check = [this](const HoldCandidate& c, std::size_t) { return carryMemo(c).why; };
    carry.expensive = true;
    t.stages.push_back(carry);
    return t;
  }

  /// Best of K: the higher visibility score (empty without the render).
  [[nodiscard]] SearchOptions<HoldCandidate> options() {
    SearchOptions<HoldCandidate> o;
    o.max_feasible = std::max<std::size_t>(1, P_.max_feasible);
    if (P_.use_visibility) {
      o.better = [this](const HoldCandidate& a, const HoldCandidate& b) {
        return visibility(a).score > visibility(b).score;
      };
    }
    return o;
  }

  [[nodiscard]] Plan plan(const HoldCandidate& c, const std::string& level) {
    PickMemo& pm = pickMemo(c.grasp);
    const PickMotion& pick = *pm.motion;
    const CarryMemo& carry = carryMemo(c);
    const HoldPoint& point = points_[static_cast<std::size_t>(c.place)];
    Plan plan;
    plan.task = task_.name;
    plan.object = ctx_.object.name;
    plan.support.clear();  // held up, placed on nothing
    plan.X_object_tool = pick.grasp->X_object_tool;
    plan.grasp_width = pick.grasp->width;
    plan.X_W_place = pose(c);
    plan.q_grasp = pick.q_grasp;
    plan.q_place = *holdIk(c).q;
    auto traj = [&](const std::vector<Eigen::VectorXd>& waypoints) {
      return timedTrajectory(ctx_.motion, waypoints, ctx_.motion.params.velocity_scale);
    };
    const twin::GripperSpec& gripper = world_.scene().robot.gripper;
    plan.actions.push_back({"open", twin::GripperCommand{twin::GripperCommand::Kind::open, gripper.max_width, ""}});
    plan.actions.push_back({"approach", traj(joined(pick.approach_path, pick.approach_segment))});
    plan.actions.push_back(
        {"grasp", twin::GripperCommand{twin::GripperCommand::Kind::close, pick.grasp->width, ctx_.object.name}});
    plan.actions.push_back({"lift", traj(pick.lift_segment)});
    plan.actions.push_back({"carry", traj(carry.path)});
    plan.effort = level;
    plan.effort_see = effortName(Ability::see, point.see);
    if (point.reach) plan.effort_reach = effortName(Ability::reach, *point.reach);
    plan.reach_distance = point.shoulder;
    // Scored for the report even when the render was not a constraint (Fig. 7(e)).
    const VisibilityScore& v = visibility(c);
    plan.visibility_score = v.score;
    plan.visible_fraction = v.visible_fraction;
    return plan;
  }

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

  // The hold points: a grid in a box in front of the eye (x forward and y to
  // the side in the horizontal, z up), each kept when the robot may reach it
  // and the human sees it (give: and reaches it) at some level.
  void buildPoints() {
    MightabilityOptions map_options;
    map_options.ignore = {twin::objectBody(ctx_.object.name)};
    std::optional<MightabilityMap> fresh;
    const MightabilityMap& map =
        humanMap(ctx_.kept_maps, ctx_.human.name, ctx_.object.name, world_, map_options, fresh);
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
  const std::vector<int>& orientationsAt(int place) {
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

 public:
  /// The object's pose for c's point and orientation: its centre of mass at the point (world).
  [[nodiscard]] twin::Pose pose(const HoldCandidate& c) const {
    const Eigen::Matrix3d R =
        ctx_.knowledge.space_orientations[static_cast<std::size_t>(c.orientation)].toRotationMatrix();
    twin::Pose X = twin::Pose::Identity();
    X.linear() = R;
    X.translation() = points_[static_cast<std::size_t>(c.place)].com - R * ctx_.object.com;
    return X;
  }

 private:
  bool hasHandGraspFromPerson(const HoldCandidate& c) const {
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

  // IK and collision at the hold pose, with the object held by c's grasp.
  const CollisionAwareIkResult& holdIk(const HoldCandidate& c) {
    auto it = hold_ik_.find(key(c));
    if (it != hold_ik_.end()) return it->second;
    ArmChecker& chk = ctx_.motion.checker;
    WorldGuard guard(world_);
    const GripperGrasp& g = grasp(c);
    const Eigen::VectorXd& q0 = ctx_.motion.q_start;
    world_.detachObject();
    chk.setArm(q0);
    chk.setGripperWidth(g.width);
    // Held as the grasp holds it, wherever the tool is; it moves with the tool.
    const twin::Pose X_W_tool0 = chk.baseInWorld() * chk.chain().toolPose(q0);
    world_.setObjectPose(ctx_.object.name, X_W_tool0 * g.X_object_tool.inverse());
    world_.attachObject(ctx_.object.name, world_.scene().robot.arm_tip_link);
    chk.setIgnored({});
    chk.setMargin(0.0);
    CollisionAwareIkResult r = solveArmIk(ctx_.motion, pose(c) * g.X_object_tool, q0, salt(c) + 101);
    return hold_ik_.emplace(key(c), std::move(r)).first->second;
  }

  VisibilityScorer& scorer() {
    if (!ctx_.scorer) throw std::logic_error("hold_in_space: the context has no visibility scorer");
    if (!target_.mesh) target_ = visibilityTarget(world_.scene(), ctx_.object.name);
    return *ctx_.scorer;
  }

  // The eye the render looks through: the human's at the least level; at a
  // higher level (the point is seen only after an effort) the eye turned to
  // look at the point from where it is, as turning the head does (a lean or
  // a step moves the eye too; this approximates those by the turn alone).
  twin::Camera eyeFor(const HoldCandidate& c) const {
    twin::Camera eye = eyeCamera(ctx_.human);
    const HoldPoint& point = points_[static_cast<std::size_t>(c.place)];
    if (point.see == EffortLevel::none) return eye;
    const Eigen::Vector3d origin = eye.X_W_camera.translation();
    const Eigen::Vector3d x = (point.com - origin).normalized();
    Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);
    if (y.norm() < 1e-9) y = Eigen::Vector3d::UnitY();
    y.normalize();
    // The camera's own axes follow the eye frame's convention (eyeCamera):
    // keep its frame's relation to the eye frame, turned with the gaze.
    const twin::Pose X_W_eye = frames_.X_W_eye;
    twin::Pose X_W_gaze = twin::Pose::Identity();
    X_W_gaze.linear().col(0) = x;
    X_W_gaze.linear().col(1) = y;
    X_W_gaze.linear().col(2) = x.cross(y);
    X_W_gaze.translation() = X_W_eye.translation();
    eye.X_W_camera = X_W_gaze * (X_W_eye.inverse() * eye.X_W_camera);
    return eye;
  }

  // The render from the human's eye with the robot at the hold configuration
  // holding the object (the arm may hide it).
  const VisibilityScore& visibility(const HoldCandidate& c) {
    auto it = visibility_.find(key(c));
    if (it != visibility_.end()) return it->second;
    const CollisionAwareIkResult& ik = holdIk(c);
    VisibilityScorer& vs = scorer();
    WorldGuard guard(world_);
    world_.detachObject();
    if (ik.q) ctx_.motion.checker.setArm(*ik.q);
    ctx_.motion.checker.setGripperWidth(grasp(c).width);
    const twin::Pose X = pose(c);
    world_.setObjectPose(ctx_.object.name, X);
    vs.setScene(world_.drawList());
    VisibilityScore s = vs.score(target_, X, eyeFor(c));
    return visibility_.emplace(key(c), s).first->second;
  }

  PickMemo& pickMemo(int g) {
    auto it = picks_.find(g);
    if (it == picks_.end()) {
      PickMemo m;
      StageReport scratch;
      m.motion = planPick(ctx_.motion, ctx_.knowledge.grasps[static_cast<std::size_t>(g)], scratch);
      if (!m.motion) m.why = "has " + firstReason(scratch, "no IK at the grasp");
      it = picks_.emplace(g, std::move(m)).first;
    }
    return it->second;
  }

  Rejection approachPath(int g) {
    auto it = approach_.find(g);
    if (it == approach_.end()) {
      StageReport scratch;
      Rejection why;
      if (!planApproachPath(ctx_.motion, *pickMemo(g).motion, scratch)) {
        why = "has " + firstReason(scratch, "no path to the pre-grasp");
      }
      it = approach_.emplace(g, why).first;
    }
    return it->second;
  }

  const CarryMemo& carryMemo(const HoldCandidate& c) {
    auto it = carry_.find(key(c));
    if (it == carry_.end()) {
      CarryMemo m;
      StageReport scratch;
      const PickMotion& pick = *pickMemo(c.grasp).motion;
      const Eigen::VectorXd& q_hold = *holdIk(c).q;
      auto path = planHeldArmPath(ctx_.motion, pick.q_lift, q_hold, q_hold, pose(c), grasp(c).width, salt(c) + 211,
                                  scratch, "no carry path");
      if (path) {
        m.path = std::move(*path);
      } else {
        m.why = "has " + firstReason(scratch, "no carry path");
      }
      it = carry_.emplace(key(c), std::move(m)).first;
    }
    return it->second;
  }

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

}  // namespace

PlanResult planHoldInSpace(HoldContext& ctx, const HoldTask& task) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  HoldSearch search(ctx, task);
  const Task<HoldCandidate> t = search.task();
  const SearchOptions<HoldCandidate> options = search.options();
  SearchResult<HoldCandidate> found = runSearch(t, options, ctx.search);
  copyReport(found, result);
  if (found.found()) {
    result.plan = search.plan(*found.answer, found.report.level);
    result.plan->relaxed = found.report.relaxed;
    result.status = PlanStatus::success;
  } else {
    result.reason = task.name + ": " + result.reason;
  }
  // With the hold points (the human's map), not only the search.
  result.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tandem::planner::detail
