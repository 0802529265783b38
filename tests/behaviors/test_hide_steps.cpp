// hide as a sequence step: its parameters map onto the hide request, the
// effort level by its see-effort name (none … displacement), and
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
twin::Scenario hideStep(const std::string& name, const twin::StepParam& value) {
  twin::Scenario s = twin::loadScenario(tandem_test::sourcePath("scenarios/place_on_box.yaml"), twin::AssetResolver{});
  s.sequence[0].task = "hide";
  s.sequence[0].agent = "alice";
  s.sequence[0].support.clear();
  s.sequence[0].params.clear();
  s.sequence[0].params[name] = value;
  return s;
}

twin::StepParam effort(const std::string& level) { return twin::StepParam::word(level, 12); }

TEST(HideParams, MapOntoTheHideRequest) {
  twin::Scenario s = hideStep("effort", effort("torso"));
  s.sequence[0].params["max_visible_fraction"] = {0.02, 13};
  s.sequence[0].params["min_clearance"] = {0.05, 14};
  const planner::TaskRequest r = makeTaskRequest(s, 0);
  EXPECT_EQ(r.task, "hide");
  EXPECT_EQ(r.human, "alice");
  EXPECT_EQ(r.hide.effort, planner::EffortLevel::torso);
  EXPECT_NEAR(r.hide.max_visible_fraction, 0.02, 1e-12);
  EXPECT_NEAR(r.hide.min_clearance, 0.05, 1e-12);
  EXPECT_NEAR(r.hide.grid_step, 0.04, 1e-12);  // the default
}

TEST(HideParams, EffortTakesEveryLevelToSeeByName) {
  const auto levelOf = [](const std::string& name) {
    return makeTaskRequest(hideStep("effort", effort(name)), 0).hide.effort;
  };
  EXPECT_EQ(levelOf("none"), planner::EffortLevel::none);
  EXPECT_EQ(levelOf("head"), planner::EffortLevel::arm_or_head);
  EXPECT_EQ(levelOf("torso"), planner::EffortLevel::torso);
  EXPECT_EQ(levelOf("whole_body"), planner::EffortLevel::whole_body);
  EXPECT_EQ(levelOf("displacement"), planner::EffortLevel::displacement);
}

TEST(HideParams, TheDefaultEffortIsTheLeast) {
  const planner::TaskRequest r = makeTaskRequest(hideStep("grid_step", {0.05, 12}), 0);
  EXPECT_EQ(r.hide.effort, planner::EffortLevel::none);
  EXPECT_NEAR(r.hide.max_visible_fraction, 0.05, 1e-12);  // the hide band's maximum
}

constexpr const char* kEffortExpected =
    "expected an effort to see: none, head, torso, whole_body or displacement, got ";

// The old spelling, a level's number, names the one to write instead.
TEST(HideParams, AnEffortNumberNamesTheLevelToWrite) {
  tandem_test::expectBadStepParam(hideStep("grid_step", {0.05, 12}), 0, "effort", 2.0,
                                  std::string(kEffortExpected) + "2 (write effort: torso)");
  tandem_test::expectBadStepParam(hideStep("grid_step", {0.05, 12}), 0, "effort", 0.0,
                                  std::string(kEffortExpected) + "0 (write effort: none)");
  tandem_test::expectBadStepParam(hideStep("grid_step", {0.05, 12}), 0, "effort", 4.0,
                                  std::string(kEffortExpected) + "4 (write effort: displacement)");
}
TEST(HideParams, ANumberThatIsNoLevelIsRejectedWithoutAHint) {
  for (const double v : {1.5, 5.0, -1.0}) {
    const twin::StepParam p = twin::StepParam::number(v, 12);
    try {
      (void)makeTaskRequest(hideStep("effort", p), 0);
      FAIL() << "expected an InputError for effort " << v;
    } catch (const twin::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(kEffortExpected), std::string::npos) << what;
      EXPECT_EQ(what.find("(write"), std::string::npos) << what;
    }
  }
}
TEST(HideParams, AReachLevelOrAFlagIsNoEffortToSee) {
  tandem_test::expectBadStepParam(hideStep("grid_step", {0.05, 12}), 0, "effort", twin::StepParam::word("arm", 0),
                                  std::string(kEffortExpected) + "\"arm\"");
  tandem_test::expectBadStepParam(hideStep("grid_step", {0.05, 12}), 0, "effort", twin::StepParam::boolean(true, 0),
                                  std::string(kEffortExpected) + "true");
}
TEST(HideParams, AWordForANumberIsRejected) {
  tandem_test::expectBadStepParam(hideStep("grid_step", {0.05, 12}), 0, "min_clearance",
                                  twin::StepParam::word("torso", 0), "expected a number, got \"torso\"");
}
TEST(HideParams, AnUnknownParameterListsTheHideOnes) {
  tandem_test::expectBadStepParam(hideStep("region_min_x", {0.1, 12}), 0, "region_min_x", 0.1,
                                  "unknown parameter for task 'hide'; expected one of: approach_distance");
}

// The whole message for the old spelling in a file: file, line, key, the expected
// names and the one to write (tests/data/scenarios/bad_cli/hide_effort_number.yaml).
TEST(HideParams, TheOldEffortSpellingInAFileGivesOneMessage) {
  const std::string path = tandem_test::sourcePath("tests/data/scenarios/bad_cli/hide_effort_number.yaml");
  EXPECT_EQ(tandem_test::stepParamError(path),
            path + ":28: sequence[0].params.effort: " + kEffortExpected + "2 (write effort: torso)");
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
