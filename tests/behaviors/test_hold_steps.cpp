// show and give as sequence steps: their parameters, the run on the twin
// (the object ends held up, not placed), and a later step that would need
// the held object failing with a reason.
#include <tandem/behaviors/report.hpp>
#include <tandem/behaviors/sequencer.hpp>
#include <tandem/behaviors/task_config.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem_test/bad_step_param.hpp>
#include <tandem_test/hold_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace tandem::behaviors {
namespace {

TEST(HoldParams, MapOntoTheShowAndGiveRequests) {
  twin::Scenario s = tandem_test::scenarioFile("show_horse.yaml");
  s.sequence[0].params["use_visibility"] = twin::StepParam::boolean(false, 40);
  s.sequence[0].params["max_front_angle"] = {0.5, 41};
  s.sequence[0].params["grid_step"] = {0.08, 42};
  s.sequence[0].params["max_feasible"] = {3.0, 43};
  const planner::TaskRequest r = makeTaskRequest(s, 0);
  EXPECT_EQ(r.task, "show");
  EXPECT_EQ(r.human, "alice");
  EXPECT_FALSE(r.show.use_visibility);
  EXPECT_NEAR(r.show.max_front_angle, 0.5, 1e-12);
  EXPECT_NEAR(r.show.max_top_angle, 60.0 * M_PI / 180.0, 1e-12);  // the paper's default stays
  EXPECT_NEAR(r.show.grid_step, 0.08, 1e-12);
  EXPECT_EQ(r.show.max_feasible, 3u);

  twin::Scenario g = tandem_test::scenarioFile("give_bottle.yaml");
  g.sequence[0].params["use_simultaneous"] = twin::StepParam::boolean(false, 44);
  g.sequence[0].params["hold_distance"] = {0.5, 45};
  const planner::TaskRequest rg = makeTaskRequest(g, 0);
  EXPECT_EQ(rg.task, "give");
  EXPECT_FALSE(rg.give.use_simultaneous);
  EXPECT_NEAR(rg.give.hold.hold_distance, 0.5, 1e-12);
  EXPECT_NEAR(rg.show.hold_distance, planner::ShowParams{}.hold_distance, 1e-12);  // show's own untouched
}

TEST(HoldParams, SwitchesTakeTrueOrFalse) {
  twin::Scenario s = tandem_test::scenarioFile("show_horse.yaml");
  s.sequence[0].params["use_visibility"] = twin::StepParam::boolean(true, 40);
  EXPECT_TRUE(makeTaskRequest(s, 0).show.use_visibility);
  twin::Scenario g = tandem_test::scenarioFile("give_bottle.yaml");
  g.sequence[0].params["use_simultaneous"] = twin::StepParam::boolean(true, 44);
  g.sequence[0].params["use_visibility"] = twin::StepParam::boolean(false, 45);
  const planner::TaskRequest rg = makeTaskRequest(g, 0);
  EXPECT_TRUE(rg.give.use_simultaneous);
  EXPECT_FALSE(rg.give.hold.use_visibility);
}

// The old spellings 0 and 1 name the one to write instead.
TEST(HoldParams, ASwitchWrittenAsANumberNamesTheSpellingToWrite) {
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("show_horse.yaml"), 0, "use_visibility", 0.0,
                                  "expected true or false, got 0 (write use_visibility: false)");
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("give_bottle.yaml"), 0, "use_simultaneous", 1.0,
                                  "expected true or false, got 1 (write use_simultaneous: true)");
}

TEST(HoldParams, ASwitchIsNeitherAFractionNorAWord) {
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("show_horse.yaml"), 0, "use_visibility", 0.5,
                                  "expected true or false, got 0.5");
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("give_bottle.yaml"), 0, "use_simultaneous",
                                  twin::StepParam::word("yes", 0), "expected true or false, got \"yes\"");
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("show_horse.yaml"), 0, "max_places", 2.5,
                                  "expected a whole number");
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("show_horse.yaml"), 0, "max_places",
                                  twin::StepParam::boolean(true, 0), "expected a number, got true");
}

// The whole message for the old spelling in a file: file, line, key, what
// is expected and what to write (tests/data/scenarios/bad_cli/).
TEST(HoldParams, TheOldSwitchSpellingInAFileGivesOneMessage) {
  const std::string path = tandem_test::sourcePath("tests/data/scenarios/bad_cli/show_visibility_number.yaml");
  EXPECT_EQ(
      tandem_test::stepParamError(path),
      path + ":28: sequence[0].params.use_visibility: expected true or false, got 0 (write use_visibility: false)");
}

TEST(HoldParams, OutOfRangeAnglesAreRejected) {
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("show_horse.yaml"), 0, "max_top_angle", 4.0,
                                  "expected a value in [0.000000, 3.141593], got 4.000000");
}

TEST(HoldParams, AnEmptyBoxOfHoldPointsNamesTheKey) {
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("show_horse.yaml"), 0, "max_distance", 0.30,
                                  "expected max_distance (0.300000) above min_distance (0.350000)");
}

TEST(HoldParams, GiveOnlyNameIsUnknownToShow) {
  tandem_test::expectBadStepParam(tandem_test::scenarioFile("show_horse.yaml"), 0, "use_simultaneous",
                                  twin::StepParam::boolean(true, 0),
                                  "unknown parameter for task 'show'; expected one of: ");
}

TEST(HoldRun, TheShownHorseStaysHeldAndALaterStepNeedingItFailsWithAReason) {
  twin::Scenario s = tandem_test::scenarioFile("show_horse.yaml");
  twin::StepSpec again;
  again.task = "make_accessible";
  again.object = "toy_horse";
  again.agent = "alice";
  s.sequence.push_back(again);
  hw::TwinDriver driver(s.scene);
  Sequencer seq(s, driver);
  const RunReport report = seq.run();
  ASSERT_EQ(report.steps.size(), 2u);
  const StepReport& shown = report.steps[0];
  ASSERT_EQ(shown.status, StepStatus::succeeded) << shown.reason;
  ASSERT_TRUE(shown.plan.has_value());
  EXPECT_TRUE(shown.plan->support.empty());
  // Held, where the plan holds it (the twin's own world, physics on).
  const twin::World& sim = driver.simulatedWorld();
  EXPECT_EQ(sim.heldObject(), std::optional<std::string>("toy_horse"));
  EXPECT_LT((sim.objectPose("toy_horse").translation() - shown.plan->X_W_place.translation()).norm(), 0.01);
  ASSERT_TRUE(shown.settle_motion.has_value());
  EXPECT_LT(*shown.settle_motion, 0.01);
  const StepReport& later = report.steps[1];
  EXPECT_EQ(later.status, StepStatus::failed);
  EXPECT_NE(later.reason.find("the gripper holds 'toy_horse' (an earlier show or give step left it held up)"),
            std::string::npos)
      << later.reason;
  EXPECT_EQ(later.plan_status, planner::PlanStatus::precondition);
  EXPECT_FALSE(report.success);
  // The report tells a world that does not allow the task from a search that found nothing.
  const nlohmann::json j = nlohmann::json::parse(reportJson(report));
  EXPECT_EQ(j["steps"][0]["plan"]["status"], "success");
  EXPECT_EQ(j["steps"][1]["plan"], nlohmann::json({{"status", "precondition"}}));
  EXPECT_TRUE(j["steps"][1]["stages"].empty());
}

}  // namespace
}  // namespace tandem::behaviors
