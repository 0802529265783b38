// World: the Bullet twin of a scene. Kinematics of the robot bodies,
// collision and distance queries, ray casts, physics settling, attaching,
// snapshots, clones, syncing from observations, support tops and the draw
// list, on the demo scenario and on tandem_test::tableScene().
#include <tandem/twin/world.hpp>
#include <tandem_test/arm_fixtures.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace tandem::twin {
namespace {

using tandem_test::kCubeSize;
using tandem_test::kTableTopZ;

constexpr double kCubeRestZ = kTableTopZ + 0.5 * kCubeSize;  // m, the cube's centre on the table

double poseError(const Pose& a, const Pose& b) { return (a.matrix() - b.matrix()).norm(); }

bool hasContact(const std::vector<Contact>& contacts, const std::string& body) {
  return std::any_of(contacts.begin(), contacts.end(),
                     [&](const Contact& c) { return c.body_a == body || c.body_b == body; });
}

// The table scene with the cube moved to X_W_cube.
Scene tableSceneWithCubeAt(const Eigen::Vector3d& p_W) {
  Scene scene = tandem_test::tableScene();
  scene.objects.front().pose = makePose(p_W);
  return scene;
}

// --- construction ----------------------------------------------------------

TEST(WorldTest, SceneWithoutRobotDescriptionThrows) {
  Scene scene = tandem_test::tableScene();
  scene.robot.description.reset();
  EXPECT_THROW(World{scene}, std::invalid_argument);
}

TEST(WorldTest, ObjectWithoutMeshThrows) {
  Scene scene = tandem_test::tableScene();
  scene.objects.front().mesh.reset();
  EXPECT_THROW(World{scene}, std::invalid_argument);
}

TEST(WorldTest, InitialStateIsTheScenes) {
  const Scene scene = tandem_test::tableScene();
  const World world(scene);
  for (const auto& [name, value] : tandem_test::pandaReady())
    EXPECT_DOUBLE_EQ(world.jointPositions().at(name), value) << name;
  EXPECT_LT(poseError(world.objectPose("cube"), scene.objects.front().pose), 1e-12);
  EXPECT_LT(poseError(world.linkPose("panda_link0"), scene.robot.base_pose), 1e-12);
  EXPECT_FALSE(world.heldObject().has_value());
}

// --- robot kinematics ------------------------------------------------------

TEST(WorldTest, LinkPosesFollowSetJointPositions) {
  const Scene scene = tandem_test::tableScene();
  World world(scene);
  world.setJointPositions({{"panda_joint1", 0.5}, {"panda_joint2", -0.3}});
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint1"), 0.5);
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint2"), -0.3);
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint4"), tandem_test::pandaReady().at("panda_joint4"));

  // panda_joint1 sits 0.333 m above the base and turns about its z.
  Pose expected_link1 = scene.robot.base_pose;
  expected_link1.translate(Eigen::Vector3d(0.0, 0.0, 0.333));
  expected_link1.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(poseError(world.linkPose("panda_link1"), expected_link1), 1e-12);

  const auto expected = linkPoses(*scene.robot.description, world.jointPositions(), scene.robot.base_pose);
  for (const auto& link : scene.robot.description->links) {
    EXPECT_LT(poseError(world.linkPose(link.name), expected.at(link.name)), 1e-12) << link.name;
  }
}

TEST(WorldTest, FingerJointMovesBothFingersThroughTheMimic) {
  World world(tandem_test::tableScene());
  world.setJointPositions({{"panda_finger_joint1", 0.01}});
  const Pose X_hand = world.linkPose("panda_hand");
  const Eigen::Vector3d left = (X_hand.inverse() * world.linkPose("panda_leftfinger")).translation();
  const Eigen::Vector3d right = (X_hand.inverse() * world.linkPose("panda_rightfinger")).translation();
  EXPECT_NEAR(left.y(), 0.01, 1e-12);
  EXPECT_NEAR(right.y(), -0.01, 1e-12);
}

// --- collision -------------------------------------------------------------

TEST(WorldTest, DemoReadyPoseIsCollisionFree) {
  const World world(tandem_test::demoScenario().scene);
  const auto contacts = world.robotContacts();
  EXPECT_TRUE(contacts.empty()) << contacts.front().body_a << " touches " << contacts.front().body_b;
  EXPECT_FALSE(world.robotInCollision());
}

TEST(WorldTest, HandPushedIntoTheTableTouchesTheTable) {
  const Scene scene = tandem_test::tableScene();
  World world(scene);
  // The TCP 4 cm below the table top, away from the cube.
  world.setJointPositions(tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, 0.70})));
  const auto contacts = world.robotContacts();
  const auto it =
      std::find_if(contacts.begin(), contacts.end(), [](const Contact& c) { return c.body_b == "support/table"; });
  ASSERT_NE(it, contacts.end());
  EXPECT_EQ(it->body_a.rfind("robot/", 0), 0u) << it->body_a;
  EXPECT_LT(it->distance, -0.01);  // the fingers are 4 cm deep at the TCP
  EXPECT_LT(it->point_on_a.z(), kTableTopZ + 1e-3);

  // Ignoring the table leaves nothing else in contact.
  EXPECT_FALSE(hasContact(world.robotContacts(0.0, {"support/table"}), "support/table"));
  EXPECT_FALSE(world.robotInCollision(0.0, {"support/table"}));
}

