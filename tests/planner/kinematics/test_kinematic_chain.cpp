#include <tandem/planner/kinematics/kinematic_chain.hpp>
#include <tandem_test/chain_sampling.hpp>
#include <tandem_test/panda_description.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <unordered_map>

namespace {

using tandem::planner::KinematicChain;
using tandem::planner::MissingJoint;
using tandem::twin::Pose;

using tandem_test::randomConfiguration;

/// Craig's modified DH link transform, written out element by element so
/// that it shares no code with the URDF-style fixture or the chain.
Eigen::Matrix4d craigDh(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d T;
  T << ct, -st, 0, a,                  //
      st * ca, ct * ca, -sa, -sa * d,  //
      st * sa, ct * sa, ca, ca * d,    //
      0, 0, 0, 1;
  return T;
}

Eigen::Matrix4d pandaFlangeByDh(const Eigen::VectorXd& q) {
  const auto dh = tandem_test::pandaDh();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 7; ++i) T = T * craigDh(dh[i].a, dh[i].alpha, dh[i].d, q(i));
  return T * craigDh(0.0, 0.0, tandem_test::kPandaFlangeD, 0.0);
}

/// Naive reference FK: walks the joints by name and composes origin·motion
/// for every joint, with no folding, for comparison against the chain.
Pose naiveFk(const tandem::twin::RobotDescription& robot, const std::string& base, const std::string& tip,
             const std::unordered_map<std::string, double>& values) {
  Pose X = Pose::Identity();
  std::string link = tip;
  while (link != base) {
    const tandem::twin::Joint* j = nullptr;
    for (const auto& jj : robot.joints) {
      if (jj.child_link == link) j = &jj;
    }
    EXPECT_NE(j, nullptr) << link;
    if (!j) return X;
    Pose motion = Pose::Identity();
    auto it = values.find(j->name);
    const double v = it == values.end() ? 0.0 : it->second;
    if (j->type == tandem::twin::JointType::prismatic) {
      motion.translation() = v * j->axis.normalized();
    } else if (j->movable()) {
      motion.linear() = Eigen::AngleAxisd(v, j->axis.normalized()).toRotationMatrix();
    }
    X = j->origin * motion * X;
    link = j->parent_link;
  }
  return X;
}

void expectPoseNear(const Pose& a, const Eigen::Matrix4d& b, double tol) {
  EXPECT_LE((a.matrix() - b).cwiseAbs().maxCoeff(), tol) << "\n" << a.matrix() << "\nvs\n" << b;
}

TEST(KinematicChainTest, PandaHasSevenDofWithLimitsInUrdfOrder) {
  const auto robot = tandem_test::pandaDescription();
  const KinematicChain chain(robot, "panda_link0", "panda_link8");
  ASSERT_EQ(chain.dof(), 7);
  const auto lim = tandem_test::pandaLimits();
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(chain.jointNames()[i], "panda_joint" + std::to_string(i + 1));
    EXPECT_EQ(chain.lowerLimits()(i), lim[i].first);
    EXPECT_EQ(chain.upperLimits()(i), lim[i].second);
  }
}

TEST(KinematicChainTest, PandaFlangePoseMatchesDhProducts) {
  const auto robot = tandem_test::pandaDescription();
  const KinematicChain chain(robot, "panda_link0", "panda_link8");
  std::mt19937_64 rng(7);
  expectPoseNear(chain.toolPose(Eigen::VectorXd::Zero(7)), pandaFlangeByDh(Eigen::VectorXd::Zero(7)), 1e-9);
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = randomConfiguration(chain, rng);
    expectPoseNear(chain.toolPose(q), pandaFlangeByDh(q), 1e-9);
  }
}

