// RobotCollisionQuery on a cluttered table (tandem_test/clutter_scene.hpp,
// 40 objects): its culls (world boxes, oriented boxes, the pair that
// collided last tried first) must not change an answer, at a margin of 0,
// a 5 mm clearance and a 2 mm tolerated penetration. The reference is
// World::robotContacts on the same state.
#include <tandem/twin/world.hpp>
#include <tandem_test/clutter_scene.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <random>

namespace tandem::twin {
namespace {

TEST(RobotCollisionQueryClutter, AgreesWithRobotContactsAmongFortyObjects) {
  World world(tandem_test::clutteredScenario(40).scene);
  World reference(world.scene());
  const std::vector<std::string> names = tandem_test::pandaArmJoints();
  const RobotDescription& robot = *world.scene().robot.description;
  for (const double margin : {0.0, 0.005, -0.002}) {
    RobotCollisionQuerySpec spec;
    spec.joints = names;
    spec.margin = margin;
    RobotCollisionQuery query(world, spec);
    std::mt19937_64 rng(11);
    int colliding = 0, free = 0, disagreements = 0;
    for (int k = 0; k < 300; ++k) {
      JointPositions q;
      Eigen::VectorXd v(static_cast<Eigen::Index>(names.size()));
      for (std::size_t i = 0; i < names.size(); ++i) {
        const Joint& j = *robot.findJoint(names[i]);
        q[names[i]] = std::uniform_real_distribution<double>(j.limits.lower, j.limits.upper)(rng);
        v[static_cast<Eigen::Index>(i)] = q[names[i]];
      }
      reference.setJointPositions(q);
      const bool expected = reference.robotInCollision(margin);
      if (expected != query.inCollision(v)) {
        // Only a grazing pair may differ: with 0.5 mm either way both agree.
        ++disagreements;
        EXPECT_TRUE(reference.robotInCollision(margin + 0.0005)) << "margin " << margin << ", k = " << k;
        EXPECT_FALSE(reference.robotInCollision(margin - 0.0005)) << "margin " << margin << ", k = " << k;
      }
      (expected ? colliding : free)++;
    }
    EXPECT_GT(colliding, 30) << "margin " << margin;  // both outcomes are well represented
    EXPECT_GT(free, 30) << "margin " << margin;
    EXPECT_LE(disagreements, 2) << "margin " << margin;
  }
}

}  // namespace
}  // namespace tandem::twin
