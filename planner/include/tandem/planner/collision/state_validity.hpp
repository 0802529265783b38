#pragma once
// The question every path and IK search asks of the collision model: is this
// arm configuration free? A plain callback, so searches below the collision
// module (IK, paths, OMPL) plug into any checker (OMPL's StateValidityChecker
// idea) without knowing it.
#include <Eigen/Core>

#include <functional>

namespace tandem::planner {

/// True when the arm configuration q (dim = chain dof) is collision-free.
using StateValidity = std::function<bool(const Eigen::VectorXd& q)>;

}  // namespace tandem::planner
