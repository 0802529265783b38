// Failure policies: retry re-observes and replans, fallback runs the next
// step mapping; the scenario syntax loads into StepSpec.
#include "driver_doubles.hpp"

#include <tandem/behaviors/sequencer.hpp>
#include <tandem/twin/loaders.hpp>

#include <gtest/gtest.h>

namespace tb = tandem::behaviors;
namespace tt = tandem::twin;

using tandem_test::demoFirstStep;

TEST(FailurePolicySyntax, RetryAndFallbackLoad) {
  const tt::Scenario s = tt::loadScenario(std::string(TANDEM_TEST_DATA_DIR) + "/scenarios/policies.yaml", {});
  ASSERT_EQ(s.sequence.size(), 3u);
  EXPECT_EQ(s.sequence[0].on_failure, tt::FailurePolicy::retry);
  EXPECT_EQ(s.sequence[0].retries, 2);
  EXPECT_EQ(s.sequence[1].on_failure, tt::FailurePolicy::fallback);
  ASSERT_EQ(s.sequence[1].fallback.size(), 2u);
  EXPECT_EQ(s.sequence[1].fallback[0].task, "show");
  EXPECT_EQ(s.sequence[1].fallback[1].task, "make_accessible");
  EXPECT_EQ(s.sequence[1].fallback[1].on_failure, tt::FailurePolicy::retry);
  EXPECT_EQ(s.sequence[1].fallback[1].retries, 1);
  EXPECT_EQ(s.sequence[1].fallback[1].params.at("grid_step").value, 0.04);
  EXPECT_EQ(s.sequence[2].on_failure, tt::FailurePolicy::skip);
}

TEST(FailurePolicies, RetryReplansAndSucceedsAfterAFailedExecute) {
  tt::Scenario s = demoFirstStep();
  s.sequence[0].on_failure = tt::FailurePolicy::retry;
  s.sequence[0].retries = 2;
  tandem_test::FailingExecuteDriver driver(s.scene, 1);
  tb::Sequencer seq(s, driver);
  int planned = 0;
  tb::SequencerCallbacks cb;
  cb.on_step_planned = [&](const tb::StepReport&) { ++planned; };
  const tb::RunReport r = seq.run(cb);
  ASSERT_EQ(r.steps.size(), 1u);
  const tb::StepReport& step = r.steps[0];
  EXPECT_EQ(step.status, tb::StepStatus::succeeded) << step.reason;
  EXPECT_TRUE(r.success);
  EXPECT_EQ(step.attempts, 2);
  EXPECT_EQ(planned, 2);  // replanned after the failure, not re-sent
  ASSERT_EQ(step.attempt_failures.size(), 1u);
  EXPECT_NE(step.attempt_failures[0].find("aborted: test double: protective stop"), std::string::npos)
      << step.attempt_failures[0];
  // The first execute failed; the second attempt executed every trajectory of its plan.
  int trajectories = 0;
  for (const auto& a : step.plan->actions) trajectories += std::holds_alternative<tt::JointTrajectory>(a.command);
  EXPECT_EQ(driver.executes, 1 + trajectories);
  EXPECT_LT((driver.simulatedWorld().objectPose("mug").translation() - step.plan->X_W_place.translation()).norm(),
            0.01);
}

TEST(FailurePolicies, RetryGivesUpAfterNMoreAttempts) {
  tt::Scenario s = demoFirstStep();
  s.sequence[0].on_failure = tt::FailurePolicy::retry;
  s.sequence[0].retries = 2;
  tandem_test::FailingExecuteDriver driver(s.scene, 100);
  tb::Sequencer seq(s, driver);
  const tb::RunReport r = seq.run();
  const tb::StepReport& step = r.steps[0];
  EXPECT_EQ(step.status, tb::StepStatus::failed);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(step.attempts, 3);
  EXPECT_EQ(driver.executes, 3);
  EXPECT_EQ(step.attempt_failures.size(), 2u);
  EXPECT_NE(step.reason.find("protective stop"), std::string::npos) << step.reason;
}

TEST(FailurePolicies, FallbackRunsWhenTheStepFails) {
  tt::Scenario s = demoFirstStep();
  // A give with no hold point within the robot's reach always fails: the fallback must run.
  s.sequence[0].task = "give";
  s.sequence[0].params["robot_reach"] = {0.1, 0};
  s.sequence[0].on_failure = tt::FailurePolicy::fallback;
  tt::StepSpec fallback;
  fallback.task = "make_accessible";
  fallback.object = "mug";
  fallback.agent = "alice";
  s.sequence[0].fallback = {fallback};
  tandem_test::ForwardingDriver driver(s.scene);
  tb::Sequencer seq(s, driver);
  const tb::RunReport r = seq.run();
  const tb::StepReport& step = r.steps[0];
  EXPECT_EQ(step.status, tb::StepStatus::succeeded) << step.reason;
  EXPECT_EQ(step.fallback_used, 1);
  EXPECT_EQ(step.attempts, 2);
  ASSERT_EQ(step.attempt_failures.size(), 1u);
  EXPECT_NE(step.attempt_failures[0].find("(give mug): no plan"), std::string::npos) << step.attempt_failures[0];
  ASSERT_TRUE(step.plan.has_value());
  EXPECT_EQ(step.plan->task, "make_accessible");
  EXPECT_EQ(driver.closed_on, std::vector<std::string>{"mug"});
  const auto top = driver.simulatedWorld().restingOn("mug");
  ASSERT_TRUE(top.has_value());
  EXPECT_EQ(top->body, step.plan->support);
}

TEST(FailurePolicies, FailedFallbacksAbortTheRun) {
  tt::Scenario s = demoFirstStep();
  // give and show with no hold point within the robot's reach always fail.
  s.sequence[0].task = "give";
  s.sequence[0].params["robot_reach"] = {0.1, 0};
  s.sequence[0].on_failure = tt::FailurePolicy::fallback;
  tt::StepSpec show;
  show.task = "show";
  show.object = "mug";
  show.agent = "alice";
  show.params["robot_reach"] = {0.1, 0};
  s.sequence[0].fallback = {show, show};
  tandem_test::ForwardingDriver driver(s.scene);
  tb::Sequencer seq(s, driver);
  const tb::RunReport r = seq.run();
  EXPECT_EQ(r.steps[0].status, tb::StepStatus::failed);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.steps[0].attempts, 3);
  EXPECT_EQ(r.steps[0].fallback_used, 0);
  EXPECT_EQ(driver.executes, 0);
}