TEST(KinematicChainTest, PandaZeroPoseHasKnownFlangePosition) {
  // At q = 0 the flange sits at x = a4 − a5 + a7 = 0.088, z = d1 + d3 + d5 − d_flange,
  // pointing down.
  const auto robot = tandem_test::pandaDescription();
  const KinematicChain chain(robot, "panda_link0", "panda_link8");
  const Pose X = chain.toolPose(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(X.translation().x(), 0.088, 1e-12);
  EXPECT_NEAR(X.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(X.translation().z(), 0.333 + 0.316 + 0.384 - 0.107, 1e-12);
  EXPECT_NEAR(X.linear().col(2).z(), -1.0, 1e-12);
}

TEST(KinematicChainTest, ToolOffsetAndFixedTailAreAppended) {
  const auto robot = tandem_test::pandaDescription();
  const Pose X_tip_tool = tandem_test::xyzRpy(0.01, -0.02, 0.05, 0.1, 0.2, 0.3);
  const KinematicChain flange(robot, "panda_link0", "panda_link8");
  const KinematicChain tcp(robot, "panda_link0", "panda_hand_tcp", X_tip_tool);
  ASSERT_EQ(tcp.dof(), 7);
  std::mt19937_64 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = randomConfiguration(flange, rng);
    const Pose expected = flange.toolPose(q) * tandem_test::xyzRpy(0, 0, 0, 0, 0, -std::numbers::pi / 4) *
                          tandem_test::xyzRpy(0, 0, 0.1034) * X_tip_tool;
    expectPoseNear(tcp.toolPose(q), expected.matrix(), 1e-12);
  }
}

TEST(KinematicChainTest, PlanarArmMatchesClosedForm) {
  const double l1 = 1.0, l2 = 0.5;
  const auto robot = tandem_test::planarTwoLinkDescription(l1, l2);
  const KinematicChain chain(robot, "base", "tool");
  ASSERT_EQ(chain.dof(), 2);
  const Eigen::Vector2d q(std::numbers::pi / 6.0, std::numbers::pi / 3.0);
  const Pose X = chain.toolPose(q);
  // Elbow at (l1 cos 30°, l1 sin 30°); the tool 0.5 m further at 90°.
  EXPECT_NEAR(X.translation().x(), l1 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(X.translation().y(), l1 * 0.5 + l2, 1e-12);
  EXPECT_NEAR(X.translation().z(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(X.linear()(1, 0), X.linear()(0, 0)), std::numbers::pi / 2.0, 1e-12);

  // Closed-form Jacobian of the planar 2R arm: rows x, y and ω_z.
  const auto J = chain.jacobian(q);
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
  EXPECT_NEAR(J(0, 0), -l1 * s1 - l2 * s12, 1e-12);
  EXPECT_NEAR(J(0, 1), -l2 * s12, 1e-12);
  EXPECT_NEAR(J(1, 0), l1 * c1 + l2 * c12, 1e-12);
  EXPECT_NEAR(J(1, 1), l2 * c12, 1e-12);
  EXPECT_NEAR(J(5, 0), 1.0, 1e-12);
  EXPECT_NEAR(J(5, 1), 1.0, 1e-12);
  EXPECT_NEAR(J.row(2).norm() + J.row(3).norm() + J.row(4).norm(), 0.0, 1e-12);
}

TEST(KinematicChainTest, MixedChainFoldsFixedJointsAndSkipsBranches) {
  const auto robot = tandem_test::prismaticChainDescription();
  const KinematicChain chain(robot, "base", "tip");
  ASSERT_EQ(chain.dof(), 3);
  EXPECT_EQ(chain.jointNames(), (std::vector<std::string>{"shoulder", "slide", "wrist"}));
  // The continuous wrist gets ±2π.
  EXPECT_DOUBLE_EQ(chain.lowerLimits()(2), -2.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(chain.upperLimits()(2), 2.0 * std::numbers::pi);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = randomConfiguration(chain, rng);
    const Pose ref = naiveFk(robot, "base", "tip", {{"shoulder", q(0)}, {"slide", q(1)}, {"wrist", q(2)}});
    expectPoseNear(chain.toolPose(q), ref.matrix(), 1e-12);
  }
}

TEST(KinematicChainTest, SubChainStartsAtAnIntermediateLink) {
  const auto robot = tandem_test::pandaDescription();
  const KinematicChain full(robot, "panda_link0", "panda_link8");
  const KinematicChain lower(robot, "panda_link0", "panda_link3");
  const KinematicChain upper(robot, "panda_link3", "panda_link8");
  ASSERT_EQ(lower.dof(), 3);
  ASSERT_EQ(upper.dof(), 4);
  EXPECT_EQ(upper.jointNames().front(), "panda_joint4");
  std::mt19937_64 rng(5);
  const Eigen::VectorXd q = randomConfiguration(full, rng);
  const Pose composed = lower.toolPose(q.head(3)) * upper.toolPose(q.tail(4));
  expectPoseNear(full.toolPose(q), composed.matrix(), 1e-12);
  const KinematicChain empty(robot, "panda_link4", "panda_link4");
  EXPECT_EQ(empty.dof(), 0);
  expectPoseNear(empty.toolPose(Eigen::VectorXd(0)), Eigen::Matrix4d::Identity(), 0.0);
}

/// Central differences of the tool pose: linear velocity from the position,
/// angular velocity from log(R(q+h)·R(q−h)ᵀ) / 2h, both in the base frame.
tandem::planner::Jacobian finiteDifferenceJacobian(const KinematicChain& chain, const Eigen::VectorXd& q, double h) {
  tandem::planner::Jacobian J(6, chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp(i) += h;
    qm(i) -= h;
    const Pose Xp = chain.toolPose(qp), Xm = chain.toolPose(qm);
    J.col(i).head<3>() = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::AngleAxisd aa(Eigen::Matrix3d(Xp.linear() * Xm.linear().transpose()));
    J.col(i).tail<3>() = aa.angle() * aa.axis() / (2 * h);
  }
  return J;
}

TEST(KinematicChainTest, JacobianMatchesFiniteDifferences) {
  const auto panda = tandem_test::pandaDescription();
  const auto slider = tandem_test::prismaticChainDescription();
  const KinematicChain chains[] = {
      KinematicChain(panda, "panda_link0", "panda_hand_tcp", tandem_test::xyzRpy(0.02, 0, 0.03)),
      KinematicChain(slider, "base", "tip"), KinematicChain(tandem_test::planarTwoLinkDescription(), "base", "tool")};
  std::mt19937_64 rng(13);
  for (const KinematicChain& chain : chains) {
    for (int k = 0; k < 30; ++k) {
      const Eigen::VectorXd q = randomConfiguration(chain, rng);
      const auto J = chain.jacobian(q);
      const auto J_fd = finiteDifferenceJacobian(chain, q, 1e-6);
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-6) << chain.tipLink() << "\n" << J << "\n\n" << J_fd;
    }
  }
}

TEST(KinematicChainTest, ToolPoseAndJacobianAgreeWithSeparateCalls) {
  const auto robot = tandem_test::pandaDescription();
  const KinematicChain chain(robot, "panda_link0", "panda_link8");
  std::mt19937_64 rng(17);
  tandem::planner::Jacobian J;  // sized on first use, reused afterwards
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = randomConfiguration(chain, rng);
    const Pose X = chain.toolPoseAndJacobian(q, J);
    EXPECT_EQ(X.matrix(), chain.toolPose(q).matrix());
    EXPECT_EQ(J, chain.jacobian(q));
  }
}

TEST(KinematicChainTest, MimicJointFollowsLeaderOnChainAndFreezesOffChain) {
  auto robot = tandem_test::startRobot("mimic", "base");
  tandem_test::addJoint(robot, "a", tandem::twin::JointType::revolute, "base", "l1", Pose::Identity(),
                        Eigen::Vector3d::UnitZ(), -3, 3);
  auto& b = tandem_test::addJoint(robot, "b", tandem::twin::JointType::revolute, "l1", "l2",
                                  tandem_test::xyzRpy(1, 0, 0), Eigen::Vector3d::UnitZ(), -3, 3);
  b.mimic = tandem::twin::Mimic{"a", 2.0, 0.1};
  tandem_test::addJoint(robot, "tool", tandem::twin::JointType::fixed, "l2", "tip", tandem_test::xyzRpy(0.5, 0, 0));
  const KinematicChain chain(robot, "base", "tip");
  ASSERT_EQ(chain.dof(), 1);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.4);
  const Pose X = chain.toolPose(q);
  const double t2 = 0.4 + (2.0 * 0.4 + 0.1);
  EXPECT_NEAR(X.translation().x(), std::cos(0.4) + 0.5 * std::cos(t2), 1e-12);
  EXPECT_NEAR(X.translation().y(), std::sin(0.4) + 0.5 * std::sin(t2), 1e-12);
  const auto J_fd = finiteDifferenceJacobian(chain, q, 1e-6);
  EXPECT_LT((chain.jacobian(q) - J_fd).cwiseAbs().maxCoeff(), 1e-6);

  // panda_finger_joint2 mimics panda_finger_joint1, which is off this chain.
  const auto panda = tandem_test::pandaDescription();
  EXPECT_EQ(KinematicChain(panda, "panda_link0", "panda_rightfinger").dof(), 7);
  const KinematicChain left(panda, "panda_link0", "panda_leftfinger");
  ASSERT_EQ(left.dof(), 8);
  EXPECT_EQ(left.jointNames().back(), "panda_finger_joint1");
  EXPECT_EQ(left.upperLimits()(7), 0.04);
}

