#pragma once
// The constraint-hierarchy search (Pandey et al. 2012, §III-J, Figs. 5 and 6):
// "introduce the right constraint at the right stage". The stages run in the
// task's order, lazily and depth first: a later stage pulls the next
// candidate from the earlier ones, so an expensive filter sees only what the
// cheap ones before it passed; when a stage empties, the search backtracks to
// the previous generator for its next candidate (Fig. 5). The outer loop is
// over the task's levels (the human's effort), least first; the search stops
// at the first level with a feasible candidate, after max_feasible of them,
// and returns the best by the ranking. When no level has one, the task's
// relaxable constraints are dropped one more at a time, in order, and the
// levels are searched again.
//
// Usage: a task is a list of Stage<C> over one candidate type C (e.g. indices
// of a grasp, a place and an orientation), each generator filling its part:
//   Task<Pick> task{.stages = {places, upright, grasps, ik}, .levels = {"arm", "torso"}};
//   SearchResult<Pick> r = hierarchySearch(task, {.max_feasible = 5, .better = closer});
// flatSearch() (flat_search.hpp) is the baseline that applies the same
// stages to the whole candidate product; it gives the same answer.
#include <tandem/planner/search/hierarchy_engine.hpp>

namespace tandem::planner {

namespace detail {

// Depth first from stage `s`; true once max_feasible candidates are found.
template <class C>
bool descend(SearchEngine<C>& engine, std::size_t s, const C& candidate, std::size_t level, std::size_t max_feasible,
             std::vector<C>& feasible) {
  if (s == engine.size()) {
    feasible.push_back(candidate);
    return feasible.size() >= max_feasible;
  }
  if (engine.relaxed(s)) return descend(engine, s + 1, candidate, level, max_feasible, feasible);
  if (engine.stage(s).kind == StageKind::filter) {
    return engine.passes(s, candidate, level) && descend(engine, s + 1, candidate, level, max_feasible, feasible);
  }
  for (const C& next : engine.expand(s, candidate, level)) {
    if (descend(engine, s + 1, next, level, max_feasible, feasible)) return true;
  }
  return false;
}

}  // namespace detail

/// Runs `task` from `root` (the candidate before any generator; the first
/// stage usually generates). Throws std::invalid_argument when the task is
/// misused (see detail::validateTask); whatever a stage throws propagates.
/// Not finding a candidate is a normal result: answer empty, report.failure set.
template <class C>
[[nodiscard]] SearchResult<C> hierarchySearch(const Task<C>& task, const SearchOptions<C>& options = {},
                                              const C& root = C{}) {
  detail::SearchEngine<C> engine(task, options);
  return engine.run(
      [&](std::size_t level, std::vector<C>& feasible) {
        detail::descend(engine, 0, root, level, options.max_feasible, feasible);
      },
      /*every_level=*/false);
}

}  // namespace tandem::planner
