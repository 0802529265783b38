// Parallel-jaw grasps: antipodal axes, ranking, collision-free hands, seeds.
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/twin/convex_hull.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem_test/mesh_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using tandem::planner::boxTriangleOverlap;
using tandem::planner::computeGripperGrasps;
using tandem::planner::GraspOptions;
using tandem::planner::gripperBoxes;
using tandem::planner::GripperGeometry;
using tandem::planner::GripperGrasp;
using tandem::planner::OrientedBox;
using tandem::twin::TriangleMesh;

// Brute force over all triangles with the library's SAT routine.
bool handCollides(const TriangleMesh& mesh, const OrientedBox& box) {
  for (const auto& t : mesh.triangles) {
    if (boxTriangleOverlap(box, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])) return true;
  }
  return false;
}

// Independent of the SAT: for a convex mesh, no grid point of the box lies
// strictly inside the object's hull, and no object vertex strictly inside the box.
void expectNoPenetrationByPoints(const TriangleMesh& mesh, const OrientedBox& box, double tol) {
  const auto hull = tandem::twin::computeConvexHull(mesh.vertices);
  auto inside_object = [&](const Eigen::Vector3d& p) {
    for (const auto& f : hull.faces) {
      if (f.normal.dot(p) - f.offset > -tol) return false;
    }
    return true;
  };
  constexpr int kSteps = 8;
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      for (int k = 0; k <= kSteps; ++k) {
        const Eigen::Vector3d local =
            (Eigen::Vector3d(i, j, k) * (2.0 / kSteps) - Eigen::Vector3d::Ones()).cwiseProduct(box.half_size);
        ASSERT_FALSE(inside_object(box.X_object_box * local));
      }
    }
  }
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d local = box.X_object_box.inverse() * v;
    ASSERT_FALSE(((local.cwiseAbs() - box.half_size).array() < -tol).all());
  }
}

void expectCollisionFree(const TriangleMesh& mesh, const std::vector<GripperGrasp>& grasps,
                         const GripperGeometry& gripper, const GraspOptions& options) {
  for (const auto& g : grasps) {
    for (const auto& box : gripperBoxes(gripper, g.X_object_tool, g.width + options.clearance)) {
      ASSERT_FALSE(handCollides(mesh, box));
      expectNoPenetrationByPoints(mesh, box, 1e-9);
    }
  }
}

TEST(GripperGrasps, BottleGraspsAreHorizontalThroughItsAxisBestAtTheCom) {
  const double r = 0.03, len = 0.2;
  const auto bottle = tandem_test::cylinderMesh(r, len, 24);
  const GripperGeometry gripper;
  GraspOptions options;
  const auto grasps = computeGripperGrasps(bottle, Eigen::Vector3d::Zero(), gripper, options);
  ASSERT_GE(grasps.size(), 10u);
  const double max_axis_offset = r * std::sin(std::numbers::pi / 24) + 1e-9;  // half a side facet
  for (const auto& g : grasps) {
    const Eigen::Vector3d y = g.X_object_tool.linear().col(1);
    const Eigen::Vector3d c = g.X_object_tool.translation();
    EXPECT_NEAR(y.z(), 0.0, 1e-9);
    // Distance from the bottle's axis (object z) to the horizontal grasp line.
    EXPECT_LE(std::abs(c.x() * y.y() - c.y() * y.x()), max_axis_offset);
    EXPECT_NEAR(g.width, 2.0 * r * std::cos(std::numbers::pi / 24), 1e-9);
    EXPECT_NEAR(g.antipodal_quality, 1.0, 1e-9);  // parallel opposite facets
    EXPECT_NEAR(g.com_distance, c.norm(), 1e-12);
    // A right-handed TCP frame.
    EXPECT_TRUE(g.X_object_tool.linear().isUnitary(1e-9));
    EXPECT_NEAR(g.X_object_tool.linear().determinant(), 1.0, 1e-9);
  }
  for (std::size_t i = 1; i < grasps.size(); ++i) EXPECT_GE(grasps[i - 1].score, grasps[i].score);
  EXPECT_LT(std::abs(grasps.front().X_object_tool.translation().z()), 0.01);
  // From the side: a top-down hand would drive its fingers into the bottle.
  EXPECT_NEAR(grasps.front().X_object_tool.linear().col(2).z(), 0.0, 1e-9);
  expectCollisionFree(bottle, grasps, gripper, options);
}

