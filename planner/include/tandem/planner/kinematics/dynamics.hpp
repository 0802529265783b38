#pragma once
// Static dynamics of a RobotModel: gravity torques, payload torques, the
// payload margin and the single-joint torque cost, with their gradients.
//
// Sign convention: every torque here is the torque the joint motors must
// apply to hold the arm still, τ = g(q) in M(q)q̈ + C(q,q̇)q̇ + g(q) = τ. It
// equals +∂V/∂q for the potential energy V(q) = −Σ m_k·gravity·c_k(q), so the
// torque gravity itself exerts on the joints is −τ.
//
// The payload-margin metric and the single-joint torque proxy are those of
// L. Chang and N. Pollard, "Posture optimization for pre-grasp interaction
// planning" (../shared/papers/chang-pollard-pregrasp-posture-optimization.txt), section IV-B: the margin is
// set by the limiting (weakest) joint, and the torque magnitude of one chosen
// joint is a cheaper proxy cost for it.
//
// Every function takes the model and a workspace made by model.makeData();
// the workspace's kinematics are recomputed at q. Throws std::invalid_argument
// on a wrong-sized q, a foreign workspace or a joint index out of range.
#include <tandem/planner/kinematics/robot_model.hpp>

#include <Eigen/Core>
#include <limits>

namespace tandem::planner {

/// Gravity in the chain's base frame, m/s² (base z up).
inline Eigen::Vector3d standardGravity() { return {0.0, 0.0, -9.81}; }

/// τ_g(q), dim dof (N·m or N): a recursive Newton–Euler pass with q̇ = q̈ = 0.
/// The outward pass places every body (with the base accelerated by −gravity,
/// each body's acceleration is −gravity); the inward pass sums each body's
/// force and moment about every joint axis.
[[nodiscard]] Eigen::VectorXd gravityTorques(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                             const Eigen::Vector3d& gravity = standardGravity());

/// ∂τ_g/∂q (dof × dof, symmetric: the Hessian of V), analytic.
[[nodiscard]] Eigen::MatrixXd gravityTorqueDerivative(const RobotModel& model, RobotData& data,
                                                      const Eigen::VectorXd& q,
                                                      const Eigen::Vector3d& gravity = standardGravity());

/// A point mass held by the tool.
struct Payload {
  double mass{0.0};                                      ///< kg
  Eigen::Vector3d com_in_tool{Eigen::Vector3d::Zero()};  ///< m, its COM in the tool frame
};

/// The torques (dim dof) that hold `payload` against `gravity`: Jᵀ·F with
/// F = [f; (c − p_tool) × f], f = −mass·gravity, J the tool Jacobian.
[[nodiscard]] Eigen::VectorXd payloadTorques(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                             const Payload& payload,
                                             const Eigen::Vector3d& gravity = standardGravity());

struct PayloadMarginOptions {
  Eigen::Vector3d gravity{standardGravity()};            ///< m/s², base frame
  Eigen::Vector3d com_in_tool{Eigen::Vector3d::Zero()};  ///< m, payload COM in the tool frame
  /// A joint whose torque changes by at most this much per kg of payload
  /// (N·m/kg) is not loaded by the payload and cannot limit it.
  double min_loading{1e-9};
};

enum class MarginStatus {
  bounded,     ///< mass is the margin, limiting_joint the joint that sets it
  unbounded,   ///< no joint with an effort limit is loaded by the payload: mass = +inf
  overloaded,  ///< the arm's own weight already exceeds a joint's effort limit
};
[[nodiscard]] const char* toString(MarginStatus status);

/// The payload margin at one configuration (Chang & Pollard §IV-B).
struct PayloadMargin {
  MarginStatus status{MarginStatus::unbounded};
  /// kg: the largest extra mass at the payload COM before some joint's
  /// |τ_g + m·τ_unit| exceeds its effort limit. +inf when unbounded. When
  /// overloaded it is still the smallest per-joint bound (≤ 0 for the
  /// overloaded joint when the payload makes it worse) so that gradients stay
  /// meaningful, but it is no feasible load.
  double mass{std::numeric_limits<double>::infinity()};
  /// q index of the limiting joint (bounded), of the most overloaded joint
  /// (overloaded), −1 when unbounded.
  int limiting_joint{-1};
  Eigen::VectorXd gravity_torque;  ///< τ_g(q), N·m
  Eigen::VectorXd unit_torque;     ///< payload torque per kg, N·m/kg
};

/// Joints with an effort limit of 0 (unspecified in the URDF) are ignored.
[[nodiscard]] PayloadMargin payloadMargin(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                          const PayloadMarginOptions& options = {});

struct PayloadMarginGradient {
  PayloadMargin margin;
  /// ∂mass/∂q (dim dof, kg per rad or m) of the limiting joint's bound; zero
  /// when unbounded. Analytic, from ∂τ_g/∂q and ∂τ_unit/∂q.
  Eigen::VectorXd gradient;
};
[[nodiscard]] PayloadMarginGradient payloadMarginGradient(const RobotModel& model, RobotData& data,
                                                          const Eigen::VectorXd& q,
                                                          const PayloadMarginOptions& options = {});

/// One projected gradient-ascent step on the margin: q + step·∂mass/∂q,
/// clamped into the joint limits. step in rad² per kg (≥ 0).
[[nodiscard]] Eigen::VectorXd payloadMarginStep(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                                double step, const PayloadMarginOptions& options = {});

/// Chang & Pollard's single-joint torque cost (§IV-B): the magnitude of the
/// static torque of one chosen joint with the payload held,
/// cost = |τ_g,j(q) + mass·τ_unit,j(q)| (N·m), and its gradient
/// sign(τ_j)·∂τ_j/∂q (zero where τ_j = 0).
struct JointTorqueCost {
  double cost{0.0};          ///< N·m
  double torque{0.0};        ///< the signed τ_j, N·m
  Eigen::VectorXd gradient;  ///< ∂cost/∂q, dim dof
};
[[nodiscard]] JointTorqueCost singleJointTorqueCost(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                                    int joint, double payload_mass,
                                                    const PayloadMarginOptions& options = {});

}  // namespace tandem::planner
