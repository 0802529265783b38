// The planning collision checker: never-colliding pairs, self-collision, the
// held object, thread-safe clones, and collision-aware IK.
#include <tandem/planner/collision/collision_aware_ik.hpp>
#include <tandem/planner/collision/collision_checker.hpp>
#include <tandem/planner/collision/never_colliding.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/motion_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

/// Never-colliding pairs of the Panda, computed once for the file (2000
/// samples keep the suite fast; the planner uses 10 000).
const tp::NeverCollidingPairs& pandaPairs() {
  static const tp::NeverCollidingPairs pairs = [] {
    tp::NeverCollidingOptions o;
    o.samples = 2000;
    o.seed = 3;
    return tp::computeNeverCollidingPairs(tt::World(tandem_test::tableScene()), o);
  }();
  return pairs;
}

bool disabled(const tp::NeverCollidingPairs& p, const std::string& a, const std::string& b) {
  return std::any_of(p.disabled.begin(), p.disabled.end(), [&](const tp::LinkPair& l) {
    return (l.link_a == a && l.link_b == b) || (l.link_a == b && l.link_b == a);
  });
}

std::string link(const std::string& body) { return body.substr(std::string("robot/").size()); }

tt::JointPositions randomArm(const tp::KinematicChain& chain, std::mt19937_64& rng) {
  return chain.toJointPositions(tandem_test::randomConfiguration(chain, rng));
}

}  // namespace

TEST(NeverCollidingPairs, SameSeedGivesTheSamePairs) {
  tp::NeverCollidingOptions o;
  o.samples = 2000;
  o.seed = 3;
  const auto again = tp::computeNeverCollidingPairs(tt::World(tandem_test::tableScene()), o);
  EXPECT_EQ(again.disabled, pandaPairs().disabled);
  EXPECT_EQ(again.seen_colliding, pandaPairs().seen_colliding);
  EXPECT_EQ(again.samples, 2000);
}

TEST(NeverCollidingPairs, NeverIncludesAPairSeenColliding) {
  const auto& p = pandaPairs();
  // 11 links with geometry: 55 pairs, 10 adjacent or siblings; most of the
  // rest can never touch.
  EXPECT_GT(p.disabled.size(), 20u);
  for (const auto& d : p.disabled) {
    if (d.reason == tp::DisabledReason::never) {
      EXPECT_EQ(d.collisions, 0) << d.link_a << "–" << d.link_b;
      for (const auto& s : p.seen_colliding) EXPECT_FALSE(s.link_a == d.link_a && s.link_b == d.link_b);
    } else {
      EXPECT_GE(d.collisions, 0.95 * p.samples) << d.link_a << "–" << d.link_b;
    }
  }
  // Adjacent links and sibling fingers are World's and are not listed.
  EXPECT_FALSE(disabled(p, "panda_leftfinger", "panda_rightfinger"));
  EXPECT_FALSE(disabled(p, "panda_link1", "panda_link2"));
  for (const auto& s : p.seen_colliding) EXPECT_FALSE(s.link_a == "panda_link3" && s.link_b == "panda_link4");
  // Links far apart along the arm cannot touch: the base and the forearm.
  EXPECT_TRUE(disabled(p, "panda_link0", "panda_link3"));
  // The hand can reach the shoulder: never disabled.
  EXPECT_FALSE(disabled(p, "panda_link1", "panda_hand"));
}

TEST(NeverCollidingPairs, IndependentSamplesNeverSeeADisabledNeverPairCollide) {
  // The reference check (World::robotContacts) on fresh samples of another seed.
  tt::World world(tandem_test::tableScene());
  const tp::KinematicChain chain = tandem_test::armChain(world.scene());
  std::mt19937_64 rng(77);
  int self_contacts = 0;
  for (int k = 0; k < 600; ++k) {
    world.setJointPositions(randomArm(chain, rng));
    for (const auto& c : world.robotContacts()) {
      if (c.body_b.rfind("robot/", 0) != 0) continue;
      ++self_contacts;
      const auto& d = pandaPairs().disabled;
      const auto it = std::find_if(d.begin(), d.end(), [&](const tp::LinkPair& l) {
        return (l.link_a == link(c.body_a) && l.link_b == link(c.body_b)) ||
               (l.link_b == link(c.body_a) && l.link_a == link(c.body_b));
      });
      EXPECT_TRUE(it == d.end() || it->reason != tp::DisabledReason::never) << c.body_a << " " << c.body_b;
    }
  }
  EXPECT_GT(self_contacts, 10);  // the samples do exercise self-collision
}

