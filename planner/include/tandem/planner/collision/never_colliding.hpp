#pragma once
// The robot link pairs that planning never needs to check, found once per
// robot by sampling, as MoveIt's setup assistant does: pairs in collision in
// (almost) every sample are touching by design, and pairs in collision in no
// sample cannot collide within the joint limits. Adjacent links are already
// skipped by twin::World and need no entry here.
#include <tandem/twin/world.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tandem::planner {

struct NeverCollidingOptions {
  /// Random configurations drawn (MoveIt's setup assistant defaults to 10 000;
  /// 10 000 takes about 0.1 s on the Panda, see bench/bench_motion.cpp).
  int samples{10000};
  /// A pair colliding in at least this fraction of the samples is "always"
  /// in collision (MoveIt's setup assistant uses 95 %).
  double always_fraction{0.95};
  std::uint64_t seed{0};  ///< seeds the std::mt19937_64 that draws the configurations
};

enum class DisabledReason {
  always,  ///< in collision in ≥ always_fraction of the samples
  never,   ///< in collision in no sample
};

/// Stable lowercase name ("always", "never").
[[nodiscard]] const char* toString(DisabledReason reason);

struct LinkPair {
  std::string link_a;  ///< URDF order: link_a comes before link_b
  std::string link_b;
  DisabledReason reason{DisabledReason::never};
  int collisions{0};  ///< samples in which the pair collided
  bool operator==(const LinkPair&) const = default;
};

struct NeverCollidingPairs {
  std::vector<LinkPair> disabled;  ///< sorted by (link_a, link_b) in URDF order
  int samples{0};
  /// Every pair seen colliding at least once (not only the disabled ones),
  /// for reports and tests. Its count is exact for the disabled pairs; a pair
  /// that planning checks stops being sampled once that is certain (seen
  /// colliding, and free too often to be "always"), so its count is the
  /// collisions up to then (≥ 1).
  std::vector<LinkPair> seen_colliding;

  /// The disabled pairs as (link_a, link_b), for twin::RobotCollisionQuerySpec.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> linkPairs() const;
};

/// Samples every active joint of the world's robot uniformly within its
/// limits (continuous joints over ±π) and classifies each pair of links
/// with collision geometry that World checks for self-collision (not the
/// adjacent links, not sibling fingers). The world's state is read, not changed; only the
/// robot matters (self contacts). A pure function of (robot, options).
/// Throws std::invalid_argument when samples < 1 or always_fraction ∉ (0, 1].
[[nodiscard]] NeverCollidingPairs computeNeverCollidingPairs(const twin::World& world,
                                                             const NeverCollidingOptions& options = {});

}  // namespace tandem::planner
