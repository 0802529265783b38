#pragma once
// The human's Mightability map for a plan, kept between plans when it can be
// brought up to date. Private to the planner (make_accessible, hide, ...).
#include "tasks.hpp"

#include <tandem/planner/human/mightability_map.hpp>

#include <optional>
#include <string>

namespace tandem::planner::detail {

/// The map of `human` for a plan that moves `object` (the map ignores what
/// options.ignore names): the kept one in kept_maps, brought up to date with
/// MightabilityMap::update(), when its grid and the scene's static bodies
/// (supports, humans' specs, objects' shapes) are unchanged, since update()
/// then equals a fresh build cell by cell; else a fresh one, which is kept in
/// its place. kept_maps null: a fresh map in `fresh`, returned.
[[nodiscard]] const MightabilityMap& humanMap(KeptMaps* kept_maps, const std::string& human, const std::string& object,
                                              const twin::World& world, const MightabilityOptions& options,
                                              std::optional<MightabilityMap>& fresh);

}  // namespace tandem::planner::detail
