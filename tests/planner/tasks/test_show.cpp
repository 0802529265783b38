// show (Pandey et al. 2012, §IV "Show an object", §V Fig. 7): the
// toy horse held up in front of the seated person, checked from her eye by a
// render of our own (not the planner's claim).
#include <tandem/planner/human/alignment.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/world.hpp>
#include <tandem_test/hold_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

constexpr double kDeg = M_PI / 180.0;

class ShowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new tt::Scenario(tandem_test::scenarioFile("show_horse.yaml"));
    world_ = new tt::World(scenario_->scene);
    world_->settle();
    planner_ = new tp::Planner(scenario_->scene);
  }
  static void TearDownTestSuite() {
    delete planner_;
    delete world_;
    delete scenario_;
  }

  static tp::TaskRequest request() {
    tp::TaskRequest r;
    r.task = "show";
    r.object = "toy_horse";
    r.human = "alice";
    r.seed = 7;
    return r;
  }

  static tp::PlanResult plan(const tp::TaskRequest& r) { return planner_->plan(r, *world_); }

  static tt::Scenario* scenario_;
  static tt::World* world_;
  static tp::Planner* planner_;
};

tt::Scenario* ShowTest::scenario_ = nullptr;
tt::World* ShowTest::world_ = nullptr;
tp::Planner* ShowTest::planner_ = nullptr;

TEST_F(ShowTest, TheHeldHorseFacesTheEyeAndTheArmDoesNotHideIt) {
  const tp::PlanResult r = plan(request());
  ASSERT_TRUE(r.ok()) << r.reason;
  const tp::Plan& p = *r.plan;
  EXPECT_EQ(p.task, "show");
  EXPECT_TRUE(p.support.empty()) << "held up, placed on nothing";
  // Ends held: pick, lift, carry; no release, no retreat.
  ASSERT_FALSE(p.actions.empty());
  EXPECT_EQ(p.actions.back().name, "carry");
  for (const auto& a : p.actions) EXPECT_NE(a.name, "release");
  // The object is in the air, above the table.
  EXPECT_GT((p.X_W_place * scenario_->scene.findObject("toy_horse")->com).z(), 0.80);

  const tt::HumanSpec& alice = *scenario_->scene.findHuman("alice");
  const tt::Pose X_W_eye = tt::humanFrames(alice).X_W_eye;
  const tp::AlignmentAngles a = tp::objectAlignment(*scenario_->scene.findObject("toy_horse"), p.X_W_place, X_W_eye);
  EXPECT_LE(a.front_angle, 60.0 * kDeg);
  EXPECT_LE(a.top_angle, 60.0 * kDeg);
  ASSERT_TRUE(p.front_angle && p.top_angle);
  EXPECT_NEAR(*p.front_angle, a.front_angle, 1e-9);
  EXPECT_NEAR(*p.top_angle, a.top_angle, 1e-9);
  const tp::AlignmentAngles w = tp::wristAlignment(p.X_W_place * p.X_object_tool, X_W_eye);
  EXPECT_LE(w.front_angle, 75.0 * kDeg);
  EXPECT_LE(w.top_angle, 75.0 * kDeg);

  // Our own render, with the robot at the hold configuration.
  const tp::VisibilityScore v = tandem_test::heldObjectVisibility(*world_, planner_->chain(), p, "alice");
  EXPECT_GE(v.visible_fraction, 0.9);
  ASSERT_TRUE(p.visibility_score && p.visible_fraction);
  EXPECT_NEAR(*p.visible_fraction, v.visible_fraction, 1e-9);
  EXPECT_NEAR(*p.visibility_score, v.score, 1e-9);
  EXPECT_EQ(p.effort, "none");
  EXPECT_EQ(p.effort_see, "none");
  ASSERT_TRUE(p.grasp_index.has_value());
  EXPECT_NEAR(p.grasp_center_offset,
              (p.X_object_tool.translation() - scenario_->scene.findObject("toy_horse")->com).norm(), 1e-12);
}

TEST_F(ShowTest, TurningVisibilityOffChangesTheGrasp) {
  // Fig. 7(d)-(f): without the visibility constraint the planner keeps the
  // first (most stable) grasp it can hold, and the arm may hide the horse.
  tp::TaskRequest off = request();
  off.show.use_visibility = false;
  const tp::PlanResult without = plan(off);
  const tp::PlanResult with = plan(request());
  ASSERT_TRUE(without.ok()) << without.reason;
  ASSERT_TRUE(with.ok()) << with.reason;
  ASSERT_TRUE(without.plan->grasp_index && with.plan->grasp_index);
  EXPECT_NE(*without.plan->grasp_index, *with.plan->grasp_index);
  // Off, the chosen hold is still scored: less of the horse shows than with it on.
  const tp::VisibilityScore v_off =
      tandem_test::heldObjectVisibility(*world_, planner_->chain(), *without.plan, "alice");
  EXPECT_NEAR(*without.plan->visible_fraction, v_off.visible_fraction, 1e-9);
  EXPECT_LT(v_off.visible_fraction, *with.plan->visible_fraction);
  // No render stage when it is off.
  for (const auto& s : without.stages) EXPECT_NE(s.name, "visibility");
}

