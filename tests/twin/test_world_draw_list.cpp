// World: the usable tops of the supports, and the draw list (every body with
// its documented id, following the state).
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include "test_world_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace tandem::twin {
namespace {

using world_test::kTableTopZ;
using world_test::poseError;

// --- support tops ----------------------------------------------------------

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

// --- draw list -------------------------------------------------------------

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

}  // namespace
}  // namespace tandem::twin