TEST(GripperGrasps, WideBoxIsGraspedOnlyAcrossItsNarrowAxis) {
  const Eigen::Vector3d size(0.2, 0.15, 0.05);
  const auto box = tandem_test::boxMesh(size);
  const GripperGeometry gripper;
  const GraspOptions options;
  const auto grasps = computeGripperGrasps(box, Eigen::Vector3d::Zero(), gripper, options);
  ASSERT_FALSE(grasps.empty());
  for (const auto& g : grasps) {
    EXPECT_NEAR(std::abs(g.X_object_tool.linear().col(1).z()), 1.0, 1e-9);
    EXPECT_NEAR(g.width, 0.05, 1e-9);
    // The palm stays outside: the hand holds the slab by its rim.
    const Eigen::Vector3d c = g.X_object_tool.translation();
    const double to_rim = std::min(0.1 - std::abs(c.x()), 0.075 - std::abs(c.y()));
    EXPECT_LE(to_rim, gripper.finger_length - gripper.tcp_to_tip + 1e-9);
  }
  expectCollisionFree(box, grasps, gripper, options);
}

TEST(GripperGrasps, ObjectWiderThanTheGripperEverywhereHasNoGrasps) {
  const auto cube = tandem_test::boxMesh({0.1, 0.1, 0.1});
  EXPECT_TRUE(computeGripperGrasps(cube, Eigen::Vector3d::Zero(), GripperGeometry{}, GraspOptions{}).empty());
}

TEST(GripperGrasps, FrictionConeLimitsTheContactPairs) {
  // A regular tetrahedron (edge 4 cm): a ray through a face meets another
  // face 70.5° off its normal, outside atan(0.5) but inside atan(3).
  const double e = 0.04;
  TriangleMesh tet;
  tet.vertices = {{e, e, e}, {e, -e, -e}, {-e, e, -e}, {-e, -e, e}};
  for (auto& v : tet.vertices) v *= 0.5 / std::sqrt(2.0);
  tet.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  GraspOptions options;
  EXPECT_TRUE(computeGripperGrasps(tet, Eigen::Vector3d::Zero(), GripperGeometry{}, options).empty());
  options.friction = 3.0;
  const auto grasps = computeGripperGrasps(tet, Eigen::Vector3d::Zero(), GripperGeometry{}, options);
  ASSERT_FALSE(grasps.empty());
  for (const auto& g : grasps) EXPECT_LT(g.antipodal_quality, 1.0);
  expectCollisionFree(tet, grasps, GripperGeometry{}, options);
}

TEST(GripperGrasps, SameSeedSameGraspsOtherSeedOtherSamples) {
  const auto bottle = tandem_test::cylinderMesh(0.03, 0.2, 24);
  GraspOptions options;
  options.seed = 7;
  const auto a = computeGripperGrasps(bottle, Eigen::Vector3d::Zero(), GripperGeometry{}, options);
  const auto b = computeGripperGrasps(bottle, Eigen::Vector3d::Zero(), GripperGeometry{}, options);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].X_object_tool.matrix(), b[i].X_object_tool.matrix());
    EXPECT_EQ(a[i].score, b[i].score);
  }
  options.seed = 8;
  const auto c = computeGripperGrasps(bottle, Eigen::Vector3d::Zero(), GripperGeometry{}, options);
  ASSERT_FALSE(c.empty());
  EXPECT_NE(a.front().X_object_tool.translation(), c.front().X_object_tool.translation());
}

TEST(GripperGrasps, OffCentreComMovesTheBestGrasp) {
  const auto bottle = tandem_test::cylinderMesh(0.03, 0.2, 24);
  const Eigen::Vector3d com(0.0, 0.0, -0.05);
  const auto grasps = computeGripperGrasps(bottle, com, GripperGeometry{}, GraspOptions{});
  ASSERT_FALSE(grasps.empty());
  EXPECT_NEAR(grasps.front().X_object_tool.translation().z(), -0.05, 0.01);
}