TEST(WorldTest, NegativeMarginToleratesShallowPenetration) {
  const Scene scene = tandem_test::tableScene();
  World world(scene);
  // Finger tips (9 mm beyond the TCP) 2 mm into the table.
  world.setJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, kTableTopZ + 0.009 - 0.002})));
  EXPECT_TRUE(hasContact(world.robotContacts(0.0), "support/table"));
  EXPECT_FALSE(hasContact(world.robotContacts(-0.005), "support/table"));
}

TEST(WorldTest, PositiveMarginReportsNearbyBodies) {
  const Scene scene = tandem_test::tableScene();
  World world(scene);
  // Finger tips 1 cm above the table.
  world.setJointPositions(
      tandem_test::armConfiguration(scene, tandem_test::topDownTcp({0.45, 0.30, kTableTopZ + 0.009 + 0.01})));
  EXPECT_FALSE(hasContact(world.robotContacts(0.0), "support/table"));
  EXPECT_TRUE(hasContact(world.robotContacts(0.02), "support/table"));
}

// --- physics ---------------------------------------------------------------

TEST(WorldTest, CubeTwoMillimetresAboveTheTableSettlesOnIt) {
  World world(tableSceneWithCubeAt({0.45, 0.0, kCubeRestZ + 0.002}));
  const SettleReport report = world.settle();
  EXPECT_TRUE(report.at_rest);
  EXPECT_LT(report.displacement.at("cube"), 0.003);
  EXPECT_LT(report.rotation.at("cube"), 0.01);
  EXPECT_GT(report.simulated_time, 0.0);
  const auto on = world.restingOn("cube");
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(on->body, "support/table");
  EXPECT_NEAR(world.objectBottomZ("cube"), kTableTopZ, 0.002);
}

TEST(WorldTest, CubeReleasedFiveCentimetresAboveFallsFiveCentimetres) {
  World world(tableSceneWithCubeAt({0.45, 0.0, kCubeRestZ + 0.05}));
  EXPECT_FALSE(world.restingOn("cube").has_value());
  const SettleReport report = world.settle();
  EXPECT_TRUE(report.at_rest);
  EXPECT_NEAR(report.displacement.at("cube"), 0.05, 0.003);
  const Pose X = world.objectPose("cube");
  EXPECT_NEAR(X.translation().x(), 0.45, 0.003);
  EXPECT_NEAR(X.translation().y(), 0.0, 0.003);
  EXPECT_NEAR(X.translation().z(), kCubeRestZ, 0.003);
  ASSERT_TRUE(world.restingOn("cube").has_value());
}

TEST(WorldTest, CubeWithItsCentreOverTheEdgeTipsOffButInsideStays) {
  const double edge_x = 0.85;  // the table's +x edge
  {
    World world(tableSceneWithCubeAt({edge_x - 0.01, 0.0, kCubeRestZ + 0.001}));
    world.settle();
    EXPECT_NEAR(world.objectPose("cube").translation().z(), kCubeRestZ, 0.003);
    EXPECT_TRUE(world.restingOn("cube").has_value());
  }
  {
    World world(tableSceneWithCubeAt({edge_x + 0.01, 0.0, kCubeRestZ + 0.001}));
    SettleOptions long_enough;
    long_enough.max_time = 6.0;  // tipping starts slowly from a 1 cm overhang
    world.settle(long_enough);
    EXPECT_LT(world.objectBottomZ("cube"), 0.01);  // on the floor
    EXPECT_GT(world.objectPose("cube").translation().x(), edge_x);
    EXPECT_FALSE(world.restingOn("cube").has_value());
  }
}

