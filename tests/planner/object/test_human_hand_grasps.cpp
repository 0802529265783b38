// Human-hand grasps: anthropometric sizes, power grasps on a bottle's body and
// pinches on its cap, envelopes clear of the object, aperture limits, seeds.
#include <tandem/planner/object/human_hand_grasps.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem_test/mesh_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using tandem::planner::boxTriangleOverlap;
using tandem::planner::computeHumanHandGrasps;
using tandem::planner::handBoxes;
using tandem::planner::HandGrasp;
using tandem::planner::HandGraspOptions;
using tandem::planner::HumanHandGeometry;
using tandem::planner::OrientedBox;
using tandem::twin::TriangleMesh;

TriangleMesh loadAsset(const std::string& name) {
  return tandem::twin::loadMesh(std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/objects/" + name);
}

// Bottle asset: z up from the bottom, 0.22 m tall; body up to z = 0.15 m,
// neck and cap above z = 0.185 m (see the .obj header and the generator).
constexpr double kBottleBodyTop = 0.15;
constexpr double kBottleNeckBottom = 0.185;
const Eigen::Vector3d kBottleCom(0.0, 0.0, 0.1);

// Ray-parity inside test, written here independently of the library's BVH:
// an oblique ray so it rarely grazes edges.
bool insideMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.5773, 0.5923, 0.5620).normalized();
  int crossings = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d e1 = mesh.vertices[t[1]] - a;
    const Eigen::Vector3d e2 = mesh.vertices[t[2]] - a;
    const Eigen::Vector3d q = d.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(q) / det;
    const Eigen::Vector3d r = s.cross(e1);
    const double v = d.dot(r) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
    if (e2.dot(r) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

// No triangle touches the box (brute force over all triangles) and no point
// of a 3×3×3 grid in the box is inside the object (parity test).
bool penetrates(const TriangleMesh& mesh, const OrientedBox& box) {
  for (const auto& t : mesh.triangles) {
    if (boxTriangleOverlap(box, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])) return true;
  }
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        const Eigen::Vector3d local = box.half_size.cwiseProduct(Eigen::Vector3d(i, j, k));
        if (insideMesh(mesh, box.X_object_box * local)) return true;
      }
    }
  }
  return false;
}

TEST(HumanHandGeometry, DefaultsMatchTheReferenceAdultAndScaleWithStature) {
  const HumanHandGeometry def;
  const HumanHandGeometry ref = HumanHandGeometry::fromStature(0.189 / 0.1085);
  EXPECT_NEAR(ref.hand_length, def.hand_length, 1e-12);
  EXPECT_NEAR(ref.hand_breadth, def.hand_breadth, 1e-12);
  const HumanHandGeometry small = HumanHandGeometry::fromStature(1.5);
  EXPECT_NEAR(small.hand_length, 0.1085 * 1.5, 1e-9);
  EXPECT_LT(small.power_max_aperture, def.power_max_aperture);
  EXPECT_NEAR(small.hand_breadth / small.hand_length, def.hand_breadth / def.hand_length, 1e-12);
  EXPECT_THROW((void)HumanHandGeometry::fromStature(0.1), std::invalid_argument);
  EXPECT_THROW((void)HumanHandGeometry::fromStature(std::nan("")), std::invalid_argument);
}

TEST(HumanHandGrasps, BottleGetsPowerGraspsOnItsBodyAndPinchesOnItsCap) {
  const TriangleMesh bottle = loadAsset("bottle.obj");
  // All grasps kept: the cap's pinches are far from the COM and rank below
  // the body's, so the default max_grasps would cut them.
  HandGraspOptions options;
  options.max_grasps = 100000;
  const auto grasps = computeHumanHandGrasps(bottle, kBottleCom, HumanHandGeometry{}, options);
  int power_on_body = 0;
  int pinch_on_top = 0;
  for (const auto& g : grasps) {
    const Eigen::Vector3d c = g.X_object_hand.translation();
    if (g.kind == HandGrasp::Kind::power && c.z() < kBottleBodyTop && std::abs(g.aperture - 0.065) < 0.004) {
      ++power_on_body;
    }
    if (g.kind == HandGrasp::Kind::pinch && c.z() > kBottleNeckBottom && g.aperture < 0.035) ++pinch_on_top;
    // No side power grasp (the hand's breadth along the bottle) fits around
    // the neck and cap: the palm, a hand breadth wide, would hit the shoulder.
    // (Palm-on-top power grasps of the cap do fit.)
    const bool side = std::abs(g.X_object_hand.linear().col(0).z()) > 0.9;
    if (g.kind == HandGrasp::Kind::power && side) { EXPECT_LT(c.z(), kBottleNeckBottom); }
  }
  EXPECT_GT(power_on_body, 5);
  EXPECT_GT(pinch_on_top, 5);
  std::printf("bottle: %zu grasps, %d power on the body, %d pinches on the neck and cap\n", grasps.size(),
              power_on_body, pinch_on_top);
}