TEST(NeverCollidingPairs, BadOptionsThrow) {
  const tt::World world(tandem_test::tableScene());
  EXPECT_THROW((void)tp::computeNeverCollidingPairs(world, {0, 0.95, 0}), std::invalid_argument);
  EXPECT_THROW((void)tp::computeNeverCollidingPairs(world, {10, 1.5, 0}), std::invalid_argument);
}

TEST(CollisionChecker, DetectsSelfCollision) {
  // Every sample in which the reference sees two links touch (a pair the
  // checker does not skip) is rejected by the checker, with the world's
  // other bodies ignored so that only self contacts count.
  const tt::Scene scene = tandem_test::tableScene();
  tt::World reference(scene);
  auto pairs = std::make_shared<const tp::NeverCollidingPairs>(pandaPairs());
  tp::CollisionChecker checker(reference, tandem_test::armChain(scene), pairs);
  std::set<std::string> others{"floor", "support/table", "object/cube", "human/alice"};
  checker.arm().setIgnored(others);
  std::mt19937_64 rng(9);
  int self = 0;
  for (int k = 0; k < 800; ++k) {
    const Eigen::VectorXd q = tandem_test::randomConfiguration(checker.chain(), rng);
    reference.setJointPositions(checker.chain().toJointPositions(q));
    bool touching = false;
    for (const auto& c : reference.robotContacts(-0.001, others)) {
      touching = touching || !disabled(*pairs, link(c.body_a), link(c.body_b));
    }
    if (!touching) continue;
    ++self;
    EXPECT_FALSE(checker.valid(q)) << "sample " << k;
    const auto pair = checker.firstCollision(q);
    ASSERT_TRUE(pair.has_value());
    EXPECT_EQ(pair->second.rfind("robot/", 0), 0u) << pair->second;
  }
  EXPECT_GT(self, 10);
}

TEST(CollisionChecker, HeldObjectCollidesWithTheTableAndTheArmButNotWithItsGripper) {
  const tt::Scene scene = tandem_test::tableScene();
  tt::World world(scene);
  tp::CollisionChecker checker(world, tandem_test::armChain(scene));
  tt::World& w = checker.world();
  const Eigen::VectorXd ready = checker.chain().fromJointPositions(tandem_test::pandaReady(), tp::MissingJoint::zero);
  // Held between the fingers: touching its own gripper is fine.
  w.setObjectPose("cube", w.linkPose("panda_hand_tcp"));
  w.attachObject("cube", "panda_hand_tcp");
  EXPECT_TRUE(checker.valid(ready));
  // The TCP 2 cm above the table: the hand is clear, the cube (2.5 cm half size) is not.
  const Eigen::VectorXd low = checker.chain().fromJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, tandem_test::kTableTopZ + 0.02})));
  const auto pair = checker.firstCollision(low);
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(*pair, std::make_pair(std::string("object/cube"), std::string("support/table")));
  w.detachObject();
  w.setObjectPose("cube", tt::makePose({0.45, -0.3, 0.765}));
  EXPECT_TRUE(checker.valid(low));
  // Held against the forearm (panda_link5's origin) it collides with the arm.
  w.setObjectPose("cube", w.linkPose("panda_link5"));
  w.attachObject("cube", "panda_hand_tcp");
  const auto arm = checker.firstCollision(ready);
  ASSERT_TRUE(arm.has_value());
  EXPECT_EQ(arm->first.rfind("robot/panda_link", 0), 0u) << arm->first;
  EXPECT_EQ(arm->second, "object/cube");
}

TEST(CollisionChecker, ClonesOnTwoThreadsAgreeWithOneThread) {
  const tt::Scene scene = tandem_test::demoScenario().scene;
  tp::CollisionChecker checker(tt::World(scene), tandem_test::armChain(scene),
                               std::make_shared<const tp::NeverCollidingPairs>(pandaPairs()));
  std::mt19937_64 rng(21);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 600; ++k) qs.push_back(tandem_test::randomConfiguration(checker.chain(), rng));
  std::vector<char> single;
  for (const auto& q : qs) single.push_back(checker.valid(q));
  auto a = checker.clone();
  auto b = checker.clone();
  std::vector<char> ra(qs.size()), rb(qs.size());
  std::thread ta([&] {
    for (std::size_t k = 0; k < qs.size(); ++k) ra[k] = a->valid(qs[k]);
  });
  std::thread tb([&] {
    for (std::size_t k = qs.size(); k-- > 0;) rb[k] = b->valid(qs[k]);  // the other order
  });
  ta.join();
  tb.join();
  EXPECT_EQ(ra, single);
  EXPECT_EQ(rb, single);
  const auto colliding = std::count(single.begin(), single.end(), 0);
  EXPECT_GT(colliding, 50);
  EXPECT_LT(colliding, 550);
}

