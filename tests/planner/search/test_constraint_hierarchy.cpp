// The generic constraint-hierarchy search (Pandey et al. 2012, Figs. 5 and 6)
// and its flat baseline, on synthetic stages (tandem_test/search_stages.hpp):
// the order of the stages, ranking, effort levels, relaxation and misuse.
#include <tandem/planner/search/constraint_hierarchy.hpp>
#include <tandem/planner/search/flat_search.hpp>
#include <tandem_test/search_stages.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace tp = tandem::planner;

namespace {

using tandem_test::filter;
using tandem_test::indices;
using tandem_test::Pick;
using tandem_test::stage;
using tandem_test::threeLists;

TEST(ConstraintHierarchy, ExpensiveFilterSeesOnlyWhatCheapFiltersPassed) {
  std::vector<Pick> seen;
  const auto r = tp::hierarchySearch(threeLists([](const Pick&) { return false; }, &seen));
  EXPECT_FALSE(r.found());
  // 5 even places × 2 upright orientations × 5 grasps.
  ASSERT_EQ(seen.size(), 50u);
  for (const Pick& p : seen) {
    EXPECT_EQ(p.place % 2, 0);
    EXPECT_LT(p.orient, 2);
  }
  EXPECT_EQ(r.report.expensive_checks, 50u);
  EXPECT_EQ(stage(r.report, "place_support").in, 10u);
  EXPECT_EQ(stage(r.report, "place_support").out, 5u);
  EXPECT_EQ(stage(r.report, "orientations_PO").in, 5u);
  EXPECT_EQ(stage(r.report, "upright").in, 20u);
  EXPECT_EQ(stage(r.report, "upright").rejections.at("is not upright"), 10u);
  EXPECT_EQ(stage(r.report, "grasps_GL").out, 50u);
  EXPECT_EQ(stage(r.report, "ik").rejections.at("has no IK solution"), 50u);
}

TEST(ConstraintHierarchy, StopsPullingAtTheFirstFeasibleCandidate) {
  const Pick target{4, 1, 2};
  std::vector<Pick> seen;
  const auto r = tp::hierarchySearch(threeLists([&](const Pick& p) { return p == target; }, &seen));
  ASSERT_TRUE(r.found());
  EXPECT_EQ(*r.answer, target);
  // Places 0 and 2: 2 orientations × 5 grasps each; place 4: 5 at orientation 0, then grasps 0..2.
  EXPECT_EQ(r.report.expensive_checks, 28u);
  EXPECT_EQ(seen.size(), 28u);
  EXPECT_EQ(stage(r.report, "place_support").in, 5u);  // places 0..4 pulled, 5..9 never
  EXPECT_EQ(stage(r.report, "place_support").out, 3u);
  EXPECT_EQ(stage(r.report, "orientations_PO").in, 3u);
  EXPECT_EQ(stage(r.report, "upright").in, 10u);
  EXPECT_EQ(stage(r.report, "grasps_GL").in, 6u);
  EXPECT_EQ(stage(r.report, "ik").out, 1u);
  EXPECT_EQ(r.report.feasible, 1u);
  EXPECT_TRUE(r.report.failure.empty());
}

TEST(ConstraintHierarchy, BacktracksToThePreviousGeneratorWhenAStageEmpties) {
  // Fig. 5: place 0 has no grasp at all, and at place 2 every grasp of
  // orientation 0 fails IK, so the search pulls the next place, then the next orientation.
  tp::Task<Pick> task = threeLists([](const Pick& p) { return p.place == 2 && p.orient == 1 && p.grasp == 3; });
  task.stages[4] = indices("grasps_GL", &Pick::grasp, [](const Pick& p, std::size_t) { return p.place == 0 ? 0 : 5; });
  task.stages[4].when_empty = "has no grasp";
  const auto r = tp::hierarchySearch(task);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(*r.answer, (Pick{2, 1, 3}));
  EXPECT_EQ(stage(r.report, "grasps_GL").rejections.at("has no grasp"), 2u);  // place 0, orientations 0 and 1
  EXPECT_EQ(stage(r.report, "grasps_GL").in, 4u);
  EXPECT_EQ(stage(r.report, "ik").in, 5u + 4u);
  EXPECT_EQ(stage(r.report, "ik").rejections.at("has no IK solution"), 8u);
}

// Scores for the ranking tests: lower is better.
double cost(const Pick& p) {
  static const std::vector<double> by_grasp{5.0, 3.0, 3.0, 1.0, 0.5};
  return by_grasp[static_cast<std::size_t>(p.grasp)] + p.place;
}

TEST(ConstraintHierarchy, FirstFeasibleIgnoresTheRanking) {
  tp::SearchOptions<Pick> options;
  options.better = [](const Pick& a, const Pick& b) { return cost(a) < cost(b); };
  const auto r = tp::hierarchySearch(threeLists([](const Pick&) { return true; }), options);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(*r.answer, (Pick{0, 0, 0}));
  EXPECT_EQ(r.report.expensive_checks, 1u);
}

TEST(ConstraintHierarchy, BestOfKRanksTheFirstKFeasibleWithTiesToTheEarlier) {
  tp::SearchOptions<Pick> options;
  options.better = [](const Pick& a, const Pick& b) { return cost(a) < cost(b); };
  options.max_feasible = 3;  // grasps 0, 1, 2 of (0, 0): costs 5, 3, 3
  const auto r3 = tp::hierarchySearch(threeLists([](const Pick&) { return true; }), options);
  ASSERT_TRUE(r3.found());
  EXPECT_EQ(*r3.answer, (Pick{0, 0, 1}));  // the tie with grasp 2 goes to the earlier
  EXPECT_EQ(r3.report.feasible, 3u);
  EXPECT_EQ(r3.report.expensive_checks, 3u);

  options.max_feasible = 5;  // grasp 4, the cheapest, is the fifth
  const auto r5 = tp::hierarchySearch(threeLists([](const Pick&) { return true; }), options);
  ASSERT_TRUE(r5.found());
  EXPECT_EQ(*r5.answer, (Pick{0, 0, 4}));
  EXPECT_EQ(r5.report.expensive_checks, 5u);
}

TEST(ConstraintHierarchy, BestOfKReturnsTheBestOfFewerWhenTheLevelHasFewer) {
  tp::SearchOptions<Pick> options;
  options.better = [](const Pick& a, const Pick& b) { return cost(a) < cost(b); };
  options.max_feasible = 100;
  const auto r = tp::hierarchySearch(threeLists([](const Pick& p) { return p.grasp == 1 || p.grasp == 3; }), options);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.report.feasible, 20u);  // 5 places × 2 orientations × 2 grasps, all searched
  EXPECT_EQ(*r.answer, (Pick{0, 0, 3}));
  EXPECT_EQ(r.report.expensive_checks, 50u);
}

