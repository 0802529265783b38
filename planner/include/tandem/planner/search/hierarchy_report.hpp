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

/// Why the search found nothing at one level.
struct LevelFailure {
  std::string level;  ///< the level's label
  /// "every <subject> <top reason> (n of m)", from the stage that emptied;
  /// empty when no stage received a candidate at that level.
  std::string clause;
  bool names_level{false};  ///< the emptied stage's subject names the level ("{level}")
};

/// The failure at one level, from the stage that emptied (the last stage
/// that received a candidate at that level, which then let none through):
/// "every <subject> <top reason> (n of m)", the second reason appended as
/// "or <reason> (k of m)" when there is one, the rest as "or for other
/// reasons (j of m)". `level_stages` are the counts at that level only.
[[nodiscard]] LevelFailure explainEmptiedLevel(const std::vector<StageReport>& level_stages,
                                               const std::vector<StageWording>& wording, const std::string& level);

/// The one-line failure from every level of the last round, least first,
/// each distinct cause named once, joined by "; ". When more than one level
/// was searched, a clause that does not name its level is led by the levels
/// that failed that way ("at arm and torso effort: every grasp ..."); a clause
/// that names its level stands alone. " (relaxed: a, b)" follows when
/// constraints were relaxed; "no stage received a candidate" when no level
/// has a clause.
[[nodiscard]] std::string joinFailure(const std::vector<LevelFailure>& levels, const std::vector<std::string>& relaxed);

/// Adds `from`'s counts, time and rejections into `into` (same stage).
void accumulate(StageReport& into, const StageReport& from);

}  // namespace detail

}  // namespace tandem::planner
