#include <tandem/planner/pregrasp/pregrasp_posture.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tandem::planner {
namespace {

constexpr int kRedundancyIndex = 6;      // q7 of a Panda-class arm (panda_ik.hpp)
constexpr double kCompassShrink = 0.25;  // step factor between the compass fallback's rings

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void checkInputs(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& o, const char* fn) {
  const std::string f = std::string(fn) + ": ";
  require(std::isfinite(o.angle_min) && std::isfinite(o.angle_max) && o.angle_min <= o.angle_max,
          f + "PregraspOptions::angle_min must be <= angle_max (finite, rad), got [" + std::to_string(o.angle_min) +
              ", " + std::to_string(o.angle_max) + "]");
  require(o.angle_step > 0.0 && std::isfinite(o.angle_step),
          f + "PregraspOptions::angle_step must be > 0 rad, got " + std::to_string(o.angle_step));
  require(o.redundancy_step > 0.0 && std::isfinite(o.redundancy_step),
          f + "PregraspOptions::redundancy_step must be > 0 rad, got " + std::to_string(o.redundancy_step));
  require(o.max_steps >= 0, f + "PregraspOptions::max_steps must be >= 0, got " + std::to_string(o.max_steps));
  require(o.refine_candidates >= 1,
          f + "PregraspOptions::refine_candidates must be >= 1, got " + std::to_string(o.refine_candidates));
  require(o.initial_step > 0.0 && o.max_step >= o.initial_step && o.min_step > 0.0 && o.min_step <= o.initial_step,
          f + "PregraspOptions steps must satisfy 0 < min_step <= initial_step <= max_step");
  require(o.difference_step > 0.0,
          f + "PregraspOptions::difference_step must be > 0 rad, got " + std::to_string(o.difference_step));
  require(o.max_joint_jump > 0.0,
          f + "PregraspOptions::max_joint_jump must be > 0 rad, got " + std::to_string(o.max_joint_jump));
  require(o.min_improvement >= 0.0, f + "PregraspOptions::min_improvement must be >= 0");
  require(o.gravity.norm() > 0.0 && o.gravity.allFinite(), f + "PregraspOptions::gravity must be non-zero");
  if (o.cost.kind == PostureCostKind::joint_torque) {
    require(o.cost.joint >= 0 && o.cost.joint < ik.model().dof(),
            f + "PostureCost::joint " + std::to_string(o.cost.joint) + " is out of range [0, " +
                std::to_string(ik.model().dof()) + ") for the joint_torque cost");
  }
  require(std::isfinite(setup.object_mass) && setup.object_mass >= 0.0,
          f + "PivotSetup::object_mass must be finite and >= 0 kg, got " + std::to_string(setup.object_mass));
  require(setup.com_object.allFinite(), f + "PivotSetup::com_object must be finite");
}

/// The sampled object angles: angle_min, angle_min + step, … ≤ angle_max; a
/// full turn does not repeat its first angle.
std::vector<double> sampledAngles(const PregraspOptions& o) {
  std::vector<double> angles;
  const double span = o.angle_max - o.angle_min;
  const long n = static_cast<long>(std::floor(span / o.angle_step + 1e-9));
  const bool full_turn = span >= 2.0 * std::numbers::pi - 1e-9;
  for (long k = 0; k <= n; ++k) {
    const double a = o.angle_min + static_cast<double>(k) * o.angle_step;
    if (full_turn && a >= o.angle_min + 2.0 * std::numbers::pi - 1e-9) break;
    angles.push_back(std::min(a, o.angle_max));
  }
  return angles;
}

/// Evaluates postures of one (setup, options): the payload COM in the tool
/// frame per grasp and a reused workspace.
class Scorer {
 public:
  Scorer(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& o)
      : model_(ik.model()), setup_(setup), o_(o), data_(model_.makeData()) {
    margin_options_.gravity = o.gravity;
  }

  void setGrasp(std::size_t grasp) {
    margin_options_.com_in_tool = setup_.handle_grasps[grasp].inverse() * setup_.com_object;
  }

