#include <tandem/planner/motion/cartesian_path.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tandem::planner {

const char* toString(CartesianStatus status) {
  switch (status) {
    case CartesianStatus::success: return "success";
    case CartesianStatus::ik_failed: return "ik_failed";
    case CartesianStatus::joint_jump: return "joint_jump";
    case CartesianStatus::deviation: return "deviation";
    case CartesianStatus::collision: return "collision";
  }
  return "?";
}

namespace {

twin::Pose interpolate(const twin::Pose& A, const twin::Pose& B, double s) {
  twin::Pose X = twin::Pose::Identity();
  X.translation() = (1.0 - s) * A.translation() + s * B.translation();
  X.linear() = Eigen::Quaterniond(A.linear()).slerp(s, Eigen::Quaterniond(B.linear())).toRotationMatrix();
  return X;
}

}  // namespace

LineDeviation lineDeviation(const twin::Pose& X_from, const twin::Pose& X_to, double s, const twin::Pose& X_tool) {
  LineDeviation d;
  const Eigen::Vector3d a = X_from.translation();
  const Eigen::Vector3d ab = X_to.translation() - a;
  const double L2 = ab.squaredNorm();
  const double u = L2 > 0.0 ? std::clamp((X_tool.translation() - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  d.position = (X_tool.translation() - (a + u * ab)).norm();
  const twin::Pose X_s = interpolate(X_from, X_to, s);
  d.orientation = Eigen::AngleAxisd(X_s.linear().transpose() * X_tool.linear()).angle();
  return d;
}

CartesianPathResult planCartesianPath(const KinematicChain& chain, const StateValidity& valid,
                                      const Eigen::VectorXd& q_start, const twin::Pose& X_goal,
                                      const CartesianPathOptions& o) {
  if (q_start.size() != chain.dof()) throw std::invalid_argument("planCartesianPath: q_start must be dim dof");
  if (!(o.position_step > 0) || !(o.rotation_step > 0) || !(o.max_joint_step > 0) || !(o.check_resolution > 0) ||
      !(o.position_tolerance > 0) || !(o.orientation_tolerance > 0)) {
    throw std::invalid_argument("planCartesianPath: steps and tolerances must be positive");
  }
  CartesianPathResult r;
  const twin::Pose X_start = chain.toolPose(q_start);
  const double distance = (X_goal.translation() - X_start.translation()).norm();
  const double angle = Eigen::AngleAxisd(X_start.linear().transpose() * X_goal.linear()).angle();
  const int steps = std::max({1, static_cast<int>(std::ceil(distance / o.position_step)),
                              static_cast<int>(std::ceil(angle / o.rotation_step))});
  IkOptions ik = o.ik;
  ik.max_restarts = 0;
  ik.time_budget_s = 0.0;

  auto deviationOk = [&](const Eigen::VectorXd& qa, double sa, const Eigen::VectorXd& qb, double sb, int samples) {
    for (int i = 1; i < samples; ++i) {
      const double u = static_cast<double>(i) / samples;
      const LineDeviation d = lineDeviation(X_start, X_goal, sa + u * (sb - sa), chain.toolPose(qa + u * (qb - qa)));
      if (d.position > o.position_tolerance || d.orientation > o.orientation_tolerance) return false;
    }
    return true;
  };

  // Dense IK, each step seeded by the previous solution.
  if (!valid(q_start)) {
    r.status = CartesianStatus::collision;
    r.reason = "the start of the Cartesian segment is invalid";
    return r;
  }
  std::vector<Eigen::VectorXd> dense{q_start};
  std::vector<double> s_of{0.0};
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    const IkResult sol = solveIk(chain, interpolate(X_start, X_goal, s), dense.back(), ik);
    auto fail = [&](CartesianStatus status, const std::string& why) {
      r.status = status;
      r.reason = why + " at " + std::to_string(static_cast<int>(std::lround(100.0 * s))) + " % of the segment";
      r.fraction = s_of.back();
      r.waypoints = dense;
      return r;
    };
    if (!sol.solved()) return fail(CartesianStatus::ik_failed, "no IK near the previous step");
    if ((sol.q - dense.back()).cwiseAbs().maxCoeff() > o.max_joint_step) {
      return fail(CartesianStatus::joint_jump, "a joint jumped more than " + std::to_string(o.max_joint_step) + " rad");
    }
    if (!deviationOk(dense.back(), s_of.back(), sol.q, s, 4)) {
      return fail(CartesianStatus::deviation, "the tool left the line between two steps");
    }
    if (!straightLineValid(valid, dense.back(), sol.q, o.check_resolution)) {
      return fail(CartesianStatus::collision, "collision");
    }
    dense.push_back(sol.q);
    s_of.push_back(s);
  }

  // Keep only the waypoints the line needs: from each kept one, reach as far
  // as a joint-space chord stays on the line (checked at every dense step it
  // spans, and between) and valid.
  // The cheap test (tool deviation, FK only) picks the farthest candidate;
  // the collision check then runs once per kept chord, backing off only when
  // that chord is blocked (a chord to i + 1 is a dense step: already valid).
  std::vector<Eigen::VectorXd> kept{dense.front()};
  std::size_t i = 0;
  while (i + 1 < dense.size()) {
    std::size_t j = i + 1;
    while (j + 1 < dense.size() &&
           deviationOk(dense[i], s_of[i], dense[j + 1], s_of[j + 1], 2 * static_cast<int>(j + 1 - i))) {
      ++j;
    }
    while (j > i + 1 && !straightLineValid(valid, dense[i], dense[j], o.check_resolution)) --j;
    kept.push_back(dense[j]);
    i = j;
  }
  r.status = CartesianStatus::success;
  r.fraction = 1.0;
  r.waypoints = std::move(kept);
  return r;
}

}  // namespace tandem::planner
