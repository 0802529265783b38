// Convex hull: face merging, orientation, volume, degenerate inputs.
#include <tandem/twin/convex_hull.hpp>
#include <tandem_test/mesh_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using tandem::twin::computeConvexHull;
using tandem::twin::ConvexHull;

// Every face is planar (within `planarity`, m), CCW seen from outside (its polygon's area vector
// points along the normal), and every point lies on the inner side.
void expectWellFormed(const ConvexHull& hull, const std::vector<Eigen::Vector3d>& points, double tol,
                      double planarity = 1e-9) {
  for (const auto& f : hull.faces) {
    ASSERT_GE(f.vertices.size(), 3u);
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
    const auto poly = hull.facePolygon(f);
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      area += poly[i].cross(poly[(i + 1) % poly.size()]);
      EXPECT_NEAR(f.normal.dot(poly[i]), f.offset, planarity);
    }
    EXPECT_GT(area.dot(f.normal), 0.0);
    for (const auto& p : points) EXPECT_LE(f.normal.dot(p) - f.offset, tol);
  }
}

TEST(ConvexHull, CubeHasSixSquareFacesAndItsVolume) {
  const auto box = tandem_test::boxMesh({0.1, 0.2, 0.3});
  const auto hull = computeConvexHull(box.vertices);
  EXPECT_EQ(hull.vertices.size(), 8u);
  ASSERT_EQ(hull.faces.size(), 6u);
  for (const auto& f : hull.faces) {
    EXPECT_EQ(f.vertices.size(), 4u);
    // Axis-aligned normals, offsets equal to the half extents.
    const Eigen::Vector3d a = f.normal.cwiseAbs();
    int axis = 0;
    EXPECT_NEAR(a.maxCoeff(&axis), 1.0, 1e-12);
    EXPECT_NEAR(f.offset, 0.5 * Eigen::Vector3d(0.1, 0.2, 0.3)[axis], 1e-12);
  }
  EXPECT_NEAR(hull.volume, 0.1 * 0.2 * 0.3, 1e-12);
  expectWellFormed(hull, box.vertices, 1e-12);
}

TEST(ConvexHull, CubeWithInteriorAndFacePointsKeepsSixFaces) {
  auto pts = tandem_test::boxMesh({1.0, 1.0, 1.0}).vertices;
  pts.emplace_back(0.0, 0.0, 0.0);   // interior
  pts.emplace_back(0.1, -0.2, 0.5);  // on the top face
  pts.emplace_back(0.5, 0.0, 0.0);   // on a side face
  const auto hull = computeConvexHull(pts);
  ASSERT_EQ(hull.faces.size(), 6u);
  for (const auto& f : hull.faces) EXPECT_EQ(f.vertices.size(), 4u);
  EXPECT_NEAR(hull.volume, 1.0, 1e-12);
}

TEST(ConvexHull, TetrahedronHasFourTriangles) {
  const std::vector<Eigen::Vector3d> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto hull = computeConvexHull(pts);
  ASSERT_EQ(hull.faces.size(), 4u);
  for (const auto& f : hull.faces) EXPECT_EQ(f.vertices.size(), 3u);
  EXPECT_NEAR(hull.volume, 1.0 / 6.0, 1e-12);
  expectWellFormed(hull, pts, 1e-12);
}

TEST(ConvexHull, RandomPointsInSphereLieInsideEveryFacePlane) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  while (pts.size() < 500) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    if (p.norm() <= 1.0) pts.push_back(0.2 * p);
  }
  const auto hull = computeConvexHull(pts);
  EXPECT_GE(hull.faces.size(), 4u);
  EXPECT_GT(hull.volume, 0.0);
  EXPECT_LT(hull.volume, 4.0 / 3.0 * std::numbers::pi * 0.008);
  // Bullet snaps to a grid of about 1e-4 of the extent, so facets are
  // planar only to that resolution once the planes support every point.
  expectWellFormed(hull, pts, 1e-12, 2e-4 * 0.4);
  // Euler's formula for a convex polyhedron whose faces are all triangles
  // or merged polygons: V - E + F = 2 with E = Σ face sizes / 2.
  std::size_t half_edges = 0;
  std::vector<bool> used(hull.vertices.size(), false);
  for (const auto& f : hull.faces) {
    half_edges += f.vertices.size();
    for (int v : f.vertices) used[static_cast<std::size_t>(v)] = true;
  }
  const auto v_count = static_cast<long>(std::count(used.begin(), used.end(), true));
  EXPECT_EQ(v_count - static_cast<long>(half_edges / 2) + static_cast<long>(hull.faces.size()), 2);
}