TEST(WorldTest, ObjectContactsSeeTheSupportUnderARestingCube) {
  World world(tandem_test::tableScene());
  world.settle();
  EXPECT_TRUE(hasContact(world.objectContacts("cube", 0.005), "support/table"));
  EXPECT_FALSE(hasContact(world.objectContacts("cube", 0.005, {"support/table"}), "support/table"));
  world.setObjectPose("cube", makePose({0.45, 0.0, kCubeRestZ + 0.1}));
  EXPECT_TRUE(world.objectContacts("cube", 0.005).empty());
}

// --- distance and rays -----------------------------------------------------

Scene twoCubes() {
  Scene scene = tandem_test::tableScene();
  scene.objects.clear();
  const Eigen::Vector3d size = Eigen::Vector3d::Constant(kCubeSize);
  scene.objects.push_back(tandem_test::boxObject("a", size, 0.1, makePose({0.30, -0.30, kCubeRestZ})));
  // Centres 15 cm apart along y: the facing faces are 10 cm apart.
  scene.objects.push_back(tandem_test::boxObject("b", size, 0.1, makePose({0.30, -0.15, kCubeRestZ})));
  return scene;
}

TEST(WorldTest, DistanceBetweenCubesIsTheGapBetweenTheirFaces) {
  World world(twoCubes());
  EXPECT_NEAR(world.distance("object/a", "object/b"), 0.10, 0.003);
  EXPECT_NEAR(world.distance("object/b", "object/a"), 0.10, 0.003);
  // Farther than max_distance gives max_distance.
  EXPECT_DOUBLE_EQ(world.distance("object/a", "object/b", 0.05), 0.05);
  // Overlapping by 1 cm gives a negative distance.
  world.setObjectPose("b", makePose({0.30, -0.26, kCubeRestZ}));
  const double d = world.distance("object/a", "object/b");
  EXPECT_LT(d, 0.0);
  EXPECT_NEAR(d, -0.01, 0.003);
}

TEST(WorldTest, DistanceOfARestingCubeToItsSupportIsAboutZero) {
  const World world(tandem_test::tableScene());
  EXPECT_NEAR(world.distance("object/cube", "support/table"), 0.0, 0.003);
  EXPECT_NEAR(world.distance("object/cube", "floor"), kTableTopZ, 0.003);
}

TEST(WorldTest, CastRayHitsTheNearestBodyAndHonoursIgnore) {
  const World world(tandem_test::tableScene());
  const Eigen::Vector3d from(0.45, 0.0, 1.0);
  const Eigen::Vector3d to(0.45, 0.0, 0.5);
  const RayHit cube = world.castRay(from, to);
  ASSERT_TRUE(cube.hit());
  EXPECT_EQ(cube.body, "object/cube");
  EXPECT_NEAR(cube.fraction, (1.0 - (kTableTopZ + kCubeSize)) / 0.5, 0.005);
  EXPECT_NEAR(cube.point.z(), kTableTopZ + kCubeSize, 0.002);

  const RayHit table = world.castRay(from, to, {"object/cube"});
  ASSERT_TRUE(table.hit());
  EXPECT_EQ(table.body, "support/table");
  EXPECT_NEAR(table.fraction, (1.0 - kTableTopZ) / 0.5, 1e-6);
  EXPECT_NEAR(table.point.z(), kTableTopZ, 1e-6);

  EXPECT_FALSE(world.castRay(from, to, {"object/cube", "support/table"}).hit());
  const RayHit floor = world.castRay(from, {0.45, 0.0, -0.5}, {"object/cube", "support/table"});
  ASSERT_TRUE(floor.hit());
  EXPECT_EQ(floor.body, "floor");
  EXPECT_NEAR(floor.point.z(), 0.0, 1e-6);
}

