#pragma once
// Physics verification of a planned placement: the expensive last check of
// the constraint hierarchy (DESIGN.md, "Constraint hierarchy", step 4). The
// facet test of stable placements is quasi-static; this one drops the object
// in a clone of the twin and lets Bullet decide whether it stays.
#include <tandem/twin/world.hpp>

#include <string>

namespace tandem::twin {

struct PlacementCheckOptions {
  SettleOptions settle{};          ///< how long and how still (see World::settle)
  double max_displacement{0.005};  ///< m: the object moved less than this to count as stayed
  double max_rotation{0.05};       ///< rad: and turned less than this
};

struct PlacementCheck {
  double displacement{0.0};            ///< m, from X_W_object to where it came to rest
  double rotation{0.0};                ///< rad, rotation angle from X_W_object to the rest pose
  bool at_rest{false};                 ///< the object and what it touches stopped within settle.max_time
  bool stayed{false};                  ///< at_rest and both thresholds held
  Pose X_W_settled{Pose::Identity()};  ///< the object's pose after the settle
};

/// Clones `world` (the original is untouched), puts `object` at
/// `X_W_object`, settles it with the objects it touches (SettleOptions::judge;
/// the rest of the scene stays still), and reports how far the object moved.
/// The touched objects must come to rest too (at_rest) but their motion does
/// not count. Throws std::invalid_argument for an unknown
/// object or negative thresholds.
[[nodiscard]] PlacementCheck verifyPlacementBySettle(const World& world, const std::string& object,
                                                     const Pose& X_W_object, const PlacementCheckOptions& options = {});

}  // namespace tandem::twin
