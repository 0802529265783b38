// Orientations in space: counts, coverage and determinism of the
// super-Fibonacci SO(3) sampling.
#include <tandem/planner/object/space_orientations.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace {

using tandem::planner::rotationDistance;
using tandem::planner::sampleSpaceOrientations;
using tandem::planner::spaceOrientationCount;
using tandem::planner::superFibonacciOrientations;

// A uniformly random rotation (Shoemake's method), from a seeded stream.
Eigen::Quaterniond randomRotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return {a * std::sin(2 * std::numbers::pi * u2), a * std::cos(2 * std::numbers::pi * u2),
          b * std::sin(2 * std::numbers::pi * u3), b * std::cos(2 * std::numbers::pi * u3)};
}

// Max over `probes` random rotations of the distance to the nearest sample:
// a lower estimate of the covering radius (rad).
double coveringRadius(const std::vector<Eigen::Quaterniond>& samples, int probes) {
  std::mt19937_64 rng(7);
  double worst = 0.0;
  for (int i = 0; i < probes; ++i) {
    const Eigen::Quaterniond q = randomRotation(rng);
    double best = std::numbers::pi;
    for (const auto& s : samples) best = std::min(best, rotationDistance(q, s));
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(SpaceOrientations, CountMatchesTheBallVolumeFormulaAndScalesWithTheCube) {
  // n = ceil(pi / (r - sin r)).
  EXPECT_EQ(spaceOrientationCount(0.5), static_cast<int>(std::ceil(std::numbers::pi / (0.5 - std::sin(0.5)))));
  EXPECT_EQ(spaceOrientationCount(std::numbers::pi), 1);
  // Halving the resolution: about 8x the samples (r^3 law, within 5 %).
  const double ratio = static_cast<double>(spaceOrientationCount(0.1)) / spaceOrientationCount(0.2);
  EXPECT_NEAR(ratio, 8.0, 0.4);
  EXPECT_GT(spaceOrientationCount(0.25), spaceOrientationCount(0.3));
  EXPECT_EQ(sampleSpaceOrientations(0.4).size(), static_cast<std::size_t>(spaceOrientationCount(0.4)));
}

TEST(SpaceOrientations, SamplesAreUnitQuaternionsWithNonNegativeW) {
  for (const auto& q : superFibonacciOrientations(500)) {
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    EXPECT_GE(q.w(), 0.0);
  }
}

TEST(SpaceOrientations, CoveringRadiusStaysWithinTwiceTheResolution) {
  for (double resolution : {0.6, 0.4, 0.3}) {
    const auto samples = sampleSpaceOrientations(resolution);
    const double cover = coveringRadius(samples, 1500);
    EXPECT_LT(cover, 2.0 * resolution) << "resolution " << resolution << ", " << samples.size() << " samples";
    // And not absurdly better than the volume bound allows: every sample
    // covers at most one resolution-ball's share.
    EXPECT_GT(cover, 0.5 * resolution);
  }
}

TEST(SpaceOrientations, SamplesAreDistinctAndSpreadOut) {
  // No two samples closer than a fifth of the mean spacing: a spiral, not a
  // clump.
  const double resolution = 0.5;
  const auto samples = sampleSpaceOrientations(resolution);
  double closest = std::numbers::pi;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (std::size_t j = i + 1; j < samples.size(); ++j)
      closest = std::min(closest, rotationDistance(samples[i], samples[j]));
  }
  EXPECT_GT(closest, 0.2 * resolution);
}

TEST(SpaceOrientations, SameCountSameSamples) {
  const auto a = superFibonacciOrientations(300);
  const auto b = superFibonacciOrientations(300);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].coeffs(), b[i].coeffs());
}

TEST(SpaceOrientations, BadArgumentsThrow) {
  EXPECT_THROW((void)spaceOrientationCount(0.0), std::invalid_argument);
  EXPECT_THROW((void)spaceOrientationCount(-0.1), std::invalid_argument);
  EXPECT_THROW((void)spaceOrientationCount(4.0), std::invalid_argument);
  EXPECT_THROW((void)spaceOrientationCount(std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)spaceOrientationCount(1e-4), std::invalid_argument);  // > 1e7 samples
  EXPECT_THROW((void)superFibonacciOrientations(0), std::invalid_argument);
}

TEST(SpaceOrientations, RotationDistanceIsTheRotationAngleAndSignFree) {
  const Eigen::Quaterniond a = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  EXPECT_NEAR(rotationDistance(a, b), 0.7, 1e-12);
  EXPECT_NEAR(rotationDistance(a, Eigen::Quaterniond(-b.coeffs())), 0.7, 1e-12);
}

}  // namespace
