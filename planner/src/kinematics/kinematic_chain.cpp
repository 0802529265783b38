#include <tandem/planner/kinematics/kinematic_chain.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace tandem::planner {
namespace {

using twin::Joint;
using twin::JointType;
using twin::Pose;

/// Continuous joints get these limits (rad) so restarts can sample them.
constexpr double kContinuousLimit = 2.0 * std::numbers::pi;

/// Follows a mimic joint to the non-mimic joint that drives it, composing
/// value = multiplier·q_leader + offset. Throws on an unknown leader or a cycle.
struct MimicSource {
  const Joint* leader{nullptr};
  double multiplier{1.0};
  double offset{0.0};
};

MimicSource resolveMimic(const Joint& joint, const std::unordered_map<std::string, const Joint*>& by_name) {
  MimicSource src{&joint, 1.0, 0.0};
  for (std::size_t hops = 0; src.leader->mimic; ++hops) {
    if (hops > by_name.size()) {
      throw std::invalid_argument("KinematicChain: mimic joints form a cycle through '" + joint.name + "'");
    }
    const twin::Mimic& m = *src.leader->mimic;
    auto it = by_name.find(m.joint);
    if (it == by_name.end()) {
      throw std::invalid_argument("KinematicChain: joint '" + src.leader->name + "' mimics unknown joint '" + m.joint +
                                  "'");
    }
    // v_this = mult·v_leader + off, and v_leader = m.multiplier·v_next + m.offset.
    src.offset += src.multiplier * m.offset;
    src.multiplier *= m.multiplier;
    src.leader = it->second;
  }
  return src;
}

/// X_jointframe_child for a revolute/continuous/prismatic joint at `value`
/// (rad or m). Local so the chain does not depend on twin's FK.
Pose motionOf(const Joint& j, double value) {
  Pose X = Pose::Identity();
  if (j.type == JointType::prismatic) {
    X.translation() = value * j.axis.normalized();
  } else {
    X.linear() = Eigen::AngleAxisd(value, j.axis.normalized()).toRotationMatrix();
  }
  return X;
}

}  // namespace

KinematicChain::KinematicChain(const twin::RobotDescription& robot, const std::string& base_link,
                               const std::string& tip_link, const twin::Pose& X_tip_tool)
    : base_link_(base_link), tip_link_(tip_link), X_tip_tool_(X_tip_tool) {
  const auto has_link = [&](const std::string& name) {
    return std::any_of(robot.links.begin(), robot.links.end(), [&](const twin::Link& l) { return l.name == name; });
  };
  for (const std::string* name : {&base_link, &tip_link}) {
    if (!has_link(*name)) {
      throw std::invalid_argument("KinematicChain: robot '" + robot.name + "' has no link '" + *name + "' (chain '" +
                                  base_link + "' -> '" + tip_link + "')");
    }
  }

  std::unordered_map<std::string, const Joint*> by_child;
  std::unordered_map<std::string, const Joint*> by_name;
  for (const Joint& j : robot.joints) {
    by_child.emplace(j.child_link, &j);
    by_name.emplace(j.name, &j);
  }

  // Walk up from the tip; the path is found when the base is reached.
  std::vector<const Joint*> path;  // tip to base
  std::string link = tip_link;
  while (link != base_link) {
    auto it = by_child.find(link);
    if (it == by_child.end() || path.size() > robot.joints.size()) {
      throw std::invalid_argument("KinematicChain: no path from base link '" + base_link + "' to tip link '" +
                                  tip_link + "' in robot '" + robot.name + "': '" + base_link +
                                  "' is not an ancestor of '" + tip_link + "'");
    }
    path.push_back(it->second);
    link = it->second->parent_link;
  }
  std::reverse(path.begin(), path.end());

  // Active joints first, so mimic joints can find their leader's index.
  for (const Joint* j : path) {
    if (j->type == JointType::floating || j->type == JointType::planar) {
      throw std::invalid_argument("KinematicChain: joint '" + j->name + "' on the chain '" + base_link + "' -> '" +
                                  tip_link + "' is floating or planar, which a serial chain cannot model");
    }
    if (j->movable() && !(j->axis.norm() > 1e-12)) {
      throw std::invalid_argument("KinematicChain: joint '" + j->name + "' has a zero axis");
    }
    if (!j->movable() || j->mimic) continue;
    joint_names_.push_back(j->name);
  }
  const int n = dof();
  lower_.resize(n);
  upper_.resize(n);
  std::unordered_map<std::string, int> index_of;
  for (int i = 0; i < n; ++i) {
    const Joint& j = *by_name.at(joint_names_[i]);
    index_of.emplace(j.name, i);
    if (j.type == JointType::continuous) {
      lower_(i) = -kContinuousLimit;
      upper_(i) = kContinuousLimit;
    } else {
      lower_(i) = j.limits.lower;
      upper_(i) = j.limits.upper;
    }
  }

  // Fold everything between moving joints into one constant transform.
  Pose X_prev_acc = Pose::Identity();  // from the previous moving joint (or base) frame
  for (const Joint* j : path) {
    X_prev_acc = X_prev_acc * j->origin;
    if (!j->movable()) continue;
    Segment s;
    s.prismatic = j->type == JointType::prismatic;
    if (j->mimic) {
      const MimicSource src = resolveMimic(*j, by_name);
      auto it = index_of.find(src.leader->name);
      if (it == index_of.end() || !src.leader->movable()) {
        // Leader off the chain: frozen where twin::linkPoses puts it with the
        // leader at 0, so it is just one more fixed transform.
        X_prev_acc = X_prev_acc * motionOf(*j, src.offset);
        continue;
      }
      s.q_index = it->second;
      s.multiplier = src.multiplier;
      s.offset = src.offset;
    } else {
      s.q_index = index_of.at(j->name);
    }
    // Motion about/along axis a is R_a·M_z(v)·R_aᵀ with R_a·z = a: fold R_a
    // into this segment's constant and R_aᵀ into the next one, so FK only
    // ever turns or slides about local z (cheap: two columns change).
    const Eigen::Matrix3d R_a =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), j->axis.normalized()).toRotationMatrix();
    s.R_prev_joint = X_prev_acc.linear() * R_a;
    s.p_prev_joint = X_prev_acc.translation();
    segments_.push_back(s);
    X_prev_acc = Pose::Identity();
    X_prev_acc.linear() = R_a.transpose();
  }
  const Pose X_last_tool = X_prev_acc * X_tip_tool;
  R_last_tool_ = X_last_tool.linear();
  p_last_tool_ = X_last_tool.translation();
}

