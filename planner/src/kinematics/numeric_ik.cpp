#include <tandem/planner/kinematics/numeric_ik.hpp>

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

namespace tandem::planner {
namespace {

using Clock = std::chrono::steady_clock;

/// μ starts here and moves by these factors on rejected / accepted steps.
/// Growing faster than shrinking keeps the step from oscillating between
/// accept and reject near a solution.
constexpr double kInitialDampingFactor = 1.0;
constexpr double kDampingGrow = 4.0;
constexpr double kDampingShrink = 0.25;
constexpr double kMinDampingFactor = 1e-6;
/// Relative cost decrease below which an accepted step counts as a stall,
/// and the number of consecutive stalls that ends an attempt.
constexpr double kStallRelativeDecrease = 1e-2;
constexpr int kMaxStalls = 5;

/// Uniform double in [0, 1) from the top 53 bits: the same numbers on every
/// standard library, unlike std::uniform_real_distribution.
double unitUniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Pose error of X against the target, in the base frame: position (m) and
/// the rotation vector (rad) taking R to R_target.
struct PoseError {
  Eigen::Vector3d dp;
  Eigen::Vector3d dtheta;
  [[nodiscard]] double position() const { return dp.norm(); }
  [[nodiscard]] double orientation() const { return dtheta.norm(); }
};

PoseError poseError(const twin::Pose& X_target, const twin::Pose& X) {
  PoseError e;
  e.dp = X_target.translation() - X.translation();
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(X_target.linear() * X.linear().transpose()));
  e.dtheta = aa.angle() * aa.axis();
  return e;
}

struct Attempt {
  bool converged{false};
  bool timed_out{false};
  int iterations{0};
};

/// The mutable workspace of one solve: every buffer is sized once, so the
/// LM iterations themselves do not allocate.
class LmSolver {
 public:
  LmSolver(const KinematicChain& chain, const twin::Pose& target, const IkOptions& options,
           std::optional<Clock::time_point> deadline)
      : chain_(chain),
        target_(target),
        opt_(options),
        deadline_(deadline),
        n_(chain.dof()),
        J_(6, n_),
        J_trial_(6, n_),
        H_(n_, n_),
        g_(n_),
        dq_(n_),
        q_(n_),
        q_trial_(n_),
        ldlt_(n_) {}

  /// Runs LM from q_start (within limits). The final iterate is in q().
  Attempt run(const Eigen::VectorXd& q_start) {
    Attempt out;
    q_ = q_start;
    X_ = chain_.toolPoseAndJacobian(q_, J_);
    err_ = poseError(target_, X_);
    double cost = weightedCost(err_);
    double mu = kInitialDampingFactor;
    int stalls = 0;
    while (true) {
      if (meetsTolerance(err_)) {
        out.converged = true;
        return out;
      }
      if (out.iterations >= opt_.max_iterations || mu > opt_.max_damping_factor || stalls >= kMaxStalls) { return out; }
      if (deadline_ && Clock::now() >= *deadline_) {
        out.timed_out = true;
        return out;
      }
      ++out.iterations;
      computeStep(mu * 2.0 * cost + opt_.damping_floor);

      q_trial_ = (q_ + dq_).cwiseMax(chain_.lowerLimits()).cwiseMin(chain_.upperLimits());
      const twin::Pose X_trial = chain_.toolPoseAndJacobian(q_trial_, J_trial_);
      const PoseError err_trial = poseError(target_, X_trial);
      const double cost_trial = weightedCost(err_trial);
      if (cost_trial < cost) {
        stalls = (cost - cost_trial) < kStallRelativeDecrease * cost ? stalls + 1 : 0;
        q_.swap(q_trial_);
        J_.swap(J_trial_);
        X_ = X_trial;
        err_ = err_trial;
        cost = cost_trial;
        mu = std::max(mu * kDampingShrink, kMinDampingFactor);
      } else {
        mu *= kDampingGrow;
      }
    }
  }