TEST(GripperGrasps, MaxGraspsAndDeduplicationBoundTheResult) {
  const auto bottle = tandem_test::cylinderMesh(0.03, 0.2, 24);
  GraspOptions options;
  options.max_grasps = 5;
  const auto grasps = computeGripperGrasps(bottle, Eigen::Vector3d::Zero(), GripperGeometry{}, options);
  EXPECT_EQ(grasps.size(), 5u);
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    for (std::size_t j = i + 1; j < grasps.size(); ++j) {
      const bool same_place = (grasps[i].X_object_tool.translation() - grasps[j].X_object_tool.translation()).norm() <
                              options.dedup_distance;
      const bool same_approach = grasps[i].X_object_tool.linear().col(2).dot(grasps[j].X_object_tool.linear().col(2)) >
                                 std::cos(options.dedup_angle);
      EXPECT_FALSE(same_place && same_approach);
    }
  }
}

TEST(GripperGrasps, BadArgumentsThrow) {
  const auto cube = tandem_test::boxMesh({0.05, 0.05, 0.05});
  GraspOptions options;
  options.friction = 0.0;
  EXPECT_THROW((void)computeGripperGrasps(cube, Eigen::Vector3d::Zero(), GripperGeometry{}, options),
               std::invalid_argument);
  GripperGeometry gripper;
  gripper.finger_length = -1.0;
  EXPECT_THROW((void)computeGripperGrasps(cube, Eigen::Vector3d::Zero(), gripper, GraspOptions{}),
               std::invalid_argument);
  TriangleMesh broken = cube;
  broken.triangles.emplace_back(0, 1, 99);
  EXPECT_THROW((void)computeGripperGrasps(broken, Eigen::Vector3d::Zero(), GripperGeometry{}, GraspOptions{}),
               std::invalid_argument);
  EXPECT_TRUE(computeGripperGrasps(TriangleMesh{}, Eigen::Vector3d::Zero(), GripperGeometry{}, GraspOptions{}).empty());
}

TEST(BoxTriangleOverlap, SeparatingAxesAndTouching) {
  OrientedBox box;
  box.half_size = {0.1, 0.1, 0.1};
  // Crossing the box without any vertex inside it.
  EXPECT_TRUE(boxTriangleOverlap(box, {-1.0, -1.0, 0.0}, {1.0, -1.0, 0.0}, {0.0, 1.0, 0.0}));
  // Entirely beside it.
  EXPECT_FALSE(boxTriangleOverlap(box, {0.2, 0.0, 0.0}, {0.3, 0.0, 0.0}, {0.2, 0.1, 0.0}));
  // Near a corner: no face axis separates, the triangle's normal does (the
  // plane x + y + z = 0.31 just misses the corner, where x + y + z = 0.3).
  EXPECT_FALSE(boxTriangleOverlap(box, {0.31, 0.0, 0.0}, {0.0, 0.31, 0.0}, {0.0, 0.0, 0.31}));
  EXPECT_TRUE(boxTriangleOverlap(box, {0.29, 0.0, 0.0}, {0.0, 0.29, 0.0}, {0.0, 0.0, 0.29}));
  // Flat in z = 0 beyond the box's vertical edge at x = y = 0.1: the face
  // axes and the normal overlap; only edge × z along (1, 1, 0) separates.
  EXPECT_FALSE(boxTriangleOverlap(box, {0.25, 0.0, 0.0}, {0.0, 0.25, 0.0}, {0.3, 0.3, 0.0}));
  EXPECT_TRUE(boxTriangleOverlap(box, {0.19, 0.0, 0.0}, {0.0, 0.19, 0.0}, {0.3, 0.3, 0.0}));
  // Rotated and moved boxes.
  box.X_object_box = tandem::twin::Pose(Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()));
  box.X_object_box.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_TRUE(boxTriangleOverlap(box, {1.13, -0.5, -0.5}, {1.13, 0.5, -0.5}, {1.13, 0.0, 0.5}));  // within 0.1·√2
  EXPECT_FALSE(boxTriangleOverlap(box, {1.15, -0.5, -0.5}, {1.15, 0.5, -0.5}, {1.15, 0.0, 0.5}));
}

TEST(GripperBoxes, FingersFlankTheTcpAndThePalmSitsBehind) {
  const GripperGeometry g;
  const auto boxes = gripperBoxes(g, tandem::twin::Pose::Identity(), 0.06);
  ASSERT_EQ(boxes.size(), 3u);
  // Fingers: inner faces at ±0.03, tips at z = tcp_to_tip.
  EXPECT_NEAR(boxes[1].X_object_box.translation().y() - boxes[1].half_size.y(), 0.03, 1e-12);
  EXPECT_NEAR(boxes[2].X_object_box.translation().y() + boxes[2].half_size.y(), -0.03, 1e-12);
  EXPECT_NEAR(boxes[1].X_object_box.translation().z() + boxes[1].half_size.z(), g.tcp_to_tip, 1e-12);
  // Palm front where the fingers start.
  EXPECT_NEAR(boxes[0].X_object_box.translation().z() + boxes[0].half_size.z(), g.tcp_to_tip - g.finger_length, 1e-12);
}

