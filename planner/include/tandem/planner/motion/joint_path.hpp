#pragma once
// Joint-space paths checked densely for collision. straightLineValid is the
// dense check every planner here uses; paths come from planMotion
// (motion_planner.hpp, OMPL RRTConnect) and are timed by
// timeParametrizeTrapezoidal (time_parametrization.hpp).
#include <tandem/planner/collision/state_validity.hpp>

#include <Eigen/Core>

namespace tandem::planner {

struct JointPathOptions {
  double max_check_step{0.02};  ///< rad: largest joint change between two checked states
};

/// True when every state on the straight line a→b, at most `max_step` apart
/// in every joint, is valid (both ends included).
[[nodiscard]] bool straightLineValid(const StateValidity& valid, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                     double max_step);

}  // namespace tandem::planner
