#pragma once
// Checks a scenario's expectations against the world after a run.
#include <tandem/behaviors/run_report.hpp>
#include <tandem/twin/scenario.hpp>
#include <tandem/twin/world.hpp>

#include <vector>

namespace tandem::behaviors {

/// Tolerance (m) for "rests on a support": the object's lowest point within
/// this of the top's plane, and its centre of mass over the top.
inline constexpr double kRestingTolerance = 0.01;

/// One result per checked item of `expected`; `world` is the belief after
/// the run and `report` supplies step outcomes and settle motions.
[[nodiscard]] std::vector<ExpectationResult> checkExpectations(const twin::Expectations& expected,
                                                               const twin::World& world, const RunReport& report);

}  // namespace tandem::behaviors