void KinematicChain::checkSize(const Eigen::VectorXd& q, const char* what) const {
  if (q.size() != dof()) {
    throw std::invalid_argument(std::string("KinematicChain::") + what + ": q has size " + std::to_string(q.size()) +
                                ", expected dof() = " + std::to_string(dof()) + " (chain '" + base_link_ + "' -> '" +
                                tip_link_ + "')");
  }
}

twin::Pose KinematicChain::forward(const Eigen::VectorXd& q, Jacobian* J) const {
  // Running X_base_frame as (R, p); the motion of each joint is applied in
  // its own frame. Jacobian columns are built as [p_j × z_j ; z_j] and the
  // z_j × p_tool term is added once p_tool is known, so one pass suffices.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  if (J) J->setZero();
  for (const Segment& s : segments_) {
    p.noalias() += R * s.p_prev_joint;
    R = R * s.R_prev_joint;  // Eigen evaluates into a temporary: no aliasing
    const double value = s.multiplier * q(s.q_index) + s.offset;
    const Eigen::Vector3d z = R.col(2);  // joint axis in the base frame
    if (s.prismatic) {
      if (J) J->col(s.q_index).head<3>() += s.multiplier * z;
      p += value * z;
    } else {
      if (J) {
        J->col(s.q_index).head<3>() += s.multiplier * p.cross(z);
        J->col(s.q_index).tail<3>() += s.multiplier * z;
      }
      // R·Rz(value): only the x and y columns change.
      const double c = std::cos(value), sn = std::sin(value);
      const Eigen::Vector3d x = R.col(0);
      R.col(0) = c * x + sn * R.col(1);
      R.col(1) = c * R.col(1) - sn * x;
    }
  }
  p += R * p_last_tool_;
  R = R * R_last_tool_;
  if (J) {
    for (int i = 0; i < J->cols(); ++i) { J->col(i).head<3>() += J->col(i).tail<3>().cross(p); }
  }
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

twin::Pose KinematicChain::toolPose(const Eigen::VectorXd& q) const {
  checkSize(q, "toolPose");
  return forward(q, nullptr);
}

Jacobian KinematicChain::jacobian(const Eigen::VectorXd& q) const {
  Jacobian J(6, dof());
  toolPoseAndJacobian(q, J);
  return J;
}

twin::Pose KinematicChain::toolPoseAndJacobian(const Eigen::VectorXd& q, Jacobian& J) const {
  checkSize(q, "jacobian");
  if (J.cols() != dof()) J.resize(6, dof());
  return forward(q, &J);
}

twin::JointPositions KinematicChain::toJointPositions(const Eigen::VectorXd& q) const {
  checkSize(q, "toJointPositions");
  twin::JointPositions out;
  for (int i = 0; i < dof(); ++i) out.emplace(joint_names_[i], q(i));
  return out;
}

Eigen::VectorXd KinematicChain::fromJointPositions(const twin::JointPositions& q, MissingJoint missing) const {
  Eigen::VectorXd out(dof());
  for (int i = 0; i < dof(); ++i) {
    auto it = q.find(joint_names_[i]);
    if (it != q.end()) {
      out(i) = it->second;
    } else if (missing == MissingJoint::zero) {
      out(i) = 0.0;
    } else {
      throw std::invalid_argument("KinematicChain::fromJointPositions: no value for joint '" + joint_names_[i] +
                                  "' of the chain '" + base_link_ + "' -> '" + tip_link_ + "'");
    }
  }
  return out;
}

bool KinematicChain::withinLimits(const Eigen::VectorXd& q, double tol) const {
  if (q.size() != dof()) return false;
  return ((q.array() >= lower_.array() - tol) && (q.array() <= upper_.array() + tol)).all();
}

Eigen::VectorXd KinematicChain::clampToLimits(const Eigen::VectorXd& q) const {
  checkSize(q, "clampToLimits");
  return q.cwiseMax(lower_).cwiseMin(upper_);
}

}  // namespace tandem::planner
