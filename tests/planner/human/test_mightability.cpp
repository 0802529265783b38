// Mightability maps (Pandey et al. 2012, §III-E): nested effort sets, occlusion
// that standing up overcomes, exact incremental updates, and the robot's reach.
#include <tandem/planner/human/mightability_map.hpp>
#include <tandem/twin/world.hpp>

#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Brute force: the least level at which some eye sample of the model sees
// the cell centre with an unobstructed segment, by World::castRay alone (no
// prefilter), with the map's rules (own body and robot ignored, hits inside
// the target cell do not count).
std::uint8_t bruteForceSee(const tt::World& world, const tp::HumanModel& model, const tp::GridSpec& grid,
                           std::size_t cell) {
  std::set<std::string> ignore = world.robotBodyNames();
  ignore.insert(tt::humanBody(model.spec().name));
  const Eigen::Vector3d c = grid.centre(cell);
  const Eigen::AlignedBox3d box(c - Eigen::Vector3d::Constant(0.5 * grid.resolution),
                                c + Eigen::Vector3d::Constant(0.5 * grid.resolution));
  for (std::size_t L = 0; L < tp::kEffortLevelCount; ++L) {
    for (const auto& s : model.levels()[L].eyes) {
      if (!model.inView(s, c)) continue;
      const tt::RayHit hit = world.castRay(s.eye, c, ignore);
      if (!hit.hit() || box.exteriorDistance(hit.point) < 1e-9) return static_cast<std::uint8_t>(L);
    }
  }
  return tp::MightabilityMap::kNever;
}

std::uint8_t bruteForceReach(const tp::HumanModel& model, const Eigen::Vector3d& c) {
  for (std::size_t L = 0; L < tp::kEffortLevelCount; ++L) {
    for (const auto& s : model.levels()[L].shoulders) {
      if (model.inReach(s, c)) return static_cast<std::uint8_t>(L);
    }
  }
  return tp::MightabilityMap::kNever;
}

// A seated person at the origin facing +x, and a wide opaque wall 1.25 m
// high at x ∈ [0.95, 1.05]; the robot stands far away.
tt::Scene wallScene(bool with_wall) {
  tt::Scene scene = tandem_test::tableScene();
  scene.robot.base_pose = tt::makePose({-4.0, -4.0, 0.0});
  scene.supports.clear();
  scene.objects.clear();
  if (with_wall) {
    scene.supports.push_back(tandem_test::boxSupport("wall", {0.10, 3.0, 1.25}, tt::makePose({1.0, 0.0, 0.625})));
  }
  scene.humans.front().pose = tt::Pose::Identity();
  scene.humans.front().eye_pitch = 0.0;
  return scene;
}

class DemoMapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = tandem_test::demoScenario();
    world_ = std::make_unique<tt::World>(scenario_.scene);
  }
  tt::Scenario scenario_;
  std::unique_ptr<tt::World> world_;
};

}  // namespace

TEST(HumanModelTest, LevelsAddTheSamplesTheirEffortAllows) {
  const tt::World world(wallScene(false));
  const tp::HumanModel m(world, "alice");
  const auto& L = m.levels();
  ASSERT_EQ(L[0].eyes.size(), 1u);
  EXPECT_TRUE(L[0].shoulders.empty());  // reach starts at the arm
  ASSERT_EQ(L[1].eyes.size(), 1u);
  EXPECT_EQ(L[1].eyes[0].eye, L[0].eyes[0].eye);  // a head turn keeps the eye
  EXPECT_EQ(L[1].shoulders.size(), 2u);
  // Torso: (2·2 + 1) yaws × (2 + 1) leans, minus the unmoved one; two shoulders each.
  EXPECT_EQ(L[2].eyes.size(), 14u);
  EXPECT_EQ(L[2].shoulders.size(), 28u);
  // Standing up raises the eye by (hip − seat) = (0.530 − 0.285)·1.70 m.
  EXPECT_NEAR(L[3].eyes[0].eye.z() - L[0].eyes[0].eye.z(), (0.530 - 0.285) * 1.70, 1e-9);
  EXPECT_TRUE(L[3].eyes[0].any_yaw);
  // Walking points lie on free floor within the radius, off the current spot.
  ASSERT_FALSE(m.walkingPoints().empty());
  for (const auto& p : m.walkingPoints()) {
    EXPECT_LE(p.head<2>().norm(), 1.5 + 1e-9);
    EXPECT_GT(p.head<2>().norm(), 0.1);
  }
  EXPECT_EQ(L[4].eyes.size(), m.walkingPoints().size());
}

