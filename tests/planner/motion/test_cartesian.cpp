// Straight-line Cartesian segments: the tool stays on the line, the end is
// the goal, and obstacles, jumps and bad options are reported.
#include <tandem/planner/motion/cartesian_path.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/motion_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

struct Fixture {
  tt::Scene scene = tandem_test::tableScene();
  tp::CollisionChecker checker{tt::World(scene), tandem_test::armChain(scene)};
  tp::StateValidity valid = [this](const Eigen::VectorXd& q) { return checker.valid(q); };
  const tp::KinematicChain& chain() { return checker.chain(); }
  Eigen::VectorXd at(const tt::Pose& X_W_tool) {
    return chain().fromJointPositions(tandem_test::armConfiguration(scene, X_W_tool));
  }
  tt::Pose inBase(const tt::Pose& X_W) { return scene.robot.base_pose.inverse() * X_W; }
};

/// The worst deviation of the executed path (linear in joint space between
/// the waypoints, sampled every 1/200 of each segment) from the line.
tp::LineDeviation worstDeviation(const tp::KinematicChain& chain, const std::vector<Eigen::VectorXd>& path,
                                 const tt::Pose& X_from, const tt::Pose& X_to) {
  tp::LineDeviation worst;
  const Eigen::Vector3d ab = X_to.translation() - X_from.translation();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    for (int i = 0; i <= 200; ++i) {
      const tt::Pose X = chain.toolPose(path[k] + (i / 200.0) * (path[k + 1] - path[k]));
      // The fraction along the line, for the orientation reference.
      const double s = ab.squaredNorm() > 0
                           ? std::clamp((X.translation() - X_from.translation()).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                           : 0.0;
      const tp::LineDeviation d = tp::lineDeviation(X_from, X_to, s, X);
      worst.position = std::max(worst.position, d.position);
      worst.orientation = std::max(worst.orientation, d.orientation);
    }
  }
  return worst;
}

}  // namespace

TEST(CartesianPath, DescentStaysOnTheLineAndEndsAtTheGoal) {
  Fixture f;
  const tt::Pose X_W_from = tandem_test::topDownTcp({0.45, 0.25, 0.95});
  const tt::Pose X_W_to = tandem_test::topDownTcp({0.45, 0.25, 0.80});
  const Eigen::VectorXd q0 = f.at(X_W_from);
  const auto r = tp::planCartesianPath(f.chain(), f.valid, q0, f.inBase(X_W_to));
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_EQ(r.fraction, 1.0);
  EXPECT_EQ(r.waypoints.front(), q0);
  const tt::Pose X_end = f.chain().toolPose(r.waypoints.back());
  EXPECT_LT((X_end.translation() - f.inBase(X_W_to).translation()).norm(), 1e-4);
  const auto worst = worstDeviation(f.chain(), r.waypoints, f.chain().toolPose(q0), f.inBase(X_W_to));
  const tp::CartesianPathOptions defaults;
  EXPECT_LT(worst.position, defaults.position_tolerance + 1e-4);
  EXPECT_LT(worst.orientation, defaults.orientation_tolerance + 1e-3);
  // Waypoint reduction: fewer than the 15 IK steps of 1 cm.
  EXPECT_LT(r.waypoints.size(), 8u);
}

TEST(CartesianPath, SlantedMoveWithARotationStaysOnTheLine) {
  Fixture f;
  const tt::Pose X_W_from = tandem_test::topDownTcp({0.40, -0.20, 0.95});
  tt::Pose X_W_to = tandem_test::topDownTcp({0.55, -0.05, 0.85});
  X_W_to.linear() = X_W_to.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::VectorXd q0 = f.at(X_W_from);
  tp::CartesianPathOptions o;
  o.position_tolerance = 0.001;
  const auto r = tp::planCartesianPath(f.chain(), f.valid, q0, f.inBase(X_W_to), o);
  ASSERT_TRUE(r.solved()) << r.reason;
  const auto worst = worstDeviation(f.chain(), r.waypoints, f.chain().toolPose(q0), f.inBase(X_W_to));
  EXPECT_LT(worst.position, 0.001 + 1e-4);
  const tt::Pose X_end = f.chain().toolPose(r.waypoints.back());
  EXPECT_LT(Eigen::AngleAxisd(X_end.linear().transpose() * f.inBase(X_W_to).linear()).angle(), 1e-3);
}

TEST(CartesianPath, StopsAtAnObstacleOnTheLine) {
  Fixture f;
  // Straight down onto the cube (its top at 0.79 m), one finger (pads at
  // y = 0.03 ± 0.04) over it.
  const tt::Pose X_W_from = tandem_test::topDownTcp({0.45, 0.03, 0.95});
  const tt::Pose X_W_to = tandem_test::topDownTcp({0.45, 0.03, 0.76});
  const auto r = tp::planCartesianPath(f.chain(), f.valid, f.at(X_W_from), f.inBase(X_W_to));
  EXPECT_EQ(r.status, tp::CartesianStatus::collision);
  EXPECT_GT(r.fraction, 0.5);  // the fingertips reach the cube's top at ~ 70 %
  EXPECT_LT(r.fraction, 0.95);
  EXPECT_NE(r.reason.find("collision"), std::string::npos);
  for (const auto& q : r.waypoints) EXPECT_TRUE(f.valid(q));
}

TEST(CartesianPath, ReportsAJointJumpAndRejectsBadOptions) {
  Fixture f;
  const tt::Pose X_W_from = tandem_test::topDownTcp({0.45, 0.25, 0.95});
  const tt::Pose X_W_to = tandem_test::topDownTcp({0.45, 0.25, 0.85});
  tp::CartesianPathOptions o;
  o.max_joint_step = 1e-4;  // any 1 cm step moves some joint more than this
  const auto r = tp::planCartesianPath(f.chain(), f.valid, f.at(X_W_from), f.inBase(X_W_to), o);
  EXPECT_EQ(r.status, tp::CartesianStatus::joint_jump);
  EXPECT_STREQ(tp::toString(r.status), "joint_jump");
  o = {};
  o.position_step = 0.0;
  EXPECT_THROW((void)tp::planCartesianPath(f.chain(), f.valid, f.at(X_W_from), f.inBase(X_W_to), o),
               std::invalid_argument);
  EXPECT_THROW((void)tp::planCartesianPath(f.chain(), f.valid, Eigen::VectorXd::Zero(3), f.inBase(X_W_to)),
               std::invalid_argument);
}
