#pragma once
// Seeded random configurations of a kinematic chain, for tests and benches.
#include <tandem/planner/kinematics/kinematic_chain.hpp>

#include <random>

namespace tandem_test {

/// Uniform configuration within the chain's limits (dim = chain dof).
inline Eigen::VectorXd randomConfiguration(const tandem::planner::KinematicChain& chain, std::mt19937_64& rng) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    std::uniform_real_distribution<double> d(chain.lowerLimits()(i), chain.upperLimits()(i));
    q(i) = d(rng);
  }
  return q;
}

}  // namespace tandem_test
