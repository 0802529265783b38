#pragma once
// The physics settle of a released object, judged (Pandey et al. 2012, §IV:
// a placement "verified by physics"): the object is released at a pose and the
// twin settles the object and whatever it touches, nothing else
// (twin::SettleOptions::judge). Internal to the tasks module.
#include <tandem/planner/search/hierarchy_stage.hpp>
#include <tandem/twin/world.hpp>

#include <string>

namespace tandem::planner::detail {

/// Releases `object` at `X_W_object` (the rest of the world as it is),
/// settles it with the bodies it touches, restores the world, and says why
/// the placement fails, if it does:
///   - the object, or an object it touches, is still moving at the time cap;
///   - the object moved more than `max_motion` (m) from where it was released;
///   - it pushed an object it touches more than `max_motion`.
[[nodiscard]] Rejection settleRejection(twin::World& world, const std::string& object, const twin::Pose& X_W_object,
                                        double max_motion);

/// The settle stage's shared cause (Stage::shared_cause): the object released
/// where it stands now does not come to rest either. An object that cannot
/// rest on the top it already stands on (it rolls or rocks) is taken to rest
/// on no top, so the stage stops instead of settling every candidate to the
/// time cap. std::nullopt when the object rests where it stands.
[[nodiscard]] Rejection restlessWhereItStands(twin::World& world, const std::string& object);

}  // namespace tandem::planner::detail
