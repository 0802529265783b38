// make_accessible on the scenes of Pandey et al. 2012, Fig. 9(a)-(d): the
// least-effort place is a box's top, not the table; a tipped-over toy horse
// is set down standing upright.
#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

tt::Scenario load(const char* name) {
  return tt::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/" + name, {});
}

tp::PlanResult planFirstStep(const tt::Scenario& s) {
  tt::World world(s.scene);
  world.settle();
  tp::Planner planner(s.scene);
  return planner.plan(tandem::behaviors::makeTaskRequest(s, 0), world);
}

}  // namespace

TEST(MakeAccessibleFig9, TheBoxTopNeedsLessEffortThanTheTable) {
  tt::Scenario s = load("make_accessible_box_top.yaml");
  const tp::PlanResult with_box = planFirstStep(s);
  ASSERT_TRUE(with_box.ok()) << with_box.reason;
  EXPECT_EQ(with_box.plan->support, "support/box");
  EXPECT_EQ(with_box.plan->effort, "arm");
  EXPECT_EQ(with_box.plan->effort_reach, "arm");
  // Without the box, the same person reaches the table only leaning forward.
  auto& supports = s.scene.supports;
  supports.erase(std::remove_if(supports.begin(), supports.end(), [](const auto& x) { return x.name == "box"; }),
                 supports.end());
  const tp::PlanResult table_only = planFirstStep(s);
  ASSERT_TRUE(table_only.ok()) << table_only.reason;
  EXPECT_EQ(table_only.plan->support, "support/table");
  EXPECT_EQ(table_only.plan->effort, "torso");
  EXPECT_GT(table_only.plan->reach_distance, with_box.plan->reach_distance);
}

TEST(MakeAccessibleFig9, TheTippedHorseIsSetDownUpright) {
  const tt::Scenario s = load("make_accessible_horse_upright.yaml");
  const tt::ObjectSpec& horse = *s.scene.findObject("toy_horse");
  tt::World world(s.scene);
  world.settle();
  // It starts far from upright...
  const Eigen::Vector3d top_start = world.objectPose("toy_horse").linear() * horse.top;
  EXPECT_LT(top_start.z(), std::cos(60.0 * M_PI / 180.0));
  tp::Planner planner(s.scene);
  const tp::PlanResult r = planner.plan(tandem::behaviors::makeTaskRequest(s, 0), world);
  ASSERT_TRUE(r.ok()) << r.reason;
  // ...and is placed with its top within make_accessible's 10° of up.
  const Eigen::Vector3d top_placed = r.plan->X_W_place.linear() * horse.top;
  EXPECT_GT(top_placed.z(), std::cos(10.0 * M_PI / 180.0));
  EXPECT_LE(r.plan->upright_error, 10.0 * M_PI / 180.0);
  // One grasp serves both: it holds the horse where it lies and where it stands.
  ASSERT_TRUE(r.plan->grasp_index.has_value());
  EXPECT_EQ(planner.knowledge(horse).grasps[*r.plan->grasp_index].X_object_tool.matrix(),
            r.plan->X_object_tool.matrix());
}

TEST(MakeAccessibleParams, MaxSettleMotionIsAStepParamInRange) {
  tt::Scenario s = load("make_accessible_three.yaml");
  EXPECT_NEAR(tandem::behaviors::makeTaskRequest(s, 0).make_accessible.max_settle_motion, 0.01, 1e-12);  // default
  s.sequence[0].params["max_settle_motion"] = {0.02, 41};
  EXPECT_NEAR(tandem::behaviors::makeTaskRequest(s, 0).make_accessible.max_settle_motion, 0.02, 1e-12);
  s.sequence[0].params["max_settle_motion"] = {0.9, 41};
  try {
    (void)tandem::behaviors::makeTaskRequest(s, 0);
    FAIL() << "expected an InputError";
  } catch (const tt::InputError& e) {
    EXPECT_EQ(e.key(), "sequence[0].params.max_settle_motion");
    EXPECT_EQ(e.line(), 41);
    EXPECT_NE(std::string(e.what()).find("expected a value in [0.000000, 0.500000], got 0.900000"), std::string::npos)
        << e.what();
  }
}