  [[nodiscard]] const Eigen::VectorXd& q() const { return q_; }
  [[nodiscard]] const PoseError& error() const { return err_; }
  [[nodiscard]] double cost() const { return weightedCost(err_); }

 private:
  [[nodiscard]] bool meetsTolerance(const PoseError& e) const {
    return e.position() <= opt_.position_tolerance && e.orientation() <= opt_.orientation_tolerance;
  }

  /// ½|W e|², m², with W = diag(1, 1, 1, w, w, w).
  [[nodiscard]] double weightedCost(const PoseError& e) const {
    const double w = opt_.orientation_weight;
    return 0.5 * (e.dp.squaredNorm() + w * w * e.dtheta.squaredNorm());
  }

  /// Solves (JᵀW²J + λI) dq = JᵀW²e. Joints resting on a limit whose step
  /// would push them further out are then locked and the system re-solved,
  /// so that clamping does not bend the step of the remaining joints.
  void computeStep(double lambda) {
    const double w2 = opt_.orientation_weight * opt_.orientation_weight;
    Eigen::Matrix<double, 6, 1> e;
    e << err_.dp, w2 * err_.dtheta;
    // JᵀW²J = J_vᵀJ_v + w²·J_ωᵀJ_ω, formed without a scaled copy of J.
    H_.noalias() = J_.topRows<3>().transpose() * J_.topRows<3>();
    H_.noalias() += w2 * (J_.bottomRows<3>().transpose() * J_.bottomRows<3>());
    g_.noalias() = J_.transpose() * e;
    H_.diagonal().array() += lambda;
    ldlt_.compute(H_);
    dq_ = ldlt_.solve(g_);

    const Eigen::VectorXd& lo = chain_.lowerLimits();
    const Eigen::VectorXd& hi = chain_.upperLimits();
    bool locked = false;
    for (int i = 0; i < n_; ++i) {
      const bool out_low = q_(i) <= lo(i) && dq_(i) < 0.0;
      const bool out_high = q_(i) >= hi(i) && dq_(i) > 0.0;
      if (out_low || out_high) {
        H_.row(i).setZero();
        H_.col(i).setZero();
        H_(i, i) = 1.0;
        g_(i) = 0.0;
        locked = true;
      }
    }
    if (locked) {
      ldlt_.compute(H_);
      dq_ = ldlt_.solve(g_);
    }
  }

  const KinematicChain& chain_;
  const twin::Pose& target_;
  const IkOptions& opt_;
  std::optional<Clock::time_point> deadline_;
  int n_;
  Jacobian J_, J_trial_;
  Eigen::MatrixXd H_;
  Eigen::VectorXd g_, dq_, q_, q_trial_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  twin::Pose X_{twin::Pose::Identity()};
  PoseError err_{};
};

void validate(const KinematicChain& chain, const Eigen::VectorXd& q_seed, const IkOptions& o, bool seed_required) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("solveIk: " + what); };
  if (q_seed.size() != chain.dof() && (seed_required || q_seed.size() != 0)) {
    fail("q_seed has size " + std::to_string(q_seed.size()) + ", expected " + (seed_required ? "" : "0 or ") +
         "dof() = " + std::to_string(chain.dof()));
  }
  if (!(o.position_tolerance >= 0.0) || !(o.orientation_tolerance >= 0.0)) {
    fail("position_tolerance and orientation_tolerance must be >= 0");
  }
  if (o.max_iterations < 0 || o.max_restarts < 0) { fail("max_iterations and max_restarts must be >= 0"); }
  if (!(o.time_budget_s >= 0.0)) fail("time_budget_s must be >= 0 (0 = no limit)");
  if (!(o.orientation_weight > 0.0) || !(o.damping_floor >= 0.0) || !(o.max_damping_factor > 0.0)) {
    fail("orientation_weight and max_damping_factor must be > 0, damping_floor >= 0");
  }
}