TEST(HumanModelTest, ViewWidensWithEffort) {
  const tt::World world(wallScene(false));
  const tp::HumanModel m(world, "alice");
  const auto& L = m.levels();
  const Eigen::Vector3d eye = L[0].eyes[0].eye;
  const Eigen::Vector3d ahead = eye + Eigen::Vector3d(1.0, 0.0, 0.0);
  const Eigen::Vector3d side = eye + Eigen::Vector3d(std::cos(100 * kDeg), std::sin(100 * kDeg), 0.0);
  const Eigen::Vector3d behind = eye + Eigen::Vector3d(-1.0, 0.05, 0.0);
  EXPECT_TRUE(m.inView(L[0].eyes[0], ahead));
  EXPECT_FALSE(m.inView(L[0].eyes[0], side));    // 100° off: outside ±60°
  EXPECT_TRUE(m.inView(L[1].eyes[0], side));     // ±70° head + ±60° field
  EXPECT_FALSE(m.inView(L[1].eyes[0], behind));  // 177° off
  EXPECT_TRUE(m.inView(L[3].eyes[0], behind));   // turning in place
}

TEST(HumanModelTest, EachLevelSeesAndReachesWhatTheLowerLevelsDo) {
  // The geometric nesting behind the stored least level: a point in view of
  // the current gaze is in view of the head's range, and every torso,
  // standing and walking sample set includes the lower levels' by being added
  // to them. Checked on random points around the person.
  const tt::World world(wallScene(false));
  const tp::HumanModel m(world, "alice");
  const auto& L = m.levels();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::size_t in_none = 0;
  std::size_t in_head = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), 1.0 + 0.5 * u(rng));
    const bool none = m.inView(L[0].eyes[0], p);
    const bool head = m.inView(L[1].eyes[0], p);
    EXPECT_TRUE(!none || head) << p.transpose();
    in_none += none;
    in_head += head;
  }
  EXPECT_GT(in_head, in_none + 1000);  // the head turn widens the view
  EXPECT_GT(in_none, 1000u);
}

TEST(HumanModelTest, BadParametersNameTheField) {
  const tt::World world(wallScene(false));
  tp::HumanModelParams p;
  p.fov.horizontal = 0.0;
  try {
    (void)tp::HumanModel(world, "alice", p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fov.horizontal"), std::string::npos) << e.what();
  }
  p = {};
  p.walking.spacing = -1.0;
  EXPECT_THROW((void)tp::HumanModel(world, "alice", p), std::invalid_argument);
  EXPECT_THROW((void)tp::HumanModel(world, "bob"), std::invalid_argument);
}

TEST(MightabilityTest, ACellBehindAWallIsSeenOnlyAfterStandingUp) {
  const Eigen::Vector3d target(1.625, 0.025, 1.125);  // a cell centre on the 5 cm grid below
  tp::MightabilityOptions o;
  o.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-1.0, -1.0, 0.0), Eigen::Vector3d(2.0, 1.0, 2.0));
  {
    const tt::World open(wallScene(false));
    const auto map = tp::MightabilityMap::forHuman(open, "alice", {}, o);
    EXPECT_EQ(map.leastAt(tp::Ability::see, target), tp::EffortLevel::none);
  }
  const tt::World walled(wallScene(true));
  const auto map = tp::MightabilityMap::forHuman(walled, "alice", {}, o);
  EXPECT_EQ(map.leastAt(tp::Ability::see, target), tp::EffortLevel::whole_body);
  // Ignoring the wall gives the open answer back.
  o.ignore = {tt::supportBody("wall")};
  const auto ignoring = tp::MightabilityMap::forHuman(walled, "alice", {}, o);
  EXPECT_EQ(ignoring.leastAt(tp::Ability::see, target), tp::EffortLevel::none);
  // Cells inside the wall are never seen.
  EXPECT_EQ(map.leastAt(tp::Ability::see, {1.0, 0.0, 0.5}), std::nullopt);
}

TEST_F(DemoMapTest, EffortSetsAreNestedAndMatchRayCastsCellByCell) {
  tp::MightabilityOptions o;
  o.resolution = 0.15;  // coarse, so the brute force stays quick
  const auto map = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
  const tp::GridSpec& g = map.grid();
  std::array<std::size_t, tp::kEffortLevelCount> see_count{};
  std::array<std::size_t, tp::kEffortLevelCount> reach_count{};
  for (std::size_t c = 0; c < g.cellCount(); ++c) {
    const std::uint8_t see = bruteForceSee(*world_, map.human(), g, c);
    const std::uint8_t reach = bruteForceReach(map.human(), g.centre(c));
    ASSERT_EQ(map.cells(tp::Ability::see)[c], see) << "cell " << c << " at " << g.centre(c).transpose();
    ASSERT_EQ(map.cells(tp::Ability::reach)[c], reach) << "cell " << c;
    for (std::size_t L = 0; L < tp::kEffortLevelCount; ++L) {
      see_count[L] += see <= L;
      reach_count[L] += reach <= L;
    }
  }
  for (std::size_t L = 0; L < tp::kEffortLevelCount; ++L) {
    const auto level = static_cast<tp::EffortLevel>(L);
    EXPECT_EQ(map.count(tp::Ability::see, level), see_count[L]);
    EXPECT_EQ(map.count(tp::Ability::reach, level), reach_count[L]);
  }
  // Each effort adds cells in this scene: the sets grow strictly.
  EXPECT_EQ(reach_count[0], 0u);
  for (std::size_t L = 1; L < tp::kEffortLevelCount; ++L) {
    EXPECT_GT(see_count[L], see_count[L - 1]) << L;
    if (L > 1) { EXPECT_GT(reach_count[L], reach_count[L - 1]) << L; }
  }
  // Some cells are never seen (inside the table) and the prefilter did most work.
  EXPECT_LT(see_count[4], g.cellCount());
}

