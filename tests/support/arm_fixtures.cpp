// Twin-level arm fixtures; see arm_fixtures.hpp.
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <tandem/twin/robot_description.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace tandem_test {

namespace twin = tandem::twin;

namespace {

/// The movable, non-mimic joints from arm_base_link to arm_tip_link, base first.
std::vector<const twin::Joint*> armJoints(const twin::Scene& scene) {
  const twin::RobotDescription& robot = *scene.robot.description;
  std::vector<const twin::Joint*> joints;
  std::string link = scene.robot.arm_tip_link;
  while (link != scene.robot.arm_base_link) {
    const twin::Joint* j = robot.parentJoint(link);
    if (!j) throw std::runtime_error("tandem_test: arm_tip_link is not below arm_base_link");
    if (j->movable() && !j->mimic) joints.push_back(j);
    link = j->parent_link;
  }
  std::reverse(joints.begin(), joints.end());
  return joints;
}

/// The 6-vector (position error, m; rotation error as a rotation vector, rad,
/// world frame) from the tool at `q` to X_W_target.
Eigen::Matrix<double, 6, 1> toolError(const twin::Scene& scene, const twin::JointPositions& q,
                                      const twin::Pose& X_W_target) {
  const twin::Pose X = toolPose(scene, q);
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = X.translation() - X_W_target.translation();
  const Eigen::AngleAxisd r(X.linear() * X_W_target.linear().transpose());
  e.tail<3>() = r.angle() * r.axis();
  return e;
}

}  // namespace

twin::Pose toolPose(const twin::Scene& scene, const twin::JointPositions& q) {
  const auto poses = twin::linkPoses(*scene.robot.description, q, scene.robot.base_pose);
  return poses.at(scene.robot.arm_tip_link) * scene.robot.tool_offset;
}

twin::JointPositions armConfiguration(const twin::Scene& scene, const twin::Pose& X_W_tool, twin::JointPositions seed) {
  constexpr int kMaxIterations = 500;
  constexpr double kTolerance = 1e-9;    // m and rad, the error's norm
  constexpr double kStep = 1e-6;         // rad or m, central differences
  constexpr double kDamping = 1e-3;      // λ of damped least squares
  constexpr double kMaxJointStep = 0.2;  // rad or m per iteration
  const std::vector<const twin::Joint*> joints = armJoints(scene);
  if (seed.empty()) seed = pandaReady();
  twin::JointPositions q;
  for (const twin::Joint* j : joints) q[j->name] = seed.count(j->name) ? seed.at(j->name) : 0.0;
  const auto n = static_cast<Eigen::Index>(joints.size());
  for (int it = 0; it < kMaxIterations; ++it) {
    const Eigen::Matrix<double, 6, 1> e = toolError(scene, q, X_W_tool);
    if (e.norm() < kTolerance) return q;
    Eigen::MatrixXd J(6, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const std::string& name = joints[static_cast<std::size_t>(k)]->name;
      twin::JointPositions plus = q, minus = q;
      plus[name] += kStep;
      minus[name] -= kStep;
      J.col(k) = (toolError(scene, plus, X_W_tool) - toolError(scene, minus, X_W_tool)) / (2 * kStep);
    }
    const Eigen::Matrix<double, 6, 6> JJt =
        J * J.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::VectorXd dq = -J.transpose() * JJt.ldlt().solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > kMaxJointStep) dq *= kMaxJointStep / largest;
    for (Eigen::Index k = 0; k < n; ++k) {
      const twin::Joint& j = *joints[static_cast<std::size_t>(k)];
      double& v = q[j.name];
      v += dq[k];
      if (j.type != twin::JointType::continuous && j.limits.upper > j.limits.lower) {
        v = std::clamp(v, j.limits.lower, j.limits.upper);
      }
    }
  }
  throw std::runtime_error("tandem_test::armConfiguration: IK did not converge");
}

}  // namespace tandem_test
