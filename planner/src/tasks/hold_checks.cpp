// The memoized expensive checks of holding an object in space
// (hold_search.hpp): IK and collision at the hold pose, the render from the
// human's eye, and the pick, approach and carry motions. Each is computed
// once per key, so the stages stay functions of their arguments.
#include "hold_search.hpp"

#include <stdexcept>

namespace tandem::planner::detail {

// IK and collision at the hold pose, with the object held by c's grasp.
const CollisionAwareIkResult& HoldSearch::holdIk(const HoldCandidate& c) {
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

VisibilityScorer& HoldSearch::scorer() {
  if (!ctx_.scorer) throw std::logic_error("hold_in_space: the context has no visibility scorer");
  if (!target_.mesh) target_ = visibilityTarget(world_.scene(), ctx_.object.name);
  return *ctx_.scorer;
}

// The eye the render looks through: the human's at the least level; at a
// higher level (the point is seen only after an effort) the eye turned to
// look at the point from where it is, as turning the head does (a lean or
// a step moves the eye too; this approximates those by the turn alone).
twin::Camera HoldSearch::eyeFor(const HoldCandidate& c) const {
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
const VisibilityScore& HoldSearch::visibility(const HoldCandidate& c) {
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

HoldSearch::PickMemo& HoldSearch::pickMemo(int g) {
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

Rejection HoldSearch::approachPath(int g) {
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

const HoldSearch::CarryMemo& HoldSearch::carryMemo(const HoldCandidate& c) {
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

}  // namespace tandem::planner::detail