TEST_F(DemoMapTest, CountsAreCumulativeAndCoverTheDemoObjects) {
  const auto map = tp::MightabilityMap::forHuman(*world_, "alice");
  const auto& see = map.cells(tp::Ability::see);
  const auto& reach = map.cells(tp::Ability::reach);
  std::size_t prev_see = 0;
  std::size_t prev_reach = 0;
  for (const tp::EffortLevel L : tp::kEffortLevels) {
    std::size_t s = 0;
    std::size_t r = 0;
    for (std::size_t c = 0; c < see.size(); ++c) {
      s += see[c] <= static_cast<std::uint8_t>(L);
      r += reach[c] <= static_cast<std::uint8_t>(L);
    }
    EXPECT_EQ(s, map.count(tp::Ability::see, L));
    EXPECT_GE(s, prev_see);
    EXPECT_GE(r, prev_reach);
    prev_see = s;
    prev_reach = r;
  }
  // The person reaches the table's near edge with the arm. With the mug
  // itself ignored (as make_accessible does for the object it moves), its
  // cell is seen with at most a head turn; otherwise the mug's own surface,
  // outside the 5 cm cell holding its centre, hides that cell.
  EXPECT_EQ(map.leastAt(tp::Ability::see, world_->objectPose("mug") * scenario_.scene.findObject("mug")->com),
            std::nullopt);
  tp::MightabilityOptions ignoring_mug;
  ignoring_mug.ignore = {tt::objectBody("mug")};
  const auto map2 = tp::MightabilityMap::forHuman(*world_, "alice", {}, ignoring_mug);
  const Eigen::Vector3d mug = world_->objectPose("mug") * scenario_.scene.findObject("mug")->com;
  const auto mug_see = map2.leastAt(tp::Ability::see, mug);
  ASSERT_TRUE(mug_see.has_value());
  EXPECT_LE(*mug_see, tp::EffortLevel::arm_or_head);
  EXPECT_EQ(map.leastAt(tp::Ability::reach, {0.75, 0.0, 0.80}), tp::EffortLevel::arm_or_head);
  EXPECT_EQ(map.leastAt(tp::Ability::see, {50.0, 0.0, 0.0}), std::nullopt);  // outside the grid
}

TEST_F(DemoMapTest, IncrementalUpdateEqualsAFullRebuild) {
  // One grid for both (bounds taken from the scene would follow the objects).
  tp::MightabilityOptions o;
  o.bounds = tp::sceneBounds(*world_);
  auto map = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
  const std::vector<std::uint8_t> initial = map.cells(tp::Ability::see);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-0.05, 0.80);
  std::uniform_real_distribution<double> y(-0.55, 0.55);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  const std::vector<std::string> names{"mug", "bottle", "small_box"};
  std::size_t changed_cells = 0;
  for (int move = 0; move < 6; ++move) {
    const std::string& name = names[static_cast<std::size_t>(move) % names.size()];
    tt::Pose X = world_->objectPose(name);
    X.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X.translation().x() = x(rng);
    X.translation().y() = y(rng);
    world_->setObjectPose(name, X);
    const std::vector<std::uint8_t> before = map.cells(tp::Ability::see);
    const tp::MightabilityStats st = map.update(*world_);
    EXPECT_FALSE(st.full_rebuild);
    EXPECT_GT(st.cells_evaluated, 0u);
    EXPECT_LT(st.cells_evaluated, map.grid().cellCount() / 4) << "move " << move;
    const auto full = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
    ASSERT_EQ(full.grid().cellCount(), map.grid().cellCount());
    for (std::size_t c = 0; c < map.grid().cellCount(); ++c) {
      ASSERT_EQ(map.cells(tp::Ability::see)[c], full.cells(tp::Ability::see)[c]) << "move " << move << " cell " << c;
      ASSERT_EQ(map.cells(tp::Ability::reach)[c], full.cells(tp::Ability::reach)[c]) << "move " << move;
      changed_cells += before[c] != map.cells(tp::Ability::see)[c];
    }
  }
  EXPECT_GT(changed_cells, 0u);  // the moves did hide or reveal cells
  // Moving the person rebuilds everything.
  tt::Pose h = world_->humanPose("alice");
  h.translation().y() += 0.3;
  world_->setHumanPose("alice", h);
  EXPECT_TRUE(map.update(*world_).full_rebuild);
  const auto full = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
  EXPECT_EQ(map.cells(tp::Ability::see), full.cells(tp::Ability::see));
  EXPECT_EQ(map.cells(tp::Ability::reach), full.cells(tp::Ability::reach));
  EXPECT_NE(map.cells(tp::Ability::see), initial);
}