TEST(KinematicChainTest, JointPositionsRoundTripByName) {
  const auto robot = tandem_test::pandaDescription();
  const KinematicChain chain(robot, "panda_link0", "panda_link8");
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.1, -0.2, 0.3, -1.5, 0.5, 1.2, -0.7).finished();
  auto named = chain.toJointPositions(q);
  ASSERT_EQ(named.size(), 7u);
  EXPECT_EQ(named.at("panda_joint4"), -1.5);
  named["panda_finger_joint1"] = 0.02;  // extra names are ignored
  EXPECT_EQ(chain.fromJointPositions(named), q);

  named.erase("panda_joint6");
  try {
    (void)chain.fromJointPositions(named);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("panda_joint6"), std::string::npos) << e.what();
  }
  const Eigen::VectorXd with_zero = chain.fromJointPositions(named, MissingJoint::zero);
  EXPECT_EQ(with_zero(5), 0.0);
  EXPECT_EQ(with_zero(4), 0.5);
}

TEST(KinematicChainTest, WithinLimitsChecksEveryJointWithTolerance) {
  const auto robot = tandem_test::pandaDescription();
  const KinematicChain chain(robot, "panda_link0", "panda_link8");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  EXPECT_FALSE(chain.withinLimits(q));  // q4 = 0 is above its upper limit −0.0698
  q(3) = -1.0;
  EXPECT_TRUE(chain.withinLimits(q));
  q(5) = -0.0175 - 1e-10;
  EXPECT_TRUE(chain.withinLimits(q));
  EXPECT_FALSE(chain.withinLimits(q, 0.0));
  EXPECT_FALSE(chain.withinLimits(Eigen::VectorXd::Zero(6)));
  EXPECT_TRUE(chain.withinLimits(chain.clampToLimits(Eigen::VectorXd::Constant(7, 10.0)), 0.0));
}

