#pragma once
// Collision-aware IK (Pandey et al. 2012, §III-H: IK gives collision-free
// grasp and place configurations): IK solutions filtered through a validity
// check. Any solver plugs in through IkSolverFn, so an analytic solver that
// returns every branch (e.g. for the Panda) replaces the numeric one.
#include <tandem/planner/collision/state_validity.hpp>
#include <tandem/planner/kinematics/kinematic_chain.hpp>
#include <tandem/planner/kinematics/numeric_ik.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tandem::planner {

/// IK solutions (each dim dof) for X_base_tool (the tool in the chain's base
/// frame), starting from `q_seed`; `attempt` (0, 1, …) asks for a different
/// set each call (a numeric solver reseeds its restarts, an analytic one may
/// ignore it). An empty result means no solution for this attempt.
using IkSolverFn = std::function<std::vector<Eigen::VectorXd>(const twin::Pose& X_base_tool,
                                                              const Eigen::VectorXd& q_seed, int attempt)>;

/// solveIk (damped least squares with restarts) as an IkSolverFn: one
/// solution per attempt, attempt k seeded by options.seed mixed with k
/// (no wall-clock budget, so deterministic). `chain` must outlive the result.
[[nodiscard]] IkSolverFn numericIkSolver(const KinematicChain& chain, IkOptions options);

struct CollisionAwareIkOptions {
  int max_attempts{6};  ///< solver calls before giving up
};

struct CollisionAwareIkResult {
  std::optional<Eigen::VectorXd> q;  ///< the valid solution nearest to q_seed (Euclidean), if any
  int solutions{0};                  ///< solutions the solver returned
  int rejected{0};                   ///< of them, invalid (collision or limits)
  std::string reason;                ///< "no IK solution" or "every IK solution collides"; empty on success

  [[nodiscard]] bool solved() const { return q.has_value(); }
};

/// Calls `solver` up to max_attempts times and returns at the first attempt
/// that yields a valid solution (the nearest to q_seed among that attempt's
/// valid ones).
[[nodiscard]] CollisionAwareIkResult solveCollisionFreeIk(const IkSolverFn& solver, const StateValidity& valid,
                                                          const twin::Pose& X_base_tool, const Eigen::VectorXd& q_seed,
                                                          const CollisionAwareIkOptions& options = {});

}  // namespace tandem::planner