TEST(CollisionChecker, CloneKeepsIgnoresMarginAndHeldObject) {
  const tt::Scene scene = tandem_test::tableScene();
  tp::CollisionChecker checker(tt::World(scene), tandem_test::armChain(scene));
  const Eigen::VectorXd deep = checker.chain().fromJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, 0.70})));
  EXPECT_FALSE(checker.valid(deep));
  checker.arm().setIgnored({"support/table"});
  EXPECT_TRUE(checker.valid(deep));
  auto copy = checker.clone();
  EXPECT_TRUE(copy->valid(deep));
  copy->arm().setIgnored({});
  EXPECT_FALSE(copy->valid(deep));
  EXPECT_TRUE(checker.valid(deep));  // independent
}

TEST(CollisionAwareIk, ReturnsTheValidSolutionAndSkipsCollidingOnes) {
  Eigen::VectorXd bad(2), good(2), seed(2);
  bad << 0.0, 0.0;
  good << 1.0, 1.0;
  seed << 0.1, 0.1;
  auto valid = [](const Eigen::VectorXd& q) { return q.norm() > 0.5; };
  int calls = 0;
  tp::IkSolverFn solver = [&](const tt::Pose&, const Eigen::VectorXd&, int attempt) {
    ++calls;
    return attempt == 0 ? std::vector<Eigen::VectorXd>{bad} : std::vector<Eigen::VectorXd>{bad, good};
  };
  const auto r = tp::solveCollisionFreeIk(solver, valid, tt::Pose::Identity(), seed);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(*r.q, good);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(r.solutions, 3);
  EXPECT_EQ(r.rejected, 2);

  tp::IkSolverFn colliding = [&](const tt::Pose&, const Eigen::VectorXd&, int) {
    return std::vector<Eigen::VectorXd>{bad};
  };
  const auto c = tp::solveCollisionFreeIk(colliding, valid, tt::Pose::Identity(), seed, {3});
  EXPECT_FALSE(c.solved());
  EXPECT_EQ(c.reason, "every IK solution collides");
  EXPECT_EQ(c.rejected, 3);
  tp::IkSolverFn none = [](const tt::Pose&, const Eigen::VectorXd&, int) { return std::vector<Eigen::VectorXd>{}; };
  EXPECT_EQ(tp::solveCollisionFreeIk(none, valid, tt::Pose::Identity(), seed).reason, "no IK solution");
}

TEST(CollisionAwareIk, NumericSolverFindsACollisionFreeGraspNextToTheCube) {
  const tt::Scene scene = tandem_test::tableScene();
  tp::CollisionChecker checker(tt::World(scene), tandem_test::armChain(scene));
  tp::IkOptions ik;
  ik.seed = 4;
  const tp::IkSolverFn solver = tp::numericIkSolver(checker.chain(), ik);
  // The TCP 3 cm above the table, 8 cm beside the cube.
  const tt::Pose X_W_tool = tandem_test::topDownTcp({0.45, 0.08, tandem_test::kTableTopZ + 0.03});
  const tt::Pose X_base_tool = scene.robot.base_pose.inverse() * X_W_tool;
  const Eigen::VectorXd seed = checker.chain().fromJointPositions(tandem_test::pandaReady(), tp::MissingJoint::zero);
  const auto r = tp::solveCollisionFreeIk(
      solver, [&](const Eigen::VectorXd& q) { return checker.valid(q); }, X_base_tool, seed);
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_TRUE(checker.valid(*r.q));
  const tt::Pose X = checker.chain().toolPose(*r.q);
  EXPECT_LT((X.translation() - X_base_tool.translation()).norm(), 1e-4);
  EXPECT_LT(Eigen::AngleAxisd(X.linear().transpose() * X_base_tool.linear()).angle(), 1e-3);
}