// Places at level L are the ones reachable with effort L or less: place k
// needs effort k / 4 (0..2), and only places needing effort 1 pass IK.
tp::Task<Pick> effortLevels() {
  tp::Task<Pick> task = threeLists([](const Pick& p) { return p.place / 4 == 1; });
  task.levels = {"arm", "torso", "whole_body"};
  task.stages[0] = indices("places_PL", &Pick::place, [](const Pick&, std::size_t level) {
    return std::min(10, 4 * static_cast<int>(level + 1));
  });
  return task;
}

TEST(ConstraintHierarchy, LevelsRunLeastFirstAndTheAnswerNamesItsLevel) {
  const auto r = tp::hierarchySearch(effortLevels());
  ASSERT_TRUE(r.found());
  EXPECT_EQ(*r.answer, (Pick{4, 0, 0}));
  EXPECT_EQ(r.report.level, "torso");
  EXPECT_EQ(r.report.levels_tried, (std::vector<std::string>{"arm", "torso"}));
  // Summed over levels: arm checked places 0..3, torso 0..4.
  EXPECT_EQ(stage(r.report, "place_support").in, 4u + 5u);
  EXPECT_EQ(stage(r.report, "places_PL").in, 2u);
  EXPECT_EQ(stage(r.report, "places_PL").out, 4u + 8u);
  EXPECT_EQ(r.report.expensive_checks, 20u + 21u);
}