TEST(HumanHandGrasps, NoGraspPenetratesTheObject) {
  for (const std::string name : {"bottle.obj", "mug.obj"}) {
    const TriangleMesh mesh = loadAsset(name);
    const Eigen::Vector3d com = mesh.bounds().center();
    const HandGraspOptions options;
    const HumanHandGeometry hand;
    const auto grasps = computeHumanHandGrasps(mesh, com, hand, options);
    ASSERT_FALSE(grasps.empty()) << name;
    for (const auto& g : grasps) {
      for (const auto& box : handBoxes(hand, g, options.clearance)) {
        ASSERT_FALSE(penetrates(mesh, box)) << name << " grasp at " << g.X_object_hand.translation().transpose();
      }
    }
  }
}

TEST(HumanHandGrasps, AperturesFramesAndScoresAreValid) {
  const TriangleMesh mesh = tandem::twin::tessellate(tandem::twin::Shape::cylinder(0.03, 0.12), 32);
  const HumanHandGeometry hand;
  const HandGraspOptions options;
  const auto grasps = computeHumanHandGrasps(mesh, Eigen::Vector3d::Zero(), hand, options);
  ASSERT_FALSE(grasps.empty());
  bool has_power = false;
  bool has_pinch = false;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const HandGrasp& g = grasps[i];
    if (g.kind == HandGrasp::Kind::power) {
      has_power = true;
      EXPECT_LE(g.aperture + options.clearance, hand.power_max_aperture + 1e-12);
      EXPECT_GE(g.aperture, hand.power_min_aperture);
      EXPECT_LE(g.palm_distance, hand.finger_length + 1e-12);
    } else {
      has_pinch = true;
      EXPECT_LE(g.aperture + options.clearance, hand.pinch_max_aperture + 1e-12);
      EXPECT_GE(g.aperture, hand.pinch_min_aperture);
    }
    const Eigen::Matrix3d R = g.X_object_hand.linear();
    EXPECT_TRUE((R.transpose() * R).isIdentity(1e-9));
    EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
    EXPECT_GE(g.score, 0.0);
    EXPECT_LE(g.score, 1.0);
    if (i > 0) { EXPECT_GE(grasps[i - 1].score, g.score); }
  }
  EXPECT_TRUE(has_power);
  EXPECT_TRUE(has_pinch);
}

TEST(HumanHandGrasps, TooWideForEitherGraspGivesNothing) {
  // 0.2 m across every face: wider than any power grasp or pinch.
  const TriangleMesh cube = tandem_test::boxMesh(Eigen::Vector3d(0.2, 0.2, 0.2));
  EXPECT_TRUE(computeHumanHandGrasps(cube, Eigen::Vector3d::Zero(), HumanHandGeometry{}).empty());
}

TEST(HumanHandGrasps, SameSeedSameGraspsOtherSeedOtherGrasps) {
  const TriangleMesh bottle = loadAsset("bottle.obj");
  HandGraspOptions options;
  const auto a = computeHumanHandGrasps(bottle, kBottleCom, HumanHandGeometry{}, options);
  const auto b = computeHumanHandGrasps(bottle, kBottleCom, HumanHandGeometry{}, options);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].X_object_hand.isApprox(b[i].X_object_hand, 0.0));
    EXPECT_EQ(a[i].kind, b[i].kind);
    EXPECT_EQ(a[i].score, b[i].score);
  }
  options.seed = 7;
  const auto c = computeHumanHandGrasps(bottle, kBottleCom, HumanHandGeometry{}, options);
  ASSERT_FALSE(c.empty());
  EXPECT_FALSE(c.size() == a.size() && c.front().X_object_hand.isApprox(a.front().X_object_hand, 0.0));
}

TEST(HumanHandGrasps, BadArgumentsThrow) {
  const TriangleMesh cube = tandem_test::boxMesh(Eigen::Vector3d(0.05, 0.05, 0.05));
  HandGraspOptions options;
  options.friction = 0.0;
  EXPECT_THROW((void)computeHumanHandGrasps(cube, Eigen::Vector3d::Zero(), HumanHandGeometry{}, options),
               std::invalid_argument);
  HumanHandGeometry hand;
  hand.pinch_min_aperture = 0.1;  // above the maximum
  EXPECT_THROW((void)computeHumanHandGrasps(cube, Eigen::Vector3d::Zero(), hand), std::invalid_argument);
  TriangleMesh broken = cube;
  broken.triangles.emplace_back(0, 1, 99);
  EXPECT_THROW((void)computeHumanHandGrasps(broken, Eigen::Vector3d::Zero(), HumanHandGeometry{}),
               std::invalid_argument);
}

}  // namespace
