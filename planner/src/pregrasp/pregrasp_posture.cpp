// The grasping-posture optimizer's entry points and its global selection
// (Chang & Pollard, see pregrasp_posture.hpp); the local refinement is in
// posture_refinement.cpp.
#include "posture_search.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace tandem::planner {
namespace detail {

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

void checkStart(const PandaIk& ik, const PivotSetup& setup, const GraspingPosture& start) {
  require(start.grasp_index < setup.handle_grasps.size(),
          "refinePregraspPosture: start.grasp_index " + std::to_string(start.grasp_index) + " is out of range for " +
              std::to_string(setup.handle_grasps.size()) + " handle grasps");
  require(start.q.size() == ik.model().dof(), "refinePregraspPosture: start.q has size " +
                                                  std::to_string(start.q.size()) + ", expected " +
                                                  std::to_string(ik.model().dof()));
}

}  // namespace detail

namespace {

using detail::checkInputs;
using detail::checkStart;
using detail::kRedundancyIndex;
using detail::require;
using detail::Scorer;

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
    PregraspResult r = detail::refineChecked(ik, setup, options, candidates[i], admissible);
    if (!result.refined || r.refined->cost < result.refined->cost) result = std::move(r);
  }
  return result;
}

}  // namespace tandem::planner
