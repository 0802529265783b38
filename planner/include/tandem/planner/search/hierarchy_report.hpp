#pragma once
// The report of a constraint-hierarchy search (Pandey et al. 2012, §III-J,
// Figs. 5 and 6): per stage, candidates in and out, time and rejection
// reasons, summed over the levels and relaxation rounds searched; which
// level answered, what was relaxed, how many expensive checks ran, and one
// sentence explaining a failure. Independent of the candidate type, so a
// task can copy it into its PlanResult.
#include <tandem/planner/search/stage_report.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace tandem::planner {

struct HierarchyReport {
  /// One per stage, in the task's order, summed over levels and rounds.
  /// A filter's `in` counts candidates checked, `out` those kept; a
  /// generator's `in` counts parents expanded, `out` candidates produced.
  /// A relaxed stage is skipped, so it adds nothing in the rounds it is relaxed.
  std::vector<StageReport> stages;
  std::string level;                      ///< label of the level that answered; empty on failure
  std::vector<std::string> levels_tried;  ///< labels, in search order, over every round
  std::size_t expensive_checks{0};        ///< calls of the stages flagged `expensive`
  std::vector<std::string> relaxed;       ///< constraints dropped, in the order dropped
  std::size_t feasible{0};                ///< feasible candidates found at the answering level
  std::string failure;                    ///< one line when nothing was found; empty on success
  double ms{0.0};                         ///< wall time of the whole search
};

namespace detail {

/// What the explanation needs to know about one stage.
struct StageWording {
  std::string subject;     ///< "place reachable with {level} effort"; "{level}" is replaced by the level label
  std::string when_empty;  ///< a generator's reason when it yields nothing for a parent
};

/// The sentence for one level at which the search found nothing, from the
/// stage that emptied (the last stage that received a candidate at that level,
/// which then let none through): "every <subject> <top reason> (n of m)", with
/// the second reason appended as "or <reason> (k of m)" when there is one.
/// `level_stages` are the counts at that level only. Returns "" when no stage
/// received a candidate.
[[nodiscard]] std::string explainEmptiedLevel(const std::vector<StageReport>& level_stages,
                                              const std::vector<StageWording>& wording, const std::string& level);

/// The one-line failure: the level sentences joined by "; ", then
/// " (relaxed: a, b)" when constraints were relaxed.
[[nodiscard]] std::string joinFailure(const std::vector<std::string>& level_sentences,
                                      const std::vector<std::string>& relaxed);

/// Adds `from`'s counts, time and rejections into `into` (same stage).
void accumulate(StageReport& into, const StageReport& from);

}  // namespace detail

}  // namespace tandem::planner
