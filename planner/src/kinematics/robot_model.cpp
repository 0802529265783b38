#include <tandem/planner/kinematics/robot_model.hpp>

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

namespace tandem::planner {
namespace {

using twin::Joint;
using twin::Pose;

/// Adds a point-ish inertial (mass m, COM c, inertia I about c, all in the
/// body frame) to a lumped body, re-centring with the parallel-axis theorem.
void addInertial(BodyInertial& body, double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I) {
  if (!(m > 0.0)) return;
  const double M = body.mass + m;
  const Eigen::Vector3d com = (body.mass * body.com + m * c) / M;
  const auto shift = [](double mass, const Eigen::Vector3d& d) {
    // Inertia of a point mass at offset d about the origin: m(|d|²·1 − d·dᵀ).
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  body.inertia = body.inertia + shift(body.mass, body.com - com) + I + shift(m, c - com);
  body.mass = M;
  body.com = com;
}

}  // namespace

RobotModel::RobotModel(const twin::RobotDescription& robot, const std::string& base_link, const std::string& tip_link,
                       const twin::Pose& X_tip_tool)
    : chain_(robot, base_link, tip_link, X_tip_tool), robot_name_(robot.name) {
  std::unordered_map<std::string, const Joint*> by_child, by_name;
  std::unordered_map<std::string, std::vector<const Joint*>> children;
  for (const Joint& j : robot.joints) {
    by_child.emplace(j.child_link, &j);
    by_name.emplace(j.name, &j);
    children[j.parent_link].push_back(&j);
  }
  // The chain constructor has validated the path; walk it again, tip to base.
  std::vector<const Joint*> path;
  for (std::string link = tip_link; link != base_link;) {
    const Joint* j = by_child.at(link);
    path.push_back(j);
    link = j->parent_link;
  }
  std::reverse(path.begin(), path.end());

  std::unordered_map<std::string, int> index_of;
  for (int i = 0; i < chain_.dof(); ++i) index_of.emplace(chain_.jointNames()[i], i);
  velocity_.resize(chain_.dof());
  effort_.resize(chain_.dof());
  for (int i = 0; i < chain_.dof(); ++i) {
    const Joint& j = *by_name.at(chain_.jointNames()[i]);
    velocity_(i) = j.limits.velocity;
    effort_(i) = j.limits.effort;
  }

  // Segments and the place of every path link.
  std::unordered_set<std::string> on_path{base_link};
  links_[base_link] = LinkPlace{};
  link_order_.push_back(base_link);
  Pose X_prev_acc = Pose::Identity();
  int body = -1;
  for (const Joint* j : path) {
    on_path.insert(j->child_link);
    bool moving = j->movable();
    Segment s;
    if (moving) {
      s.prismatic = j->type == twin::JointType::prismatic;
      s.axis = j->axis.normalized();
      // Follow a mimic chain to its leader, composing v = mult·v_leader + off.
      const Joint* leader = j;
      for (std::size_t hops = 0; leader->mimic && hops <= by_name.size(); ++hops) {
        auto it = by_name.find(leader->mimic->joint);
        if (it == by_name.end()) break;  // the chain constructor rejects this case
        s.offset += s.multiplier * leader->mimic->offset;
        s.multiplier *= leader->mimic->multiplier;
        leader = it->second;
      }
      auto it = index_of.find(leader->name);
      if (it == index_of.end()) {
        // Leader off the chain: frozen at its 0, so a fixed transform.
        X_prev_acc = X_prev_acc * j->origin * twin::jointMotion(*j, s.offset);
        moving = false;
      } else {
        s.q_index = it->second;
      }
    }
    if (!moving) {
      if (!j->movable()) X_prev_acc = X_prev_acc * j->origin;
      links_[j->child_link] = LinkPlace{body, X_prev_acc};
      link_order_.push_back(j->child_link);
      continue;
    }
    s.X_prev_joint = X_prev_acc * j->origin;
    segments_.push_back(s);
    body = static_cast<int>(segments_.size()) - 1;
    X_prev_acc = Pose::Identity();
    links_[j->child_link] = LinkPlace{body, Pose::Identity()};
    link_order_.push_back(j->child_link);
  }
  X_lastbody_tool_ = X_prev_acc * X_tip_tool;

  // Fold the off-chain subtrees into the path link they hang from. Only the
  // tree below the base link is the arm; the base's own other children are static.
  bodies_.assign(segments_.size(), BodyInertial{});
  std::vector<std::string> stack(link_order_.rbegin(), link_order_.rend());
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    const LinkPlace place = links_.at(link);
    for (const Joint* j : children[link]) {
      if (on_path.count(j->child_link)) continue;
      double frozen = 0.0;
      if (j->mimic) frozen = j->mimic->offset;
      const Pose X = place.X_body_link * j->origin * (j->movable() ? twin::jointMotion(*j, frozen) : Pose::Identity());
      links_[j->child_link] = LinkPlace{place.body, X};
      link_order_.push_back(j->child_link);
      stack.push_back(j->child_link);
    }
  }
  for (const twin::Link& l : robot.links) {
    auto it = links_.find(l.name);
    if (it == links_.end() || it->second.body < 0 || !l.inertial) continue;
    const Pose X = it->second.X_body_link * l.inertial->origin;
    addInertial(bodies_[it->second.body], l.inertial->mass, X.translation(),
                X.linear() * l.inertial->inertia * X.linear().transpose());
  }
}

double RobotModel::movingMass() const {
  double m = 0.0;
  for (const BodyInertial& b : bodies_) m += b.mass;
  return m;
}

RobotData RobotModel::makeData() const {
  RobotData d;
  const int n = segments();
  d.X_base_body.assign(n, Pose::Identity());
  d.axis = Eigen::Matrix3Xd::Zero(3, n);
  d.origin = Eigen::Matrix3Xd::Zero(3, n);
  d.com = Eigen::Matrix3Xd::Zero(3, n);
  d.J = Jacobian::Zero(6, dof());
  d.q = Eigen::VectorXd::Zero(dof());
  return d;
}

void RobotModel::checkData(const RobotData& data, const char* what) const {
  if (static_cast<int>(data.X_base_body.size()) != segments() || data.axis.cols() != segments() ||
      data.J.cols() != dof() || data.q.size() != dof()) {
    throw std::invalid_argument(std::string("RobotModel::") + what +
                                ": the RobotData was not made by this model's makeData() (chain '" + chain_.baseLink() +
                                "' -> '" + chain_.tipLink() + "')");
  }
}

void RobotModel::forwardKinematics(const Eigen::VectorXd& q, RobotData& data, bool jacobian) const {
  if (q.size() != dof()) {
    throw std::invalid_argument("RobotModel::forwardKinematics: q has size " + std::to_string(q.size()) +
                                ", expected dof() = " + std::to_string(dof()));
  }
  checkData(data, "forwardKinematics");
  Pose X = Pose::Identity();
  for (int s = 0; s < segments(); ++s) {
    const Segment& seg = segments_[s];
    X = X * seg.X_prev_joint;
    data.axis.col(s) = X.linear() * seg.axis;
    data.origin.col(s) = X.translation();
    const double value = seg.multiplier * q(seg.q_index) + seg.offset;
    if (seg.prismatic) {
      X.translation() += X.linear() * (value * seg.axis);
    } else {
      X.linear() = X.linear() * Eigen::AngleAxisd(value, seg.axis).toRotationMatrix();
    }
    data.X_base_body[s] = X;
    data.com.col(s) = X * bodies_[s].com;
  }
  data.X_base_tool = X * X_lastbody_tool_;
  if (jacobian) chain_.toolPoseAndJacobian(q, data.J);
  data.q = q;
}

std::vector<std::string> RobotModel::linkNames() const { return link_order_; }

twin::Pose RobotModel::linkPose(const RobotData& data, const std::string& link) const {
  checkData(data, "linkPose");
  auto it = links_.find(link);
  if (it == links_.end()) {
    throw std::invalid_argument("RobotModel::linkPose: link '" + link + "' is not on the chain '" + chain_.baseLink() +
                                "' -> '" + chain_.tipLink() + "' nor attached to it");
  }
  const LinkPlace& p = it->second;
  return p.body < 0 ? p.X_body_link : data.X_base_body[p.body] * p.X_body_link;
}

}  // namespace tandem::planner
