#pragma once
// One check for every task's step params: a bad value of params.<name> in
// step `step` of a scenario is an InputError naming the key and its line,
// with `fragment` in its message (behaviors/task_config.cpp).
#include <tandem/behaviors/task_config.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/scenario.hpp>

#include <gtest/gtest.h>

#include <string>

namespace tandem_test {

/// Sets params.<name> = value (at scenario line `line`) in `s`'s step `step`
/// and expects makeTaskRequest to reject it as described.
inline void expectBadStepParam(tandem::twin::Scenario s, std::size_t step, const std::string& name, double value,
                               const std::string& fragment, int line = 33) {
  s.sequence.at(step).params[name] = {value, line};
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

}  // namespace tandem_test
