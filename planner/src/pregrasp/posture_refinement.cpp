// The local refinement of a grasping posture (Chang & Pollard §IV-A, see
// pregrasp_posture.hpp): a descent in the 2-D subspace (object angle,
// redundancy), each point mapped onto the grasp constraint by the analytic IK.
#include "posture_search.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace tandem::planner {
namespace detail {
namespace {

constexpr double kCompassShrink = 0.25;  // step factor between the compass fallback's rings

/// The point of the convex hull of `points` (2-D) nearest the origin.
Eigen::Vector2d minNormInHull(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d best = points.front();
  for (const auto& p : points) {
    if (p.squaredNorm() < best.squaredNorm()) best = p;
  }
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const Eigen::Vector2d e = points[j] - points[i];
      if (!(e.squaredNorm() > 0.0)) continue;
      const double t = std::clamp(-points[i].dot(e) / e.squaredNorm(), 0.0, 1.0);
      const Eigen::Vector2d c = points[i] + t * e;
      if (c.squaredNorm() < best.squaredNorm()) best = c;
      for (std::size_t k = j + 1; k < points.size(); ++k) {
        // The origin inside the triangle (i, j, k): the hull holds 0.
        const double c1 = cross(points[j] - points[i], -points[i]);
        const double c2 = cross(points[k] - points[j], -points[j]);
        const double c3 = cross(points[i] - points[k], -points[k]);
        if ((c1 >= 0 && c2 >= 0 && c3 >= 0) || (c1 <= 0 && c2 <= 0 && c3 <= 0)) return Eigen::Vector2d::Zero();
      }
    }
  }
  return best;
}

/// Where the search may go next from the current posture: the plain descent
/// direction and, for the payload margin at a kink, the bundle's.
struct DescentDirections {
  Eigen::Vector2d dir{Eigen::Vector2d::Zero()};    ///< tried first (the bundle's when use_bundle)
  Eigen::Vector2d plain{Eigen::Vector2d::Zero()};  ///< the projected negative gradient alone
  bool descent{false};                             ///< dir is a usable direction
  bool use_bundle{false};                          ///< dir comes from the near-active joints' bundle
};

/// The local refinement (§IV-A) of one start posture, one accepted step at a
/// time, in the 2-D subspace x = (object angle, redundancy) within the box
/// [angle_min, angle_max] × the redundancy joint's limits. Holds the
/// workspaces the steps reuse.
class SubspaceDescent {
 public:
  SubspaceDescent(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& o, std::size_t grasp,
                  const PostureFilter& admissible)
      : o_(o),
        scorer_(ik, setup, o),
        manifold_(ik, setup, o, grasp, admissible),
        dof_(ik.model().dof()),
        payload_(o.cost.kind == PostureCostKind::payload_margin),
        lo_{o.angle_min, ik.model().lowerLimits()(kRedundancyIndex)},
        hi_{o.angle_max, ik.model().upperLimits()(kRedundancyIndex)},
        q_plus_(dof_),
        q_trial_(dof_),
        jmap_(dof_, 2),
        bound_grad_(dof_, 2),
        b_now_(dof_),
        b_fd_(dof_) {
    scorer_.setGrasp(grasp);
  }

  /// The posture's cost under these options; false when its margin is not bounded.
  bool score(GraspingPosture& p) { return scorer_.score(p.q, p); }

  /// One accepted step from `current` into `next`, the step length (rad)
  /// updated as the search found it; false when no step decreases the cost.
  bool step(const GraspingPosture& current, double& step, GraspingPosture& next) {
    const Eigen::Vector2d grad = costGradient(current);
    const DescentDirections d = directions(current, grad, step);
    next = current;
    return lineSearch(current, d, step, next) || compassSearch(current, step, next);
  }