// At level 0 the visible places are 0..3, all occluded for place 0..2 and
// out of view for 3; every candidate also needs to be upright at orientation 3.
tp::Task<Pick> relaxable() {
  tp::Task<Pick> task;
  task.levels = {"arm", "torso"};
  task.stages.push_back(indices("places_PL", &Pick::place, [](const Pick&, std::size_t l) { return 4 + 2 * int(l); }));
  task.stages.back().subject = "place reachable with {level} effort";
  task.stages.push_back(indices("orientations_PO", &Pick::orient, 4));
  task.stages.push_back(filter(
      "upright",
      [](const Pick& p, std::size_t) -> tp::Rejection {
        if (p.orient == 3) return tp::keep;
        return "is tilted";
      },
      false, "upright"));
  task.stages.back().subject = "orientation";
  task.stages.push_back(filter(
      "visibility",
      [](const Pick& p, std::size_t) -> tp::Rejection {
        if (p.place < 3) return "is occluded by the box";
        return "is out of view";
      },
      true, "visibility"));
  task.stages.back().subject = "place reachable with {level} effort";
  task.relax_order = {"visibility", "upright"};
  return task;
}

TEST(ConstraintHierarchy, FailureSentenceNamesStageReasonAndLevel) {
  tp::Task<Pick> task = relaxable();
  task.relax_order.clear();
  const auto r = tp::hierarchySearch(task);
  ASSERT_FALSE(r.found());
  EXPECT_EQ(r.report.failure,
            "every place reachable with arm effort is occluded by the box (3 of 4) or is out of view (1 of 4); "
            "every place reachable with torso effort is occluded by the box (3 of 6) or is out of view (3 of 6)");
  EXPECT_TRUE(r.report.level.empty());
  EXPECT_TRUE(r.report.relaxed.empty());
}

TEST(ConstraintHierarchy, FailureSentenceFromAGeneratorThatEmpties) {
  tp::Task<Pick> task = threeLists([](const Pick&) { return true; });
  task.stages[0] = indices("places_PL", &Pick::place, 0);
  task.stages[0].subject = "search for places within {level} reach";
  task.stages[0].when_empty = "finds no support";
  const auto r = tp::hierarchySearch(task);
  ASSERT_FALSE(r.found());
  EXPECT_EQ(r.report.failure, "every search for places within arm reach finds no support (1 of 1)");
}

TEST(ConstraintHierarchy, RelaxesInTheDeclaredOrderUntilFound) {
  const auto r = tp::hierarchySearch(relaxable());
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.report.relaxed, (std::vector<std::string>{"visibility"}));
  EXPECT_EQ(*r.answer, (Pick{0, 3, -1}));
  EXPECT_EQ(r.report.level, "arm");
  EXPECT_EQ(r.report.levels_tried, (std::vector<std::string>{"arm", "torso", "arm"}));
  // Round 1 checked visibility on 4 + 6 upright candidates; round 2 skipped it.
  EXPECT_EQ(stage(r.report, "visibility").in, 10u);
  EXPECT_EQ(r.report.expensive_checks, 10u);
  EXPECT_TRUE(r.report.failure.empty());
}

TEST(ConstraintHierarchy, RelaxesTheNextConstraintWhenTheFirstIsNotEnough) {
  tp::Task<Pick> task = relaxable();
  task.stages[1] = indices("orientations_PO", &Pick::orient, 3);  // none is upright now
  const auto r = tp::hierarchySearch(task);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.report.relaxed, (std::vector<std::string>{"visibility", "upright"}));
  EXPECT_EQ(*r.answer, (Pick{0, 0, -1}));
  EXPECT_EQ(r.report.levels_tried.size(), 5u);
  EXPECT_EQ(stage(r.report, "visibility").in, 0u);
  EXPECT_EQ(stage(r.report, "upright").in, 2u * (4u + 6u) * 3u);  // rounds 1 and 2, both levels
}

