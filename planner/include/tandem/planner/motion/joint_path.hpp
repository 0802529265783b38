#pragma once
// Joint-space paths checked densely for collision, and their timing.
// straightLineValid is the dense check every planner here uses. findJointPath
// (a straight line, or two through a seeded random via point) and the
// constant-speed timeParametrize are the foundation's simple versions;
// pick-and-place now uses planMotion (motion_planner.hpp, OMPL RRTConnect)
// and timeParametrizeTrapezoidal (time_parametrization.hpp).
#include <tandem/planner/collision/state_validity.hpp>
#include <tandem/twin/trajectory.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tandem::planner {

struct JointPathOptions {
  double max_check_step{0.02};  ///< rad: largest joint change between two checked states
  int max_via_attempts{40};     ///< random via points tried when the straight line is blocked
  double via_spread{0.6};       ///< rad: via points are drawn within the box of the endpoints, widened by this
  std::uint64_t seed{0};
};

/// True when every state on the straight line a→b, at most `max_step` apart
/// in every joint, is valid (both ends included).
[[nodiscard]] bool straightLineValid(const StateValidity& valid, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                     double max_step);

/// Waypoints from a to b (both included), each consecutive pair a valid
/// straight line, or nullopt. Via points stay within [lower, upper].
[[nodiscard]] std::optional<std::vector<Eigen::VectorXd>> findJointPath(
    const StateValidity& valid, const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& lower,
    const Eigen::VectorXd& upper, const JointPathOptions& options);

/// Times waypoints so that no joint exceeds velocity_scale × its limit on a
/// segment (trapezoid-free: constant speed per segment, at least min_segment_s).
/// velocity_limits: rad/s or m/s, dim = joint count; a zero limit means 1.0.
[[nodiscard]] twin::JointTrajectory timeParametrize(const std::vector<Eigen::VectorXd>& waypoints,
                                                    const std::vector<std::string>& joint_names,
                                                    const Eigen::VectorXd& velocity_limits, double velocity_scale = 0.5,
                                                    double min_segment_s = 0.05);

}  // namespace tandem::planner
