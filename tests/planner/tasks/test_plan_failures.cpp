// How a plan fails. Its status: infeasible only when a search ran and found
// nothing, precondition when the world does not allow the task now,
// unavailable when a resource is missing. Its sentence: the constraint
// hierarchy names each distinct cause once, levels that fail the same way
// sharing one clause led by their levels, levels that fail differently
// keeping their own (hierarchy_report.hpp, joinFailure).
#include <tandem/planner/search/constraint_hierarchy.hpp>
#include <tandem/planner/search/flat_search.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace tp = tandem::planner;
namespace td = tandem::planner::detail;

namespace {

// One stage that received `in` candidates and rejected them all for `why`.
tp::StageReport emptied(const std::string& name, std::size_t in,
                        const std::vector<std::pair<std::string, std::size_t>>& why) {
  tp::StageReport s(name);
  s.in = in;
  for (const auto& [reason, n] : why) {
    if (n > 0) s.reject(reason, n);
  }
  return s;
}

// The grasp stage of make_accessible at one level: `no_ik` of 3300 grasps without IK, the rest colliding.
std::vector<tp::StageReport> graspLevel(std::size_t no_ik) {
  tp::StageReport places("places_PL");
  places.in = 1;
  places.out = 3300;
  return {places, emptied("grasp_ik", 3300, {{"has no IK at the grasp", no_ik}, {"collides", 3300 - no_ik}})};
}

const std::vector<td::StageWording> kGraspWording = {{"place", ""}, {"grasp of the toy where it stands", ""}};

}  // namespace

TEST(HierarchyFailureText, ALevelClauseNamesTheEmptiedStageAndItsTopReasons) {
  const td::LevelFailure f = td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "arm");
  EXPECT_EQ(f.level, "arm");
  EXPECT_EQ(f.clause,
            "every grasp of the toy where it stands collides (1860 of 3300) or has no IK at the grasp (1440 of 3300)");
  EXPECT_FALSE(f.names_level);
}

TEST(HierarchyFailureText, TwoLevelsThatFailAlikeShareOneClause) {
  const std::vector<td::LevelFailure> levels = {td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "arm"),
                                                td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "torso")};
  EXPECT_EQ(td::joinFailure(levels, {}),
            "at arm and torso effort: every grasp of the toy where it stands collides (1860 of 3300) or has no IK at "
            "the grasp (1440 of 3300)");
}

TEST(HierarchyFailureText, LevelsThatFailDifferentlyKeepTheirOwnClauses) {
  // arm and whole_body fail alike, torso with other counts; the order is the levels' first appearance.
  const std::vector<td::LevelFailure> levels = {
      td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "arm"),
      td::explainEmptiedLevel(graspLevel(3300), kGraspWording, "torso"),
      td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "whole_body"),
      td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "displacement")};
  EXPECT_EQ(td::joinFailure(levels, {}),
            "at arm, whole_body and displacement effort: every grasp of the toy where it stands collides (1860 of "
            "3300) or has no IK at the grasp (1440 of 3300); at torso effort: every grasp of the toy where it stands "
            "has no IK at the grasp (3300 of 3300)");
}

TEST(HierarchyFailureText, AClauseThatNamesItsLevelStandsAlone) {
  const std::vector<td::StageWording> wording = {{"place", ""}, {"place reachable with {level} effort", ""}};
  const std::vector<td::LevelFailure> levels = {
      td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "arm"),
      td::explainEmptiedLevel({emptied("places_PL", 1, {}), emptied("reach", 4, {{"is out of reach", 4}})}, wording,
                              "torso")};
  EXPECT_TRUE(levels[1].names_level);
  EXPECT_EQ(td::joinFailure(levels, {}),
            "at arm effort: every grasp of the toy where it stands collides (1860 of 3300) or has no IK at the grasp "
            "(1440 of 3300); every place reachable with torso effort is out of reach (4 of 4)");
}

TEST(HierarchyFailureText, ASingleLevelTaskHasNoLevelPrefix) {
  const std::vector<td::LevelFailure> levels = {td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "none")};
  EXPECT_EQ(td::joinFailure(levels, {"upright"}),
            "every grasp of the toy where it stands collides (1860 of 3300) or has no IK at the grasp (1440 of 3300) "
            "(relaxed: upright)");
}

TEST(HierarchyFailureText, LevelsWhereNoStageReceivedACandidateAreLeftOut) {
  const td::LevelFailure nothing = td::explainEmptiedLevel({tp::StageReport("places_PL")}, kGraspWording, "arm");
  EXPECT_TRUE(nothing.clause.empty());
  EXPECT_EQ(td::joinFailure({nothing}, {}), "no stage received a candidate");
  const std::vector<td::LevelFailure> levels = {nothing,
                                                td::explainEmptiedLevel(graspLevel(1440), kGraspWording, "torso")};
  EXPECT_EQ(td::joinFailure(levels, {}),
            "at torso effort: every grasp of the toy where it stands collides (1860 of 3300) or has no IK at the grasp "
            "(1440 of 3300)");
}

TEST(HierarchyFailureText, ThreeOrMoreReasonsEndWithOtherReasons) {
  const td::LevelFailure f = td::explainEmptiedLevel(
      {emptied("places_PL", 1, {}), emptied("grasp_ik", 10, {{"a", 5}, {"b", 3}, {"c", 1}, {"d", 1}})}, kGraspWording,
      "arm");
  EXPECT_EQ(f.clause,
            "every grasp of the toy where it stands a (5 of 10) or b (3 of 10) or for other reasons (2 of 10)");
}

