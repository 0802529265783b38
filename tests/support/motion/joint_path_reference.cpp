// The via-point joint path and the constant-speed timing; see
// joint_path_reference.hpp.
#include <tandem_test/joint_path_reference.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace tandem_test {

using tandem::planner::straightLineValid;

std::optional<std::vector<Eigen::VectorXd>> findJointPath(const tandem::planner::StateValidity& valid,
                                                          const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                                          const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                                          const ViaPathOptions& options) {
  if (a.size() != b.size() || a.size() != lower.size() || a.size() != upper.size()) {
    throw std::invalid_argument("findJointPath: configurations and limits differ in size");
  }
  if (!valid(a) || !valid(b)) return std::nullopt;
  if (straightLineValid(valid, a, b, options.max_check_step)) return std::vector<Eigen::VectorXd>{a, b};

  std::mt19937_64 rng(options.seed);
  const Eigen::VectorXd lo = a.cwiseMin(b).array() - options.via_spread;
  const Eigen::VectorXd hi = a.cwiseMax(b).array() + options.via_spread;
  for (int attempt = 0; attempt < options.max_via_attempts; ++attempt) {
    Eigen::VectorXd via(a.size());
    for (Eigen::Index j = 0; j < a.size(); ++j) {
      const double l = std::max(lo[j], lower[j]);
      const double h = std::min(hi[j], upper[j]);
      via[j] = std::uniform_real_distribution<double>(l, std::max(l, h))(rng);
    }
    if (!valid(via)) continue;
    if (straightLineValid(valid, a, via, options.max_check_step) &&
        straightLineValid(valid, via, b, options.max_check_step)) {
      return std::vector<Eigen::VectorXd>{a, via, b};
    }
  }
  return std::nullopt;
}

tandem::twin::JointTrajectory timeParametrize(const std::vector<Eigen::VectorXd>& waypoints,
                                              const std::vector<std::string>& joint_names,
                                              const Eigen::VectorXd& velocity_limits, double velocity_scale,
                                              double min_segment_s) {
  tandem::twin::JointTrajectory traj;
  traj.joint_names = joint_names;
  double t = 0.0;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (k > 0) {
      double seg = min_segment_s;
      for (Eigen::Index j = 0; j < waypoints[k].size(); ++j) {
        const double v = velocity_limits[j] > 0 ? velocity_limits[j] : 1.0;
        seg = std::max(seg, std::abs(waypoints[k][j] - waypoints[k - 1][j]) / (velocity_scale * v));
      }
      t += seg;
    }
    traj.positions.push_back(waypoints[k]);
    traj.time_from_start.push_back(t);
  }
  return traj;
}

}  // namespace tandem_test