TEST_F(DemoMapTest, ARobotThatDoesNotOccludeMovesWithoutARebuild) {
  tp::MightabilityOptions o;
  o.bounds = tp::sceneBounds(*world_);
  o.resolution = 0.1;
  auto map = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
  tt::JointPositions q = world_->jointPositions();
  q.at("panda_joint1") += 0.5;
  world_->setJointPositions(q);
  tt::Pose X = world_->objectPose("mug");
  X.translation().y() += 0.3;
  world_->setObjectPose("mug", X);
  const tp::MightabilityStats st = map.update(*world_);
  EXPECT_FALSE(st.full_rebuild);
  EXPECT_GT(st.cells_evaluated, 0u);
  const auto full = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
  EXPECT_EQ(map.cells(tp::Ability::see), full.cells(tp::Ability::see));
  EXPECT_EQ(map.cells(tp::Ability::reach), full.cells(tp::Ability::reach));
  // When the robot blocks views, its motion rebuilds the map.
  o.robot_occludes = true;
  auto occluded = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
  q.at("panda_joint1") -= 0.5;
  world_->setJointPositions(q);
  EXPECT_TRUE(occluded.update(*world_).full_rebuild);
  EXPECT_EQ(occluded.cells(tp::Ability::see),
            tp::MightabilityMap::forHuman(*world_, "alice", {}, o).cells(tp::Ability::see));
}

TEST_F(DemoMapTest, RobotReachComesFromItsWorkspace) {
  const tp::KinematicChain chain(*scenario_.scene.robot.description, "panda_link0", "panda_hand_tcp");
  const tp::RobotWorkspace ws(chain, {50000, 3, 0.05});
  const auto map = tp::MightabilityMap::forRobot(*world_, ws);
  EXPECT_FALSE(map.hasSee());
  EXPECT_EQ(map.count(tp::Ability::see, tp::EffortLevel::displacement), 0u);
  // The tool's current position is reached with the arm; 1.5 m away is not.
  const Eigen::Vector3d tcp = world_->linkPose("panda_hand_tcp").translation();
  EXPECT_EQ(map.leastAt(tp::Ability::reach, tcp), tp::EffortLevel::arm_or_head);
  EXPECT_EQ(map.leastAt(tp::Ability::reach, {-1.4, 0.0, 0.8}), std::nullopt);
  // The robot has no other level.
  EXPECT_EQ(map.count(tp::Ability::reach, tp::EffortLevel::arm_or_head),
            map.count(tp::Ability::reach, tp::EffortLevel::displacement));
  EXPECT_GT(map.count(tp::Ability::reach, tp::EffortLevel::arm_or_head), 1000u);
  EXPECT_THROW(tp::RobotWorkspace(chain, {0, 1, 0.05}), std::invalid_argument);
}

TEST(MightabilityGridTest, GridsCoverTheirBounds) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.0, 0.5, 0.26));
  const tp::GridSpec g = tp::gridOver(box, 0.05);
  EXPECT_EQ(g.size, (std::array<int, 3>{20, 10, 6}));
  const std::size_t c = *g.cellAt({0.07, 0.49, 0.01});
  EXPECT_EQ(g.ijk(c), (std::array<int, 3>{1, 9, 0}));
  EXPECT_TRUE(g.centre(c).isApprox(Eigen::Vector3d(0.075, 0.475, 0.025)));
  EXPECT_FALSE(g.cellAt({1.01, 0.2, 0.1}).has_value());
  const tp::GridSpec s = tp::gridWithSize(box, {40, 40, 40});
  EXPECT_EQ(s.cellCount(), 64000u);
  EXPECT_NEAR(s.resolution, 0.025, 1e-12);
  EXPECT_THROW((void)tp::gridOver(box, 0.0), std::invalid_argument);
  EXPECT_THROW((void)tp::gridWithSize(box, {0, 1, 1}), std::invalid_argument);
}
