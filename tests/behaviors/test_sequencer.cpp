#include <tandem/behaviors/sequencer.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>

#include <gtest/gtest.h>

namespace tb = tandem::behaviors;
namespace tt = tandem::twin;

namespace {

tt::Scenario demo() {
  return tt::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/make_accessible_three.yaml", {});
}

/// Moves alice out of everyone's reach, so no make_accessible can succeed.
void moveHumanAway(tt::Scenario& s) { s.scene.humans[0].pose.translation().x() += 3.0; }

}  // namespace

TEST(Sequencer, RunsTheDemoAndUpdatesTheWorldAfterEachStep) {
  const tt::Scenario s = demo();
  tandem::hw::TwinDriver driver(s.scene);
  tb::Sequencer seq(s, driver);
  std::vector<int> started;
  int done = 0;
  tb::SequencerCallbacks cb;
  cb.on_step_start = [&](int i, const tt::StepSpec&) { started.push_back(i); };
  cb.on_step_done = [&](tb::StepReport&, const tt::World&) { ++done; };
  const tb::RunReport r = seq.run(cb);
  EXPECT_TRUE(r.success);
  EXPECT_TRUE(r.expectations_met);
  EXPECT_EQ(started, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(done, 3);
  ASSERT_EQ(r.steps.size(), 3u);
  for (const auto& step : r.steps) {
    EXPECT_EQ(step.status, tb::StepStatus::succeeded) << step.reason;
    ASSERT_TRUE(step.plan.has_value());
    // The object was observed where it was placed (physics settled it there).
    const tt::Pose& seen = step.world_after.at(step.object);
    EXPECT_LT((seen.translation() - step.plan->X_W_place.translation()).norm(), 0.01) << step.object;
    EXPECT_GT((seen.translation() - r.world_initial.at(step.object).translation()).norm(), 0.1) << step.object;
  }
  // A later step sees the earlier objects where they ended up.
  EXPECT_TRUE(r.steps[2].world_after.at("mug").isApprox(r.steps[0].world_after.at("mug"), 1e-3));
  // The belief world mirrors the driver's simulated world.
  for (const auto& o : s.scene.objects) {
    EXPECT_LT((seq.belief().objectPose(o.name).translation() - driver.simulatedWorld().objectPose(o.name).translation())
                  .norm(),
              1e-9);
  }
}

TEST(Sequencer, AbortPolicySkipsTheRest) {
  tt::Scenario s = demo();
  moveHumanAway(s);
  tandem::hw::TwinDriver driver(s.scene);
  tb::Sequencer seq(s, driver);
  const tb::RunReport r = seq.run();
  EXPECT_FALSE(r.success);
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_EQ(r.steps[0].status, tb::StepStatus::failed);
  EXPECT_NE(r.steps[0].reason.find("out of the human's reach"), std::string::npos) << r.steps[0].reason;
  EXPECT_EQ(r.steps[1].status, tb::StepStatus::skipped);
  EXPECT_EQ(r.steps[2].status, tb::StepStatus::skipped);
  EXPECT_FALSE(r.expectations_met);
}

TEST(Sequencer, SkipPolicyGoesOn) {
  tt::Scenario s = demo();
  moveHumanAway(s);
  for (auto& step : s.sequence) step.on_failure = tt::FailurePolicy::skip;
  tandem::hw::TwinDriver driver(s.scene);
  tb::Sequencer seq(s, driver);
  int planned = 0;
  tb::SequencerCallbacks cb;
  cb.on_step_start = [&](int, const tt::StepSpec&) { ++planned; };
  const tb::RunReport r = seq.run(cb);
  EXPECT_EQ(planned, 3);  // every step was tried
  for (const auto& step : r.steps) {
    EXPECT_EQ(step.status, tb::StepStatus::skipped);
    EXPECT_FALSE(step.reason.empty());
  }
  EXPECT_TRUE(r.success);  // tolerated failures do not fail the run
}

TEST(Sequencer, ABadParameterIsRejectedBeforeAnythingMoves) {
  tt::Scenario s = demo();
  s.sequence[2].params["grid_spacing"] = {0.05, 42};
  tandem::hw::TwinDriver driver(s.scene);
  const auto before = driver.observe().observation.joints;
  try {
    tb::Sequencer seq(s, driver);
    FAIL() << "expected an InputError";
  } catch (const tt::InputError& e) {
    EXPECT_EQ(e.line(), 42);
    EXPECT_EQ(e.key(), "sequence[2].params.grid_spacing");
  }
  EXPECT_EQ(driver.observe().observation.joints, before);
}
