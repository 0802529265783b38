// RobotDescription and forward kinematics on a small hand-built tree:
// linkPoses() against poses worked out by hand (revolute, prismatic, fixed,
// mimic and continuous joints), jointMotion(), activeJointNames() and the
// lookups.
#include <tandem/twin/robot_description.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tandem::twin {
namespace {

constexpr double kTol = 1e-12;
constexpr double kPi = std::numbers::pi;

Pose translation(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Joint makeJoint(const std::string& name, JointType type, const std::string& parent, const std::string& child,
                const Pose& origin, const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ()) {
  Joint j;
  j.name = name;
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.origin = origin;
  j.axis = axis;
  j.limits = {-kPi, kPi, 1.0, 10.0};
  return j;
}

// base ── j_rev (revolute about z; origin (0.1, 0, 0.2), then Rx(π/2)) ── l1
//   l1 ── j_pri (prismatic along the unnormalised axis (1, 1, 0); origin (0, 0.3, 0)) ── l2
//     l2 ── j_fix (fixed; origin (0, 0, 0.05)) ── tool
//   l1 ── j_mim (revolute about x, mimics j_rev: 2·q − π/2; origin (0, −0.1, 0)) ── l3
// base ── j_cont (continuous about y; origin (0, 0, 1)) ── l4
RobotDescription smallTree() {
  RobotDescription r;
  r.name = "small";
  r.root_link = "base";
  for (const char* name : {"base", "l1", "l2", "tool", "l3", "l4"}) {
    Link l;
    l.name = name;
    r.links.push_back(l);
  }
  Pose rev_origin = translation(0.1, 0.0, 0.2);
  rev_origin.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  r.joints.push_back(makeJoint("j_rev", JointType::revolute, "base", "l1", rev_origin));
  r.joints.push_back(makeJoint("j_pri", JointType::prismatic, "l1", "l2", translation(0.0, 0.3, 0.0), {1.0, 1.0, 0.0}));
  r.joints.push_back(makeJoint("j_fix", JointType::fixed, "l2", "tool", translation(0.0, 0.0, 0.05)));
  Joint mim =
      makeJoint("j_mim", JointType::revolute, "l1", "l3", translation(0.0, -0.1, 0.0), Eigen::Vector3d::UnitX());
  mim.mimic = Mimic{"j_rev", 2.0, -kPi / 2};
  r.joints.push_back(mim);
  r.joints.push_back(
      makeJoint("j_cont", JointType::continuous, "base", "l4", translation(0.0, 0.0, 1.0), Eigen::Vector3d::UnitY()));
  return r;
}

Eigen::Matrix3d columns(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

void expectPose(const Pose& actual, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  EXPECT_LT((actual.translation() - p).norm(), kTol)
      << "translation " << actual.translation().transpose() << " expected " << p.transpose();
  EXPECT_LT((actual.linear() - R).norm(), kTol) << "rotation\n" << actual.linear() << "\nexpected\n" << R;
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

// --- linkPoses -------------------------------------------------------------

TEST(LinkPosesTest, HandComputedPosesForEveryJointKind) {
  const RobotDescription r = smallTree();
  // j_rev = π/2; j_pri = √2·0.1 so l2 moves by (0.1, 0.1, 0) in l1; j_cont = π/2.
  const JointPositions q{{"j_rev", kPi / 2}, {"j_pri", std::sqrt(2.0) * 0.1}, {"j_cont", kPi / 2}};
  const auto poses = linkPoses(r, q, Pose::Identity());
  ASSERT_EQ(poses.size(), 6u);

  expectPose(poses.at("base"), Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  // Rx(π/2)·Rz(π/2): x1 = z_W, y1 = −x_W, z1 = −y_W.
  const Eigen::Matrix3d R1 = columns(kZ, -kX, -kY);
  expectPose(poses.at("l1"), {0.1, 0.0, 0.2}, R1);
  // (0.1, 0, 0.2) + R1·(0.1, 0.4, 0) = (0.1 − 0.4, 0, 0.2 + 0.1).
  expectPose(poses.at("l2"), {-0.3, 0.0, 0.3}, R1);
  // + R1·(0, 0, 0.05) = −0.05 along y_W.
  expectPose(poses.at("tool"), {-0.3, -0.05, 0.3}, R1);
  // Mimic value 2·(π/2) − π/2 = π/2 about x: R1·Rx(π/2) has columns z_W, −y_W, x_W;
  // position (0.1, 0, 0.2) + R1·(0, −0.1, 0) = (0.2, 0, 0.2).
  expectPose(poses.at("l3"), {0.2, 0.0, 0.2}, columns(kZ, -kY, kX));
  // Ry(π/2): x4 = −z_W, y4 = y_W, z4 = x_W.
  expectPose(poses.at("l4"), {0.0, 0.0, 1.0}, columns(-kZ, kY, kX));
}

TEST(LinkPosesTest, MissingJointsAreTakenAtZeroAndMimicKeepsItsOffset) {
  const RobotDescription r = smallTree();
  const auto poses = linkPoses(r, {}, Pose::Identity());
  // Rx(π/2): x1 = x_W, y1 = z_W, z1 = −y_W.
  const Eigen::Matrix3d R1 = columns(kX, kZ, -kY);
  expectPose(poses.at("l1"), {0.1, 0.0, 0.2}, R1);
  expectPose(poses.at("l2"), {0.1, 0.0, 0.5}, R1);
  // The mimic joint sits at its offset −π/2 about x1 = x_W: R1·Rx(−π/2) = I.
  expectPose(poses.at("l3"), {0.1, 0.0, 0.1}, Eigen::Matrix3d::Identity());
  expectPose(poses.at("l4"), {0.0, 0.0, 1.0}, Eigen::Matrix3d::Identity());
}

TEST(LinkPosesTest, MimicFollowsItsLeaderWithMultiplierAndOffset) {
  const RobotDescription r = smallTree();
  for (const double q_rev : {-1.0, 0.3, 2.0}) {
    const auto poses = linkPoses(r, {{"j_rev", q_rev}}, Pose::Identity());
    const Pose X_l1_l3 = poses.at("l1").inverse() * poses.at("l3");
    const double expected = 2.0 * q_rev - kPi / 2;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(expected, kX).toRotationMatrix();
    expectPose(X_l1_l3, {0.0, -0.1, 0.0}, R);
  }
}

TEST(LinkPosesTest, ValueForAMimicJointItselfIsIgnored) {
  const RobotDescription r = smallTree();
  const auto with = linkPoses(r, {{"j_rev", 0.4}, {"j_mim", 1.0}}, Pose::Identity());
  const auto without = linkPoses(r, {{"j_rev", 0.4}}, Pose::Identity());
  EXPECT_LT((with.at("l3").matrix() - without.at("l3").matrix()).norm(), kTol);
}

TEST(LinkPosesTest, RootPoseMovesTheWholeTreeRigidly) {
  const RobotDescription r = smallTree();
  const JointPositions q{{"j_rev", 0.7}, {"j_pri", 0.2}, {"j_cont", -1.1}};
  Pose X_W_root = translation(1.0, -2.0, 0.5);
  X_W_root.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const auto local = linkPoses(r, q, Pose::Identity());
  const auto world = linkPoses(r, q, X_W_root);
  for (const auto& [link, X] : local) {
    EXPECT_LT(((X_W_root * X).matrix() - world.at(link).matrix()).norm(), kTol) << link;
  }
}

TEST(LinkPosesTest, JointNamesNotInTheRobotAreIgnored) {
  const RobotDescription r = smallTree();
  const auto a = linkPoses(r, {{"j_rev", 0.5}}, Pose::Identity());
  const auto b = linkPoses(r, {{"j_rev", 0.5}, {"no_such_joint", 3.0}}, Pose::Identity());
  for (const auto& [link, X] : a) EXPECT_LT((X.matrix() - b.at(link).matrix()).norm(), kTol) << link;
}

// --- jointMotion -----------------------------------------------------------

TEST(JointMotionTest, RevoluteRotatesAboutTheNormalisedAxis) {
  Joint j = makeJoint("j", JointType::revolute, "a", "b", Pose::Identity(), {0.0, 0.0, 2.0});
  const Pose X = jointMotion(j, 0.3);
  EXPECT_LT(X.translation().norm(), kTol);
  EXPECT_LT((X.linear() - Eigen::AngleAxisd(0.3, kZ).toRotationMatrix()).norm(), kTol);
}

TEST(JointMotionTest, ContinuousBehavesAsRevolute) {
  Joint j = makeJoint("j", JointType::continuous, "a", "b", Pose::Identity(), {0.0, 1.0, 0.0});
  const Pose X = jointMotion(j, 4.0);  // beyond π: no wrapping or clamping
  EXPECT_LT((X.linear() - Eigen::AngleAxisd(4.0, kY).toRotationMatrix()).norm(), kTol);
  EXPECT_LT(X.translation().norm(), kTol);
}

TEST(JointMotionTest, PrismaticTranslatesAlongTheNormalisedAxis) {
  Joint j = makeJoint("j", JointType::prismatic, "a", "b", Pose::Identity(), {0.0, 3.0, 4.0});
  const Pose X = jointMotion(j, 0.5);
  EXPECT_LT((X.translation() - Eigen::Vector3d(0.0, 0.3, 0.4)).norm(), kTol);
  EXPECT_LT((X.linear() - Eigen::Matrix3d::Identity()).norm(), kTol);
}

TEST(JointMotionTest, FixedAndFloatingJointsDoNotMove) {
  for (const JointType type : {JointType::fixed, JointType::floating, JointType::planar}) {
    Joint j = makeJoint("j", type, "a", "b", translation(1, 2, 3));
    EXPECT_LT((jointMotion(j, 0.8).matrix() - Eigen::Matrix4d::Identity()).norm(), kTol);
  }
}

TEST(JointMotionTest, ZeroValueIsIdentity) {
  for (const JointType type : {JointType::revolute, JointType::continuous, JointType::prismatic}) {
    Joint j = makeJoint("j", type, "a", "b", translation(1, 2, 3), {1.0, -2.0, 0.5});
    EXPECT_LT((jointMotion(j, 0.0).matrix() - Eigen::Matrix4d::Identity()).norm(), kTol);
  }
}

// --- names and lookups -----------------------------------------------------

TEST(RobotDescriptionTest, ActiveJointNamesExcludeMimicAndFixedJointsInOrder) {
  const RobotDescription r = smallTree();
  EXPECT_EQ(r.activeJointNames(), (std::vector<std::string>{"j_rev", "j_pri", "j_cont"}));
}

TEST(RobotDescriptionTest, MovableIsTrueOnlyForRevoluteContinuousAndPrismatic) {
  EXPECT_TRUE(makeJoint("a", JointType::revolute, "p", "c", Pose::Identity()).movable());
  EXPECT_TRUE(makeJoint("a", JointType::continuous, "p", "c", Pose::Identity()).movable());
  EXPECT_TRUE(makeJoint("a", JointType::prismatic, "p", "c", Pose::Identity()).movable());
  EXPECT_FALSE(makeJoint("a", JointType::fixed, "p", "c", Pose::Identity()).movable());
  EXPECT_FALSE(makeJoint("a", JointType::floating, "p", "c", Pose::Identity()).movable());
  EXPECT_FALSE(makeJoint("a", JointType::planar, "p", "c", Pose::Identity()).movable());
}

TEST(RobotDescriptionTest, FindLinkAndFindJointReturnTheNamedElementOrNull) {
  const RobotDescription r = smallTree();
  ASSERT_NE(r.findLink("l3"), nullptr);
  EXPECT_EQ(r.findLink("l3")->name, "l3");
  EXPECT_EQ(r.findLink("nope"), nullptr);
  ASSERT_NE(r.findJoint("j_pri"), nullptr);
  EXPECT_EQ(r.findJoint("j_pri")->type, JointType::prismatic);
  EXPECT_EQ(r.findJoint("l1"), nullptr);  // a link name is not a joint name
  EXPECT_EQ(r.findJoint("nope"), nullptr);
}

TEST(RobotDescriptionTest, ParentJointIsTheJointWhoseChildIsTheLink) {
  const RobotDescription r = smallTree();
  EXPECT_EQ(r.parentJoint("base"), nullptr);
  ASSERT_NE(r.parentJoint("l2"), nullptr);
  EXPECT_EQ(r.parentJoint("l2")->name, "j_pri");
  ASSERT_NE(r.parentJoint("tool"), nullptr);
  EXPECT_EQ(r.parentJoint("tool")->name, "j_fix");
  ASSERT_NE(r.parentJoint("l3"), nullptr);
  EXPECT_EQ(r.parentJoint("l3")->parent_link, "l1");
  EXPECT_EQ(r.parentJoint("nope"), nullptr);
}

}  // namespace
}  // namespace tandem::twin