  /// Cost, margin and limiting joint at q; false when the margin is not bounded.
  bool score(const Eigen::VectorXd& q, GraspingPosture& p) {
    const PayloadMargin m = payloadMargin(model_, data_, q, margin_options_);
    if (m.status != MarginStatus::bounded || !std::isfinite(m.mass)) return false;
    p.payload_margin_kg = m.mass - setup_.object_mass;
    p.limiting_joint = m.limiting_joint;
    if (o_.cost.kind == PostureCostKind::payload_margin) {
      p.cost = -p.payload_margin_kg;
    } else {
      const int j = o_.cost.joint;
      p.cost = std::abs(m.gravity_torque(j) + setup_.object_mass * m.unit_torque(j));
    }
    return true;
  }

  /// Every joint's payload bound at q (kg, dim dof; +inf for a joint with no
  /// effort limit or not loaded by the payload), the per-joint terms whose
  /// minimum payloadMargin() reports (dynamics.hpp, same formula).
  void bounds(const Eigen::VectorXd& q, Eigen::VectorXd& out) {
    const PayloadMargin m = payloadMargin(model_, data_, q, margin_options_);
    const Eigen::VectorXd& limit = model_.effortLimits();
    out.resize(model_.dof());
    for (int i = 0; i < model_.dof(); ++i) {
      const double tu = m.unit_torque(i);
      out(i) = !(limit(i) > 0.0) || std::abs(tu) <= margin_options_.min_loading
                   ? std::numeric_limits<double>::infinity()
                   : (std::copysign(limit(i), tu) - m.gravity_torque(i)) / tu;
    }
  }

  /// ∂cost/∂q at q (analytic, dynamics.hpp).
  Eigen::VectorXd costGradient(const Eigen::VectorXd& q) {
    if (o_.cost.kind == PostureCostKind::payload_margin) {
      return -payloadMarginGradient(model_, data_, q, margin_options_).gradient;
    }
    return singleJointTorqueCost(model_, data_, q, o_.cost.joint, setup_.object_mass, margin_options_).gradient;
  }

 private:
  const RobotModel& model_;
  const PivotSetup& setup_;
  const PregraspOptions& o_;
  RobotData data_;
  PayloadMarginOptions margin_options_;
};

/// The subspace point (angle, redundancy) mapped to a full posture through
/// the analytic IK: the solution nearest q_prev, within max_joint_jump of it
/// in every joint, admissible.
class ManifoldMap {
 public:
  ManifoldMap(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& o, std::size_t grasp,
              const PostureFilter& admissible)
      : ik_(ik), setup_(setup), o_(o), grasp_(grasp), admissible_(admissible) {}

  bool map(double angle, double redundancy, const Eigen::VectorXd& q_prev, Eigen::VectorXd& q_out) {
    ik_.solve(graspTarget(setup_, angle, grasp_, o_.gravity), redundancy, sols_);
    int best = -1;
    double best_jump = std::numeric_limits<double>::infinity();
    for (int i = 0; i < sols_.count; ++i) {
      const double jump = (sols_.q[i] - q_prev).cwiseAbs().maxCoeff();
      if (jump < best_jump) {
        best_jump = jump;
        best = i;
      }
    }
    if (best < 0 || best_jump > o_.max_joint_jump) return false;
    q_out = sols_.q[best];
    return !admissible_ || admissible_(q_out);
  }

