// tandem test PATH... [--out DIR] [--images] [--no-cache] [--twin-first]
// [--asset-path DIR]...: every scenario (a file, or each *.yaml with a
// top-level `sequence:` in a directory, sorted, not recursive) run on the
// twin and checked against its expectations, with a summary table.
//
// A scenario file that does not load (or whose steps do not validate, or
// whose initial scene has interpenetrating bodies) is bad input: its one-line message goes to stderr, the other scenarios still run,
// and the command exits 2; otherwise it exits 1 when any scenario failed.
#include "arguments.hpp"
#include "commands.hpp"
#include "scenario_run.hpp"

#include <tandem/behaviors/journal.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace tandem::cli {

namespace {

namespace fs = std::filesystem;

enum class Outcome { passed, failed, bad_input };

const char* toString(Outcome o) {
  switch (o) {
    case Outcome::passed: return "pass";
    case Outcome::failed: return "FAIL";
    case Outcome::bad_input: return "BAD INPUT";
  }
  return "?";
}

struct ScenarioResult {
  std::string stem;
  Outcome outcome{Outcome::failed};
  double seconds{0.0};
  int steps_ok{0};
  int steps{0};
  int expectations_met{0};
  int expectations{0};
};

/// True when the file has a top-level `sequence:` key (a line starting with
/// it): the mark of a scenario among other YAML files.
bool hasTopLevelSequence(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("sequence:", 0) == 0) return true;
  }
  return false;
}

/// The scenario files of the PATH arguments, in order: a file as given; a
/// directory's *.yaml files with a top-level sequence: key, sorted by name
/// (other *.yaml files are skipped with a line saying so). Throws
/// twin::InputError for a path that does not exist or a directory without a
/// scenario.
std::vector<fs::path> scenarioFiles(const std::vector<std::string>& paths) {
  std::vector<fs::path> files;
  for (const auto& p : paths) {
    std::error_code ec;
    const fs::file_status status = fs::status(p, ec);
    if (!fs::exists(status)) throw twin::InputError(p, 0, "", "no such file or directory");
    if (!fs::is_directory(status)) {
      files.emplace_back(p);
      continue;
    }
    std::vector<fs::path> yaml;
    for (const auto& entry : fs::directory_iterator(p, ec)) {
      if (entry.is_regular_file() && entry.path().extension() == ".yaml") yaml.push_back(entry.path());
    }
    std::sort(yaml.begin(), yaml.end());
    std::size_t found = 0;
    for (const auto& f : yaml) {
      if (hasTopLevelSequence(f)) {
        files.push_back(f);
        ++found;
      } else {
        std::printf("tandem test: skipping %s: not a scenario (no top-level sequence:)\n", f.string().c_str());
      }
    }
    if (found == 0) {
      throw twin::InputError(p, 0, "", "no scenario in this directory (expected *.yaml files with a sequence:)");
    }
  }
  return files;
}

/// A fresh directory under the system's temp directory.
std::string freshTempDir() {
  std::string pattern = (fs::temp_directory_path() / "tandem-test-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw twin::InputError(pattern, 0, "--out", "cannot create a temporary output directory");
  }
  return pattern;
}

