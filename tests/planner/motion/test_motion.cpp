// RRTConnect in joint space: dense re-validation, detours around obstacles,
// determinism and failure reasons.
#include <tandem/planner/motion/motion_planner.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/motion_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

Eigen::VectorXd v2(double a, double b) {
  Eigen::VectorXd q(2);
  q << a, b;
  return q;
}

// A 2-D joint space with a disc obstacle of radius 0.5 at the origin.
bool outsideDisc(const Eigen::VectorXd& q) { return q.norm() > 0.5; }

/// Every state on the path, at most `step` apart per joint, is valid.
bool denselyValid(const tp::StateValidity& valid, const std::vector<Eigen::VectorXd>& path, double step) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (!tp::straightLineValid(valid, path[k], path[k + 1], step)) return false;
  }
  return true;
}

tp::MotionPlanOptions seeded(std::uint64_t seed) {
  tp::MotionPlanOptions o;
  o.seed = seed;
  return o;
}

}  // namespace

TEST(MotionPlanner, StraightLineWhenItIsFree) {
  const auto r = tp::planMotion(outsideDisc, v2(-3, -3), v2(3, 3), v2(-1, 1), v2(1, 1));
  ASSERT_TRUE(r.solved()) << r.reason;
  ASSERT_EQ(r.path.size(), 2u);
  EXPECT_EQ(r.iterations, 0);
}

TEST(MotionPlanner, GoesAroundTheDiscAndEverySegmentIsValid) {
  const auto r = tp::planMotion(outsideDisc, v2(-3, -3), v2(3, 3), v2(-1, 0), v2(1, 0), seeded(2));
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_GE(r.path.size(), 3u);
  EXPECT_EQ(r.path.front(), v2(-1, 0));
  EXPECT_EQ(r.path.back(), v2(1, 0));
  EXPECT_TRUE(denselyValid(outsideDisc, r.path, 1e-3));
  // Shortcutting leaves a path not much longer than the tangent detour (≈ 2.27).
  double length = 0;
  for (std::size_t k = 1; k < r.path.size(); ++k) length += (r.path[k] - r.path[k - 1]).norm();
  EXPECT_LT(length, 3.0);
}

TEST(MotionPlanner, SameSeedSamePathAcrossPlans) {
  const auto a = tp::planMotion(outsideDisc, v2(-3, -3), v2(3, 3), v2(-1, 0), v2(1, 0), seeded(17));
  const auto b = tp::planMotion(outsideDisc, v2(-3, -3), v2(3, 3), v2(-1, 0), v2(1, 0), seeded(17));
  ASSERT_TRUE(a.solved() && b.solved());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t k = 0; k < a.path.size(); ++k) EXPECT_EQ(a.path[k], b.path[k]);  // bit for bit
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.states_checked, b.states_checked);
}

TEST(MotionPlanner, FailureReasons) {
  tp::MotionPlanOptions o;
  o.explain = [](const Eigen::VectorXd&) { return std::string("inside the disc"); };
  const auto start = tp::planMotion(outsideDisc, v2(-3, -3), v2(3, 3), v2(0, 0), v2(1, 0), o);
  EXPECT_EQ(start.status, tp::MotionPlanStatus::invalid_start);
  EXPECT_EQ(start.reason, "the start is out of limits or in collision: inside the disc");
  const auto goal = tp::planMotion(outsideDisc, v2(-3, -3), v2(3, 3), v2(1, 0), v2(5, 0), o);
  EXPECT_EQ(goal.status, tp::MotionPlanStatus::invalid_goal);
  // The goal inside a closed ring (0.8 < |q| < 1.0 is blocked): no path.
  auto ring = [](const Eigen::VectorXd& q) { return q.norm() < 0.8 || q.norm() > 1.0; };
  o.max_iterations = 300;
  const auto none = tp::planMotion(ring, v2(-3, -3), v2(3, 3), v2(2, 0), v2(0, 0), o);
  EXPECT_EQ(none.status, tp::MotionPlanStatus::no_path);
  EXPECT_EQ(none.reason.rfind("RRTConnect found no path in 300 iterations", 0), 0u) << none.reason;
  EXPECT_EQ(none.iterations, 300);
  EXPECT_TRUE(none.path.empty());
  const auto sizes = tp::planMotion(outsideDisc, v2(-3, -3), v2(3, 3), v2(1, 0), Eigen::VectorXd::Ones(3));
  EXPECT_EQ(sizes.status, tp::MotionPlanStatus::invalid_input);
  EXPECT_STREQ(tp::toString(none.status), "no_path");
}

TEST(MotionPlanner, PandaPathsAreCollisionFreeUnderDenseRevalidation) {
  // Random collision-free start/goal pairs in the demo scene. Planning keeps
  // 1 cm clearance at the planner's 0.02 rad resolution (as pick-and-place
  // does); re-validation is at contact (margin 0), every 1 mrad.
  const tt::Scene scene = tandem_test::demoScenario().scene;
  tp::CollisionChecker reference(tt::World(scene), tandem_test::armChain(scene));
  auto planning = reference.clone();
  planning->arm().setMargin(0.01);
  const tp::StateValidity plan_valid = [&](const Eigen::VectorXd& q) { return planning->valid(q); };
  const tp::StateValidity dense_valid = [&](const Eigen::VectorXd& q) { return reference.valid(q); };
  std::mt19937_64 rng(12);
  tp::MotionPlanOptions o;
  o.resolution = 0.02;
  int solved = 0, detours = 0;
  for (int k = 0; k < 40; ++k) {
    const Eigen::VectorXd a = tandem_test::randomValidConfiguration(*planning, rng);
    const Eigen::VectorXd b = tandem_test::randomValidConfiguration(*planning, rng);
    o.seed = static_cast<std::uint64_t>(k);
    const auto r =
        tp::planMotion(plan_valid, reference.chain().lowerLimits(), reference.chain().upperLimits(), a, b, o);
    if (!r.solved()) continue;
    ++solved;
    if (r.path.size() > 2) ++detours;
    EXPECT_TRUE(denselyValid(dense_valid, r.path, 1e-3)) << "query " << k;
    EXPECT_EQ(r.path.front(), a);
    EXPECT_EQ(r.path.back(), b);
  }
  EXPECT_GE(solved, 36);  // RRTConnect solves almost every tabletop query
  EXPECT_GE(detours, 5);  // and many of them need more than a straight line
}

