#pragma once
// The flat baseline of the constraint hierarchy, for side-by-side benchmarks
// only: the same stages, but all constraints applied at once to the whole
// Cartesian product of the generators' outputs, at every level, with no
// pruning between stages and no early exit. Each full candidate meets the
// filters as one conjunction (C++ `&&`, so a candidate rejected by one filter
// is not checked by the later ones). Under the Stage contract
// (hierarchy_stage.hpp) it returns the same answer as hierarchySearch(): the
// best of the first max_feasible feasible candidates, in the same search
// order, of the least level that has any, after the same relaxations.
#include <tandem/planner/search/hierarchy_engine.hpp>

namespace tandem::planner {

namespace detail {

// Generators only, depth first; the filters meet each full candidate.
template <class C>
void enumerate(SearchEngine<C>& engine, std::size_t s, const C& candidate, std::size_t level,
               std::vector<C>& feasible) {
  if (s == engine.size()) {
    for (std::size_t f = 0; f < engine.size(); ++f) {
      if (engine.stage(f).kind != StageKind::filter || engine.relaxed(f)) continue;
      if (!engine.passes(f, candidate, level)) return;
    }
    feasible.push_back(candidate);
    return;
  }
  if (engine.stage(s).kind == StageKind::filter) return enumerate(engine, s + 1, candidate, level, feasible);
  for (const C& next : engine.expand(s, candidate, level)) enumerate(engine, s + 1, next, level, feasible);
}

}  // namespace detail

/// As hierarchySearch(), over the full product. report.feasible counts every
/// feasible candidate of the answering level. Throws as hierarchySearch().
template <class C>
[[nodiscard]] SearchResult<C> flatSearch(const Task<C>& task, const SearchOptions<C>& options = {},
                                         const C& root = C{}) {
  detail::SearchEngine<C> engine(task, options);
  return engine.run(
      [&](std::size_t level, std::vector<C>& feasible) { detail::enumerate(engine, 0, root, level, feasible); },
      /*every_level=*/true);
}

}  // namespace tandem::planner