TEST(WorldTest, CastRayFromEitherSideHitsTheNearFace) {
  const World world(tandem_test::tableScene());
  const RayHit left = world.castRay({0.45, -0.5, kCubeRestZ}, {0.45, 0.5, kCubeRestZ});
  ASSERT_TRUE(left.hit());
  EXPECT_EQ(left.body, "object/cube");
  EXPECT_NEAR(left.point.y(), -0.5 * kCubeSize, 0.002);
  const RayHit right = world.castRay({0.45, 0.5, kCubeRestZ}, {0.45, -0.5, kCubeRestZ});
  ASSERT_TRUE(right.hit());
  EXPECT_NEAR(right.point.y(), 0.5 * kCubeSize, 0.002);
  // A ray that misses everything.
  const RayHit miss = world.castRay({-2.0, -2.0, 2.5}, {2.0, 2.0, 2.5});
  EXPECT_FALSE(miss.hit());
  EXPECT_TRUE(miss.body.empty());
}

TEST(WorldTest, CastRayHitsRobotLinks) {
  const World world(tandem_test::tableScene());
  // Straight down onto the hand from above the arm.
  const Eigen::Vector3d p = world.linkPose("panda_hand").translation();
  const RayHit hit = world.castRay(p + Eigen::Vector3d(0, 0, 1.0), p);
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit.body.rfind("robot/", 0), 0u) << hit.body;
}

// --- attaching -------------------------------------------------------------

TEST(WorldTest, AttachedObjectFollowsTheLinkAndStaysWhenDetached) {
  World world(tandem_test::tableScene());
  const std::string link = "panda_hand_tcp";
  world.attachObject("cube", link);
  ASSERT_EQ(world.heldObject(), std::optional<std::string>("cube"));
  const Pose X_link_cube = world.linkPose(link).inverse() * world.objectPose("cube");
  const Pose X_W_before = world.objectPose("cube");

  world.setJointPositions({{"panda_joint1", 0.4}, {"panda_joint4", -2.0}});
  EXPECT_LT(poseError(world.linkPose(link).inverse() * world.objectPose("cube"), X_link_cube), 1e-9);
  EXPECT_GT((world.objectPose("cube").translation() - X_W_before.translation()).norm(), 0.05);

  // Settling does not move a held object relative to its link.
  world.settle();
  EXPECT_LT(poseError(world.linkPose(link).inverse() * world.objectPose("cube"), X_link_cube), 1e-9);

  world.detachObject();
  EXPECT_FALSE(world.heldObject().has_value());
  const Pose X_W_released = world.objectPose("cube");
  world.setJointPositions(tandem_test::pandaReady());
  EXPECT_LT(poseError(world.objectPose("cube"), X_W_released), 1e-12);
}

TEST(WorldTest, DetachedObjectFallsUnderPhysicsAgain) {
  World world(tandem_test::tableScene());
  world.attachObject("cube", "panda_hand_tcp");
  world.setObjectPose("cube", makePose({0.45, 0.0, kCubeRestZ + 0.05}));  // lifted 5 cm with the hand
  world.detachObject();
  const SettleReport report = world.settle();
  EXPECT_NEAR(report.displacement.at("cube"), 0.05, 0.003);
  EXPECT_TRUE(world.restingOn("cube").has_value());
}

TEST(WorldTest, SetObjectPoseOfAHeldObjectChangesItsGrip) {
  World world(tandem_test::tableScene());
  const std::string link = "panda_hand_tcp";
  world.attachObject("cube", link);
  const Pose X_W_new = makePose({0.40, 0.05, 1.0});
  world.setObjectPose("cube", X_W_new);
  const Pose X_link_cube = world.linkPose(link).inverse() * X_W_new;
  world.setJointPositions({{"panda_joint1", -0.3}});
  EXPECT_LT(poseError(world.linkPose(link).inverse() * world.objectPose("cube"), X_link_cube), 1e-9);
}

// --- snapshots, clones, sync -----------------------------------------------

