// tandem run SCENARIO: the sequence against a target, with a report and a
// run journal.
#include "arguments.hpp"
#include "commands.hpp"
#include "scenario_run.hpp"
#include "targets.hpp"

#include <tandem/behaviors/journal.hpp>
#include <tandem/behaviors/journal_recorder.hpp>
#include <tandem/twin/loaders.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

namespace tandem::cli {

namespace {

double positiveNumber(const Arguments& args, const std::string& flag, double fallback) {
  const auto v = args.value(flag);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double x = std::stod(*v, &used);
    if (used == v->size() && std::isfinite(x) && x > 0.0) return x;
  } catch (const std::exception&) {}
  throw UsageError{flag + " expects a number > 0, got '" + *v + "'"};
}

}  // namespace

int runCommand(const std::vector<std::string>& raw) {
  const Arguments args(raw,
                       {"--out", "--seed", "--asset-path", "--target", "--journal", "--resume", "--divergence-tol",
                        "--token", "--tls-root-cert"},
                       {"--no-images", "--no-cache", "--twin-first"}, {"--asset-path"});
  if (args.positional().size() != 1) throw UsageError{"expects exactly one SCENARIO file"};
  const std::string scenario_path = args.positional()[0];
  const std::string out_dir = args.value("--out").value_or("out");
  const TargetSpec target = parseTarget(args.value("--target").value_or("twin"));
  const auto resume_path = args.value("--resume");
  if (resume_path && args.value("--journal") && *args.value("--journal") != *resume_path) {
    throw UsageError{"--resume continues the run in its own journal; give --journal only with the same file"};
  }
  RunSettings settings;
  settings.out_dir = out_dir;
  settings.target = target;
  settings.sequencer.twin_first = args.has("--twin-first");
  settings.sequencer.divergence_tolerance =
      positiveNumber(args, "--divergence-tol", settings.sequencer.divergence_tolerance);
  settings.images = !args.has("--no-images");
  settings.use_cache = !args.has("--no-cache");
  settings.journal_path = args.value("--journal").value_or("");
  settings.target_options.token = args.value("--token").value_or("");
  settings.target_options.root_cert_file = args.value("--tls-root-cert").value_or("");

  twin::Scenario scenario =
      twin::loadScenario(scenario_path, twin::AssetResolver::fromEnvironment(args.values("--asset-path")));
  const auto seed_flag = args.unsignedValue("--seed");
  if (seed_flag) scenario.seed = *seed_flag;

  // The journal is opened (and a resume checked) before anything moves; a
  // JournalError is bad input (main: exit 2).
  JournalSession session;
  if (resume_path) {
    session.journal = std::make_unique<behaviors::RunJournal>(*resume_path, behaviors::RunJournal::Mode::open_existing);
    session.resumed = session.journal->newestInterruptedRun();
    if (!session.resumed) throw behaviors::JournalError(*resume_path + ": no interrupted run to resume");
    behaviors::requireSameScenario(*session.journal, *session.resumed, behaviors::scenarioContentHash(scenario_path));
    if (seed_flag && *seed_flag != session.resumed->seed) {
      throw behaviors::JournalError(*resume_path + ": run " + std::to_string(session.resumed->id) + " used seed " +
                                    std::to_string(session.resumed->seed) + ", not " + std::to_string(*seed_flag));
    }
    scenario.seed = session.resumed->seed;
    session.resume = behaviors::resumePoint(*session.journal, *session.resumed, scenario);
  }

  const behaviors::RunReport report = runScenario(scenario, scenario_path, settings, session);
  for (const auto& e : report.expectations) {
    if (!e.passed) std::printf("expectation failed: %s %s: %s\n", e.object.c_str(), e.check.c_str(), e.detail.c_str());
  }
  std::printf("tandem: run %s, %zu expectation checks %s; report in %s/report.json\n",
              report.success ? "succeeded" : "failed", report.expectations.size(),
              report.expectations_met ? "passed" : "did not all pass", out_dir.c_str());
  return report.success && report.expectations_met ? 0 : 1;
}

}  // namespace tandem::cli
