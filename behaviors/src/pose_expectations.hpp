#pragma once
// The expectations on an object's pose and hold after a run: max_top_tilt,
// min_top_tilt, held, min_grasp_offset, max_grasp_offset. Private to
// behaviors (expectations.cpp).
#include <tandem/behaviors/run_report.hpp>
#include <tandem/twin/scenario.hpp>
#include <tandem/twin/world.hpp>

#include <vector>

namespace tandem::behaviors::detail {

/// rad, in [0, π]: the angle between the object's top vector (ObjectSpec::top
/// turned into the world) and world up (+z) at its pose in `world`.
[[nodiscard]] double topTilt(const twin::World& world, const std::string& object);

/// m: |TCP − the object's centre of mass| in the world, the TCP being
/// X_W_tip · robot.tool_offset at the world's joint state.
[[nodiscard]] double graspOffset(const twin::World& world, const std::string& object);

/// Appends one result per pose/hold key `e` gives (the object is in the scene).
void checkPoseAndHold(const twin::ObjectExpectation& e, const twin::World& world,
                      std::vector<ExpectationResult>& results);

}  // namespace tandem::behaviors::detail