void expectInvalidArgumentMentioning(const std::function<void()>& f, const std::vector<std::string>& words) {
  try {
    f();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    for (const auto& w : words) {
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what() << " lacks " << w;
    }
  }
}

TEST(KinematicChainTest, InvalidBaseOrTipThrowsNamingTheLinks) {
  const auto robot = tandem_test::pandaDescription();
  // Reversed: the tip is an ancestor of the base, not the other way round.
  expectInvalidArgumentMentioning([&] { KinematicChain(robot, "panda_link8", "panda_link0"); },
                                  {"panda_link8", "panda_link0"});
  // Sibling branches: no path from one finger to the other.
  expectInvalidArgumentMentioning([&] { KinematicChain(robot, "panda_leftfinger", "panda_rightfinger"); },
                                  {"panda_leftfinger", "panda_rightfinger"});
  expectInvalidArgumentMentioning([&] { KinematicChain(robot, "panda_link0", "no_such_link"); }, {"no_such_link"});
  expectInvalidArgumentMentioning([&] { KinematicChain(robot, "nowhere", "panda_link8"); }, {"nowhere"});
}

TEST(KinematicChainTest, WrongSizedQThrows) {
  const auto robot = tandem_test::pandaDescription();
  const KinematicChain chain(robot, "panda_link0", "panda_link8");
  EXPECT_THROW((void)chain.toolPose(Eigen::VectorXd::Zero(6)), std::invalid_argument);
  EXPECT_THROW((void)chain.jacobian(Eigen::VectorXd::Zero(8)), std::invalid_argument);
}

}  // namespace
