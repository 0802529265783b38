// Trapezoidal time parameterization: limits hold numerically, the path is
// followed exactly, Franka's limits are the Panda's defaults.
#include <tandem/planner/motion/time_parametrization.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <random>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

std::vector<std::string> names(int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back("j" + std::to_string(i));
  return out;
}

}  // namespace

TEST(TimeParametrization, NeverExceedsVelocityOrAccelerationLimits) {
  std::mt19937_64 rng(4);
  const Eigen::VectorXd vmax = (Eigen::VectorXd(7) << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished();
  const Eigen::VectorXd amax = (Eigen::VectorXd(7) << 15, 7.5, 10, 12.5, 15, 20, 20).finished();
  tp::TimeParametrizationOptions o;
  o.velocity_scale = 0.5;
  o.acceleration_scale = 0.5;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::VectorXd> path;
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd q(7);
      for (int j = 0; j < 7; ++j) q[j] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
      // Short and long segments: triangular and trapezoidal profiles.
      if (k % 2 == 1) q = path.back() + 0.01 * (q - path.back());
      path.push_back(q);
    }
    const tt::JointTrajectory t = tp::timeParametrizeTrapezoidal(path, names(7), vmax, amax, o);
    ASSERT_EQ(t.positions.size(), t.time_from_start.size());
    EXPECT_EQ(t.positions.front(), path.front());
    EXPECT_EQ(t.positions.back(), path.back());
    // Every waypoint is a sample (the arm stops on it).
    for (const auto& w : path) {
      EXPECT_TRUE(
          std::any_of(t.positions.begin(), t.positions.end(), [&](const Eigen::VectorXd& p) { return p == w; }));
    }
    // Velocities (first divided differences) and accelerations (second ones:
    // an average of q̈ over the samples' span, so bounded by its maximum).
    std::vector<Eigen::VectorXd> v;
    for (std::size_t k = 1; k < t.positions.size(); ++k) {
      const double dt = t.time_from_start[k] - t.time_from_start[k - 1];
      ASSERT_GT(dt, 0.0);
      v.push_back((t.positions[k] - t.positions[k - 1]) / dt);
      for (int j = 0; j < 7; ++j) EXPECT_LE(std::abs(v.back()[j]), 0.5 * vmax[j] * (1 + 1e-9));
    }
    for (std::size_t k = 1; k < v.size(); ++k) {
      const double span = 0.5 * (t.time_from_start[k + 1] - t.time_from_start[k - 1]);
      const Eigen::VectorXd a = (v[k] - v[k - 1]) / span;
      for (int j = 0; j < 7; ++j) EXPECT_LE(std::abs(a[j]), 0.5 * amax[j] * (1 + 1e-6)) << "trial " << trial;
    }
    // At rest at both ends: the first and last steps are slow.
    EXPECT_LT(v.front().cwiseAbs().maxCoeff(), 0.5 * vmax.maxCoeff());
  }
}

TEST(TimeParametrization, OneJointSegmentTakesTheTimeOptimalProfile) {
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(1, 1.0);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, 2.0);
  tp::TimeParametrizationOptions o;
  o.velocity_scale = 1.0;
  o.acceleration_scale = 1.0;
  // 2 rad at v = 1, a = 2: 0.5 s up, 1.5 s coasting, 0.5 s down.
  const auto trapezoid =
      tp::timeParametrizeTrapezoidal({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 2.0)}, names(1), v, a, o);
  EXPECT_NEAR(trapezoid.duration(), 2.5, 1e-12);
  // 0.125 rad never reaches v: a triangle of 2·sqrt(d/a) = 0.5 s.
  const auto triangle = tp::timeParametrizeTrapezoidal({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 0.125)},
                                                       names(1), v, a, o);
  EXPECT_NEAR(triangle.duration(), 0.5, 1e-12);
  // Halving both scales (v = 0.5, a = 1): 0.5 s ramps over 0.25 rad, 1.75 rad coasting in 3.5 s.
  o.velocity_scale = 0.5;
  o.acceleration_scale = 0.5;
  const auto slow =
      tp::timeParametrizeTrapezoidal({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 2.0)}, names(1), v, a, o);
  EXPECT_NEAR(slow.duration(), 4.5, 1e-12);
  // Samples no farther apart than the period.
  for (std::size_t k = 1; k < slow.time_from_start.size(); ++k) {
    EXPECT_LE(slow.time_from_start[k] - slow.time_from_start[k - 1], o.sample_period + 1e-12);
  }
}

TEST(TimeParametrization, PandaDefaultsAreFrankasPublishedLimits) {
  const auto robot = tandem_test::pandaRobot();
  const Eigen::VectorXd a = tp::defaultAccelerationLimits(*robot, tandem_test::pandaArmJoints());
  const Eigen::VectorXd expected = (Eigen::VectorXd(7) << 15, 7.5, 10, 12.5, 15, 20, 20).finished();
  EXPECT_EQ(a, expected);
  // Any other joint: its velocity limit reached in 0.5 s.
  const Eigen::VectorXd finger = tp::defaultAccelerationLimits(*robot, {"panda_finger_joint1"});
  const double v = robot->findJoint("panda_finger_joint1")->limits.velocity;
  EXPECT_DOUBLE_EQ(finger[0], (v > 0 ? v : 1.0) / 0.5);
  EXPECT_THROW((void)tp::defaultAccelerationLimits(*robot, {"nope"}), std::invalid_argument);
  const Eigen::VectorXd vel = tp::velocityLimits(*robot, tandem_test::pandaArmJoints());
  EXPECT_DOUBLE_EQ(vel[0], 2.175);
}

TEST(TimeParametrization, BadInputThrows) {
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(2);
  const std::vector<Eigen::VectorXd> path{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2)};
  EXPECT_THROW((void)tp::timeParametrizeTrapezoidal({}, names(2), one, one), std::invalid_argument);
  EXPECT_THROW((void)tp::timeParametrizeTrapezoidal(path, names(3), one, one), std::invalid_argument);
  EXPECT_THROW((void)tp::timeParametrizeTrapezoidal(path, names(2), -one, one), std::invalid_argument);
  tp::TimeParametrizationOptions o;
  o.acceleration_scale = 0.0;
  EXPECT_THROW((void)tp::timeParametrizeTrapezoidal(path, names(2), one, one, o), std::invalid_argument);
  // A single waypoint: one sample at t = 0.
  const auto still = tp::timeParametrizeTrapezoidal({one}, names(2), one, one);
  EXPECT_EQ(still.positions.size(), 1u);
  EXPECT_EQ(still.duration(), 0.0);
}
