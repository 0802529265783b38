#pragma once
// Time parameterization of a piecewise-linear joint path that respects every
// joint's velocity and acceleration limits: the arm follows each straight
// segment with a synchronised trapezoidal (or, when short, triangular)
// velocity profile and stops at every interior waypoint, so the executed
// motion is exactly the validated polyline (no blend leaves it) and the
// velocity is continuous. Along each segment the profile is time-optimal for
// the limits (bang-coast-bang in the path parameter).
#include <tandem/twin/robot_description.hpp>
#include <tandem/twin/trajectory.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tandem::planner {

struct TimeParametrizationOptions {
  double velocity_scale{0.5};      ///< fraction of each joint's velocity limit, (0, 1]
  double acceleration_scale{0.5};  ///< fraction of each joint's acceleration limit, (0, 1]
  /// s: the output samples the profile at least this densely (the waypoints
  /// and the ends of the acceleration phases are always samples), so a
  /// driver that interpolates linearly between samples follows it.
  double sample_period{0.02};
};

/// Franka's published joint acceleration limits for the Panda, rad/s²:
/// [15, 7.5, 10, 12.5, 15, 20, 20] (Franka Control Interface documentation,
/// "Robot and interface specifications", limits for Panda; also libfranka's
/// kMaxJointAcceleration). Used for joints named panda_joint1 … panda_joint7.
/// Any other joint gets the acceleration that reaches its velocity limit in
/// 0.5 s (2·v_max per s; 2 rad/s² or m/s² when the URDF gives no velocity).
/// Throws std::invalid_argument for a name that is not a joint of `robot`.
[[nodiscard]] Eigen::VectorXd defaultAccelerationLimits(const twin::RobotDescription& robot,
                                                        const std::vector<std::string>& joint_names);

/// The velocity limits of the named joints from the URDF (rad/s or m/s); a
/// joint without one gets 1.0. Throws std::invalid_argument for an unknown name.
[[nodiscard]] Eigen::VectorXd velocityLimits(const twin::RobotDescription& robot,
                                             const std::vector<std::string>& joint_names);

/// Times `waypoints` (each dim joint_names.size()) as described above.
/// velocity_limits and acceleration_limits are per joint (> 0). Consecutive
/// duplicates are dropped; a single waypoint gives a one-sample trajectory.
/// Throws std::invalid_argument on mismatched sizes, a non-positive limit or
/// option, or an empty path.
[[nodiscard]] twin::JointTrajectory timeParametrizeTrapezoidal(const std::vector<Eigen::VectorXd>& waypoints,
                                                               const std::vector<std::string>& joint_names,
                                                               const Eigen::VectorXd& velocity_limits,
                                                               const Eigen::VectorXd& acceleration_limits,
                                                               const TimeParametrizationOptions& options = {});

}  // namespace tandem::planner
