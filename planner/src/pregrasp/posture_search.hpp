#pragma once
// The parts of the grasping-posture optimizer (pregrasp_posture.hpp) that
// its global selection (pregrasp_posture.cpp) and its local refinement
// (posture_refinement.cpp) share: the input checks, the posture scorer and
// the map from the 2-D subspace to full postures. Private to the planner.
#include <tandem/planner/pregrasp/pregrasp_posture.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tandem::planner::detail {

constexpr int kRedundancyIndex = 6;  // q7 of a Panda-class arm (panda_ik.hpp)

inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

/// Throws std::invalid_argument, naming `fn`, on bad options or setup (see
/// optimizePregraspPosture).
void checkInputs(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& o, const char* fn);

/// Throws std::invalid_argument on a start whose grasp_index or q is out of range.
void checkStart(const PandaIk& ik, const PivotSetup& setup, const GraspingPosture& start);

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

/// refinePregraspPosture on checked inputs.
[[nodiscard]] PregraspResult refineChecked(const PandaIk& ik, const PivotSetup& setup, const PregraspOptions& o,
                                           const GraspingPosture& start, const PostureFilter& admissible);

}  // namespace tandem::planner::detail
