#pragma once
// One run of a loaded scenario against a target, as `tandem run` and
// `tandem test` both do it: the driver, the sequencer, the run journal, one
// picture per step (optional), progress lines (optional) and report.json.
#include "targets.hpp"

#include <tandem/behaviors/journal.hpp>
#include <tandem/behaviors/run_report.hpp>
#include <tandem/behaviors/sequencer.hpp>
#include <tandem/twin/scenario.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace tandem::cli {

/// The journal and the run in it that one invocation writes.
struct JournalSession {
  std::unique_ptr<behaviors::RunJournal> journal;  ///< null: created as RunSettings::journal_path says
  std::int64_t run{0};
  behaviors::ResumePoint resume;
  std::optional<behaviors::JournalRun> resumed;  ///< set when continuing an interrupted run
};

struct RunSettings {
  std::string out_dir;  ///< created if missing; report.json, report.html, step PNGs, the journal
  TargetSpec target;
  TargetOptions target_options;
  behaviors::SequencerOptions sequencer;
  bool images{true};         ///< one PNG per step from the step's human's eye (when rendering works)
  bool use_cache{true};      ///< object knowledge cached in planner::defaultCacheDirectory()
  bool print_steps{true};    ///< the start line and a line per step on stdout
  std::string journal_path;  ///< empty: out_dir/journal.sqlite (unless the session's journal is open)
  /// When loading began, for the start line's "loaded in" time.
  std::chrono::steady_clock::time_point loaded_from{std::chrono::steady_clock::now()};
};

/// Runs `scenario`'s sequence (from session.resume) on settings.target and
/// writes settings.out_dir/report.json (behaviors::writeReport). The
/// sequencer validates every step, then the initial scene is checked
/// (twin::checkScene: its warnings go to stderr and RunReport::warnings),
/// before anything moves or is written. Throws twin::InputError for a bad
/// step parameter, bodies of the initial scene that interpenetrate, or an
/// output directory that cannot be created, behaviors::JournalError for a journal that cannot be
/// written, UsageError for a bad target.
[[nodiscard]] behaviors::RunReport runScenario(const twin::Scenario& scenario, const std::string& scenario_path,
                                               const RunSettings& settings, JournalSession& session);

}  // namespace tandem::cli
