#pragma once
// The postconditions of a placing step, checked on a world synced from an
// observation: after the twin-first dry run and after real execution alike.
#include <tandem/planner/tasks/plan.hpp>
#include <tandem/twin/world.hpp>

#include <optional>
#include <string>

namespace tandem::behaviors {

/// Limits for "the object ends placed stably where it was planned".
struct PlacementTolerances {
  double max_settle_motion{0.01};     ///< m, release pose → rest pose
  double max_position_error{0.02};    ///< m, rest pose vs planned X_W_place
  double max_orientation_error{0.2};  ///< rad, rest orientation vs planned
  double resting_tolerance{0.01};     ///< m, World::restingOn tolerance
};

struct PlacementCheck {
  /// Empty when every postcondition holds; otherwise "NAME: detail" for the
  /// first violated one (released, on_support, settle_motion, position, orientation).
  std::string violation;
  double position_error{0.0};           ///< m
  double orientation_error{0.0};        ///< rad
  std::optional<double> settle_motion;  ///< m, when the release pose is known
  std::string rested_on;                ///< body, empty when it rests on no support

  [[nodiscard]] bool ok() const { return violation.empty(); }
};

/// Checks the plan's object in `world` (synced after execution) against the
/// plan. `before_release` is X_W_object observed just before the release.
/// A plan without a support (holding the object up) places nothing: ok.
[[nodiscard]] PlacementCheck checkPlacement(const twin::World& world, const planner::Plan& plan,
                                            const std::optional<twin::Pose>& before_release,
                                            const PlacementTolerances& tolerances);

}  // namespace tandem::behaviors
