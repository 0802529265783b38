#include <tandem/planner/collision/collision_aware_ik.hpp>

#include <limits>

namespace tandem::planner {

IkSolverFn numericIkSolver(const KinematicChain& chain, IkOptions options) {
  options.time_budget_s = 0.0;
  return [&chain, options](const twin::Pose& X, const Eigen::VectorXd& q_seed, int attempt) {
    IkOptions o = options;
    o.seed = options.seed ^ (static_cast<std::uint64_t>(attempt) * 0x9E3779B97F4A7C15ULL);
    // Later attempts start from a random configuration: the seed's basin
    // already gave a colliding (or no) solution.
    const IkResult r = solveIk(chain, X, attempt == 0 ? q_seed : Eigen::VectorXd(), o);
    return r.solved() ? std::vector<Eigen::VectorXd>{r.q} : std::vector<Eigen::VectorXd>{};
  };
}

CollisionAwareIkResult solveCollisionFreeIk(const IkSolverFn& solver, const StateValidity& valid,
                                            const twin::Pose& X_base_tool, const Eigen::VectorXd& q_seed,
                                            const CollisionAwareIkOptions& options) {
  CollisionAwareIkResult r;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::VectorXd& q : solver(X_base_tool, q_seed, attempt)) {
      ++r.solutions;
      if (!valid(q)) {
        ++r.rejected;
        continue;
      }
      const double d = q_seed.size() == q.size() ? (q - q_seed).norm() : 0.0;
      if (d < best) {
        best = d;
        r.q = q;
      }
    }
    if (r.q) return r;
  }
  r.reason = r.solutions == 0 ? "no IK solution" : "every IK solution collides";
  return r;
}

}  // namespace tandem::planner
