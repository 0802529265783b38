#pragma once
// The state of a MightabilityMap, shared by its build (mightability_map.cpp)
// and its incremental update (mightability_update.cpp). Private to the planner.
#include <tandem/planner/human/mightability_map.hpp>

#include "body_boxes.hpp"
#include "sight_lines.hpp"

#include <array>
#include <cmath>
#include <map>
#include <optional>

namespace tandem::planner {

namespace detail {

/// An eye sample of one level with the index of its (deduplicated) position
/// and its view window.
struct SeeSample {
  const EyeSample* sample;
  int eye;
  ViewWindow window;
};

}  // namespace detail

struct MightabilityMap::Impl {
  GridSpec grid;
  MightabilityOptions options;
  HumanModelParams params;
  std::string human;  // empty for the robot
  std::optional<HumanModel> model;
  const RobotWorkspace* workspace{nullptr};
  twin::Pose X_base_W{twin::Pose::Identity()};

  std::vector<std::uint8_t> see;
  std::vector<std::uint8_t> reach;
  std::vector<std::uint8_t> static_never;  // see: wholly inside a support
  // see: per cell, an eye that sees it at its level (unset for never): while
  // no moved object crosses that eye's segment, the cell keeps its level.
  std::vector<std::uint32_t> witness;

  std::vector<Eigen::Vector3d> eyes;    // unique eye positions
  std::vector<std::uint8_t> eye_level;  // least level using each
  std::array<std::vector<detail::SeeSample>, kEffortLevelCount> see_samples;
  std::unique_ptr<detail::SightLines> sight;

  // Per-evaluation memo of the line of sight from each eye: valid when its
  // stamp equals the evaluation's generation.
  std::size_t generation{0};
  mutable std::vector<std::size_t> memo_stamp;
  mutable std::vector<std::uint8_t> memo_clear;
  mutable std::array<std::size_t, kEffortLevelCount> hint{};  // last eye sample that saw, per level

  // The state the map reflects.
  twin::JointPositions joints;
  std::map<std::string, twin::Pose> human_poses;
  std::map<std::string, twin::Pose> object_poses;
  std::map<std::string, detail::BodyBox> object_bounds;

  MightabilityStats stats;

  void recordState(const twin::World& world) {
    joints = world.jointPositions();
    human_poses.clear();
    for (const auto& h : world.scene().humans) human_poses[h.name] = world.humanPose(h.name);
    object_poses.clear();
    for (const auto& o : world.scene().objects) object_poses[o.name] = world.objectPose(o.name);
    object_bounds.clear();
    for (const auto& o : world.scene().objects) object_bounds[twin::objectBody(o.name)] = detail::objectBox(world, o);
  }

  std::set<std::string> ignoreSet(const twin::World& world) const {
    std::set<std::string> ignore = options.ignore;
    if (!human.empty()) ignore.insert(twin::humanBody(human));
    if (!options.robot_occludes) {
      for (const auto& n : world.robotBodyNames()) ignore.insert(n);
    }
    return ignore;
  }

  void buildAll(const twin::World& world);
  void buildHumanSamples();
  void buildStaticNever();
  void buildReach();
  [[nodiscard]] std::uint8_t evalSee(const twin::World& world, std::size_t cell, const Eigen::Vector3d& c);
  [[nodiscard]] std::uint8_t evalSeeAfterMove(const twin::World& world, std::size_t cell, const Eigen::Vector3d& c,
                                              const std::uint64_t* affected);
  // update(): per cell, a bit per eye whose segment to the cell may cross a
  // moved object (cellCount × affected_words, cleared after each use).
  std::vector<std::uint64_t> affected;
  std::size_t affected_words{0};
  struct WalkGrid {
    bool usable{false};
    std::vector<std::uint8_t> is_walk;              // by eye index
    Eigen::Vector3d here{Eigen::Vector3d::Zero()};  // the human's floor position
    double spacing{1.0};
    double z{0.0};           // m, the walking eyes' height
    int n{0};                // grid offsets in [−n, n]
    std::vector<int> index;  // (2n+1)² → eye index or −1

    [[nodiscard]] int at(int u, int v) const {
      return index[static_cast<std::size_t>((u + n) + (2 * n + 1) * (v + n))];
    }
    // The offset range [u0, u1] × [v0, v1] holding every walking eye whose
    // segment to x can cross box b; nullopt when that is not bounded.
    [[nodiscard]] std::optional<std::array<int, 4>> candidates(const Eigen::Vector3d& x,
                                                               const detail::BodyBox& b) const {
      double zlo = 0.0;
      double zhi = 0.0;
      if (x.z() < z) {
        if (b.lo.z() <= x.z()) return std::nullopt;
        zlo = b.lo.z();
        zhi = std::min(b.hi.z(), z);
      } else if (x.z() > z) {
        if (b.hi.z() >= x.z()) return std::nullopt;
        zlo = std::max(b.lo.z(), z);
        zhi = b.hi.z();
      } else {
        return std::nullopt;
      }
      if (zlo > zhi) return std::array<int, 4>{1, 0, 1, 0};  // empty: the box is not between them
      Eigen::AlignedBox2d proj;
      for (int q = 0; q < 8; ++q) {
        const Eigen::Vector3d corner(q & 1 ? b.hi.x() : b.lo.x(), q & 2 ? b.hi.y() : b.lo.y(), q & 4 ? zhi : zlo);
        const double t = (z - x.z()) / (corner.z() - x.z());
        proj.extend(Eigen::Vector2d(x.x() + (corner.x() - x.x()) * t, x.y() + (corner.y() - x.y()) * t));
      }
      const auto lo = ((proj.min() - here.head<2>()) / spacing).array().floor() - 1.0;
      const auto hi = ((proj.max() - here.head<2>()) / spacing).array().ceil() + 1.0;
      return std::array<int, 4>{
          static_cast<int>(std::max<double>(-n, lo.x())), static_cast<int>(std::min<double>(n, hi.x())),
          static_cast<int>(std::max<double>(-n, lo.y())), static_cast<int>(std::min<double>(n, hi.y()))};
    }
  };
  [[nodiscard]] WalkGrid walkGrid() const;

  std::size_t updateObjects(const twin::World& world,
                            const std::vector<std::pair<detail::BodyBox, detail::BodyBox>>& moved);
};

}  // namespace tandem::planner