TEST(ConvexHull, TessellatedCylinderMergesCapsIntoTwoFaces) {
  constexpr int kSegments = 24;
  const double r = 0.04, len = 0.2;
  const auto cyl = tandem_test::cylinderMesh(r, len, kSegments);
  const auto hull = computeConvexHull(cyl.vertices);
  ASSERT_EQ(hull.faces.size(), static_cast<std::size_t>(kSegments + 2));
  int caps = 0;
  for (const auto& f : hull.faces) {
    if (std::abs(f.normal.z()) > 0.999) {
      ++caps;
      EXPECT_EQ(f.vertices.size(), static_cast<std::size_t>(kSegments));
      EXPECT_NEAR(f.offset, 0.5 * len, 1e-12);
    } else {
      EXPECT_EQ(f.vertices.size(), 4u);
      EXPECT_NEAR(f.normal.z(), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(caps, 2);
  // A regular 24-gon prism.
  const double polygon_area = 0.5 * kSegments * r * r * std::sin(2.0 * std::numbers::pi / kSegments);
  EXPECT_NEAR(hull.volume, polygon_area * len, 1e-12);
  expectWellFormed(hull, cyl.vertices, 1e-12);
}

TEST(ConvexHull, NearlyCoplanarTrianglesMergeWithinTolerance) {
  // A unit cube whose top centre is raised 1 mm: four slightly tilted top
  // triangles (2 mrad, within the angle tolerance). They stay separate under
  // a 0.1 mm plane distance and merge under 2 mm.
  auto pts = tandem_test::boxMesh({1.0, 1.0, 1.0}).vertices;
  pts.emplace_back(0.0, 0.0, 0.5 + 1e-3);
  const auto strict = computeConvexHull(pts, 0.02, 1e-4);
  EXPECT_EQ(strict.faces.size(), 9u);
  expectWellFormed(strict, pts, 1e-12);
  const auto merged = computeConvexHull(pts, 0.02, 2e-3);
  ASSERT_EQ(merged.faces.size(), 6u);
  expectWellFormed(merged, pts, 1e-12, 2e-3);
  // The merged top is the square, and its plane supports the raised point.
  for (const auto& f : merged.faces) {
    if (f.normal.z() > 0.99) {
      EXPECT_EQ(f.vertices.size(), 4u);
      EXPECT_NEAR(f.offset, 0.5 + 1e-3, 1e-4);
    }
  }
}

TEST(ConvexHull, PointsBarelyOutsideStillInsideEveryFacePlane) {
  // 10 µm above the top face: below Bullet's grid resolution, so Bullet may
  // drop it, but the face planes must still support it.
  auto pts = tandem_test::boxMesh({1.0, 1.0, 1.0}).vertices;
  pts.emplace_back(0.0, 0.0, 0.5 + 1e-5);
  const auto hull = computeConvexHull(pts);
  EXPECT_EQ(hull.faces.size(), 6u);
  expectWellFormed(hull, pts, 1e-12, 1e-4);
}

TEST(ConvexHull, DegenerateSetsGiveNoFacesAndZeroVolume) {
  const std::vector<std::vector<Eigen::Vector3d>> sets{
      {},
      {{0, 0, 0}},
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
      {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {-1, -1, -1}},     // collinear
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.2, 0.0}},  // coplanar
      {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}},                   // coincident
  };
  for (const auto& s : sets) {
    const auto hull = computeConvexHull(s);
    EXPECT_TRUE(hull.faces.empty());
    EXPECT_EQ(hull.volume, 0.0);
  }
}

TEST(ConvexHull, NonFinitePointThrows) {
  std::vector<Eigen::Vector3d> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}};
  EXPECT_THROW((void)computeConvexHull(pts), std::invalid_argument);
}

}  // namespace
