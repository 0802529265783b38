#pragma once
// What the hierarchy search and the flat baseline share: running one stage
// with its timing and counts, the relaxation rounds around the level loop,
// and choosing the best of the feasible candidates. Internal to
// constraint_hierarchy.hpp and flat_search.hpp.
#include <tandem/planner/search/hierarchy_stage.hpp>

#include <algorithm>
#include <chrono>
#include <utility>

namespace tandem::planner::detail {

template <class C>
class SearchEngine {
 public:
  /// Throws std::invalid_argument on a misused task (validateTask()).
  /// `task` and `options` must outlive the engine.
  SearchEngine(const Task<C>& task, const SearchOptions<C>& options)
      : task_(task), options_(options), relaxed_(task.stages.size(), false), shared_causes_(task.stages.size()) {
    validate(task, options);
    report_.stages = freshStages();
  }

  [[nodiscard]] std::size_t size() const { return task_.stages.size(); }
  [[nodiscard]] const Stage<C>& stage(std::size_t s) const { return task_.stages[s]; }
  [[nodiscard]] bool relaxed(std::size_t s) const { return relaxed_[s]; }

  /// Generator `s` on one parent, timed and counted at the current level.
  std::vector<C> expand(std::size_t s, const C& parent, std::size_t level) {
    const auto t0 = Clock::now();
    std::vector<C> batch = task_.stages[s].expand(parent, level);
    StageReport& r = level_stages_[s];
    r.ms += msSince(t0);
    r.in += 1;
    r.out += batch.size();
    if (batch.empty()) r.reject(task_.stages[s].when_empty);
    if (task_.stages[s].expensive) ++report_.expensive_checks;
    return batch;
  }

  /// Filter `s` on one candidate, timed and counted at the current level.
  /// After the filter's first rejection its shared cause, if any, is asked;
  /// once that names one, it rejects every later candidate.
  bool passes(std::size_t s, const C& candidate, std::size_t level) {
    const auto t0 = Clock::now();
    const Stage<C>& stage = task_.stages[s];
    SharedCause& shared = shared_causes_[s];
    const bool checked = !shared.reason;
    Rejection why = checked ? stage.check(candidate, level) : shared.reason;
    if (why && stage.shared_cause && !shared.asked) {
      shared.asked = true;
      if (const Rejection cause = stage.shared_cause()) shared.reason = "stops early: " + *cause;
    }
    StageReport& r = level_stages_[s];
    r.ms += msSince(t0);
    r.in += 1;
    if (why) {
      r.reject(*why);
    } else {
      r.out += 1;
    }
    if (stage.expensive && checked) ++report_.expensive_checks;
    return !why;
  }

  /// The rounds: all constraints first, then the relaxable ones dropped one
  /// more at a time in relax_order. In each round the levels run least first;
  /// `search_level(level, feasible)` appends the level's feasible candidates
  /// in search order. With `every_level` false the round stops at the first
  /// level that has one (the hierarchy); true runs them all (the flat
  /// baseline). The answer is the best of the first max_feasible feasible
  /// candidates of the least level that has any.
  template <class SearchLevel>
  SearchResult<C> run(SearchLevel&& search_level, bool every_level) {
    const auto t0 = Clock::now();
    SearchResult<C> result;
    const std::vector<StageWording> words = wording(task_);
    std::vector<LevelFailure> failures;  // the last round's, one per level searched
    for (std::size_t round = 0; round <= task_.relax_order.size(); ++round) {
      if (round > 0) relax(task_.relax_order[round - 1]);
      failures.clear();
      std::optional<std::size_t> answer_level;
      std::vector<C> answer_feasible;
      for (std::size_t level = 0; level < task_.levels.size(); ++level) {
        level_stages_ = freshStages();
        std::vector<C> feasible;
        search_level(level, feasible);
        report_.levels_tried.push_back(task_.levels[level]);
        for (std::size_t s = 0; s < size(); ++s) accumulate(report_.stages[s], level_stages_[s]);
        if (feasible.empty()) {
          failures.push_back(explainEmptiedLevel(level_stages_, words, task_.levels[level]));
        } else if (!answer_level) {
          answer_level = level;
          answer_feasible = std::move(feasible);
          if (!every_level) break;
        }
      }
      if (answer_level) {
        result.answer = best(answer_feasible);
        report_.level = task_.levels[*answer_level];
        report_.feasible = answer_feasible.size();
        break;
      }
    }
    if (!result.answer) report_.failure = joinFailure(failures, report_.relaxed);
    report_.ms = msSince(t0);
    result.report = std::move(report_);
    return result;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  }

  std::vector<StageReport> freshStages() const {
    std::vector<StageReport> stages;
    stages.reserve(size());
    for (const Stage<C>& s : task_.stages) stages.emplace_back(s.name);
    return stages;
  }

  void relax(const std::string& constraint) {
    for (std::size_t s = 0; s < size(); ++s) {
      if (task_.stages[s].relaxable == constraint) relaxed_[s] = true;
    }
    report_.relaxed.push_back(constraint);
  }

  // The best of the first max_feasible, ties to the earlier.
  C best(const std::vector<C>& feasible) const {
    const std::size_t n = std::min(feasible.size(), options_.max_feasible);
    std::size_t chosen = 0;
    for (std::size_t k = 1; k < n; ++k) {
      if (options_.better && options_.better(feasible[k], feasible[chosen])) chosen = k;
    }
    return feasible[chosen];
  }

  // A filter's shared cause: asked yet, and what it named.
  struct SharedCause {
    bool asked{false};
    Rejection reason;
  };

  const Task<C>& task_;
  const SearchOptions<C>& options_;
  std::vector<bool> relaxed_;
  std::vector<SharedCause> shared_causes_;
  HierarchyReport report_;
  std::vector<StageReport> level_stages_;
};

}  // namespace tandem::planner::detail
