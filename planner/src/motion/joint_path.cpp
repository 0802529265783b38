#include <tandem/planner/motion/joint_path.hpp>

#include <algorithm>
#include <cmath>

namespace tandem::planner {

bool straightLineValid(const StateValidity& valid, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                       double max_step) {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / max_step)));
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    if (!valid(a + t * (b - a))) return false;
  }
  return true;
}

}  // namespace tandem::planner
