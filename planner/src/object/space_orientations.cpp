// Super-Fibonacci spirals (Alexa 2022, Algorithm 1): sample i of n places a
// point on S^3 at volume-uniform radii r = sqrt(s / n), R = sqrt(1 − s / n)
// (s = i + 1/2) of its two orthogonal circles, turned by angles 2πs/φ and
// 2πs/ψ with the irrational constants φ = √2 and ψ, the real root of
// ψ^4 = ψ + 4, so that no two samples line up.
#include <tandem/planner/object/space_orientations.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tandem::planner {

namespace {

// Alexa 2022, §4: φ = √2 and ψ ≈ 1.533751168755204288118041 (ψ^4 = ψ + 4).
constexpr double kPhi = std::numbers::sqrt2;
constexpr double kPsi = 1.533751168755204288118041;

// Largest count accepted: a guard against resolutions so fine that the
// sample vector would not fit in memory (1e7 samples ≈ 320 MB).
constexpr double kMaxCount = 1e7;

}  // namespace

int spaceOrientationCount(double resolution) {
  if (!(resolution > 0.0) || resolution > std::numbers::pi) {
    throw std::invalid_argument("spaceOrientationCount: resolution must be in (0, pi] rad, got " +
                                std::to_string(resolution));
  }
  const double n = std::ceil(std::numbers::pi / (resolution - std::sin(resolution)));
  if (!(n <= kMaxCount)) {
    throw std::invalid_argument("spaceOrientationCount: resolution " + std::to_string(resolution) +
                                " rad needs more than 1e7 samples; use a coarser one");
  }
  return std::max(1, static_cast<int>(n));
}

std::vector<Eigen::Quaterniond> superFibonacciOrientations(int count) {
  if (count < 1) {
    throw std::invalid_argument("superFibonacciOrientations: count must be >= 1, got " + std::to_string(count));
  }
  std::vector<Eigen::Quaterniond> out;
  out.reserve(static_cast<std::size_t>(count));
  const double n = static_cast<double>(count);
  for (int i = 0; i < count; ++i) {
    const double s = i + 0.5;
    const double r = std::sqrt(s / n);
    const double R = std::sqrt(1.0 - s / n);
    const double alpha = 2.0 * std::numbers::pi * s / kPhi;
    const double beta = 2.0 * std::numbers::pi * s / kPsi;
    Eigen::Quaterniond q(R * std::cos(beta), r * std::sin(alpha), r * std::cos(alpha), R * std::sin(beta));
    q.normalize();  // unit by construction; normalise away rounding
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    out.push_back(q);
  }
  return out;
}

std::vector<Eigen::Quaterniond> sampleSpaceOrientations(double resolution) {
  return superFibonacciOrientations(spaceOrientationCount(resolution));
}

double rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const double d = std::abs(a.normalized().dot(b.normalized()));
  return 2.0 * std::acos(std::min(1.0, d));
}

}  // namespace tandem::planner