 private:
  const PandaIk& ik_;
  const PivotSetup& setup_;
  const PregraspOptions& o_;
  std::size_t grasp_;
  const PostureFilter& admissible_;
  PandaSolutions sols_;
};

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

void checkStart(const PandaIk& ik, const PivotSetup& setup, const GraspingPosture& start) {
  require(start.grasp_index < setup.handle_grasps.size(),
          "refinePregraspPosture: start.grasp_index " + std::to_string(start.grasp_index) + " is out of range for " +
              std::to_string(setup.handle_grasps.size()) + " handle grasps");
  require(start.q.size() == ik.model().dof(), "refinePregraspPosture: start.q has size " +
                                                  std::to_string(start.q.size()) + ", expected " +
                                                  std::to_string(ik.model().dof()));
}

PregraspResult refineChecked(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& o,
                             const GraspingPosture& start, const PostureFilter& admissible) {
  PregraspResult result;
  result.initial = start;
  GraspingPosture current = start;
  Scorer scorer(ik, setup, o);
  scorer.setGrasp(start.grasp_index);
  ManifoldMap manifold(ik, setup, o, start.grasp_index, admissible);
  const double r_lo = ik.model().lowerLimits()(kRedundancyIndex);
  const double r_hi = ik.model().upperLimits()(kRedundancyIndex);
  const double h = o.difference_step;
  // The start's own cost under these options (it may come from elsewhere).
  if (!scorer.score(current.q, current)) {
    result.refined = start;
    result.reason = "the start posture has no bounded payload margin";
    return result;
  }
  result.initial = current;

  Eigen::VectorXd q_plus(ik.model().dof()), q_trial(ik.model().dof());
  const int dof = ik.model().dof();
  const bool payload = o.cost.kind == PostureCostKind::payload_margin;
  Eigen::Matrix<double, Eigen::Dynamic, 2> jmap(dof, 2);        // ∂q/∂(angle, redundancy)
  Eigen::Matrix<double, Eigen::Dynamic, 2> bound_grad(dof, 2);  // ∂bound_j/∂(angle, redundancy), kg/rad
  Eigen::VectorXd b_now(dof), b_fd(dof);
  std::vector<Eigen::Vector2d> bundle;
  double step = o.initial_step;
  for (int accepted = 0; accepted < o.max_steps;) {
    // ∂q/∂(angle, redundancy) by differences of the IK map, chained with the
    // analytic ∂cost/∂q.
    const Eigen::VectorXd dcost_dq = scorer.costGradient(current.q);
    jmap.setZero();
    bound_grad.setZero();
    if (payload) scorer.bounds(current.q, b_now);
    const double x[2] = {current.object_angle, current.redundancy};
    const double lo[2] = {o.angle_min, r_lo};
    const double hi[2] = {o.angle_max, r_hi};
    for (int d = 0; d < 2; ++d) {
      if (lo[d] == hi[d]) continue;
      double xp[2] = {x[0], x[1]};
      double xm[2] = {x[0], x[1]};
      xp[d] = std::min(x[d] + h, hi[d]);
      xm[d] = std::max(x[d] - h, lo[d]);
      // Forward differences (one IK solve per direction; the truncation
      // error O(h) is far below what the step search resolves), backward
      // where the forward point is outside the box or does not map.
      double hd = 0.0;
      if (xp[d] > x[d] && manifold.map(xp[0], xp[1], current.q, q_plus)) {
        hd = xp[d] - x[d];
      } else if (xm[d] < x[d] && manifold.map(xm[0], xm[1], current.q, q_plus)) {
        hd = xm[d] - x[d];
      }
      if (hd == 0.0) continue;
      jmap.col(d) = (q_plus - current.q) / hd;
      if (payload) {
        scorer.bounds(q_plus, b_fd);
        for (int j = 0; j < dof; ++j) bound_grad(j, d) = (b_fd(j) - b_now(j)) / hd;
      }
    }
    const Eigen::Vector2d grad = jmap.transpose() * dcost_dq;
    const auto project = [&](Eigen::Vector2d d) {
      for (int i = 0; i < 2; ++i) {
        if ((x[i] <= lo[i] && d(i) < 0.0) || (x[i] >= hi[i] && d(i) > 0.0)) d(i) = 0.0;
      }
      return d;
    };
    // Descent direction, projected onto the box of the subspace.
    Eigen::Vector2d dir = project(-grad);
    bool descent = dir.norm() > 0.0 && dir.allFinite();
    if (descent) dir.normalize();
    // The payload margin is the minimum of the joints' bounds, so its cost
    // has kinks where the limiting joint changes; along the limiting joint's
    // gradient alone the search zigzags there. Every joint whose bound could
    // become the minimum within one step is near-active; the steepest descent
    // of their maximum cost is minus the min-norm point of the hull of their
    // subspace gradients (the limiting joint's analytic, the others' from the
    // same IK-map differences).
    Eigen::Vector2d plain = dir;
    bool use_bundle = false;
    if (payload && current.limiting_joint >= 0) {
      bundle.assign(1, grad);
      const double b_min = b_now(current.limiting_joint);
      for (int j = 0; j < dof; ++j) {
        if (j == current.limiting_joint || !std::isfinite(b_now(j))) continue;
        const Eigen::Vector2d gj = -bound_grad.row(j).transpose();
        if (b_now(j) - b_min <= step * (gj.norm() + grad.norm())) bundle.push_back(gj);
      }
      if (bundle.size() > 1) {
        Eigen::Vector2d d = project(-minNormInHull(bundle));
        if (d.norm() > 1e-12 && d.allFinite()) {
          dir = d.normalized();
          descent = use_bundle = true;
        }
      }
    }

    // Step halving until the cost decreases on the manifold.
    GraspingPosture trial = current;
    const auto tryStep = [&](const Eigen::Vector2d& d, double length, GraspingPosture& out) {
      out.object_angle = std::clamp(x[0] + length * d(0), lo[0], hi[0]);
      out.redundancy = std::clamp(x[1] + length * d(1), lo[1], hi[1]);
      if (out.object_angle == x[0] && out.redundancy == x[1]) return false;
      if (!manifold.map(out.object_angle, out.redundancy, current.q, q_trial)) return false;
      out.q = q_trial;
      return scorer.score(out.q, out) && out.cost < current.cost;
    };
    bool moved = false;
    const double first_step = step;
    for (int attempt = 0; attempt < (use_bundle ? 2 : 1) && descent && !moved; ++attempt) {
      const Eigen::Vector2d& d = attempt == 0 ? dir : plain;
      if (attempt == 1 && !(plain.norm() > 0.0 && plain.allFinite())) break;
      for (step = first_step; step >= o.min_step; step *= 0.5) {
        if (tryStep(d, step, trial)) {
          moved = true;
          break;
        }
      }
    }
    if (!moved) {
      // Where neither direction decreases the cost (a kink the bundle did not
      // resolve, or the end), fall back to the eight compass directions of
      // the subspace, and take the best decrease at the largest step that
      // has one (quartering the step between rings: this runs once at the end).
      GraspingPosture candidate = current;
      for (step = o.initial_step; step >= o.min_step && !moved; step *= kCompassShrink) {
        for (int k = 0; k < 8; ++k) {
          const double phi = static_cast<double>(k) * std::numbers::pi / 4.0;
          if (tryStep(Eigen::Vector2d(std::cos(phi), std::sin(phi)), step, candidate) &&
              (!moved || candidate.cost < trial.cost)) {
            trial = candidate;
            moved = true;
          }
        }
      }
      if (moved) step /= kCompassShrink;  // undo the loop's last shrink
    }
    if (!moved) break;
    const double improvement = current.cost - trial.cost;
    current = trial;
    result.steps.push_back(current);
    ++accepted;
    step = std::min(2.0 * step, o.max_step);
    if (improvement < o.min_improvement) break;
  }
  result.refined = current;
  return result;
}

}  // namespace

