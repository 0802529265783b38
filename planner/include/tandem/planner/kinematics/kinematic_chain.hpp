#pragma once
// Forward kinematics and the geometric Jacobian of one serial chain cut out
// of a RobotDescription (any URDF tree).
//
// KinematicChain is the immutable model half of the Pinocchio-style split:
// it is built once, holds no per-query state, and every const member is safe
// to call from several threads at once. The per-query outputs (a Pose, a 6×n
// matrix) are the "data" half and belong to the caller; the overloads taking
// an output matrix do not allocate when it already has the right size.
#include <tandem/twin/robot_description.hpp>
#include <tandem/twin/types.hpp>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tandem::planner {

/// What fromJointPositions() does with a chain joint absent from its input.
enum class MissingJoint {
  throw_error,  ///< throw std::invalid_argument naming the joint
  zero,         ///< take the joint at 0 (rad or m), as twin::linkPoses does
};

/// A geometric Jacobian: rows [v; ω] (m/s and rad/s per unit joint rate),
/// columns one per chain joint (dim dof).
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class KinematicChain {
 public:
  /// The serial chain from `base_link` to `tip_link` of `robot`, plus the
  /// constant tool offset X_tip_tool (the tool frame seen in the tip link).
  ///
  /// Fixed joints on the path are folded into constant transforms here, so
  /// toolPose() is one pass of dof() joint motions. A mimic joint on the path
  /// follows its leader (multiplier·q_leader + offset) when the leader is on
  /// the path too; when the leader is off the path (a finger mimicking the
  /// other finger) it is frozen at the leader's 0, i.e. at `offset`.
  /// `robot` is copied from; it need not outlive the chain.
  ///
  /// Throws std::invalid_argument, naming the links or joints, when either
  /// link is unknown, when base_link is not an ancestor of (or equal to)
  /// tip_link, or when a floating or planar joint lies on the path.
  KinematicChain(const twin::RobotDescription& robot, const std::string& base_link, const std::string& tip_link,
                 const twin::Pose& X_tip_tool = twin::Pose::Identity());

  /// Movable (revolute, continuous, prismatic) non-mimic joints on the chain.
  [[nodiscard]] int dof() const { return static_cast<int>(joint_names_.size()); }

  /// Names of the dof() joints, base to tip; index i is q(i) everywhere.
  [[nodiscard]] const std::vector<std::string>& jointNames() const { return joint_names_; }
  [[nodiscard]] const std::string& baseLink() const { return base_link_; }
  [[nodiscard]] const std::string& tipLink() const { return tip_link_; }
  /// X_tip_tool as given at construction.
  [[nodiscard]] const twin::Pose& toolOffset() const { return X_tip_tool_; }

  /// Joint limits, dim dof, rad or m, from the URDF. Continuous joints get
  /// ±2π: wide enough for any orientation, and finite so that random
  /// restarts can sample them.
  [[nodiscard]] const Eigen::VectorXd& lowerLimits() const { return lower_; }
  [[nodiscard]] const Eigen::VectorXd& upperLimits() const { return upper_; }

  /// X_base_tool: the tool frame in the base link frame. q dim dof (rad or m).
  /// Allocation-free. Throws std::invalid_argument when q has the wrong size.
  [[nodiscard]] twin::Pose toolPose(const Eigen::VectorXd& q) const;

  /// The geometric Jacobian of the tool frame origin, expressed in the base
  /// frame: [v; ω] = J·q̇, v the linear velocity (m/s) of the tool origin and
  /// ω the angular velocity (rad/s). q dim dof. Throws on a wrong-sized q.
  [[nodiscard]] Jacobian jacobian(const Eigen::VectorXd& q) const;

  /// As jacobian(q), writing into J (resized to 6×dof only if needed, so a
  /// reused J costs no allocation), and returning X_base_tool from the same pass.
  twin::Pose toolPoseAndJacobian(const Eigen::VectorXd& q, Jacobian& J) const;

  /// The chain's joint values by name (the dof() active joints only; mimic
  /// joints are left for twin::linkPoses to derive). q dim dof.
  [[nodiscard]] twin::JointPositions toJointPositions(const Eigen::VectorXd& q) const;

  /// The chain's joint vector (dim dof) taken from `q` by name. Names in `q`
  /// that are not chain joints are ignored (a full robot state is fine). A
  /// chain joint missing from `q` throws std::invalid_argument naming it, or
  /// reads 0 with MissingJoint::zero.
  [[nodiscard]] Eigen::VectorXd fromJointPositions(const twin::JointPositions& q,
                                                   MissingJoint missing = MissingJoint::throw_error) const;

  /// True when lower − tol ≤ q(i) ≤ upper + tol for every i (tol in rad or m)
  /// and q has dim dof.
  [[nodiscard]] bool withinLimits(const Eigen::VectorXd& q, double tol = 1e-9) const;

  /// q clamped component-wise into [lower, upper]. q dim dof.
  [[nodiscard]] Eigen::VectorXd clampToLimits(const Eigen::VectorXd& q) const;

 private:
  /// One moving joint of the chain, with every fixed transform before it
  /// (since the previous moving joint) folded into X_prev_joint, and the
  /// joint frame turned so that its axis is local z.
  struct Segment {
    Eigen::Matrix3d R_prev_joint;  ///< rotation of X_prev_joint
    Eigen::Vector3d p_prev_joint;  ///< translation of X_prev_joint, m
    bool prismatic{false};
    int q_index{0};          ///< index into q of the joint (or its mimic leader)
    double multiplier{1.0};  ///< joint value = multiplier·q(q_index) + offset
    double offset{0.0};
  };

  void checkSize(const Eigen::VectorXd& q, const char* what) const;
  /// Shared FK pass; fills J when non-null (already sized 6×dof).
  twin::Pose forward(const Eigen::VectorXd& q, Jacobian* J) const;

  std::string base_link_;
  std::string tip_link_;
  twin::Pose X_tip_tool_;
  std::vector<Segment> segments_;
  Eigen::Matrix3d R_last_tool_;  ///< fixed tail after the last moving joint, incl. X_tip_tool
  Eigen::Vector3d p_last_tool_;
  std::vector<std::string> joint_names_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace tandem::planner