/// One output directory name per scenario: its file stem, made unique.
std::string uniqueStem(const fs::path& file, std::set<std::string>& taken) {
  const std::string stem = file.stem().string();
  std::string name = stem;
  for (int n = 2; !taken.insert(name).second; ++n) name = stem + "-" + std::to_string(n);
  return name;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Runs one scenario file; prints its result line and what failed.
ScenarioResult testScenario(const fs::path& file, const std::string& out_dir, const RunSettings& base,
                            const twin::AssetResolver& resolver, const std::string& progress) {
  ScenarioResult result;
  result.stem = fs::path(out_dir).filename().string();
  const auto t0 = std::chrono::steady_clock::now();
  std::printf("%s %s ...\n", progress.c_str(), file.string().c_str());
  std::fflush(stdout);
  try {
    const twin::Scenario scenario = twin::loadScenario(file.string(), resolver);
    RunSettings settings = base;
    settings.out_dir = out_dir;
    settings.loaded_from = t0;
    JournalSession session;
    const behaviors::RunReport report = runScenario(scenario, file.string(), settings, session);
    result.steps = static_cast<int>(report.steps.size());
    for (const auto& s : report.steps) result.steps_ok += s.status == behaviors::StepStatus::succeeded ? 1 : 0;
    result.expectations = static_cast<int>(report.expectations.size());
    for (const auto& e : report.expectations) result.expectations_met += e.passed ? 1 : 0;
    result.outcome = report.success && report.expectations_met ? Outcome::passed : Outcome::failed;
    result.seconds = secondsSince(t0);
    std::printf("%s %s: %s in %.1f s (%d/%d steps succeeded, %d/%d expectations met; output in %s)\n", progress.c_str(),
                result.stem.c_str(), toString(result.outcome), result.seconds, result.steps_ok, result.steps,
                result.expectations_met, result.expectations, out_dir.c_str());
    for (const auto& s : report.steps) {
      if (s.status == behaviors::StepStatus::failed) {
        std::printf("    step %d %s %s failed: %s\n", s.index, s.task.c_str(), s.object.c_str(), s.reason.c_str());
      }
    }
    for (const auto& e : report.expectations) {
      if (!e.passed) {
        std::printf("    expectation failed: %s%s%s: %s\n", e.object.c_str(), e.object.empty() ? "" : " ",
                    e.check.c_str(), e.detail.c_str());
      }
    }
  } catch (const twin::InputError& e) {
    result.outcome = Outcome::bad_input;
    result.seconds = secondsSince(t0);
    std::fflush(stdout);
    std::fprintf(stderr, "tandem: %s\n", e.what());
    std::printf("%s %s: %s in %.1f s\n", progress.c_str(), result.stem.c_str(), toString(result.outcome),
                result.seconds);
  } catch (const behaviors::JournalError& e) {
    result.outcome = Outcome::bad_input;
    result.seconds = secondsSince(t0);
    std::fflush(stdout);
    std::fprintf(stderr, "tandem: %s\n", e.what());
  } catch (const std::exception& e) {
    result.outcome = Outcome::failed;
    result.seconds = secondsSince(t0);
    std::printf("%s %s: FAIL in %.1f s — error: %s\n", progress.c_str(), result.stem.c_str(), result.seconds, e.what());
  }
  std::fflush(stdout);
  return result;
}

void printSummary(const std::vector<ScenarioResult>& results, const std::string& out_root) {
  std::size_t width = 8;
  for (const auto& r : results) width = std::max(width, r.stem.size());
  std::printf("\n%-*s  %-9s  %8s  %7s  %12s\n", static_cast<int>(width), "scenario", "result", "time", "steps",
              "expectations");
  int counts[3] = {0, 0, 0};
  double total = 0.0;
  for (const auto& r : results) {
    ++counts[static_cast<int>(r.outcome)];
    total += r.seconds;
    if (r.outcome == Outcome::bad_input) {
      std::printf("%-*s  %-9s  %6.1f s  %7s  %12s\n", static_cast<int>(width), r.stem.c_str(), toString(r.outcome),
                  r.seconds, "-", "-");
      continue;
    }
    std::printf("%-*s  %-9s  %6.1f s  %3d/%-3d  %6d/%-5d\n", static_cast<int>(width), r.stem.c_str(),
                toString(r.outcome), r.seconds, r.steps_ok, r.steps, r.expectations_met, r.expectations);
  }
  std::printf("tandem test: %d passed, %d failed, %d bad input of %zu scenario%s in %.1f s; %s%s\n", counts[0],
              counts[1], counts[2], results.size(), results.size() == 1 ? "" : "s", total,
              out_root.empty() ? "no output" : "output in ", out_root.c_str());
}

}  // namespace

int testCommand(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--out", "--asset-path"}, {"--images", "--no-cache", "--twin-first"}, {"--asset-path"});
  if (args.positional().empty()) throw UsageError{"expects at least one PATH (a scenario file or a directory)"};
  const std::vector<fs::path> files = scenarioFiles(args.positional());

  RunSettings base;
  base.target = parseTarget("twin");
  base.images = args.has("--images");
  base.use_cache = !args.has("--no-cache");
  base.print_steps = false;
  base.sequencer.twin_first = args.has("--twin-first");
  const twin::AssetResolver resolver = twin::AssetResolver::fromEnvironment(args.values("--asset-path"));

  std::string out_root;
  if (const auto out = args.value("--out")) {
    out_root = *out;
    std::error_code ec;
    fs::create_directories(out_root, ec);
    if (ec || !fs::is_directory(out_root)) {
      throw twin::InputError(out_root, 0, "--out", "cannot create the output directory: " + ec.message());
    }
  } else {
    out_root = freshTempDir();
  }
  std::printf("tandem test: %zu scenario%s; output in %s\n", files.size(), files.size() == 1 ? "" : "s",
              out_root.c_str());
  std::fflush(stdout);

  std::vector<ScenarioResult> results;
  std::set<std::string> taken;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string dir = (fs::path(out_root) / uniqueStem(files[i], taken)).string();
    const std::string progress = "[" + std::to_string(i + 1) + "/" + std::to_string(files.size()) + "]";
    results.push_back(testScenario(files[i], dir, base, resolver, progress));
  }
  // A temporary directory nothing was written to (every scenario bad input) is not left behind.
  std::error_code ec;
  if (!args.value("--out") && fs::is_empty(out_root, ec) && !ec) {
    fs::remove(out_root, ec);
    out_root.clear();
  }
  printSummary(results, out_root);
  const auto any = [&](Outcome o) {
    return std::any_of(results.begin(), results.end(), [&](const ScenarioResult& r) { return r.outcome == o; });
  };
  if (any(Outcome::bad_input)) return 2;
  return any(Outcome::failed) ? 1 : 0;
}

}  // namespace tandem::cli