const char* toString(PostureCostKind kind) {
  switch (kind) {
    case PostureCostKind::payload_margin: return "payload_margin";
    case PostureCostKind::joint_torque: return "joint_torque";
  }
  return "unknown";
}

twin::Pose rotatedObjectPose(const PivotSetup& setup, double angle, const Eigen::Vector3d& gravity) {
  require(gravity.norm() > 0.0, "rotatedObjectPose: gravity must be non-zero");
  const Eigen::Vector3d up = -gravity.normalized();
  twin::Pose R = twin::Pose::Identity();
  R.linear() = Eigen::AngleAxisd(angle, up).toRotationMatrix();
  // Turn about the axis through the pivot: p + R·(x − p).
  R.translation() = setup.pivot_base - R.linear() * setup.pivot_base;
  return R * setup.X_base_object;
}

twin::Pose graspTarget(const PivotSetup& setup, double angle, std::size_t grasp_index, const Eigen::Vector3d& gravity) {
  require(grasp_index < setup.handle_grasps.size(), "graspTarget: grasp_index " + std::to_string(grasp_index) +
                                                        " is out of range for " +
                                                        std::to_string(setup.handle_grasps.size()) + " handle grasps");
  return rotatedObjectPose(setup, angle, gravity) * setup.handle_grasps[grasp_index];
}

