// Simultaneous compatible grasps: the separating-axis distance bound, pairs
// re-checked by sampling, the bottle's hand-over pairs, the tiny cube's none.
#include <tandem/planner/object/simultaneous_grasps.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem_test/mesh_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

using tandem::planner::boxSeparation;
using tandem::planner::computeGripperGrasps;
using tandem::planner::computeHumanHandGrasps;
using tandem::planner::computeSimultaneousGrasps;
using tandem::planner::GraspOptions;
using tandem::planner::gripperBoxes;
using tandem::planner::GripperGeometry;
using tandem::planner::GripperGrasp;
using tandem::planner::handBoxes;
using tandem::planner::HandGrasp;
using tandem::planner::HumanHandGeometry;
using tandem::planner::OrientedBox;
using tandem::planner::SimultaneousOptions;
using tandem::planner::SimultaneousPair;
using tandem::twin::TriangleMesh;

OrientedBox makeBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw = 0.0) {
  OrientedBox b;
  b.X_object_box = Eigen::Translation3d(centre) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  b.half_size = half;
  return b;
}

// Exact distance from a point to a solid box: clamp in the box frame.
double pointBoxDistance(const Eigen::Vector3d& p_object, const OrientedBox& box) {
  const Eigen::Vector3d p = box.X_object_box.inverse() * p_object;
  const Eigen::Vector3d clamped = p.cwiseMax(-box.half_size).cwiseMin(box.half_size);
  return (p - clamped).norm();
}

// Brute force, independent of the SAT: the smallest distance from a 7×7×7
// grid of points in each box of `a` to any box of `b`, and vice versa. It is
// never below the true distance between the two sets.
double sampledDistance(const std::vector<OrientedBox>& a, const std::vector<OrientedBox>& b) {
  double best = std::numeric_limits<double>::infinity();
  auto sweep = [&](const std::vector<OrientedBox>& from, const std::vector<OrientedBox>& to) {
    for (const auto& box : from) {
      for (int i = 0; i <= 6; ++i) {
        for (int j = 0; j <= 6; ++j) {
          for (int k = 0; k <= 6; ++k) {
            const Eigen::Vector3d f(i / 3.0 - 1.0, j / 3.0 - 1.0, k / 3.0 - 1.0);
            const Eigen::Vector3d p = box.X_object_box * box.half_size.cwiseProduct(f);
            for (const auto& other : to) best = std::min(best, pointBoxDistance(p, other));
          }
        }
      }
    }
  };
  sweep(a, b);
  sweep(b, a);
  return best;
}

struct Scene {
  TriangleMesh mesh;
  std::vector<GripperGrasp> gripper_grasps;
  std::vector<HandGrasp> hand_grasps;
};

// Grasps for `mesh`; the gripper keeps all its grasps so the far-from-COM
// ones (a bottle's cap) are not cut by max_grasps.
Scene makeScene(TriangleMesh mesh, const Eigen::Vector3d& com) {
  Scene s{std::move(mesh), {}, {}};
  GraspOptions gripper_options;
  gripper_options.max_grasps = 5000;
  s.gripper_grasps = computeGripperGrasps(s.mesh, com, GripperGeometry{}, gripper_options);
  s.hand_grasps = computeHumanHandGrasps(s.mesh, com, HumanHandGeometry{});
  return s;
}

