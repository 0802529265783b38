// place as a sequence step: its parameters (region, relax_upright), the run
// on the twin, and what report.json says about it.
#include <tandem/behaviors/report.hpp>
#include <tandem/behaviors/sequencer.hpp>
#include <tandem/behaviors/task_config.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem_test/bad_step_param.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace tandem::behaviors {
namespace {

twin::Scenario placeScenario() {
  return twin::loadScenario(tandem_test::sourcePath("scenarios/place_on_box.yaml"), twin::AssetResolver{});
}

TEST(PlaceParams, MapOntoThePlaceRequest) {
  twin::Scenario s = placeScenario();
  s.sequence[0].params["relax_upright"] = twin::StepParam::boolean(true, 20);
  s.sequence[0].params["min_clearance"] = {0.04, 21};
  const planner::TaskRequest r = makeTaskRequest(s, 0);
  EXPECT_EQ(r.task, "place");
  EXPECT_EQ(r.support, "box");
  EXPECT_TRUE(r.place.relax_upright);
  EXPECT_NEAR(r.place.min_clearance, 0.04, 1e-12);
  EXPECT_TRUE(std::isinf(r.place.region_min_x));  // no region: the whole top
  const planner::TaskRequest r1 = makeTaskRequest(s, 1);
  EXPECT_EQ(r1.support, "table");
  EXPECT_FALSE(r1.place.relax_upright);
  EXPECT_NEAR(r1.place.region_min_x, 0.40, 1e-12);
  EXPECT_NEAR(r1.place.region_max_x, 0.65, 1e-12);
  EXPECT_NEAR(r1.place.region_min_y, -0.45, 1e-12);
  EXPECT_NEAR(r1.place.region_max_y, -0.20, 1e-12);
}

TEST(PlaceParams, RelaxUprightIsTrueOrFalse) {
  tandem_test::expectBadStepParam(placeScenario(), 1, "relax_upright", 1.0,
                                  "expected true or false, got 1 (write relax_upright: true)");
  tandem_test::expectBadStepParam(placeScenario(), 1, "relax_upright", 0.5, "expected true or false, got 0.5");
}

TEST(PlaceParams, EmptyRegionNamesTheMaxKey) {
  tandem_test::expectBadStepParam(placeScenario(), 1, "region_max_y", -0.50,
                                  "expected a value above region_min_y (-0.450000), got -0.500000");
}

TEST(PlaceParams, MakeAccessibleOnlyNameIsUnknownToPlace) {
  tandem_test::expectBadStepParam(placeScenario(), 1, "max_triplets", 5,
                                  "unknown parameter for task 'place'; expected one of: approach_distance");
}

// The run on the twin: both objects end on the named supports, and a step
// that could only place the box tilted reports "upright" as relaxed.
TEST(PlaceRun, RelaxedUprightIsInTheReport) {
  twin::Scenario s = placeScenario();
  for (auto& o : s.scene.objects) {
    if (o.name != "small_box") continue;
    o.top = Eigen::Vector3d(1, 1, 1).normalized();  // no face of the box turns it up
    o.front = Eigen::Vector3d(1, -1, 0).normalized();
  }
  s.sequence[1].params["relax_upright"] = twin::StepParam::boolean(true, 0);
  hw::TwinDriver driver(s.scene);
  Sequencer seq(s, driver);
  const RunReport report = seq.run();
  ASSERT_EQ(report.steps.size(), 2u);
  for (const StepReport& step : report.steps) ASSERT_EQ(step.status, StepStatus::succeeded) << step.reason;
  EXPECT_TRUE(report.steps[0].plan->relaxed.empty());
  EXPECT_EQ(report.steps[1].plan->relaxed, std::vector<std::string>{"upright"});
  const nlohmann::json j = nlohmann::json::parse(reportJson(report));
  EXPECT_EQ(j["steps"][0]["plan"]["support"], "support/box");
  EXPECT_TRUE(j["steps"][0]["plan"]["relaxed"].empty());
  EXPECT_EQ(j["steps"][1]["plan"]["relaxed"].get<std::vector<std::string>>(), std::vector<std::string>{"upright"});
  EXPECT_EQ(j["steps"][1]["stages"].size(), 9u);
  EXPECT_EQ(j["steps"][1]["stages"][1]["name"], "upright");
}

}  // namespace
}  // namespace tandem::behaviors