TEST(GripperGrasps, BottleAssetRanksTheCentreGraspHighestAndAllAreFreeAndInStroke) {
  const auto bottle = tandem::twin::loadMesh(std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/objects/bottle.obj");
  const Eigen::Vector3d com = tandem::twin::volumeProperties(bottle).centroid;
  const GripperGeometry gripper;
  const GraspOptions options;
  const auto grasps = computeGripperGrasps(bottle, com, gripper, options);
  ASSERT_FALSE(grasps.empty());
  // The best grasp is the one closest to the COM, give or take one 4 mm
  // dedup radius: the COM term dominates the score (weight 0.7).
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& g : grasps) closest = std::min(closest, g.com_distance);
  EXPECT_LT(grasps.front().com_distance, closest + options.dedup_distance + 1e-3);
  EXPECT_LT(grasps.front().com_distance, 0.02);
  for (const auto& g : grasps) {
    EXPECT_GE(g.width, gripper.min_opening);
    EXPECT_LE(g.width + options.clearance, gripper.max_opening + 1e-12);
    for (const auto& box : gripperBoxes(gripper, g.X_object_tool, g.width + options.clearance)) {
      ASSERT_FALSE(handCollides(bottle, box));
    }
  }
}

// --- bad meshes ---------------------------------------------------------------
// Grasps need a surface: contacts are sampled on triangles and the opposite
// contact is found by a ray cast. So a point cloud or an empty mesh has no
// grasps, a flat sheet has none (no opposite surface), zero-area triangles
// are never sampled or hit, and an open mesh is grasped only where both
// contacts exist (the documented fallback: no hull is taken).

TEST(GripperGraspsBadMeshes, PointCloudAndFlatSheetHaveNoGrasps) {
  auto cloud = tandem_test::boxMesh({0.05, 0.05, 0.05});
  cloud.triangles.clear();
  EXPECT_TRUE(computeGripperGrasps(cloud, Eigen::Vector3d::Zero(), GripperGeometry{}, GraspOptions{}).empty());
  TriangleMesh sheet;
  sheet.vertices = {{-0.02, -0.02, 0}, {0.02, -0.02, 0}, {0.02, 0.02, 0}, {-0.02, 0.02, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_TRUE(computeGripperGrasps(sheet, Eigen::Vector3d::Zero(), GripperGeometry{}, GraspOptions{}).empty());
}

TEST(GripperGraspsBadMeshes, ZeroAreaTrianglesChangeNothing) {
  const auto cube = tandem_test::boxMesh({0.05, 0.05, 0.05});
  auto degenerate = cube;
  degenerate.triangles.emplace_back(0, 0, 0);
  degenerate.triangles.emplace_back(1, 2, 2);
  const auto a = computeGripperGrasps(cube, Eigen::Vector3d::Zero(), GripperGeometry{}, GraspOptions{});
  const auto b = computeGripperGrasps(degenerate, Eigen::Vector3d::Zero(), GripperGeometry{}, GraspOptions{});
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].X_object_tool.isApprox(b[i].X_object_tool, 1e-12));
}

TEST(GripperGraspsBadMeshes, OpenBoxIsGraspedOnlyAcrossItsClosedWalls) {
  const GripperGeometry gripper;
  const GraspOptions options;
  auto open = tandem_test::boxMesh({0.05, 0.05, 0.05});
  open.triangles.resize(open.triangles.size() - 2);  // the last quad is the +x wall
  const auto grasps = computeGripperGrasps(open, Eigen::Vector3d::Zero(), gripper, options);
  ASSERT_FALSE(grasps.empty());
  for (const auto& g : grasps) {
    EXPECT_LT(std::abs(g.X_object_tool.linear().col(1).x()), 0.5);  // never closing along x
    for (const auto& box : gripperBoxes(gripper, g.X_object_tool, g.width + options.clearance)) {
      ASSERT_FALSE(handCollides(open, box));
    }
  }
}

}  // namespace
