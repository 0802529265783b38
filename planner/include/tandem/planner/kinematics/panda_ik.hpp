#pragma once
// Analytic inverse kinematics for Panda-class 7-DoF arms, after Y. He and
// S. Liu, "Analytical Inverse Kinematics for Franka Emika Panda – a
// Geometrical Solver for 7-DOF Manipulators with Unconventional Design"
// (ICCMA 2021): joint 7 is the redundancy parameter; given q7, the wrist
// point and the joint-6 axis are known, the elbow joint 4 follows from the
// shoulder–wrist distance, the elbow plane's angle about the shoulder–wrist
// line from "joint 5's axis is perpendicular to joint 6's", and the rest from
// two Euler-angle factorisations. Up to 8 solutions per q7.
//
// The geometry is derived here from the modified (Craig) DH structure of the
// Panda, Franka's published table (frankaemika.github.io/docs/control_parameters.html):
//
//   joint   α_{i-1}   a_{i-1}   d_i
//     1     (any base transform)
//     2      −π/2       0        0
//     3      +π/2       0        d3
//     4      +π/2       a3       0
//     5      −π/2       a4       d5
//     6      +π/2       0        0
//     7      +π/2       a6       0
//   tool    (any fixed transform after joint 7)
//
// Any chain with this structure (any lengths, any base and tool transform)
// is "Panda-class"; detectPandaClass() checks it on a RobotModel.
#include <tandem/planner/kinematics/robot_model.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tandem::planner {

using Vector7d = Eigen::Matrix<double, 7, 1>;

/// The lengths and fixed frames of a Panda-class chain (see the table above).
struct PandaGeometry {
  twin::Pose X_base_joint1{twin::Pose::Identity()};  ///< joint-1 frame at q = 0, in the chain base
  double d3{0.0};                                    ///< m
  double a3{0.0};                                    ///< m
  double a4{0.0};                                    ///< m
  double d5{0.0};                                    ///< m
  double a6{0.0};                                    ///< m
  twin::Pose X_7_tool{twin::Pose::Identity()};       ///< the tool in the link-7 frame
};

/// Whether a chain is Panda-class: its geometry, or why not.
struct PandaClassCheck {
  std::optional<PandaGeometry> geometry;  ///< set when the chain is Panda-class
  std::string why_not;                    ///< the first mismatch found; empty when geometry is set

  [[nodiscard]] bool ok() const { return geometry.has_value(); }
};

/// The geometry when `model` is Panda-class within `tolerance` (m and rad on
/// each fixed joint transform, unitless on axes), else the first mismatch.
[[nodiscard]] PandaClassCheck detectPandaClass(const RobotModel& model, double tolerance = 1e-9);

/// Up to 8 solutions for one q7.
struct PandaSolutions {
  std::array<Vector7d, 8> q;
  int count{0};
};

struct PandaIkOptions {
  /// Each candidate is checked by forward kinematics and kept only within
  /// these (m, rad); it guards against round-off near singular branches.
  double position_tolerance{1e-6};
  double orientation_tolerance{1e-6};
  /// rad: a joint value up to this far outside its limit is clamped onto the
  /// limit (and then kept only if the FK check still passes), so that a
  /// target generated at a limit is not lost to round-off.
  double limit_tolerance{1e-7};
};

class PandaIk {
 public:
  /// `model` must outlive the solver. Throws std::invalid_argument with the
  /// reason when the model is not Panda-class, or on a negative tolerance.
  explicit PandaIk(const RobotModel& model, PandaIkOptions options = {});

  [[nodiscard]] const RobotModel& model() const { return model_; }
  [[nodiscard]] const PandaGeometry& geometry() const { return geometry_; }
  [[nodiscard]] const PandaIkOptions& options() const { return options_; }

  /// Every solution within the joint limits with joint 7 at q7 (rad) whose
  /// tool pose is X_base_tool (the tool frame in the chain base frame).
  /// Returns the count (one 7-vector is allocated for the FK check). A q7
  /// outside joint 7's limits gives 0.
  int solve(const twin::Pose& X_base_tool, double q7, PandaSolutions& out) const;

  /// As above, as a vector of dim-7 configurations.
  [[nodiscard]] std::vector<Eigen::VectorXd> solve(const twin::Pose& X_base_tool, double q7) const;

 private:
  const RobotModel& model_;
  PandaGeometry geometry_;
  PandaIkOptions options_;
  Eigen::Matrix3d R_3_4pre_;    ///< rotation of joint 4's fixed origin (α3)
  Eigen::Vector3d t_3_4_;       ///< translation of joint 4's origin in frame 3
  Eigen::Vector3d t_4_5_;       ///< translation of joint 5's origin in frame 4
  Eigen::Vector3d z5_in_4pre_;  ///< joint 5's axis in joint 4's frame before Rz(q4)
  twin::Pose X_6_7pre_;         ///< joint 7's fixed origin in frame 6
  twin::Pose X_7_tool_inv_;
  twin::Pose X_joint1_base_;
};

}  // namespace tandem::planner
