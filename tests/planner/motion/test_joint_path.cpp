// straightLineValid (the planner's dense check) and the simple via-point
// path and constant-speed timing kept as test references.
#include <tandem/planner/motion/joint_path.hpp>
#include <tandem_test/joint_path_reference.hpp>

#include <gtest/gtest.h>

namespace tp = tandem::planner;

namespace {

// A 2-D joint space with a round obstacle of radius 0.5 at the origin.
bool outsideDisc(const Eigen::VectorXd& q) { return q.norm() > 0.5; }

Eigen::VectorXd v2(double a, double b) {
  Eigen::VectorXd q(2);
  q << a, b;
  return q;
}

}  // namespace

TEST(StraightLine, ValidWhenItMissesTheObstacle) {
  EXPECT_TRUE(tp::straightLineValid(outsideDisc, v2(-1, 1), v2(1, 1), 0.01));
}

TEST(StraightLine, InvalidWhenItCrossesTheObstacle) {
  EXPECT_FALSE(tp::straightLineValid(outsideDisc, v2(-1, 0), v2(1, 0), 0.01));
}

TEST(StraightLine, ChecksAtMostMaxStepApart) {
  int calls = 0;
  auto counting = [&](const Eigen::VectorXd&) { return ++calls > 0; };
  EXPECT_TRUE(tp::straightLineValid(counting, v2(0, 0), v2(1, 0), 0.1));
  EXPECT_EQ(calls, 11);  // 10 steps of 0.1 rad, both ends included
}

TEST(FindJointPath, GoesAroundTheObstacleThroughAViaPoint) {
  tandem_test::ViaPathOptions o;
  o.seed = 3;
  o.via_spread = 1.5;
  o.max_via_attempts = 200;
  const auto path = tandem_test::findJointPath(outsideDisc, v2(-1, 0), v2(1, 0), v2(-3, -3), v2(3, 3), o);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->size(), 3u);
  for (std::size_t k = 0; k + 1 < path->size(); ++k) {
    EXPECT_TRUE(tp::straightLineValid(outsideDisc, (*path)[k], (*path)[k + 1], 0.01));
  }
  EXPECT_TRUE((*path).front().isApprox(v2(-1, 0)));
  EXPECT_TRUE((*path).back().isApprox(v2(1, 0)));
}

TEST(FindJointPath, SameSeedSamePath) {
  tandem_test::ViaPathOptions o;
  o.seed = 11;
  o.via_spread = 1.5;
  o.max_via_attempts = 200;
  const auto a = tandem_test::findJointPath(outsideDisc, v2(-1, 0), v2(1, 0), v2(-3, -3), v2(3, 3), o);
  const auto b = tandem_test::findJointPath(outsideDisc, v2(-1, 0), v2(1, 0), v2(-3, -3), v2(3, 3), o);
  ASSERT_TRUE(a && b);
  EXPECT_EQ((*a)[1], (*b)[1]);
}

TEST(FindJointPath, NoPathWhenAnEndIsInCollision) {
  EXPECT_FALSE(tandem_test::findJointPath(outsideDisc, v2(0, 0), v2(1, 0), v2(-3, -3), v2(3, 3), {}).has_value());
}

TEST(FindJointPath, MismatchedSizesAreMisuse) {
  EXPECT_THROW(
      (void)tandem_test::findJointPath(outsideDisc, v2(1, 1), Eigen::VectorXd::Ones(3), v2(-3, -3), v2(3, 3), {}),
      std::invalid_argument);
}

TEST(TimeParametrize, RespectsScaledVelocityLimits) {
  const std::vector<Eigen::VectorXd> waypoints{v2(0, 0), v2(1.0, 0.2), v2(1.0, 2.2)};
  const Eigen::VectorXd vmax = v2(2.0, 1.0);
  const auto traj = tandem_test::timeParametrize(waypoints, {"a", "b"}, vmax, 0.5, 0.05);
  ASSERT_EQ(traj.time_from_start.size(), 3u);
  EXPECT_DOUBLE_EQ(traj.time_from_start[0], 0.0);
  EXPECT_NEAR(traj.time_from_start[1], 1.0, 1e-12);        // joint a: 1 rad at 0.5 × 2 rad/s
  EXPECT_NEAR(traj.time_from_start[2], 1.0 + 4.0, 1e-12);  // joint b: 2 rad at 0.5 × 1 rad/s
  EXPECT_EQ(traj.joint_names, (std::vector<std::string>{"a", "b"}));
}

TEST(TimeParametrize, EverySegmentTakesAtLeastTheMinimum) {
  const auto traj = tandem_test::timeParametrize({v2(0, 0), v2(0, 0)}, {"a", "b"}, v2(1, 1), 0.5, 0.05);
  EXPECT_NEAR(traj.duration(), 0.05, 1e-12);
}
