#pragma once
// The run journal: a crash-safe record of every run and step in one SQLite
// file (WAL mode, each write its own committed transaction), so that an
// interrupted run can be resumed and every run can be listed later.
// SQLite stays in the implementation (PImpl).
//
// Tables (schema "tandem.journal.v1", in the table `meta`):
//   runs(id, scenario_path, scenario_hash, seed, target, started_at,
//        finished_at, status, resumed_from)
//   steps(run_id, idx, task, object, state, reason, attempts, plan,
//         execution, world, completed_in_run, updated_at)
// Times are UTC ISO 8601 text; plan, execution and world are JSON text.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tandem::behaviors {

/// A journal that cannot be opened, is not a tandem journal, or cannot be
/// written. what() names the file and the cause.
class JournalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A step's progress, in the order a step passes through them.
enum class StepState { started, planned, executed, succeeded, failed, skipped };
[[nodiscard]] const char* toString(StepState s);
/// Parses toString()'s text; throws JournalError for anything else.
[[nodiscard]] StepState stepStateFromString(const std::string& s);
/// A step that needs no more work: succeeded, or skipped by its policy.
[[nodiscard]] inline bool isCompleted(StepState s) { return s == StepState::succeeded || s == StepState::skipped; }

/// Run status: "running" until finishRun(); "succeeded" or "failed" after;
/// "resumed" once a later run continued it.
struct JournalRun {
  std::int64_t id{0};
  std::string scenario_path;
  std::string scenario_hash;  ///< scenarioContentHash() of the file when the run started
  std::uint64_t seed{0};
  std::string target;                   ///< "twin" or a grpc:// URL
  std::string started_at, finished_at;  ///< UTC ISO 8601; finished_at empty while running
  std::string status;
  std::optional<std::int64_t> resumed_from;  ///< the run this one continued
};

struct JournalStep {
  int index{0};  ///< from 1
  std::string task, object;
  StepState state{StepState::started};
  std::string reason;
  int attempts{0};
  std::string plan;       ///< JSON: plan summary and dry-run outcome; empty before planning
  std::string execution;  ///< JSON: execution result; empty before executing
  std::string world;      ///< JSON: the observed world after the step; empty before it ends
  /// Set on a step carried over into a resumed run: the run that executed it.
  std::optional<std::int64_t> completed_in_run;
  std::string updated_at;
};

class RunJournal {
 public:
  enum class Mode {
    create,        ///< create the file and its tables when missing
    open_existing  ///< the file must exist and be a journal
  };

  /// Opens the journal at `path` (WAL mode). Throws JournalError for a file
  /// that is missing (open_existing), not SQLite, or SQLite but not a tandem journal.
  RunJournal(const std::string& path, Mode mode);
  ~RunJournal();
  RunJournal(RunJournal&&) noexcept;
  RunJournal& operator=(RunJournal&&) noexcept;
  RunJournal(const RunJournal&) = delete;
  RunJournal& operator=(const RunJournal&) = delete;

  [[nodiscard]] const std::string& path() const;

  /// Starts a run (status "running"); returns its id.
  std::int64_t beginRun(const JournalRun& run);
  /// Starts a run that continues `from`: copies from's first `completed_steps`
  /// step rows (marked completed_in_run) and marks `from` "resumed", in one
  /// transaction. Returns the new run's id.
  std::int64_t beginResumedRun(const JournalRun& run, std::int64_t from, int completed_steps);
  /// Ends a run with status "succeeded" or "failed".
  void finishRun(std::int64_t run, bool succeeded);
  /// Inserts or replaces the step's row (keyed by run and index); committed on return.
  void writeStep(std::int64_t run, const JournalStep& step);

  /// Every run, oldest first.
  [[nodiscard]] std::vector<JournalRun> runs() const;
  /// A run's steps by index.
  [[nodiscard]] std::vector<JournalStep> steps(std::int64_t run) const;
  /// The newest run whose status is "running" (it crashed) or "failed".
  [[nodiscard]] std::optional<JournalRun> newestInterruptedRun() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// A 64-bit FNV-1a hash of `bytes` as 16 hex digits: detects a changed
/// scenario file (it is not a cryptographic hash).
[[nodiscard]] std::string contentHash(const std::string& bytes);
/// contentHash() of a file's bytes. Throws JournalError naming the file when it cannot be read.
[[nodiscard]] std::string scenarioContentHash(const std::string& path);

}  // namespace tandem::behaviors
