// `tandem pregrasp scenarios/kettle_sweep.yaml --object kettle --sweep 24`
// counts an initial orientation as a pre-grasp rotation success only when the
// pregrasp_rotate task plans it (the sweep calls the task's planner): the
// handle grasped where the kettle stands, or after a turning grasp turned the
// kettle to where the handle is reachable (Chang & Pollard §III-B-1). Here the
// task planner itself must find the whole motion at such orientations, say
// when it needed a turning grasp, and name the stage when nothing works.
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace tandem::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// The sweep's orientation `heading` (rad): the kettle turned about the
/// vertical through its centre of mass, as the CLI's sweep turns it; at
/// `x` (m, world) instead of the scenario's placement when given.
twin::Scenario turnedKettle(double heading, std::optional<double> x = std::nullopt) {
  twin::Scenario s = twin::loadScenario(tandem_test::sourcePath("scenarios/kettle_sweep.yaml"), twin::AssetResolver{});
  twin::ObjectSpec* kettle = nullptr;
  for (auto& o : s.scene.objects) {
    if (o.name == "kettle") kettle = &o;
  }
  EXPECT_NE(kettle, nullptr);
  if (x) kettle->pose.translation().x() = *x;
  const Eigen::Vector3d com_W = kettle->pose * kettle->com;
  kettle->pose = Eigen::Translation3d(com_W) * Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
                 Eigen::Translation3d(-com_W) * kettle->pose;
  return s;
}

/// The plan the sweep makes: the scenario's seed, the default parameters.
PlanResult planRotation(const twin::Scenario& s) {
  const twin::World belief(s.scene);
  Planner planner(s.scene);
  TaskRequest request;
  request.task = "pregrasp_rotate";
  request.object = "kettle";
  request.seed = s.seed;
  return planner.plan(request, belief);
}

/// The actions of a plan, by name, in order.
std::vector<std::string> actionNames(const Plan& plan) {
  std::vector<std::string> names;
  for (const auto& a : plan.actions) names.push_back(a.name);
  return names;
}

struct SweepCase {
  double heading_deg;
  bool turning;  ///< the sweep reports a turning grasp there
};

class SweepOrientation : public ::testing::TestWithParam<SweepCase> {};

TEST_P(SweepOrientation, PregraspRotatePlansWhereTheSweepCountsARotation) {
  const SweepCase c = GetParam();
  const PlanResult result = planRotation(turnedKettle(c.heading_deg * kDeg));
  ASSERT_EQ(result.status, PlanStatus::success) << "heading " << c.heading_deg << " deg: " << result.reason;
  ASSERT_TRUE(result.plan.has_value());
  const Plan& plan = *result.plan;
  // The chosen angle is one the arm can lift at (the sweep's criterion),
  // within a full turn.
  EXPECT_LE(std::abs(plan.object_angle), M_PI + 1e-9);
  ASSERT_TRUE(plan.payload_margin_kg.has_value());
  EXPECT_GE(*plan.payload_margin_kg, 0.0) << "heading " << c.heading_deg << " deg";
  const std::vector<std::string> names = actionNames(plan);
  const auto count = [&](const std::string& n) { return std::count(names.begin(), names.end(), n); };
  EXPECT_EQ(count("pivot"), 1);
  EXPECT_EQ(count("lift_off"), 1);
  if (!c.turning) {
    EXPECT_TRUE(plan.turning_grasps.empty());
    EXPECT_EQ(plan.turned_angle, 0.0);
    EXPECT_EQ(count("turn"), 0);
    return;
  }
  // One turn per turning grasp, each taken, turned, released and left
  // before the handle is approached; the turn is part of the object angle,
  // and the handle pivot after it is the refinement's few degrees.
  ASSERT_FALSE(plan.turning_grasps.empty()) << "heading " << c.heading_deg << " deg";
  EXPECT_EQ(static_cast<std::size_t>(count("turn")), plan.turning_grasps.size());
  EXPECT_EQ(static_cast<std::size_t>(count("turn_release")), plan.turning_grasps.size());
  EXPECT_GT(std::abs(plan.turned_angle), 30.0 * kDeg);
  EXPECT_LT(std::abs(std::remainder(plan.object_angle - plan.turned_angle, 2 * M_PI)), 20.0 * kDeg);
  const auto last_turn = std::find(names.rbegin(), names.rend(), "turn_retreat");
  const auto approach = std::find(names.begin(), names.end(), "approach");
  ASSERT_NE(approach, names.end());
  EXPECT_LT(std::distance(names.begin(), last_turn.base()), std::distance(names.begin(), approach) + 1);
  // Every turning trajectory is a pivot on the support.
  for (const auto& a : plan.actions) {
    if (a.name == "turn") { EXPECT_TRUE(std::get<twin::JointTrajectory>(a.command).held_object_on_support); }
  }
}

// Headings (deg) `tandem pregrasp ... --sweep 24` counts as rotation
// successes (tests/cli/check_pregrasp.cmake, scenarios/kettle_sweep.yaml),
// with and without a turning grasp, as its per-orientation JSON reports.
INSTANTIATE_TEST_SUITE_P(KettleSweep, SweepOrientation,
                         ::testing::Values(SweepCase{0.0, false}, SweepCase{90.0, false}, SweepCase{300.0, false},
                                           SweepCase{135.0, true}, SweepCase{180.0, true}),
                         [](const ::testing::TestParamInfo<SweepCase>& info) {
                           return "heading" + std::to_string(static_cast<int>(info.param.heading_deg)) +
                                  (info.param.turning ? "_turning" : "_handle");
                         });

// The old placement (x 0.95 m, the handle 0.98 m from the arm's base) with
// the handle facing away: no handle grasp can start the pivot, and no
// turning grasp can be reached either; the reason names both stages.
TEST(SweepHandleAway, NoTurningGraspReachableNamesThatStage) {
  const PlanResult result = planRotation(turnedKettle(M_PI, 0.95));
  EXPECT_NE(result.status, PlanStatus::success);
  EXPECT_EQ(result.reason.rfind("unreachable handle: ", 0), 0u) << result.reason;
  EXPECT_NE(result.reason.find("turning grasp: no turning grasp reachable"), std::string::npos) << result.reason;
  bool reported = false;
  for (const auto& s : result.stages) {
    if (s.name == "turning_reach") {
      reported = true;
      EXPECT_GT(s.in, 0u);
      EXPECT_EQ(s.out, 0u);
    }
  }
  EXPECT_TRUE(reported) << "no turning_reach stage in the report";
}

}  // namespace
}  // namespace tandem::planner
