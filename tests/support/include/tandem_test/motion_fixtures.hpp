#pragma once
// Fixtures for the collision and motion tests and benches: the arm chain of
// a scene and seeded collision-free configurations in it.
#include <tandem/planner/collision/collision_checker.hpp>
#include <tandem/planner/kinematics/kinematic_chain.hpp>
#include <tandem_test/chain_sampling.hpp>

#include <random>
#include <stdexcept>

namespace tandem_test {

/// The scene's arm chain (arm_base_link → arm_tip_link, with the tool offset).
inline tandem::planner::KinematicChain armChain(const tandem::twin::Scene& scene) {
  return tandem::planner::KinematicChain(*scene.robot.description, scene.robot.arm_base_link, scene.robot.arm_tip_link,
                                         scene.robot.tool_offset);
}

/// A uniformly drawn configuration that `checker` accepts (rejection
/// sampling, at most 10 000 draws; throws std::runtime_error beyond).
inline Eigen::VectorXd randomValidConfiguration(tandem::planner::CollisionChecker& checker, std::mt19937_64& rng) {
  for (int k = 0; k < 10000; ++k) {
    Eigen::VectorXd q = randomConfiguration(checker.chain(), rng);
    if (checker.valid(q)) return q;
  }
  throw std::runtime_error("tandem_test::randomValidConfiguration: no valid configuration in 10000 draws");
}

}  // namespace tandem_test