TEST(WorldTest, SnapshotRestoreRoundTripsJointsObjectsAndHumans) {
  World world(tandem_test::demoScenario().scene);
  const Snapshot s = world.snapshot();
  ASSERT_EQ(s.objects.size(), 3u);
  ASSERT_EQ(s.humans.size(), 1u);

  world.setJointPositions({{"panda_joint1", 1.0}, {"panda_joint3", -0.5}});
  world.setObjectPose("mug", makePose({0.1, 0.2, 1.5}));
  world.setHumanPose("alice", makePose({2.0, 1.0, 0.0}));
  world.attachObject("bottle", "panda_hand_tcp");
  world.setJointPositions({{"panda_joint2", 0.3}});  // carries the bottle away

  world.restore(s);
  EXPECT_EQ(world.jointPositions(), s.joints);
  for (const auto& [name, X] : s.objects) EXPECT_LT(poseError(world.objectPose(name), X), 1e-9) << name;
  EXPECT_LT(poseError(world.humanPose("alice"), s.humans.at("alice")), 1e-12);
  EXPECT_FALSE(world.heldObject().has_value());
  const Snapshot again = world.snapshot();
  EXPECT_EQ(again.joints, s.joints);
}

TEST(WorldTest, SnapshotRestoreKeepsTheHeldObjectAndItsGrip) {
  World world(tandem_test::tableScene());
  const std::string link = "panda_hand_tcp";
  world.attachObject("cube", link);
  const Pose X_link_cube = world.linkPose(link).inverse() * world.objectPose("cube");
  const Snapshot s = world.snapshot();
  EXPECT_EQ(s.held_object, std::optional<std::string>("cube"));
  EXPECT_EQ(s.held_by_link, link);

  world.detachObject();
  world.setObjectPose("cube", makePose({0.2, -0.4, kCubeRestZ}));
  world.restore(s);
  ASSERT_EQ(world.heldObject(), std::optional<std::string>("cube"));
  world.setJointPositions({{"panda_joint1", 0.6}});
  EXPECT_LT(poseError(world.linkPose(link).inverse() * world.objectPose("cube"), X_link_cube), 1e-9);
}

TEST(WorldTest, CloneCopiesTheStateAndIsIndependent) {
  World world(tandem_test::tableScene());
  world.setJointPositions({{"panda_joint1", 0.2}});
  world.setObjectPose("cube", makePose({0.40, 0.10, kCubeRestZ}));
  const Snapshot before = world.snapshot();

  const std::unique_ptr<World> copy = world.clone();
  EXPECT_EQ(copy->jointPositions(), world.jointPositions());
  EXPECT_LT(poseError(copy->objectPose("cube"), world.objectPose("cube")), 1e-12);
  EXPECT_LT(poseError(copy->linkPose("panda_hand"), world.linkPose("panda_hand")), 1e-12);

  copy->setJointPositions({{"panda_joint1", -1.0}});
  copy->setObjectPose("cube", makePose({0.40, 0.10, kCubeRestZ + 0.1}));
  copy->settle();
  copy->attachObject("cube", "panda_hand_tcp");

  EXPECT_EQ(world.jointPositions(), before.joints);
  EXPECT_LT(poseError(world.objectPose("cube"), before.objects.at("cube")), 1e-12);
  EXPECT_FALSE(world.heldObject().has_value());
  EXPECT_NEAR(world.linkPose("panda_link1").linear()(1, 0), std::sin(0.2), 1e-12);
}

TEST(WorldTest, SyncAppliesJointsObjectsHumansAndTheHeldObject) {
  World world(tandem_test::demoScenario().scene);
  Observation obs;
  obs.joints = {{"panda_joint1", 0.3}, {"panda_joint7", 0.1}};
  obs.objects["mug"] = makePose({0.5, -0.2, 0.80});
  obs.humans["alice"] = makePose({1.4, 0.1, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ())));
  world.sync(obs);
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint1"), 0.3);
  EXPECT_DOUBLE_EQ(world.jointPositions().at("panda_joint7"), 0.1);
  EXPECT_LT(poseError(world.objectPose("mug"), obs.objects["mug"]), 1e-9);
  EXPECT_LT(poseError(world.humanPose("alice"), obs.humans["alice"]), 1e-12);
  EXPECT_FALSE(world.heldObject().has_value());

  // The held object is attached to the arm's tip link and follows it.
  obs.held_object = "mug";
  world.sync(obs);
  ASSERT_EQ(world.heldObject(), std::optional<std::string>("mug"));
  const std::string& tip = world.scene().robot.arm_tip_link;
  const Pose X_tip_mug = world.linkPose(tip).inverse() * world.objectPose("mug");
  obs.joints["panda_joint1"] = 0.5;
  obs.objects.clear();
  world.sync(obs);
  EXPECT_LT(poseError(world.linkPose(tip).inverse() * world.objectPose("mug"), X_tip_mug), 1e-9);

  obs.held_object.reset();
  world.sync(obs);
  EXPECT_FALSE(world.heldObject().has_value());
}

