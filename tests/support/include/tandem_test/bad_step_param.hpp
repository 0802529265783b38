#pragma once
// One check for every task's step params: a bad value of params.<name> in
// step `step` of a scenario is an InputError naming the key and its line,
// with `fragment` in its message (behaviors/task_config.cpp).
#include <tandem/behaviors/task_config.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/scenario.hpp>

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace tandem_test {

/// Sets params.<name> = `param` (its line replaced by `line`) in `s`'s step
/// `step` and expects makeTaskRequest to reject it as described.
inline void expectBadStepParam(tandem::twin::Scenario s, std::size_t step, const std::string& name,
                               tandem::twin::StepParam param, const std::string& fragment, int line = 33) {
  param.line = line;
  s.sequence.at(step).params[name] = param;
  const std::string key = "sequence[" + std::to_string(step) + "].params." + name;
  try {
    (void)tandem::behaviors::makeTaskRequest(s, step);
    FAIL() << "expected an InputError for " << name;
  } catch (const tandem::twin::InputError& e) {
    EXPECT_EQ(e.key(), key);
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

/// The same for a number (as the loader reads `name: 0.5`).
inline void expectBadStepParam(tandem::twin::Scenario s, std::size_t step, const std::string& name, double value,
                               const std::string& fragment, int line = 33) {
  expectBadStepParam(std::move(s), step, name, tandem::twin::StepParam::number(value, line), fragment, line);
}

/// The one message makeTaskRequest gives for the bad step param of the
/// scenario file at `path` (tests/data/scenarios/bad_cli/), or "" when it
/// accepts every step.
inline std::string stepParamError(const std::string& path) {
  const tandem::twin::Scenario s = tandem::twin::loadScenario(path, tandem::twin::AssetResolver{});
  try {
    (void)tandem::behaviors::makeTaskRequests(s);
  } catch (const tandem::twin::InputError& e) { return e.what(); }
  return "";
}

}  // namespace tandem_test
