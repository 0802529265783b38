// hide as a sequence step: its parameters map onto the hide request, the
// effort level as a whole number (0 none … 4 displacement), and
// scenarios/hide_two.yaml run on the twin, the world checked after it as the
// scenario's expectations do.
#include <tandem/behaviors/sequencer.hpp>
#include <tandem/behaviors/task_config.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem_test/bad_step_param.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace tandem::behaviors {
namespace {

// place_on_box.yaml's first step turned into a hide step (only the step's
// fields matter to makeTaskRequest).
twin::Scenario hideStep(const std::string& name, double value) {
  twin::Scenario s = twin::loadScenario(tandem_test::sourcePath("scenarios/place_on_box.yaml"), twin::AssetResolver{});
  s.sequence[0].task = "hide";
  s.sequence[0].agent = "alice";
  s.sequence[0].support.clear();
  s.sequence[0].params.clear();
  s.sequence[0].params[name] = {value, 12};
  return s;
}

TEST(HideParams, MapOntoTheHideRequest) {
  twin::Scenario s = hideStep("effort", 2.0);
  s.sequence[0].params["max_visible_fraction"] = {0.02, 13};
  s.sequence[0].params["min_clearance"] = {0.05, 14};
  const planner::TaskRequest r = makeTaskRequest(s, 0);
  EXPECT_EQ(r.task, "hide");
  EXPECT_EQ(r.human, "alice");
  EXPECT_EQ(r.hide.effort, planner::EffortLevel::torso);
  EXPECT_NEAR(r.hide.max_visible_fraction, 0.02, 1e-12);
  EXPECT_NEAR(r.hide.min_clearance, 0.05, 1e-12);
  EXPECT_NEAR(r.hide.grid_step, 0.04, 1e-12);  // the default
  EXPECT_EQ(makeTaskRequest(hideStep("effort", 0.0), 0).hide.effort, planner::EffortLevel::none);
  EXPECT_EQ(makeTaskRequest(hideStep("effort", 4.0), 0).hide.effort, planner::EffortLevel::displacement);
}

TEST(HideParams, TheDefaultEffortIsTheLeast) {
  const planner::TaskRequest r = makeTaskRequest(hideStep("grid_step", 0.05), 0);
  EXPECT_EQ(r.hide.effort, planner::EffortLevel::none);
  EXPECT_NEAR(r.hide.max_visible_fraction, 0.05, 1e-12);  // the hide band's maximum
}

TEST(HideParams, AFractionalEffortIsRejected) {
  tandem_test::expectBadStepParam(hideStep("effort", 1.5), 0, "effort", 1.5, "expected a whole number");
}
TEST(HideParams, AnEffortBeyondDisplacementIsRejected) {
  tandem_test::expectBadStepParam(hideStep("effort", 5.0), 0, "effort", 5.0,
                                  "expected a value in [0.000000, 4.000000]");
}
TEST(HideParams, AnUnknownParameterListsTheHideOnes) {
  tandem_test::expectBadStepParam(hideStep("region_min_x", 0.1), 0, "region_min_x", 0.1,
                                  "unknown parameter for task 'hide'; expected one of: approach_distance");
}

twin::Scenario hideTwo() {
  return twin::loadScenario(tandem_test::sourcePath("scenarios/hide_two.yaml"),
                            twin::AssetResolver({tandem_test::sourcePath("scenarios")}));
}

// Both objects end on the table hidden from alice's eye in a fresh render of
// the world after the run (robot drawn): the flat box upright, the book,
// which stood, laid down with "upright" relaxed.
TEST(HideRun, BothObjectsEndHiddenTheBookLaidDown) {
  const twin::Scenario s = hideTwo();
  hw::TwinDriver driver(s.scene);
  Sequencer seq(s, driver);
  const RunReport report = seq.run();
  ASSERT_EQ(report.steps.size(), 2u);
  for (const StepReport& step : report.steps) ASSERT_EQ(step.status, StepStatus::succeeded) << step.reason;
  EXPECT_TRUE(report.steps[0].plan->relaxed.empty());
  EXPECT_EQ(report.steps[1].plan->relaxed, std::vector<std::string>{"upright"});
  const twin::World& world = driver.simulatedWorld();
  twin::HumanSpec alice = *s.scene.findHuman("alice");
  alice.pose = world.humanPose("alice");
  planner::VisibilityScorer scorer(world.drawList());
  for (const char* name : {"small_box", "book"}) {
    const auto top = world.restingOn(name);
    ASSERT_TRUE(top.has_value()) << name;
    EXPECT_EQ(top->body, "support/table") << name;
    const twin::Pose X = world.objectPose(name);
    const double fraction =
        scorer.score(planner::visibilityTarget(s.scene, name), X, planner::eyeCamera(alice)).visible_fraction;
    EXPECT_LE(fraction, 0.05) << name;
    EXPECT_LT(
        (X.translation() - report.steps[name == std::string("book") ? 1 : 0].plan->X_W_place.translation()).norm(),
        0.01)
        << name << " settled away from its placement";
  }
  const double small_box_tilt =
      std::acos((world.objectPose("small_box").linear() * s.scene.findObject("small_box")->top).z());
  const double book_tilt = std::acos((world.objectPose("book").linear() * s.scene.findObject("book")->top).z());
  EXPECT_LT(small_box_tilt, 10.0 * M_PI / 180.0);
  EXPECT_GT(book_tilt, 60.0 * M_PI / 180.0);
}

}  // namespace
}  // namespace tandem::behaviors
