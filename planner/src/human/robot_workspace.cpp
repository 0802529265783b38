#include <tandem/planner/human/mightability_map.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

namespace tandem::planner {

namespace {

constexpr std::int64_t kKeyOffset = 1 << 20;  // voxel indices in [−2^20, 2^20)

std::int64_t voxelKey(const Eigen::Vector3d& p, double resolution) {
  std::int64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    const auto v = static_cast<std::int64_t>(std::floor(p[a] / resolution)) + kKeyOffset;
    key = (key << 21) | (v & ((1 << 21) - 1));
  }
  return key;
}

}  // namespace

RobotWorkspace::RobotWorkspace(const KinematicChain& chain, const RobotWorkspaceOptions& options)
    : options_(options), base_link_(chain.baseLink()) {
  if (options_.samples < 1) throw std::invalid_argument("RobotWorkspaceOptions: samples must be >= 1");
  if (!(options_.resolution > 0.0)) throw std::invalid_argument("RobotWorkspaceOptions: resolution must be > 0 m");
  std::mt19937_64 rng(options_.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd& lo = chain.lowerLimits();
  const Eigen::VectorXd& hi = chain.upperLimits();
  Eigen::VectorXd q(chain.dof());
  voxels_.reserve(static_cast<std::size_t>(options_.samples) / 4);
  for (int s = 0; s < options_.samples; ++s) {
    for (int i = 0; i < chain.dof(); ++i) q(i) = lo(i) + unit(rng) * (hi(i) - lo(i));
    voxels_.insert(voxelKey(chain.toolPose(q).translation(), options_.resolution));
  }
}

bool RobotWorkspace::reaches(const Eigen::Vector3d& p_base) const {
  return voxels_.count(voxelKey(p_base, options_.resolution)) > 0;
}

}  // namespace tandem::planner