TEST(ConstraintHierarchy, FailureAfterRelaxingEverythingSaysWhatWasRelaxed) {
  tp::Task<Pick> task = relaxable();
  task.stages[0] = indices("places_PL", &Pick::place, 2);
  task.stages.push_back(filter("path", [](const Pick&, std::size_t) -> tp::Rejection { return "has no path"; }));
  task.stages.back().subject = "placement";
  const auto r = tp::hierarchySearch(task);
  ASSERT_FALSE(r.found());
  EXPECT_EQ(r.report.relaxed, (std::vector<std::string>{"visibility", "upright"}));
  EXPECT_EQ(r.report.failure,
            "at arm and torso effort: every placement has no path (8 of 8) (relaxed: visibility, upright)");
}

TEST(ConstraintHierarchy, FlatChecksTheWholeProductAtEveryLevel) {
  // All feasible: the hierarchy checks IK once, the flat baseline checks every
  // candidate that passes the cheap filters, at every level.
  const auto f = tp::flatSearch(effortLevels());
  ASSERT_TRUE(f.found());
  EXPECT_EQ(*f.answer, (Pick{4, 0, 0}));
  EXPECT_EQ(f.report.level, "torso");
  EXPECT_EQ(f.report.levels_tried, (std::vector<std::string>{"arm", "torso", "whole_body"}));
  // Even places × 2 upright orientations × 5 grasps: 2, 4 and 5 even places at the three levels.
  EXPECT_EQ(f.report.expensive_checks, (2u + 4u + 5u) * 10u);
  // Every full candidate meets the support filter: (4 + 8 + 10) places × 4 orientations × 5 grasps.
  EXPECT_EQ(stage(f.report, "place_support").in, 22u * 20u);
  EXPECT_EQ(f.report.feasible, 20u);  // torso: even places 4 and 6 pass IK, × 2 orientations × 5 grasps
}

TEST(ConstraintHierarchy, MisuseThrowsNamingTheProblem) {
  auto expectThrow = [](const tp::Task<Pick>& task, const tp::SearchOptions<Pick>& options, const std::string& what) {
    try {
      (void)tp::hierarchySearch(task, options);
      ADD_FAILURE() << "no throw for " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const auto ok = [](const Pick&) { return true; };
  expectThrow(tp::Task<Pick>{{}, {"arm"}, {}}, {}, "the task has no stages");
  tp::Task<Pick> no_levels = threeLists(ok);
  no_levels.levels.clear();
  expectThrow(no_levels, {}, "the task has no levels");
  tp::SearchOptions<Pick> zero;
  zero.max_feasible = 0;
  expectThrow(threeLists(ok), zero, "max_feasible must be at least 1");
  tp::Task<Pick> twice = threeLists(ok);
  twice.stages[3].name = "place_support";
  expectThrow(twice, {}, "stage 'place_support' is named twice");
  tp::Task<Pick> unnamed = threeLists(ok);
  unnamed.stages[2].name.clear();
  expectThrow(unnamed, {}, "stage 3 has no name");
  tp::Task<Pick> no_check = threeLists(ok);
  no_check.stages[1].check = nullptr;
  expectThrow(no_check, {}, "stage 'place_support' has no check function");
  tp::Task<Pick> relaxable_generator = threeLists(ok);
  relaxable_generator.stages[0].relaxable = "places";
  expectThrow(relaxable_generator, {}, "stage 'places_PL' is a generator and cannot be relaxable");
  tp::Task<Pick> unknown = relaxable();
  unknown.relax_order = {"visibility", "reach"};
  expectThrow(unknown, {}, "relax_order names 'reach', which no filter declares relaxable");
  tp::Task<Pick> repeated = relaxable();
  repeated.relax_order = {"upright", "upright"};
  expectThrow(repeated, {}, "relax_order names 'upright' twice");
}

}  // namespace