 private:
  /// ∂cost/∂(angle, redundancy) at `current`: ∂q/∂x by differences of the IK
  /// map, chained with the analytic ∂cost/∂q. For the payload margin also
  /// every joint's bound (b_now_) and its differences (bound_grad_, kg/rad).
  Eigen::Vector2d costGradient(const GraspingPosture& current) {
    const Eigen::VectorXd dcost_dq = scorer_.costGradient(current.q);
    jmap_.setZero();
    bound_grad_.setZero();
    if (payload_) scorer_.bounds(current.q, b_now_);
    const double x[2] = {current.object_angle, current.redundancy};
    const double h = o_.difference_step;
    for (int d = 0; d < 2; ++d) {
      if (lo_[d] == hi_[d]) continue;
      double xp[2] = {x[0], x[1]};
      double xm[2] = {x[0], x[1]};
      xp[d] = std::min(x[d] + h, hi_[d]);
      xm[d] = std::max(x[d] - h, lo_[d]);
      // Forward differences (one IK solve per direction; the truncation
      // error O(h) is far below what the step search resolves), backward
      // where the forward point is outside the box or does not map.
      double hd = 0.0;
      if (xp[d] > x[d] && manifold_.map(xp[0], xp[1], current.q, q_plus_)) {
        hd = xp[d] - x[d];
      } else if (xm[d] < x[d] && manifold_.map(xm[0], xm[1], current.q, q_plus_)) {
        hd = xm[d] - x[d];
      }
      if (hd == 0.0) continue;
      jmap_.col(d) = (q_plus_ - current.q) / hd;
      if (payload_) {
        scorer_.bounds(q_plus_, b_fd_);
        for (int j = 0; j < dof_; ++j) bound_grad_(j, d) = (b_fd_(j) - b_now_(j)) / hd;
      }
    }
    return jmap_.transpose() * dcost_dq;
  }

  /// d with the components that would leave the box at `current` zeroed.
  Eigen::Vector2d project(const GraspingPosture& current, Eigen::Vector2d d) const {
    const double x[2] = {current.object_angle, current.redundancy};
    for (int i = 0; i < 2; ++i) {
      if ((x[i] <= lo_[i] && d(i) < 0.0) || (x[i] >= hi_[i] && d(i) > 0.0)) d(i) = 0.0;
    }
    return d;
  }

  /// The descent direction, projected onto the box of the subspace. The
  /// payload margin is the minimum of the joints' bounds, so its cost has
  /// kinks where the limiting joint changes; along the limiting joint's
  /// gradient alone the search zigzags there. Every joint whose bound could
  /// become the minimum within one step is near-active; the steepest descent
  /// of their maximum cost is minus the min-norm point of the hull of their
  /// subspace gradients (the limiting joint's analytic, the others' from the
  /// same IK-map differences).
  DescentDirections directions(const GraspingPosture& current, const Eigen::Vector2d& grad, double step) {
    DescentDirections out;
    out.dir = project(current, -grad);
    out.descent = out.dir.norm() > 0.0 && out.dir.allFinite();
    if (out.descent) out.dir.normalize();
    out.plain = out.dir;
    if (payload_ && current.limiting_joint >= 0) {
      bundle_.assign(1, grad);
      const double b_min = b_now_(current.limiting_joint);
      for (int j = 0; j < dof_; ++j) {
        if (j == current.limiting_joint || !std::isfinite(b_now_(j))) continue;
        const Eigen::Vector2d gj = -bound_grad_.row(j).transpose();
        if (b_now_(j) - b_min <= step * (gj.norm() + grad.norm())) bundle_.push_back(gj);
      }
      if (bundle_.size() > 1) {
        const Eigen::Vector2d d = project(current, -minNormInHull(bundle_));
        if (d.norm() > 1e-12 && d.allFinite()) {
          out.dir = d.normalized();
          out.descent = out.use_bundle = true;
        }
      }
    }
    return out;
  }

  /// The posture `length` rad along d from `current` (clamped to the box)
  /// into `out`; true when it maps onto the manifold and costs less.
  bool tryStep(const GraspingPosture& current, const Eigen::Vector2d& d, double length, GraspingPosture& out) {
    out.object_angle = std::clamp(current.object_angle + length * d(0), lo_[0], hi_[0]);
    out.redundancy = std::clamp(current.redundancy + length * d(1), lo_[1], hi_[1]);
    if (out.object_angle == current.object_angle && out.redundancy == current.redundancy) return false;
    if (!manifold_.map(out.object_angle, out.redundancy, current.q, q_trial_)) return false;
    out.q = q_trial_;
    return scorer_.score(out.q, out) && out.cost < current.cost;
  }

