#include <tandem/planner/kinematics/ik_sweep.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tandem::planner {
namespace {

void checkStep(const SweepOptions& o, const char* what) {
  if (!(o.step > 0.0) || !std::isfinite(o.step)) {
    throw std::invalid_argument(std::string(what) + ": SweepOptions::step must be > 0 rad, got " +
                                std::to_string(o.step));
  }
}

void fillErrors(const KinematicChain& chain, const twin::Pose& target, IkResult& r) {
  const twin::Pose X = chain.toolPose(r.q);
  r.position_error = (X.translation() - target.translation()).norm();
  r.orientation_error = Eigen::AngleAxisd(Eigen::Matrix3d(X.linear().transpose() * target.linear())).angle();
}

}  // namespace

std::vector<Eigen::VectorXd> sweepRedundancy(const PandaIk& ik, const twin::Pose& X_base_tool,
                                             const SweepOptions& options) {
  checkStep(options, "sweepRedundancy");
  const double lo = ik.model().lowerLimits()(6);
  const double hi = ik.model().upperLimits()(6);
  std::vector<Eigen::VectorXd> out;
  PandaSolutions s;
  const long samples = static_cast<long>(std::floor((hi - lo) / options.step));
  for (long i = 0; i <= samples + 1; ++i) {
    const double q7 = i <= samples ? lo + static_cast<double>(i) * options.step : hi;
    if (i == samples + 1 && hi - (lo + static_cast<double>(samples) * options.step) < 1e-12) break;
    ik.solve(X_base_tool, q7, s);
    for (int k = 0; k < s.count; ++k) out.emplace_back(s.q[k]);
  }
  return out;
}

namespace {

/// Walks q7 = seed₇, seed₇ ± step, … within joint 7's limits and keeps the
/// solution nearest q_seed. With `first_only` it stops after the first q7
/// that has a solution; otherwise once |Δq7| alone exceeds the best distance.
IkResult walkQ7(const PandaIk& ik, const twin::Pose& X_base_tool, const Eigen::VectorXd& q_seed,
                const SweepOptions& options, bool first_only, const char* what) {
  checkStep(options, what);
  if (q_seed.size() != 7) {
    throw std::invalid_argument(std::string(what) + ": q_seed has size " + std::to_string(q_seed.size()) +
                                ", expected 7");
  }
  const double lo = ik.model().lowerLimits()(6);
  const double hi = ik.model().upperLimits()(6);
  const double seed7 = std::clamp(q_seed(6), lo, hi);
  IkResult r;
  double best = std::numeric_limits<double>::infinity();
  PandaSolutions s;
  for (long k = 0;; ++k) {
    const double dq7 = static_cast<double>(k) * options.step;
    const bool up_ok = seed7 + dq7 <= hi;
    const bool down_ok = k > 0 && seed7 - dq7 >= lo;
    // Every solution at this |Δq7| is at least that far from the seed.
    if ((!up_ok && !down_ok) || dq7 >= best) break;
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && !up_ok) || (side == 1 && !down_ok)) continue;
      ++r.attempts;
      ik.solve(X_base_tool, side == 0 ? seed7 + dq7 : seed7 - dq7, s);
      for (int i = 0; i < s.count; ++i) {
        const double d = (s.q[i] - q_seed).norm();
        if (d < best) {
          best = d;
          r.q = s.q[i];
        }
      }
    }
    if (first_only && std::isfinite(best)) break;
  }
  if (std::isfinite(best)) {
    r.status = IkStatus::solved;
  } else {
    r.status = IkStatus::not_converged;
    r.q = ik.model().chain().clampToLimits(q_seed);
  }
  fillErrors(ik.model().chain(), X_base_tool, r);
  return r;
}

}  // namespace

IkResult solveAnalyticNearest(const PandaIk& ik, const twin::Pose& X_base_tool, const Eigen::VectorXd& q_seed,
                              const SweepOptions& options) {
  return walkQ7(ik, X_base_tool, q_seed, options, /*first_only=*/false, "solveAnalyticNearest");
}

IkResult solveAnalyticFromSeed(const PandaIk& ik, const twin::Pose& X_base_tool, const Eigen::VectorXd& q_seed,
                               const SweepOptions& options) {
  return walkQ7(ik, X_base_tool, q_seed, options, /*first_only=*/true, "solveAnalyticFromSeed");
}

ArmIkSolver::ArmIkSolver(const RobotModel& model, IkSolverChoice choice, IkOptions numeric, SweepOptions sweep,
                         bool nearest)
    : model_(model), choice_(choice), numeric_(numeric), sweep_(sweep), nearest_(nearest) {
  checkStep(sweep, "ArmIkSolver");
  if (choice == IkSolverChoice::numeric) return;
  const PandaClassCheck panda = detectPandaClass(model);
  if (panda.ok()) {
    PandaIkOptions o;
    o.position_tolerance = std::max(numeric.position_tolerance, 1e-9);
    o.orientation_tolerance = std::max(numeric.orientation_tolerance, 1e-9);
    analytic_ = std::make_unique<PandaIk>(model, o);
  } else if (choice == IkSolverChoice::analytic) {
    throw std::invalid_argument("the analytic solver needs a Panda-class chain, and '" + model.chain().baseLink() +
                                "' -> '" + model.chain().tipLink() + "' is not: " + panda.why_not);
  }
}

ArmIkSolver::~ArmIkSolver() = default;
ArmIkSolver::ArmIkSolver(ArmIkSolver&&) noexcept = default;

IkResult ArmIkSolver::solve(const twin::Pose& X_base_tool, const Eigen::VectorXd& q_seed) const {
  if (analytic_) {
    IkResult r = nearest_ ? solveAnalyticNearest(*analytic_, X_base_tool, q_seed, sweep_)
                          : solveAnalyticFromSeed(*analytic_, X_base_tool, q_seed, sweep_);
    if (r.solved() || choice_ == IkSolverChoice::analytic) return r;
  }
  return solveIk(model_.chain(), X_base_tool, q_seed, numeric_);
}

std::optional<IkSolverChoice> parseIkSolverChoice(const std::string& text) {
  if (text == "auto") return IkSolverChoice::automatic;
  if (text == "analytic") return IkSolverChoice::analytic;
  if (text == "numeric") return IkSolverChoice::numeric;
  return std::nullopt;
}

}  // namespace tandem::planner