// Through the search: a grasp filter that fails the same way at both levels
// is named once, with both levels, by the hierarchy and the flat baseline alike.
TEST(HierarchyFailureText, TheSearchNamesACauseSharedByItsLevelsOnce) {
  struct Pick {
    int place{-1};
    int grasp{-1};
  };
  tp::Task<Pick> task;
  task.levels = {"arm", "torso"};
  tp::Stage<Pick> places;
  places.name = "places_PL";
  places.kind = tp::StageKind::generator;
  places.subject = "search for places within {level} reach";
  places.expand = [](const Pick&, std::size_t level) { return std::vector<Pick>(level + 2, Pick{0, -1}); };
  tp::Stage<Pick> grasps;
  grasps.name = "grasps_GL";
  grasps.kind = tp::StageKind::generator;
  grasps.subject = "place";
  grasps.expand = [](const Pick& p, std::size_t) { return std::vector<Pick>(3, Pick{p.place, 0}); };
  tp::Stage<Pick> ik;
  ik.name = "ik";
  ik.kind = tp::StageKind::filter;
  ik.subject = "grasp of the toy where it stands";
  ik.check = [](const Pick&, std::size_t) -> tp::Rejection { return "has no IK at the grasp"; };
  task.stages = {places, grasps, ik};
  task.relax_order = {};

  const auto staged = tp::hierarchySearch(task);
  ASSERT_FALSE(staged.found());
  // arm: 2 places × 3 grasps; torso: 3 × 3. Different counts: two clauses.
  EXPECT_EQ(staged.report.failure,
            "at arm effort: every grasp of the toy where it stands has no IK at the grasp (6 of 6); at torso effort: "
            "every grasp of the toy where it stands has no IK at the grasp (9 of 9)");

  task.stages[0].expand = [](const Pick&, std::size_t) { return std::vector<Pick>(2, Pick{0, -1}); };
  const auto same = tp::hierarchySearch(task);
  ASSERT_FALSE(same.found());
  EXPECT_EQ(same.report.failure,
            "at arm and torso effort: every grasp of the toy where it stands has no IK at the grasp (6 of 6)");
  EXPECT_EQ(tp::flatSearch(task).report.failure, same.report.failure);
  // The report's rejections still count every level.
  EXPECT_EQ(same.report.stages[2].rejections.at("has no IK at the grasp"), 12u);
}

TEST(PlanStatus, AFullGripperIsAPreconditionNotASearch) {
  const tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/place_on_box.yaml", {});
  tandem::twin::World world(s.scene);
  world.attachObject("mug", s.scene.robot.arm_tip_link);
  tp::Planner planner(s.scene);
  tp::TaskRequest req;
  req.task = "place";
  req.object = "bottle";
  req.support = "box";
  const tp::PlanResult r = planner.plan(req, world);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status, tp::PlanStatus::precondition);
  EXPECT_EQ(r.reason,
            "place: the gripper holds 'mug' (an earlier show or give step left it held up); every task plans from an "
            "empty gripper");
  EXPECT_TRUE(r.stages.empty());
}

TEST(PlanStatus, PlacingOnAnObjectIsAPrecondition) {
  const tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/place_on_box.yaml", {});
  tandem::twin::World world(s.scene);
  world.settle();
  tp::Planner planner(s.scene);
  tp::TaskRequest req;
  req.task = "place";
  req.object = "mug";
  req.support = "bottle";
  const tp::PlanResult r = planner.plan(req, world);
  EXPECT_EQ(r.status, tp::PlanStatus::precondition);
  EXPECT_EQ(r.reason, "place: 'bottle' has no support top to place on (only supports are planned)");
}

TEST(PlanStatus, APregraspRotationWithoutTheAnalyticIkIsUnavailable) {
  // A two-joint test arm: not Panda-class, so pregrasp_rotate has no analytic IK.
  const tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_TEST_DATA_DIR) + "/scenarios/minimal.yaml", {});
  tandem::twin::World world(s.scene);
  tp::Planner planner(s.scene);
  tp::TaskRequest req;
  req.task = "pregrasp_rotate";
  req.object = "box";
  const tp::PlanResult r = planner.plan(req, world);
  EXPECT_EQ(r.status, tp::PlanStatus::unavailable);
  EXPECT_EQ(r.reason,
            "pregrasp_rotate needs a Panda-class arm for its analytic IK: the chain has 2 joints (2 moving), a "
            "Panda-class chain has 7");
}

TEST(PlanStatus, APregraspRotationOfAnObjectOffItsSupportIsAPrecondition) {
  const tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/kettle_heavy.yaml", {});
  tandem::twin::World world(s.scene);
  tandem::twin::Pose lifted = world.objectPose("kettle");
  lifted.translation().z() += 0.3;  // m: in the air, above its table
  world.setObjectPose("kettle", lifted);
  tp::Planner planner(s.scene);
  tp::TaskRequest req;
  req.task = "pregrasp_rotate";
  req.object = "kettle";
  const tp::PlanResult r = planner.plan(req, world);
  EXPECT_EQ(r.status, tp::PlanStatus::precondition);
  EXPECT_EQ(r.reason, "'kettle' does not rest on a support, so it cannot be pivoted");
}
