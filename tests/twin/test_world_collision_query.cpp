// RobotCollisionQuery, the planner's lean collision path: it agrees with
// World::robotContacts, leaves the world unchanged, follows its spec, sees
// later changes of the world and checks the held object.
#include <tandem/twin/world.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

namespace tandem::twin {
namespace {

using world_test::kCubeRestZ;
using world_test::kTableTopZ;

Eigen::VectorXd armVector(const JointPositions& q) {
  const auto names = tandem_test::pandaArmJoints();
  Eigen::VectorXd v(static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) v[static_cast<Eigen::Index>(i)] = q.at(names[i]);
  return v;
}

RobotCollisionQuerySpec armSpec(double margin = 0.0, std::set<std::string> ignore = {}) {
  RobotCollisionQuerySpec spec;
  spec.joints = tandem_test::pandaArmJoints();
  spec.margin = margin;
  spec.ignore = std::move(ignore);
  return spec;
}

// The Panda's arm joints drawn uniformly within their limits.
JointPositions randomArm(const RobotDescription& robot, std::mt19937_64& rng) {
  JointPositions q;
  for (const auto& name : tandem_test::pandaArmJoints()) {
    const Joint& j = *robot.findJoint(name);
    q[name] = std::uniform_real_distribution<double>(j.limits.lower, j.limits.upper)(rng);
  }
  return q;
}

TEST(RobotCollisionQueryTest, AgreesWithRobotContactsOnRandomConfigurations) {
  // The reference is World::robotContacts on the same state; both use
  // Bullet's GJK/EPA, so they agree except within a hair of touching.
  World world(tandem_test::demoScenario().scene);
  RobotCollisionQuery query(world, armSpec());
  World reference(world.scene());
  std::mt19937_64 rng(5);
  const RobotDescription& robot = *world.scene().robot.description;
  int colliding = 0, free = 0, disagreements = 0;
  for (int k = 0; k < 400; ++k) {
    const JointPositions q = randomArm(robot, rng);
    reference.setJointPositions(q);
    const bool expected = reference.robotInCollision();
    const bool fast = query.inCollision(armVector(q));
    if (expected != fast) {
      // Only a grazing pair may differ: with 0.5 mm either way both agree.
      ++disagreements;
      EXPECT_TRUE(reference.robotInCollision(0.0005)) << "k = " << k;
      EXPECT_FALSE(reference.robotInCollision(-0.0005)) << "k = " << k;
    }
    (expected ? colliding : free)++;
  }
  EXPECT_GT(colliding, 40);  // both outcomes are well represented
  EXPECT_GT(free, 40);
  EXPECT_LE(disagreements, 2);
}

TEST(RobotCollisionQueryTest, LeavesTheWorldUnchanged) {
  World world(tandem_test::tableScene());
  const JointPositions before = world.jointPositions();
  RobotCollisionQuery query(world, armSpec());
  // The TCP 4 cm below the table top: in collision, yet the world's arm stays put.
  const Scene& scene = world.scene();
  const Eigen::VectorXd q =
      armVector(tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, 0.70})));
  EXPECT_TRUE(query.inCollision(q));
  EXPECT_EQ(world.jointPositions(), before);
  EXPECT_FALSE(world.robotInCollision());
  const auto pair = query.firstCollision(q);
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->first.rfind("robot/", 0), 0u);
  EXPECT_FALSE(query.inCollision(armVector(tandem_test::pandaReady())));
}

TEST(RobotCollisionQueryTest, IgnoreAndMarginFollowTheSpec) {
  World world(tandem_test::tableScene());
  const Scene& scene = world.scene();
  const Eigen::VectorXd deep =
      armVector(tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, 0.70})));
  EXPECT_FALSE(RobotCollisionQuery(world, armSpec(0.0, {"support/table"})).inCollision(deep));
  // Finger tips 1 cm above the table: free at margin 0, in contact at 2 cm.
  const Eigen::VectorXd above =
      armVector(tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, kTableTopZ + 0.009 + 0.01})));
  EXPECT_FALSE(RobotCollisionQuery(world, armSpec(0.0)).inCollision(above));
  EXPECT_TRUE(RobotCollisionQuery(world, armSpec(0.02)).inCollision(above));
  // Finger tips 2 mm into the table: tolerated by a −5 mm margin.
  const Eigen::VectorXd shallow = armVector(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, kTableTopZ + 0.009 - 0.002})));
  EXPECT_TRUE(RobotCollisionQuery(world, armSpec(0.0)).inCollision(shallow));
  EXPECT_FALSE(RobotCollisionQuery(world, armSpec(-0.005)).inCollision(shallow));
}