TEST(MotionPlanner, FindsAWayAroundAWallThatBlocksTheStraightLine) {
  // A 40 cm high wall on the table between two TCP positions.
  tt::Scene scene = tandem_test::tableScene();
  scene.supports.push_back(
      tandem_test::boxSupport("wall", {0.30, 0.03, 0.40}, tt::makePose({0.45, 0.0, tandem_test::kTableTopZ + 0.20})));
  tp::CollisionChecker checker(tt::World(scene), tandem_test::armChain(scene));
  const tp::KinematicChain& chain = checker.chain();
  const Eigen::VectorXd a = chain.fromJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, -0.25, tandem_test::kTableTopZ + 0.15})));
  const Eigen::VectorXd b = chain.fromJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.25, tandem_test::kTableTopZ + 0.15})));
  const tp::StateValidity valid = [&](const Eigen::VectorXd& q) { return checker.valid(q); };
  ASSERT_TRUE(valid(a) && valid(b));
  ASSERT_FALSE(tp::straightLineValid(valid, a, b, 1e-3));  // the wall is in the way
  const auto r = tp::planMotion(valid, chain.lowerLimits(), chain.upperLimits(), a, b, seeded(5));
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_GE(r.path.size(), 3u);
  EXPECT_TRUE(denselyValid(valid, r.path, 1e-3));
  // The same seed again, on a checker that has answered other queries since: the same path.
  const auto again = tp::planMotion(valid, chain.lowerLimits(), chain.upperLimits(), a, b, seeded(5));
  ASSERT_TRUE(again.solved());
  ASSERT_EQ(again.path.size(), r.path.size());
  for (std::size_t k = 0; k < r.path.size(); ++k) EXPECT_EQ(again.path[k], r.path[k]);
}

TEST(MotionPlanner, PathWithAHeldObjectAvoidsTheTableWithTheObject) {
  // The cube held 10 cm below the TCP: the path must keep the cube, not only
  // the hand, off the table and the wall.
  tt::Scene scene = tandem_test::tableScene();
  scene.supports.push_back(
      tandem_test::boxSupport("wall", {0.30, 0.03, 0.20}, tt::makePose({0.45, 0.0, tandem_test::kTableTopZ + 0.10})));
  tp::CollisionChecker checker(tt::World(scene), tandem_test::armChain(scene));
  tt::World& w = checker.world();
  const tp::KinematicChain& chain = checker.chain();
  const Eigen::VectorXd a = chain.fromJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, -0.25, tandem_test::kTableTopZ + 0.20})));
  const Eigen::VectorXd b = chain.fromJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.25, tandem_test::kTableTopZ + 0.20})));
  w.setJointPositions(chain.toJointPositions(a));
  w.setObjectPose("cube", w.linkPose("panda_hand_tcp") * Eigen::Translation3d(0, 0, 0.10));
  w.attachObject("cube", "panda_hand_tcp");
  const tp::StateValidity valid = [&](const Eigen::VectorXd& q) { return checker.valid(q); };
  ASSERT_TRUE(valid(a) && valid(b));
  ASSERT_FALSE(tp::straightLineValid(valid, a, b, 1e-3));  // the held cube sweeps through the wall
  const auto r = tp::planMotion(valid, chain.lowerLimits(), chain.upperLimits(), a, b, seeded(8));
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_TRUE(denselyValid(valid, r.path, 1e-3));
}

namespace {

// A blocked straight line is found blocked after a few checks wherever the
// obstacle lies (the checks halve the gaps, not run from the start), and a
// free one still checks every state at the resolution.
TEST(MotionPlanner, LineChecksFindAFarObstacleAfterAFewStates) {
  const tp::StateValidity wall_near_goal = [](const Eigen::VectorXd& q) { return !(q[0] > 0.90 && q[0] < 0.95); };
  std::vector<Eigen::VectorXd> path{v2(0, 0), v2(0.5, 0.01), v2(1.0, 0)};  // 100 steps of 0.01 from end to end
  const std::size_t blocked = tp::shortcutPath(wall_near_goal, path, 0.01, 0, 1);
  // Greedy reduction tries 0 → 2 (blocked at 0.90…0.95) and keeps the path;
  // the segments of the path itself are not checked again.
  EXPECT_EQ(path.size(), 3u);
  EXPECT_EQ(blocked, 16u);  // 100, 50, 25, 75, … 87, 6, 18, … 81, 93: blocked; checked from the start: 91
  std::vector<Eigen::VectorXd> free_path{v2(0, 0), v2(0.5, 0.01), v2(1.0, 0)};
  const std::size_t free = tp::shortcutPath([](const Eigen::VectorXd&) { return true; }, free_path, 0.01, 0, 1);
  EXPECT_EQ(free_path.size(), 2u);
  EXPECT_EQ(free, 100u);  // 0 → 2 valid: every one of its 100 states checked
}

}  // namespace
