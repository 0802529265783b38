#pragma once
// The foundation's simple joint-space planner and timing, kept as test
// references (tandem_test_support_motion): a straight line, or two through a
// seeded random via point, and a constant speed per segment. Planning uses
// planMotion (motion_planner.hpp) and timeParametrizeTrapezoidal
// (time_parametrization.hpp).
#include <tandem/planner/motion/joint_path.hpp>
#include <tandem/twin/trajectory.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tandem_test {

struct ViaPathOptions {
  double max_check_step{0.02};  ///< rad: largest joint change between two checked states
  int max_via_attempts{40};     ///< random via points tried when the straight line is blocked
  double via_spread{0.6};       ///< rad: via points are drawn within the box of the endpoints, widened by this
  std::uint64_t seed{0};        ///< the via points' random generator
};

/// Waypoints from a to b (both included), each consecutive pair a valid
/// straight line, or nullopt. Via points stay within [lower, upper].
/// Throws std::invalid_argument when the sizes differ.
[[nodiscard]] std::optional<std::vector<Eigen::VectorXd>> findJointPath(
    const tandem::planner::StateValidity& valid, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const ViaPathOptions& options);

/// Times waypoints so that no joint exceeds velocity_scale × its limit on a
/// segment (trapezoid-free: constant speed per segment, at least min_segment_s).
/// velocity_limits: rad/s or m/s, dim = joint count; a zero limit means 1.0.
[[nodiscard]] tandem::twin::JointTrajectory timeParametrize(const std::vector<Eigen::VectorXd>& waypoints,
                                                            const std::vector<std::string>& joint_names,
                                                            const Eigen::VectorXd& velocity_limits,
                                                            double velocity_scale = 0.5, double min_segment_s = 0.05);

}  // namespace tandem_test
