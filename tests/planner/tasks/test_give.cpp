// give (Pandey et al. 2012, §IV "Give an object", §V Fig. 8(d)-(e)):
// the bottle held out to the seated person where she reaches it, with and
// without the simultaneous compatible grasp constraint.
#include <tandem/planner/human/alignment.hpp>
#include <tandem/planner/human/mightability_map.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/world.hpp>
#include <tandem_test/hold_fixtures.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

constexpr double kDeg = M_PI / 180.0;

class GiveTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new tt::Scenario(tandem_test::scenarioFile("give_bottle.yaml"));
    world_ = new tt::World(scenario_->scene);
    world_->settle();
    planner_ = new tp::Planner(scenario_->scene);
    on_ = new tp::PlanResult(planner_->plan(request(true), *world_));
    off_ = new tp::PlanResult(planner_->plan(request(false), *world_));
  }
  static void TearDownTestSuite() {
    delete off_;
    delete on_;
    delete planner_;
    delete world_;
    delete scenario_;
  }

  static tp::TaskRequest request(bool simultaneous) {
    tp::TaskRequest r;
    r.task = "give";
    r.object = "bottle";
    r.human = "alice";
    r.seed = 7;
    r.give.use_simultaneous = simultaneous;
    return r;
  }

  static const tt::ObjectSpec& bottle() { return *scenario_->scene.findObject("bottle"); }

  static tt::Scenario* scenario_;
  static tt::World* world_;
  static tp::Planner* planner_;
  static tp::PlanResult* on_;
  static tp::PlanResult* off_;
};

tt::Scenario* GiveTest::scenario_ = nullptr;
tt::World* GiveTest::world_ = nullptr;
tp::Planner* GiveTest::planner_ = nullptr;
tp::PlanResult* GiveTest::on_ = nullptr;
tp::PlanResult* GiveTest::off_ = nullptr;

TEST_F(GiveTest, SimultaneousOnAndOffChooseDifferentGraspsOffNearerTheCentre) {
  ASSERT_TRUE(on_->ok()) << on_->reason;
  ASSERT_TRUE(off_->ok()) << off_->reason;
  ASSERT_TRUE(on_->plan->grasp_index && off_->plan->grasp_index);
  EXPECT_NE(*on_->plan->grasp_index, *off_->plan->grasp_index);
  // Fig. 8(d): off, the most stable grasp, at the centre; (e): on, away from it.
  EXPECT_LT(off_->plan->grasp_center_offset, on_->plan->grasp_center_offset);
  // (The bottle's gripper grasps kept in its knowledge lie within 4 cm of
  // its centre of mass; the compatible one chosen is 2.6 cm off it.)
  EXPECT_LT(off_->plan->grasp_center_offset, 0.005);
  EXPECT_GT(on_->plan->grasp_center_offset, 0.02);
  const auto has = [](const tp::PlanResult& r, const std::string& name) {
    for (const auto& s : r.stages) {
      if (s.name == name) return true;
    }
    return false;
  };
  EXPECT_TRUE(has(*on_, "simultaneous_grasp"));
  EXPECT_FALSE(has(*off_, "simultaneous_grasp"));
}

TEST_F(GiveTest, TheChosenGraspLeavesRoomForAHandGraspFromThePersonsSide) {
  ASSERT_TRUE(on_->ok()) << on_->reason;
  const tp::ObjectKnowledge& k = planner_->knowledge(bottle());
  const tp::Plan& p = *on_->plan;
  const Eigen::Vector3d com = p.X_W_place * bottle().com;
  const tt::HumanFrames f = tt::humanFrames(*scenario_->scene.findHuman("alice"));
  const Eigen::Vector3d shoulder =
      (f.shoulders[0] - com).norm() < (f.shoulders[1] - com).norm() ? f.shoulders[0] : f.shoulders[1];
  std::size_t compatible = 0;
  double clearance = 0.0;
  for (const tp::SimultaneousPair& pair : k.simultaneous) {
    if (pair.gripper != *p.grasp_index) continue;
    // The hand's boxes clear the gripper's (recomputed, not the pair's claim).
    const double opening = std::min(k.grasps[pair.gripper].width + 0.005, 0.08);  // the scene's max_width
    const auto g = tp::gripperBoxes(tp::GripperGeometry{}, k.grasps[pair.gripper].X_object_tool, opening);
    const auto h = tp::handBoxes(tp::HumanHandGeometry{}, k.hand_grasps[pair.hand], 0.004);
    double gap = 1e9;
    for (const auto& a : g) {
      for (const auto& b : h) gap = std::min(gap, tp::boxSeparation(a, b));
    }
    const Eigen::Vector3d approach = p.X_W_place.linear() * k.hand_grasps[pair.hand].X_object_hand.linear().col(2);
    if (gap >= 0.01 && approach.dot(com - shoulder) >= 0.0) {
      ++compatible;
      clearance = std::max(clearance, gap);
    }
  }
  EXPECT_GT(compatible, 0u);
  EXPECT_GE(clearance, 0.01);
}

TEST_F(GiveTest, TheHoldPointIsWithinThePersonsReachAndFacesHer) {
  ASSERT_TRUE(on_->ok()) << on_->reason;
  const tp::Plan& p = *on_->plan;
  const Eigen::Vector3d com = p.X_W_place * bottle().com;
  const tt::HumanFrames f = tt::humanFrames(*scenario_->scene.findHuman("alice"));
  const double shoulder = std::min((f.shoulders[0] - com).norm(), (f.shoulders[1] - com).norm());
  EXPECT_LE(shoulder, f.arm_length);
  EXPECT_NEAR(p.reach_distance, shoulder, 1e-9);
  tp::MightabilityOptions o;
  o.ignore = {tt::objectBody("bottle")};
  const tp::MightabilityMap map = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
  const auto reach = map.leastAt(tp::Ability::reach, com);
  ASSERT_TRUE(reach.has_value());
  EXPECT_EQ(p.effort_reach, tp::effortName(tp::Ability::reach, *reach));
  EXPECT_EQ(p.effort, "arm");
  EXPECT_TRUE(p.support.empty());
  EXPECT_EQ(p.actions.back().name, "carry");
  const tp::AlignmentAngles a = tp::objectAlignment(bottle(), p.X_W_place, f.X_W_eye);
  EXPECT_LE(a.front_angle, 60.0 * kDeg);
  EXPECT_LE(a.top_angle, 60.0 * kDeg);
  const tp::VisibilityScore v = tandem_test::heldObjectVisibility(*world_, planner_->chain(), p, "alice");
  EXPECT_GE(v.visible_fraction, 0.9);
}

TEST_F(GiveTest, NoGraspWithRoomForTheHandFromHerSideFailsNamingTheStage) {
  tp::TaskRequest r = request(true);
  r.give.max_hand_approach_angle = 0.0;  // the hand would have to come exactly along the line from her shoulder
  r.give.hold.max_places = 1;
  r.give.hold.max_orientations = 2;
  const tp::PlanResult res = planner_->plan(r, *world_);
  EXPECT_FALSE(res.ok());
  EXPECT_NE(res.reason.find("leaves no human hand grasp from the person's side (within 0°)"), std::string::npos)
      << res.reason;
}

}  // namespace
