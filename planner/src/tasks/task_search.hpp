#pragma once
// One call for every constraint-hierarchy task: run the task's stages with
// the staged search or, for the side-by-side benchmark, the flat baseline,
// and copy the search's report into the PlanResult. Private to the planner.
#include <tandem/planner/search/constraint_hierarchy.hpp>
#include <tandem/planner/search/flat_search.hpp>
#include <tandem/planner/tasks/planner.hpp>

namespace tandem::planner::detail {

template <class C>
[[nodiscard]] SearchResult<C> runSearch(const Task<C>& task, const SearchOptions<C>& options, SearchMode mode) {
  return mode == SearchMode::flat ? flatSearch(task, options) : hierarchySearch(task, options);
}

/// The report's stages, time, expensive checks and, when nothing was found,
/// the infeasible status with the failure sentence (each cause once, by
/// level: joinFailure()) into `result`; the caller builds result.plan and
/// sets success when something was found.
template <class C>
void copyReport(const SearchResult<C>& found, PlanResult& result) {
  result.stages = found.report.stages;
  result.total_ms = found.report.ms;
  result.expensive_checks = found.report.expensive_checks;
  if (!found.found()) {
    result.status = PlanStatus::infeasible;
    result.reason = found.report.failure;
  }
}

}  // namespace tandem::planner::detail
