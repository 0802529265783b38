// The constraint hierarchy and the flat baseline (they must
// give equivalent answers) on real tasks: the same plan — same grasp, same
// placement pose — from PlannerOptions::search = hierarchy and = flat, for
// place and make_accessible, on candidate sets shrunk (coarser grid and yaw
// steps, fewer grasps) so the flat search's full product stays small.
#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

struct Case {
  const char* scenario;  // under scenarios/
  std::size_t step;
  double grid_step{0.10};  // m, for both searches
};

/// Plans step `c` with both searches in the scenario's initial world, with
/// the candidate sets shrunk equally for both.
std::pair<tp::PlanResult, tp::PlanResult> planBoth(const Case& c) {
  const tt::Scenario s = tt::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/" + c.scenario, {});
  tt::World world(s.scene);
  world.settle();
  tp::TaskRequest request = tandem::behaviors::makeTaskRequest(s, c.step);
  request.make_accessible.grid_step = c.grid_step;
  request.make_accessible.yaw_step = M_PI;
  request.make_accessible.motion.max_grasps = 4;
  request.place.grid_step = c.grid_step;
  request.place.yaw_step = M_PI;
  request.place.motion.max_grasps = 4;
  tp::PlannerOptions flat_options;
  flat_options.search = tp::SearchMode::flat;
  tp::Planner hierarchy(s.scene);
  tp::Planner flat(s.scene, flat_options);
  return {hierarchy.plan(request, world), flat.plan(request, world)};
}

void expectSamePlan(const tp::PlanResult& h, const tp::PlanResult& f) {
  ASSERT_TRUE(h.ok()) << h.reason;
  ASSERT_TRUE(f.ok()) << f.reason;
  ASSERT_TRUE(h.plan->grasp_index.has_value() && f.plan->grasp_index.has_value());
  EXPECT_EQ(*h.plan->grasp_index, *f.plan->grasp_index);
  EXPECT_TRUE(h.plan->X_W_place.isApprox(f.plan->X_W_place, 1e-9)) << h.plan->X_W_place.matrix() << "\nvs\n"
                                                                   << f.plan->X_W_place.matrix();
  EXPECT_EQ(h.plan->support, f.plan->support);
  EXPECT_EQ(h.plan->effort, f.plan->effort);
  EXPECT_EQ(h.plan->q_place, f.plan->q_place);
  // The flat search checks the whole product: never fewer expensive checks.
  EXPECT_GT(h.expensive_checks, 0u);
  EXPECT_GT(f.expensive_checks, h.expensive_checks);
}

}  // namespace

TEST(HierarchyVsFlat, PlaceTheMugOnTheBox) {
  const auto [h, f] = planBoth({"place_on_box.yaml", 0});
  expectSamePlan(h, f);
  EXPECT_EQ(h.plan->support, "support/box");
}

TEST(HierarchyVsFlat, PlaceTheSmallBoxInARegion) {
  // The region is 25 × 25 cm: a finer grid than the other cases' so it holds a place.
  const auto [h, f] = planBoth({"place_on_box.yaml", 1, 0.05});
  expectSamePlan(h, f);
}

TEST(HierarchyVsFlat, MakeTheMugAccessible) {
  const auto [h, f] = planBoth({"make_accessible_three.yaml", 0});
  expectSamePlan(h, f);
  EXPECT_EQ(h.plan->effort_reach, f.plan->effort_reach);
  EXPECT_EQ(h.plan->effort_see, f.plan->effort_see);
}

TEST(HierarchyVsFlat, MakeTheSmallBoxAccessible) {
  const auto [h, f] = planBoth({"make_accessible_three.yaml", 2});
  expectSamePlan(h, f);
}