std::optional<GraspingPosture> evaluateGraspingPosture(const PandaIk& ik, const PivotSetup& setup,
                                                       const PregraspOptions& options, double angle,
                                                       std::size_t grasp_index, const Eigen::VectorXd& q) {
  checkInputs(ik, setup, options, "evaluateGraspingPosture");
  GraspingPosture p;
  p.object_angle = angle;
  p.grasp_index = grasp_index;
  p.q = q;
  checkStart(ik, setup, p);
  p.redundancy = q(kRedundancyIndex);
  Scorer scorer(ik, setup, options);
  scorer.setGrasp(grasp_index);
  if (!scorer.score(q, p)) return std::nullopt;
  return p;
}

std::vector<GraspingPosture> selectGraspingPostures(const PandaIk& ik, const PivotSetup& setup,
                                                    const PregraspOptions& options, const PostureFilter& admissible) {
  checkInputs(ik, setup, options, "selectGraspingPostures");
  std::vector<GraspingPosture> best_per_angle;
  if (setup.handle_grasps.empty()) return best_per_angle;
  const double r_lo = ik.model().lowerLimits()(kRedundancyIndex);
  const double r_hi = ik.model().upperLimits()(kRedundancyIndex);
  const long samples = static_cast<long>(std::floor((r_hi - r_lo) / options.redundancy_step));
  Scorer scorer(ik, setup, options);
  PandaSolutions sols;
  GraspingPosture trial;
  trial.q.resize(ik.model().dof());
  for (const double angle : sampledAngles(options)) {
    std::optional<GraspingPosture> best;
    for (std::size_t g = 0; g < setup.handle_grasps.size(); ++g) {
      scorer.setGrasp(g);
      const twin::Pose target = graspTarget(setup, angle, g, options.gravity);
      for (long i = 0; i <= samples + 1; ++i) {
        const double r = i <= samples ? r_lo + static_cast<double>(i) * options.redundancy_step : r_hi;
        if (i == samples + 1 && r_hi - (r_lo + static_cast<double>(samples) * options.redundancy_step) < 1e-12) {
          break;
        }
        ik.solve(target, r, sols);
        for (int k = 0; k < sols.count; ++k) {
          trial.q = sols.q[k];
          if (!scorer.score(trial.q, trial)) continue;
          if (best && !(trial.cost < best->cost)) continue;
          if (admissible && !admissible(trial.q)) continue;
          trial.object_angle = angle;
          trial.redundancy = trial.q(kRedundancyIndex);
          trial.grasp_index = g;
          best = trial;
        }
      }
    }
    if (best) best_per_angle.push_back(*best);
  }
  std::stable_sort(best_per_angle.begin(), best_per_angle.end(),
                   [](const GraspingPosture& a, const GraspingPosture& b) { return a.cost < b.cost; });
  return best_per_angle;
}

PregraspResult refinePregraspPosture(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& options,
                                     const GraspingPosture& start, const PostureFilter& admissible) {
  checkInputs(ik, setup, options, "refinePregraspPosture");
  checkStart(ik, setup, start);
  return refineChecked(ik, setup, options, start, admissible);
}

PregraspResult optimizePregraspPosture(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& options,
                                       const PostureFilter& admissible) {
  checkInputs(ik, setup, options, "optimizePregraspPosture");
  PregraspResult result;
  if (setup.handle_grasps.empty()) {
    result.reason = "no handle grasps to choose from";
    return result;
  }
  const std::vector<GraspingPosture> candidates = selectGraspingPostures(ik, setup, options, admissible);
  if (candidates.empty()) {
    result.reason = "no handle grasp is reachable at any of " + std::to_string(sampledAngles(options).size()) +
                    " sampled object angles (" + std::to_string(setup.handle_grasps.size()) +
                    " grasps, redundancy swept every " + std::to_string(options.redundancy_step) +
                    " rad, within the joint limits" + (admissible ? ", admissible" : "") +
                    ", with a bounded payload margin)";
    return result;
  }
  const std::size_t n = std::min<std::size_t>(candidates.size(), static_cast<std::size_t>(options.refine_candidates));
  for (std::size_t i = 0; i < n; ++i) {
    PregraspResult r = refineChecked(ik, setup, options, candidates[i], admissible);
    if (!result.refined || r.refined->cost < result.refined->cost) result = std::move(r);
  }
  return result;
}

}  // namespace tandem::planner