TEST_F(ShowTest, TheRankingKeepsTheHighestVisibilityScoreOfTheFeasibleFound) {
  // Best of K: the first K feasible candidates in search order are the same
  // for every K, so the score of the plan for K is the best of the first K.
  std::vector<double> scores;
  for (std::size_t k = 1; k <= 5; ++k) {
    tp::TaskRequest r = request();
    r.show.max_feasible = k;
    const tp::PlanResult res = plan(r);
    ASSERT_TRUE(res.ok()) << res.reason;
    const tp::VisibilityScore v = tandem_test::heldObjectVisibility(*world_, planner_->chain(), *res.plan, "alice");
    EXPECT_NEAR(*res.plan->visibility_score, v.score, 1e-9);
    scores.push_back(v.score);
  }
  for (std::size_t k = 1; k < scores.size(); ++k) EXPECT_GE(scores[k], scores[k - 1]) << "K = " << k + 1;
  EXPECT_GT(scores.back(), scores.front()) << "the first feasible is not the best seen";
}

TEST_F(ShowTest, NoPointWithinTheRobotsReachFailsNamingTheStage) {
  tp::TaskRequest r = request();
  r.show.robot_reach = 0.2;
  const tp::PlanResult res = plan(r);
  EXPECT_FALSE(res.ok());
  EXPECT_NE(res.reason.find("show: every search for a point to hold the toy_horse at the human's 'none' effort finds "
                            "no point the human sees at that effort within the robot's reach"),
            std::string::npos)
      << res.reason;
  ASSERT_FALSE(res.stages.empty());
  EXPECT_EQ(res.stages.front().name, "places_PL");
  EXPECT_EQ(res.stages.front().out, 0u);
}

TEST_F(ShowTest, AScreenBeforeThePersonFailsNamingTheStages) {
  // A screen 2.2 m tall and 4 m wide just past the table's edge: seated, she
  // sees nothing on the robot's side; leaning forward her eye passes it (the
  // map's torso level), but then the screen hides the horse from the eye
  // the render looks through.
  tt::Scene scene = scenario_->scene;
  tt::Pose X = tt::Pose::Identity();
  X.translation() = Eigen::Vector3d(0.90, 0.0, 1.10);
  scene.supports.push_back(tandem_test::boxSupport("screen", Eigen::Vector3d(0.02, 4.0, 2.2), X));
  tt::World walled(scene);
  tp::Planner planner(scene);
  tp::TaskRequest r = request();
  r.show.max_places = 2;
  r.show.max_orientations = 2;
  const tp::PlanResult res = planner.plan(r, walled);
  EXPECT_FALSE(res.ok());
  EXPECT_NE(res.reason.find("show: every search for a point to hold the toy_horse at the human's 'none' effort finds "
                            "no point the human sees at that effort within the robot's reach"),
            std::string::npos)
      << res.reason;
  EXPECT_NE(res.reason.find(
                "every hold of the toy_horse whose grasp can be picked shows the human less than 90% of the object "
                "with the robot drawn"),
            std::string::npos)
      << res.reason;
  const auto vis =
      std::find_if(res.stages.begin(), res.stages.end(), [](const auto& s) { return s.name == "visibility"; });
  ASSERT_NE(vis, res.stages.end());
  EXPECT_GT(vis->in, 0u);
  EXPECT_EQ(vis->out, 0u);
}

TEST_F(ShowTest, TheFlatBaselineGivesTheSamePlan) {
  tp::TaskRequest r = request();
  r.show.grid_step = 0.15;
  r.show.max_places = 1;
  r.show.max_feasible = 2;
  const tp::PlanResult staged = plan(r);
  tp::PlannerOptions flat_options;
  flat_options.search = tp::SearchMode::flat;
  tp::Planner flat_planner(scenario_->scene, flat_options);
  const tp::PlanResult flat = flat_planner.plan(r, *world_);
  ASSERT_TRUE(staged.ok()) << staged.reason;
  ASSERT_TRUE(flat.ok()) << flat.reason;
  EXPECT_EQ(flat.plan->grasp_index, staged.plan->grasp_index);
  EXPECT_TRUE(flat.plan->X_W_place.isApprox(staged.plan->X_W_place, 1e-12));
  EXPECT_TRUE(flat.plan->q_place.isApprox(staged.plan->q_place, 1e-12));
  EXPECT_EQ(flat.plan->effort, staged.plan->effort);
  EXPECT_GT(flat.expensive_checks, staged.expensive_checks);
}

}  // namespace
