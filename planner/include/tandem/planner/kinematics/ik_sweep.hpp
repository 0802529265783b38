#pragma once
// Solutions across the redundancy range of a Panda-class arm (a sweep of
// joint 7), the analytic solution nearest a seed, and ArmIkSolver, which
// picks the analytic solver for a Panda-class chain and the numeric one
// (numeric_ik.hpp) for any other.
#include <tandem/planner/kinematics/numeric_ik.hpp>
#include <tandem/planner/kinematics/panda_ik.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace tandem::planner {

struct SweepOptions {
  /// Spacing of the q7 samples, rad (> 0). 0.05 rad keeps a sweep of the
  /// Panda's 5.8 rad range at 117 analytic solves.
  double step{0.05};
};

/// Every in-limit solution for q7 = lower₇, lower₇ + step, …, upper₇ (the
/// upper limit always included). Throws std::invalid_argument when step ≤ 0.
[[nodiscard]] std::vector<Eigen::VectorXd> sweepRedundancy(const PandaIk& ik, const twin::Pose& X_base_tool,
                                                           const SweepOptions& options = {});

/// The analytic solution nearest to q_seed (Euclidean joint distance) over
/// q7 = seed₇ ± k·step: the search walks outwards from the seed's q7 and stops
/// once |Δq7| alone exceeds the best distance found, so the result is the
/// nearest among all swept q7 values. status is solved or not_converged;
/// attempts counts the q7 values tried. q_seed dim 7 (throws otherwise).
[[nodiscard]] IkResult solveAnalyticNearest(const PandaIk& ik, const twin::Pose& X_base_tool,
                                            const Eigen::VectorXd& q_seed, const SweepOptions& options = {});

/// The fast variant: walks q7 outwards from the seed's q7 in the same way and
/// returns, at the first q7 that has any solution, the one nearest q_seed.
/// Usually one or two analytic solves; the result keeps the seed's q7 when
/// that is feasible, but it need not be the nearest over all q7.
[[nodiscard]] IkResult solveAnalyticFromSeed(const PandaIk& ik, const twin::Pose& X_base_tool,
                                             const Eigen::VectorXd& q_seed, const SweepOptions& options = {});

enum class IkSolverChoice {
  automatic,  ///< analytic when the chain is Panda-class, else numeric
  analytic,   ///< Panda-class chains only (the constructor throws otherwise)
  numeric,
};

/// One IK front end for any chain. Holds a reference to the model, which must
/// outlive it; const members are thread-safe.
class ArmIkSolver {
 public:
  /// Throws std::invalid_argument when `choice` is analytic and the chain is
  /// not Panda-class (the message says why).
  /// With `nearest`, analytic solves search all of q7 for the solution
  /// nearest the seed (slower; see solveAnalyticNearest).
  ArmIkSolver(const RobotModel& model, IkSolverChoice choice = IkSolverChoice::automatic, IkOptions numeric = {},
              SweepOptions sweep = {}, bool nearest = false);
  ~ArmIkSolver();
  ArmIkSolver(ArmIkSolver&&) noexcept;
  ArmIkSolver& operator=(ArmIkSolver&&) = delete;

  /// "analytic" or "numeric": the solver solve() uses.
  [[nodiscard]] const char* solverName() const { return analytic_ ? "analytic" : "numeric"; }
  [[nodiscard]] bool analytic() const { return analytic_ != nullptr; }

  /// A solution near q_seed (dim dof). Analytic: solveAnalyticFromSeed, or
  /// solveAnalyticNearest when `nearest` was set; when the sweep finds none (the feasible q7 window may be narrower than
  /// the step) and the choice was automatic, the numeric solver runs from the
  /// seed. Numeric: solveIk with the options given.
  [[nodiscard]] IkResult solve(const twin::Pose& X_base_tool, const Eigen::VectorXd& q_seed) const;

 private:
  const RobotModel& model_;
  IkSolverChoice choice_;
  IkOptions numeric_;
  SweepOptions sweep_;
  bool nearest_{false};
  std::unique_ptr<PandaIk> analytic_;
};

/// Parses "auto", "analytic" or "numeric"; std::nullopt otherwise.
[[nodiscard]] std::optional<IkSolverChoice> parseIkSolverChoice(const std::string& text);

}  // namespace tandem::planner
