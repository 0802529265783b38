// A filter's shared cause (Stage::shared_cause): asked once, after the
// filter's first rejection; when it names a cause, the filter stops running
// its check and rejects every later candidate with it, in the hierarchy
// search and in the flat baseline alike.
#include <tandem/planner/search/constraint_hierarchy.hpp>
#include <tandem/planner/search/flat_search.hpp>
#include <tandem_test/search_stages.hpp>

#include <gtest/gtest.h>

namespace tp = tandem::planner;

namespace {

using tandem_test::Pick;
using tandem_test::stage;
using tandem_test::threeLists;

// threeLists with its expensive "ik" filter given a shared cause that counts
// how often it is asked.
tp::Task<Pick> withSharedCause(tp::Task<Pick> task, tp::Rejection cause, int* asked) {
  for (tp::Stage<Pick>& s : task.stages) {
    if (s.name != "ik") continue;
    s.shared_cause = [cause, asked]() -> tp::Rejection {
      ++*asked;
      return cause;
    };
  }
  return task;
}

TEST(SharedCause, NamedCauseStopsTheFilterAfterItsFirstRejection) {
  std::vector<Pick> seen;
  int asked = 0;
  const tp::Task<Pick> task =
      withSharedCause(threeLists([](const Pick&) { return false; }, &seen), "the world never rests", &asked);
  const auto r = tp::hierarchySearch(task);
  EXPECT_FALSE(r.found());
  EXPECT_EQ(asked, 1);
  ASSERT_EQ(seen.size(), 1u);  // one check ran; the other 49 candidates were rejected by the cause
  EXPECT_EQ(r.report.expensive_checks, 1u);
  const tp::StageReport& ik = stage(r.report, "ik");
  EXPECT_EQ(ik.in, 50u);
  EXPECT_EQ(ik.rejections.at("has no IK solution"), 1u);
  EXPECT_EQ(ik.rejections.at("stops early: the world never rests"), 49u);
  EXPECT_NE(r.report.failure.find("stops early: the world never rests (49 of 50)"), std::string::npos)
      << r.report.failure;
}

TEST(SharedCause, NoCauseLeavesEveryCandidateChecked) {
  std::vector<Pick> seen;
  int asked = 0;
  const Pick target{4, 1, 2};
  const tp::Task<Pick> task =
      withSharedCause(threeLists([&](const Pick& p) { return p == target; }, &seen), tp::keep, &asked);
  const auto r = tp::hierarchySearch(task);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(*r.answer, target);
  EXPECT_EQ(asked, 1);  // asked once, at the first rejection, and never again
  EXPECT_EQ(seen.size(), 28u);
}

TEST(SharedCause, NotAskedWhileTheFilterRejectsNothing) {
  int asked = 0;
  const tp::Task<Pick> task = withSharedCause(threeLists([](const Pick&) { return true; }), "unused", &asked);
  const auto r = tp::hierarchySearch(task);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(asked, 0);
}

TEST(SharedCause, FlatBaselineStopsTheSameWay) {
  std::vector<Pick> seen;
  int asked = 0;
  const tp::Task<Pick> task =
      withSharedCause(threeLists([](const Pick&) { return false; }, &seen), "the world never rests", &asked);
  const auto r = tp::flatSearch(task);
  EXPECT_FALSE(r.found());
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(seen.size(), 1u);
}

}  // namespace