/// Shared driver: runs attempts until `max_solutions` solutions are found or
/// a budget runs out; with `nearest`, the one closest to q_seed wins.
IkResult solve(const KinematicChain& chain, const twin::Pose& target, const Eigen::VectorXd& q_seed,
               const IkOptions& options, int max_solutions, bool nearest) {
  std::optional<Clock::time_point> deadline;
  if (options.time_budget_s > 0.0) {
    deadline = Clock::now() +
               std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_budget_s));
  }
  LmSolver lm(chain, target, options, deadline);
  std::mt19937_64 rng(options.seed);
  const Eigen::VectorXd& lo = chain.lowerLimits();
  const Eigen::VectorXd& hi = chain.upperLimits();
  Eigen::VectorXd start(chain.dof());

  IkResult best;      // lowest-cost iterate, returned when nothing converges
  IkResult solution;  // chosen solution so far
  double best_cost = std::numeric_limits<double>::infinity();
  double best_distance = std::numeric_limits<double>::infinity();
  int found = 0;
  int iterations = 0;
  int attempts = 0;
  bool timed_out = false;

  for (int a = 0; a <= options.max_restarts; ++a) {
    if (a == 0 && q_seed.size() == chain.dof()) {
      start = chain.clampToLimits(q_seed);
    } else {
      for (int i = 0; i < chain.dof(); ++i) start(i) = lo(i) + unitUniform(rng) * (hi(i) - lo(i));
    }
    const Attempt at = lm.run(start);
    ++attempts;
    iterations += at.iterations;
    const PoseError& e = lm.error();
    if (at.converged) {
      const double d = nearest ? (lm.q() - q_seed).norm() : 0.0;
      if (found == 0 || d < best_distance) {
        best_distance = d;
        solution.q = lm.q();
        solution.position_error = e.position();
        solution.orientation_error = e.orientation();
      }
      if (++found >= max_solutions) break;
    } else if (lm.cost() < best_cost) {
      best_cost = lm.cost();
      best.q = lm.q();
      best.position_error = e.position();
      best.orientation_error = e.orientation();
    }
    if (at.timed_out || (deadline && Clock::now() >= *deadline)) {
      timed_out = true;
      break;
    }
  }

  IkResult out;
  if (found > 0) {
    out = std::move(solution);
    out.status = IkStatus::solved;
  } else {
    out = std::move(best);
    out.status = timed_out ? IkStatus::timeout : IkStatus::not_converged;
    // A timeout before the first step leaves no iterate; report the start.
    if (out.q.size() != chain.dof()) {
      out.q = start;
      const PoseError e = poseError(target, chain.toolPose(start));
      out.position_error = e.position();
      out.orientation_error = e.orientation();
    }
  }
  out.iterations = iterations;
  out.attempts = attempts;
  return out;
}

}  // namespace

const char* toString(IkStatus status) {
  switch (status) {
    case IkStatus::solved: return "solved";
    case IkStatus::not_converged: return "not_converged";
    case IkStatus::timeout: return "timeout";
  }
  return "unknown";
}

IkResult solveIk(const KinematicChain& chain, const twin::Pose& X_base_tool_target, const Eigen::VectorXd& q_seed,
                 const IkOptions& options) {
  validate(chain, q_seed, options, /*seed_required=*/false);
  return solve(chain, X_base_tool_target, q_seed, options, 1, /*nearest=*/false);
}

IkResult solveIkNearest(const KinematicChain& chain, const twin::Pose& X_base_tool_target,
                        const Eigen::VectorXd& q_seed, const IkOptions& options, int max_solutions) {
  validate(chain, q_seed, options, /*seed_required=*/true);
  if (max_solutions < 1) {
    throw std::invalid_argument("solveIkNearest: max_solutions must be >= 1, got " + std::to_string(max_solutions));
  }
  return solve(chain, X_base_tool_target, q_seed, options, max_solutions, /*nearest=*/true);
}

}  // namespace tandem::planner