TEST(WorldTest, SyncWithUnknownNamesThrows) {
  World world(tandem_test::demoScenario().scene);
  Observation bad_joint;
  bad_joint.joints["elbow"] = 0.1;
  EXPECT_THROW(world.sync(bad_joint), std::invalid_argument);
  Observation bad_object;
  bad_object.objects["teapot"] = Pose::Identity();
  EXPECT_THROW(world.sync(bad_object), std::invalid_argument);
  Observation bad_human;
  bad_human.humans["bob"] = Pose::Identity();
  EXPECT_THROW(world.sync(bad_human), std::invalid_argument);
  Observation bad_held;
  bad_held.held_object = "teapot";
  EXPECT_THROW(world.sync(bad_held), std::invalid_argument);
}

TEST(WorldTest, UnknownNamesThrowInvalidArgument) {
  World world(tandem_test::tableScene());
  EXPECT_THROW(world.setJointPositions({{"panda_joint9", 0.0}}), std::invalid_argument);
  EXPECT_THROW(world.setJointPositions({{"panda_finger_joint2", 0.01}}), std::invalid_argument);  // a mimic
  EXPECT_THROW((void)world.linkPose("panda_link9"), std::invalid_argument);
  EXPECT_THROW(world.setObjectPose("sphere", Pose::Identity()), std::invalid_argument);
  EXPECT_THROW((void)world.objectPose("sphere"), std::invalid_argument);
  EXPECT_THROW(world.setHumanPose("bob", Pose::Identity()), std::invalid_argument);
  EXPECT_THROW((void)world.humanPose("bob"), std::invalid_argument);
  EXPECT_THROW(world.attachObject("sphere", "panda_hand"), std::invalid_argument);
  EXPECT_THROW(world.attachObject("cube", "panda_link9"), std::invalid_argument);
  EXPECT_FALSE(world.heldObject().has_value());
  EXPECT_THROW((void)world.distance("object/cube", "object/sphere"), std::invalid_argument);
  EXPECT_THROW((void)world.objectContacts("sphere"), std::invalid_argument);
  EXPECT_THROW((void)world.restingOn("sphere"), std::invalid_argument);
}

TEST(WorldTest, RejectedJointUpdateLeavesTheStateAsIs) {
  World world(tandem_test::tableScene());
  const JointPositions before = world.jointPositions();
  const Pose hand = world.linkPose("panda_hand");
  // A known joint next to an unknown one: the whole update is refused, so the
  // joint state and the link poses stay consistent.
  EXPECT_THROW(world.setJointPositions({{"panda_joint1", 0.9}, {"zz_unknown", 0.0}}), std::invalid_argument);
  EXPECT_EQ(world.jointPositions(), before);
  EXPECT_LT(poseError(world.linkPose("panda_hand"), hand), 1e-12);
}

// --- support tops and draw list --------------------------------------------

double signedArea(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d& p = poly[k];
    const Eigen::Vector2d& q = poly[(k + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

TEST(WorldTest, SupportTopOfABoxIsItsTopFaceFootprint) {
  const World world(tandem_test::tableScene());
  const auto tops = world.supportTops();
  ASSERT_EQ(tops.size(), 1u);
  const SupportTop& top = tops.front();
  EXPECT_EQ(top.body, "support/table");
  EXPECT_NEAR(top.z, kTableTopZ, 1e-9);
  EXPECT_NEAR(signedArea(top.polygon), 1.00 * 1.20, 1e-9);  // positive: counter-clockwise
  for (const auto& p : top.polygon) {
    EXPECT_GE(p.x(), -0.15 - 1e-9);
    EXPECT_LE(p.x(), 0.85 + 1e-9);
    EXPECT_LE(std::abs(p.y()), 0.60 + 1e-9);
  }
}

TEST(WorldTest, SupportTopOfARotatedBoxFollowsItsPose) {
  Scene scene = tandem_test::tableScene();
  scene.supports.push_back(tandem_test::boxSupport(
      "crate", {0.2, 0.4, 0.1},
      makePose({-0.6, 0.8, 0.05}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())))));
  const World world(scene);
  const auto tops = world.supportTops();
  ASSERT_EQ(tops.size(), 2u);
  const auto crate =
      std::find_if(tops.begin(), tops.end(), [](const SupportTop& t) { return t.body == "support/crate"; });
  ASSERT_NE(crate, tops.end());
  EXPECT_NEAR(crate->z, 0.10, 1e-9);
  EXPECT_NEAR(signedArea(crate->polygon), 0.2 * 0.4, 1e-9);
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : crate->polygon) centre += p;
  centre /= static_cast<double>(crate->polygon.size());
  EXPECT_LT((centre - Eigen::Vector2d(-0.6, 0.8)).norm(), 1e-9);
}

