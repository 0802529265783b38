#pragma once
// The pieces of a constraint-hierarchy task (Pandey et al. 2012, §III-J,
// Figs. 5 and 6): named stages over one candidate type, the levels of the
// outer loop (the human's effort, least first) and the constraints that may
// be relaxed, in order, when nothing is found. Searched by
// hierarchySearch() (constraint_hierarchy.hpp) and, as a baseline, by
// flatSearch() (flat_search.hpp).
#include <tandem/planner/search/hierarchy_report.hpp>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tandem::planner {

/// A filter's verdict: std::nullopt keeps the candidate, a string rejects it.
/// Word the reason as a predicate that completes "every <subject> ...", e.g.
/// "is occluded by the box", so the failure sentence reads naturally.
using Rejection = std::optional<std::string>;
inline constexpr std::nullopt_t keep = std::nullopt;

enum class StageKind {
  generator,  ///< expands each survivor of the stages before into a batch of candidates
  filter,     ///< keeps or rejects each candidate, with a reason
};

/// One named stage. The candidate type C carries what the generators so far
/// have chosen (e.g. indices of a grasp, a place and an orientation).
///
/// Contract, which makes the flat baseline give the same answer: `expand`
/// and `check` are pure functions of their arguments (deterministic, no state
/// shared between calls), a generator fills only its own part of the
/// candidate, and a filter reads only the parts filled by the generators
/// before it (it may be called on a candidate whose later parts are filled).
/// Exceptions thrown by them propagate out of the search.
template <class C>
struct Stage {
  using Expand = std::function<std::vector<C>(const C& parent, std::size_t level)>;
  using Check = std::function<Rejection(const C& candidate, std::size_t level)>;

  std::string name;  ///< e.g. "places_PL"; unique within the task
  StageKind kind{StageKind::filter};
  Expand expand;  ///< generators: the batch for one parent, in search order
  Check check;    ///< filters
  /// Constraint name under which this filter may be dropped (several stages
  /// may share one); empty = never relaxed. Generators cannot be relaxed.
  std::string relaxable;
  bool expensive{false};  ///< counted in HierarchyReport::expensive_checks
  /// What the candidates reaching this stage are, for the failure sentence;
  /// "{level}" is replaced by the level label. Empty: "candidate of '<name>' at level '{level}'".
  std::string subject;
  /// A generator's rejection reason when it yields nothing for a parent.
  std::string when_empty{"yields no candidate"};
  /// Filters only, optional: a cause that would reject every candidate of
  /// this filter, whatever the candidate (e.g. the object, released where it
  /// stands, never comes to rest). Asked once per search, right after the
  /// filter's first rejection; when it names a cause, every later candidate
  /// reaching the filter is rejected with "stops early: <cause>" without
  /// running `check`, so a hopeless stage costs one check, not all of them.
  /// Pure, like `check`.
  std::function<Rejection()> shared_cause{};
};

template <class C>
struct Task {
  std::vector<Stage<C>> stages;          ///< in order: cheap first, expensive last (Fig. 6)
  std::vector<std::string> levels;       ///< outer loop, least first; the index is passed to the stages
  std::vector<std::string> relax_order;  ///< constraint names, dropped cumulatively in this order
};

template <class C>
struct SearchOptions {
  /// Stop after this many feasible candidates at a level (1 = the first
  /// feasible) and return the best of them.
  std::size_t max_feasible{1};
  /// Ranking: true when `a` is strictly better than `b`. Empty: the first
  /// found wins. Ties keep the earlier candidate in search order.
  std::function<bool(const C& a, const C& b)> better;
};

template <class C>
struct SearchResult {
  std::optional<C> answer;  ///< empty when nothing is feasible at any level, even relaxed
  HierarchyReport report;

  [[nodiscard]] bool found() const { return answer.has_value(); }
};

namespace detail {

struct StageShape {
  std::string name;
  StageKind kind;
  bool has_function;
  std::string relaxable;
};

/// Throws std::invalid_argument naming the stage or constraint when the task
/// is misused: no stages, an unnamed or duplicate stage, a stage without its
/// function, a relaxable generator, no levels, a relax_order name that no
/// stage declares (or one listed twice), or max_feasible == 0.
void validateTask(const std::vector<StageShape>& stages, const std::vector<std::string>& levels,
                  const std::vector<std::string>& relax_order, std::size_t max_feasible);

template <class C>
void validate(const Task<C>& task, const SearchOptions<C>& options) {
  std::vector<StageShape> shapes;
  shapes.reserve(task.stages.size());
  for (const Stage<C>& s : task.stages) {
    const bool has = s.kind == StageKind::generator ? static_cast<bool>(s.expand) : static_cast<bool>(s.check);
    shapes.push_back({s.name, s.kind, has, s.relaxable});
  }
  validateTask(shapes, task.levels, task.relax_order, options.max_feasible);
}

template <class C>
std::vector<StageWording> wording(const Task<C>& task) {
  std::vector<StageWording> w;
  w.reserve(task.stages.size());
  for (const Stage<C>& s : task.stages) {
    w.push_back({s.subject.empty() ? "candidate of '" + s.name + "' at level '{level}'" : s.subject, s.when_empty});
  }
  return w;
}

}  // namespace detail

}  // namespace tandem::planner