TEST(RobotCollisionQueryTest, SeesObjectsMovedAfterItWasBuilt) {
  World world(tandem_test::tableScene());
  RobotCollisionQuery query(world, armSpec());
  const Eigen::VectorXd ready = armVector(tandem_test::pandaReady());
  ASSERT_FALSE(query.inCollision(ready));
  // Put the cube where the hand is.
  world.setObjectPose("cube", world.linkPose("panda_hand"));
  EXPECT_TRUE(query.inCollision(ready));
  const auto pair = query.firstCollision(ready);
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->second, "object/cube");
}

TEST(RobotCollisionQueryTest, HeldLargeHullAgreesWithRobotContacts) {
  // The bottle's hull has far more vertices than the query's proxy keeps,
  // so its checks go through the conservative proxy first: the answers must
  // still be the full hull's.
  World world(tandem_test::demoScenario().scene);
  world.setObjectPose("bottle", world.linkPose("panda_hand_tcp") * Eigen::Translation3d(0, 0, 0.06));
  world.attachObject("bottle", "panda_hand_tcp");
  const std::unique_ptr<World> reference = world.clone();
  RobotCollisionQuery query(world, armSpec());
  std::mt19937_64 rng(11);
  const RobotDescription& robot = *world.scene().robot.description;
  int colliding = 0, free = 0, disagreements = 0;
  for (int k = 0; k < 300; ++k) {
    const JointPositions q = randomArm(robot, rng);
    reference->setJointPositions(q);
    const bool expected = reference->robotInCollision();
    if (expected != query.inCollision(armVector(q))) {
      ++disagreements;
      EXPECT_TRUE(reference->robotInCollision(0.0005)) << "k = " << k;
      EXPECT_FALSE(reference->robotInCollision(-0.0005)) << "k = " << k;
    }
    (expected ? colliding : free)++;
  }
  EXPECT_GT(colliding, 30);
  EXPECT_GT(free, 30);
  EXPECT_LE(disagreements, 2);
}

TEST(RobotCollisionQueryTest, HeldObjectIsCheckedAgainstTheWorldAndTheArm) {
  World world(tandem_test::tableScene());
  // Hold the cube 10 cm below the TCP of the ready pose.
  world.setObjectPose("cube", world.linkPose("panda_hand_tcp") * Eigen::Translation3d(0, 0, 0.10));
  world.attachObject("cube", "panda_hand_tcp");
  RobotCollisionQuery query(world, armSpec());
  const Scene& scene = world.scene();
  EXPECT_FALSE(query.inCollision(armVector(tandem_test::pandaReady())));
  // TCP 6 cm above the table: the hand is clear, the held cube (centre 10 cm
  // below the TCP, 2.5 cm half size) is in the table.
  const Eigen::VectorXd low =
      armVector(tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, kTableTopZ + 0.06})));
  const auto pair = query.firstCollision(low);
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->first, "object/cube");
  EXPECT_EQ(pair->second, "support/table");
  world.detachObject();
  world.setObjectPose("cube", makePose({0.45, -0.3, kCubeRestZ}));
  EXPECT_FALSE(query.inCollision(low));
}

TEST(RobotCollisionQueryTest, SkippedPairsAndBadNames) {
  World world(tandem_test::tableScene());
  EXPECT_THROW(RobotCollisionQuery(world, RobotCollisionQuerySpec{{"no_such_joint"}, {}, {}, 0.0}),
               std::invalid_argument);
  RobotCollisionQuerySpec bad_pair = armSpec();
  bad_pair.skipped_link_pairs = {{"panda_link1", "no_such_link"}};
  EXPECT_THROW(RobotCollisionQuery(world, bad_pair), std::invalid_argument);
  RobotCollisionQuery query(world, armSpec());
  EXPECT_THROW((void)query.inCollision(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  const std::size_t all = query.pairCount();
  RobotCollisionQuerySpec skip = armSpec();
  skip.skipped_link_pairs = {{"panda_link1", "panda_link5"}};
  RobotCollisionQuery fewer(world, skip);
  EXPECT_EQ(fewer.pairCount(), all - 1);
}

}  // namespace
}  // namespace tandem::twin