TEST(WorldTest, DrawListHasEveryBodyWithItsDocumentedId) {
  const Scene scene = tandem_test::demoScenario().scene;
  const World world(scene);
  const DrawList list = world.drawList();
  for (const auto& item : list) {
    ASSERT_TRUE(item.mesh) << item.name;
    EXPECT_FALSE(item.mesh->empty()) << item.name;
  }
  auto itemsNamed = [&](const std::string& name) {
    std::vector<DrawItem> found;
    for (const auto& item : list) {
      if (item.name == name) found.push_back(item);
    }
    return found;
  };
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto items = itemsNamed(objectBody(scene.objects[i].name));
    ASSERT_EQ(items.size(), 1u) << scene.objects[i].name;
    EXPECT_EQ(items.front().id, objectDrawId(i));
    EXPECT_EQ(items.front().id, 1u + i);
    EXPECT_LT(poseError(items.front().X_W_item, world.objectPose(scene.objects[i].name)), 1e-12);
  }
  for (std::size_t i = 0; i < scene.supports.size(); ++i) {
    const auto items = itemsNamed(supportBody(scene.supports[i].name));
    ASSERT_FALSE(items.empty()) << scene.supports[i].name;
    for (const auto& item : items) EXPECT_EQ(item.id, supportDrawId(i));
  }
  for (std::size_t i = 0; i < scene.humans.size(); ++i) {
    const auto items = itemsNamed(humanBody(scene.humans[i].name));
    ASSERT_FALSE(items.empty()) << scene.humans[i].name;
    for (const auto& item : items) EXPECT_EQ(item.id, humanDrawId(i));
  }
  const auto& links = scene.robot.description->links;
  std::size_t robot_items = 0;
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (const auto& item : itemsNamed(robotBody(links[i].name))) {
      EXPECT_EQ(item.id, robotDrawId(i)) << links[i].name;
      ++robot_items;
    }
  }
  EXPECT_FALSE(itemsNamed(robotBody("panda_hand")).empty());
  // Nothing else is drawn.
  std::size_t known = robot_items;
  for (const auto& o : scene.objects) known += itemsNamed(objectBody(o.name)).size();
  for (const auto& s : scene.supports) known += itemsNamed(supportBody(s.name)).size();
  for (const auto& h : scene.humans) known += itemsNamed(humanBody(h.name)).size();
  EXPECT_EQ(known, list.size());
}

TEST(WorldTest, DrawListFollowsTheState) {
  World world(tandem_test::tableScene());
  const Pose X_W_cube = makePose({0.3, 0.3, 1.0});
  world.setObjectPose("cube", X_W_cube);
  world.setJointPositions({{"panda_joint1", 0.7}});
  const DrawList list = world.drawList();
  const auto cube = std::find_if(list.begin(), list.end(), [](const DrawItem& d) { return d.name == "object/cube"; });
  ASSERT_NE(cube, list.end());
  EXPECT_LT(poseError(cube->X_W_item, X_W_cube), 1e-12);
  // The hand's visuals move with the hand: their pose in the hand frame is the URDF's.
  const Link* hand = world.scene().robot.description->findLink("panda_hand");
  ASSERT_NE(hand, nullptr);
  ASSERT_FALSE(hand->visuals.empty());
  const auto item =
      std::find_if(list.begin(), list.end(), [](const DrawItem& d) { return d.name == "robot/panda_hand"; });
  ASSERT_NE(item, list.end());
  EXPECT_LT(poseError(world.linkPose("panda_hand").inverse() * item->X_W_item, hand->visuals.front().origin), 1e-12);
}

// --- RobotCollisionQuery: the planner's lean path -----------------------------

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