Scene bottleScene() {
  return makeScene(tandem::twin::loadMesh(std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/objects/bottle.obj"),
                   Eigen::Vector3d(0.0, 0.0, 0.1));
}

TEST(BoxSeparation, AxisAlignedGapIsExactAndOverlapIsNotPositive) {
  const OrientedBox a = makeBox({0, 0, 0}, {0.05, 0.05, 0.05});
  EXPECT_NEAR(boxSeparation(a, makeBox({0.2, 0, 0}, {0.05, 0.05, 0.05})), 0.1, 1e-12);
  EXPECT_LE(boxSeparation(a, makeBox({0.09, 0.02, 0}, {0.05, 0.05, 0.05})), 0.0);
  EXPECT_LE(boxSeparation(a, makeBox({0.1, 0, 0}, {0.05, 0.05, 0.05})), 0.0);  // touching
}

TEST(BoxSeparation, RotatedBoxesAreBoundedByTheTrueDistance) {
  const OrientedBox a = makeBox({0, 0, 0}, {0.05, 0.05, 0.05});
  // A cube turned 45° about z, its corner towards a: the gap is 0.2 − 0.05 − 0.05·√2.
  const OrientedBox b = makeBox({0.2, 0, 0}, {0.05, 0.05, 0.05}, std::numbers::pi / 4);
  const double truth = 0.2 - 0.05 - 0.05 * std::sqrt(2.0);
  EXPECT_NEAR(boxSeparation(a, b), truth, 1e-12);
  const OrientedBox c = makeBox({0.15, 0.15, 0.03}, {0.05, 0.02, 0.05}, 0.3);
  const double sep = boxSeparation(a, c);
  EXPECT_GT(sep, 0.0);
  EXPECT_LE(sep, sampledDistance({a}, {c}) + 1e-12);
}

TEST(SimultaneousGrasps, EveryBottlePairIsCollisionFreeByBruteForce) {
  const Scene s = bottleScene();
  ASSERT_FALSE(s.gripper_grasps.empty());
  ASSERT_FALSE(s.hand_grasps.empty());
  SimultaneousOptions options;
  options.max_pairs = 300;
  const auto pairs =
      computeSimultaneousGrasps(s.gripper_grasps, GripperGeometry{}, s.hand_grasps, HumanHandGeometry{}, options);
  ASSERT_FALSE(pairs.empty());
  EXPECT_LE(pairs.size(), options.max_pairs);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const SimultaneousPair& p = pairs[i];
    ASSERT_LT(p.gripper, s.gripper_grasps.size());
    ASSERT_LT(p.hand, s.hand_grasps.size());
    EXPECT_GE(p.clearance, options.min_clearance);
    if (i > 0) { EXPECT_GE(pairs[i - 1].score, p.score); }
    const GripperGrasp& g = s.gripper_grasps[p.gripper];
    const auto gb = gripperBoxes(GripperGeometry{}, g.X_object_tool, g.width + options.gripper_clearance);
    const auto hb = handBoxes(HumanHandGeometry{}, s.hand_grasps[p.hand], options.hand_clearance);
    EXPECT_GE(sampledDistance(gb, hb), options.min_clearance - 1e-12) << "pair " << i;
  }
}

TEST(SimultaneousGrasps, BottleHasGripperOnTopWithTheHandAroundTheBody) {
  // Pandey et al. Fig. 8(e): the robot holds the top so the person can take
  // the body.
  const Scene s = bottleScene();
  SimultaneousOptions options;
  options.max_pairs = 1000000;
  const auto pairs =
      computeSimultaneousGrasps(s.gripper_grasps, GripperGeometry{}, s.hand_grasps, HumanHandGeometry{}, options);
  int top_and_body = 0;
  for (const auto& p : pairs) {
    const double z_tool = s.gripper_grasps[p.gripper].X_object_tool.translation().z();
    const HandGrasp& h = s.hand_grasps[p.hand];
    if (z_tool > 0.18 && h.kind == HandGrasp::Kind::power && h.X_object_hand.translation().z() < 0.15) ++top_and_body;
  }
  EXPECT_GT(top_and_body, 0);
}

TEST(SimultaneousGrasps, TinyCubeHasNoRoomForTwoHands) {
  const Scene s = makeScene(tandem_test::boxMesh(Eigen::Vector3d(0.02, 0.02, 0.02)), Eigen::Vector3d::Zero());
  ASSERT_FALSE(s.gripper_grasps.empty());
  ASSERT_FALSE(s.hand_grasps.empty());
  EXPECT_TRUE(
      computeSimultaneousGrasps(s.gripper_grasps, GripperGeometry{}, s.hand_grasps, HumanHandGeometry{}).empty());
}

TEST(SimultaneousGrasps, MaxPairsCapsAndBadOptionsThrow) {
  const Scene s = bottleScene();
  SimultaneousOptions options;
  options.max_pairs = 3;
  EXPECT_EQ(computeSimultaneousGrasps(s.gripper_grasps, GripperGeometry{}, s.hand_grasps, HumanHandGeometry{}, options)
                .size(),
            3u);
  options.min_clearance = -0.1;
  EXPECT_THROW(
      (void)computeSimultaneousGrasps(s.gripper_grasps, GripperGeometry{}, s.hand_grasps, HumanHandGeometry{}, options),
      std::invalid_argument);
  EXPECT_TRUE(computeSimultaneousGrasps({}, GripperGeometry{}, s.hand_grasps, HumanHandGeometry{}).empty());
}

}  // namespace