  /// Step halving from `step` until the cost decreases on the manifold: the
  /// bundle's direction first, then the plain one.
  bool lineSearch(const GraspingPosture& current, const DescentDirections& d, double& step, GraspingPosture& trial) {
    const double first_step = step;
    for (int attempt = 0; attempt < (d.use_bundle ? 2 : 1) && d.descent; ++attempt) {
      const Eigen::Vector2d& dir = attempt == 0 ? d.dir : d.plain;
      if (attempt == 1 && !(d.plain.norm() > 0.0 && d.plain.allFinite())) break;
      for (step = first_step; step >= o_.min_step; step *= 0.5) {
        if (tryStep(current, dir, step, trial)) return true;
      }
    }
    return false;
  }

  /// Where neither direction decreases the cost (a kink the bundle did not
  /// resolve, or the end): the eight compass directions of the subspace, the
  /// best decrease at the largest step that has one (quartering the step
  /// between rings: this runs once at the end).
  bool compassSearch(const GraspingPosture& current, double& step, GraspingPosture& trial) {
    bool moved = false;
    GraspingPosture candidate = current;
    for (step = o_.initial_step; step >= o_.min_step && !moved; step *= kCompassShrink) {
      for (int k = 0; k < 8; ++k) {
        const double phi = static_cast<double>(k) * std::numbers::pi / 4.0;
        if (tryStep(current, Eigen::Vector2d(std::cos(phi), std::sin(phi)), step, candidate) &&
            (!moved || candidate.cost < trial.cost)) {
          trial = candidate;
          moved = true;
        }
      }
    }
    if (moved) step /= kCompassShrink;  // undo the loop's last shrink
    return moved;
  }

  const PregraspOptions& o_;
  Scorer scorer_;
  ManifoldMap manifold_;
  const int dof_;
  const bool payload_;
  const double lo_[2];  ///< the box's lower corner: angle_min, the redundancy joint's lower limit (rad)
  const double hi_[2];  ///< and its upper corner
  Eigen::VectorXd q_plus_, q_trial_;
  Eigen::Matrix<double, Eigen::Dynamic, 2> jmap_;        // ∂q/∂(angle, redundancy)
  Eigen::Matrix<double, Eigen::Dynamic, 2> bound_grad_;  // ∂bound_j/∂(angle, redundancy), kg/rad
  Eigen::VectorXd b_now_, b_fd_;
  std::vector<Eigen::Vector2d> bundle_;
};

}  // namespace

PregraspResult refineChecked(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& o,
                             const GraspingPosture& start, const PostureFilter& admissible) {
  PregraspResult result;
  result.initial = start;
  GraspingPosture current = start;
  SubspaceDescent descent(ik, setup, o, start.grasp_index, admissible);
  // The start's own cost under these options (it may come from elsewhere).
  if (!descent.score(current)) {
    result.refined = start;
    result.reason = "the start posture has no bounded payload margin";
    return result;
  }
  result.initial = current;
  double step = o.initial_step;
  GraspingPosture next;
  for (int accepted = 0; accepted < o.max_steps; ++accepted) {
    if (!descent.step(current, step, next)) break;
    const double improvement = current.cost - next.cost;
    current = next;
    result.steps.push_back(current);
    step = std::min(2.0 * step, o.max_step);
    if (improvement < o.min_improvement) break;
  }
  result.refined = current;
  return result;
}

}  // namespace detail

PregraspResult refinePregraspPosture(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& options,
                                     const GraspingPosture& start, const PostureFilter& admissible) {
  detail::checkInputs(ik, setup, options, "refinePregraspPosture");
  detail::checkStart(ik, setup, start);
  return detail::refineChecked(ik, setup, options, start, admissible);
}

}  // namespace tandem::planner
