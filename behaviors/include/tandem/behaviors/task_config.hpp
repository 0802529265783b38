#pragma once
// Maps a scenario step onto a planner request: the edge where parameter
// names from the file meet the planner's config structs.
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/scenario.hpp>

#include <string>
#include <vector>

namespace tandem::behaviors {

/// The request for step `index` (0-based). Each parameter takes its natural
/// spelling (scenarios/README.md): a number in SI units, `true` or `false`
/// for a switch, a level name (`torso`) for hide's `effort`. Throws
/// twin::InputError naming the scenario file, the parameter's line and key
/// for an unknown parameter, a value of the wrong kind (an old numeric
/// spelling gets the one to write: "got 0 (write use_visibility: false)")
/// or a value out of range.
[[nodiscard]] planner::TaskRequest makeTaskRequest(const twin::Scenario& scenario, std::size_t index);

/// The request for any step spec of `scenario` (a fallback step, say):
/// `where` is its key path for messages ("sequence[0].on_failure.fallback[1]"),
/// `seed` its random stream. Throws twin::InputError like makeTaskRequest.
[[nodiscard]] planner::TaskRequest makeTaskRequest(const twin::Scenario& scenario, const twin::StepSpec& step,
                                                   const std::string& where, std::uint64_t seed);

/// All requests, validated before anything runs: a bad step never leads to
/// a partial run.
[[nodiscard]] std::vector<planner::TaskRequest> makeTaskRequests(const twin::Scenario& scenario);

/// The requests of step `index`'s fallbacks, in order (empty without any).
[[nodiscard]] std::vector<planner::TaskRequest> makeFallbackRequests(const twin::Scenario& scenario, std::size_t index);

}  // namespace tandem::behaviors
