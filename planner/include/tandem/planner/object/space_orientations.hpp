#pragma once
// Orientations to hold an object in space (Pandey et al. 2012, §III-B: "the
// set of object's orientations are computed by rotating it around its
// axes"). The paper leaves the set unspecified; here it is a deterministic,
// near-uniform sampling of SO(3): super-Fibonacci spirals (M. Alexa,
// "Super-Fibonacci Spirals: Fast, Low-Discrepancy Sampling of SO(3)", CVPR
// 2022), which need no random numbers and give every count n, not only the
// grid sizes a Hopf-fibration grid (Yershova et al. 2010) would.
#include <Eigen/Geometry>

#include <vector>

namespace tandem::planner {

/// The number of samples for a target resolution `resolution` (rad, a
/// rotation angle in (0, π]): the least n whose n geodesic balls of radius
/// `resolution` could fill SO(3) by volume, n = ceil(π / (r − sin r)) (the
/// ball of rotation-angle radius r holds a fraction (r − sin r) / π of
/// SO(3)). Halving a small resolution multiplies n by about 8.
/// Throws std::invalid_argument unless 0 < resolution <= π.
[[nodiscard]] int spaceOrientationCount(double resolution);

/// `count` unit quaternions (w, x, y, z of Eigen::Quaterniond, the rotation
/// R_object_held from the held orientation to the object frame's default),
/// spread over SO(3) by the super-Fibonacci spiral. Deterministic: the same
/// count gives the same samples in the same order. Each q has w >= 0 (q and
/// −q are the same rotation). Throws std::invalid_argument if count < 1.
[[nodiscard]] std::vector<Eigen::Quaterniond> superFibonacciOrientations(int count);

/// The samples for a target resolution (rad): superFibonacciOrientations(
/// spaceOrientationCount(resolution)). Measured covering radius (the largest
/// rotation angle from any rotation to its nearest sample) stays below
/// 2 × resolution; tests/planner/test_space_orientations.cpp checks it.
[[nodiscard]] std::vector<Eigen::Quaterniond> sampleSpaceOrientations(double resolution);

/// The rotation angle (rad, in [0, π]) between two unit quaternions: the
/// geodesic distance on SO(3), sign-free (q and −q are the same rotation).
[[nodiscard]] double rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace tandem::planner
