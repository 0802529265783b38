// hullFacesAround: the faces of the full hull that may hold a point's
// projection, with their indices, on both hull paths; and the 2D polygon
// helpers it relies on to skip building the other faces' polygons.
#include <tandem/twin/convex_hull.hpp>
#include <tandem_test/mesh_fixtures.hpp>

// The polygon helpers are internal to twin (header-only); tested directly
// because their proofs are what keeps the face indices exact.
#include "../../twin/src/hull_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

namespace {

using tandem::twin::computeConvexHull;
using tandem::twin::ConvexHull;
using tandem::twin::ConvexHullWorkspace;
using tandem::twin::HullFace;
using tandem::twin::hullFacesAround;
using tandem::twin::HullFaceSubset;
using tandem::twin::TriangleMesh;
namespace detail = tandem::twin::detail;

// The vase with a 1 mm groove every tenth ring: not convex, so both calls
// take the general (Bullet) path.
TriangleMesh groovedVase(int segments, int rings) {
  TriangleMesh vase = tandem_test::vaseMesh(segments, rings);
  for (int r = 5; r < rings; r += 10) {
    for (int s = 0; s < segments; ++s) {
      auto& v = vase.vertices[static_cast<std::size_t>(r * segments + s)];
      const double radius = std::hypot(v.x(), v.y());
      v.x() *= (radius - 0.001) / radius;
      v.y() *= (radius - 0.001) / radius;
    }
  }
  return vase;
}

// Whether q's projection onto the face's plane lies more than `margin` (m)
// inside every edge of its polygon (the stable-placement test).
bool holds(const ConvexHull& hull, const HullFace& face, const Eigen::Vector3d& q, double margin) {
  const std::size_t m = face.vertices.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(face.vertices[i])];
    const Eigen::Vector3d& b = hull.vertices[static_cast<std::size_t>(face.vertices[(i + 1) % m])];
    const Eigen::Vector3d e = b - a;
    if (!(face.normal.cross(e).dot(q - a) > margin * e.norm())) return false;
  }
  return true;
}

// The subset's faces are the full hull's faces at their indices, to the bit,
// and every full face that holds the point is among them.
void expectExactSubset(const TriangleMesh& mesh, const Eigen::Vector3d& point, double margin) {
  ConvexHullWorkspace workspace;
  const HullFaceSubset subset = hullFacesAround(mesh, point, margin, 0.02, 1e-4, workspace);
  const ConvexHull full = computeConvexHull(mesh, 0.02, 1e-4, workspace);
  ASSERT_EQ(subset.face_index.size(), subset.hull.faces.size());
  EXPECT_EQ(subset.hull.volume, full.volume);
  std::vector<bool> selected(full.faces.size(), false);
  for (std::size_t i = 0; i < subset.hull.faces.size(); ++i) {
    const int index = subset.face_index[i];
    ASSERT_GE(index, 0);
    ASSERT_LT(static_cast<std::size_t>(index), full.faces.size());
    if (i > 0) {
      EXPECT_GT(index, subset.face_index[i - 1]);  // the full hull's order
    }
    selected[static_cast<std::size_t>(index)] = true;
    const HullFace& f = subset.hull.faces[i];
    const HullFace& g = full.faces[static_cast<std::size_t>(index)];
    EXPECT_EQ(f.normal, g.normal);
    EXPECT_EQ(f.offset, g.offset);
    EXPECT_EQ(subset.hull.facePolygon(f), full.facePolygon(g));
  }
  int holding = 0;
  for (std::size_t f = 0; f < full.faces.size(); ++f) {
    if (!holds(full, full.faces[f], point, margin)) continue;
    ++holding;
    EXPECT_TRUE(selected[f]) << "face " << f << " holds the point but was not selected";
  }
  // Few faces beyond the holding ones: the point of the call.
  EXPECT_LE(subset.hull.faces.size(), static_cast<std::size_t>(holding) + 8 + full.faces.size() / 20);
}

TEST(HullFacesAround, ConvexMeshesGiveTheFullHullsFacesAndIndices) {
  const std::vector<TriangleMesh> meshes = {tandem_test::vaseMesh(60, 50), tandem_test::cylinderMesh(0.03, 0.2, 24),
                                            tandem_test::boxMesh({0.1, 0.2, 0.3}),
                                            tandem_test::cylinderMesh(0.05, 0.03, 200)};
  for (const auto& mesh : meshes) {
    ASSERT_TRUE(tandem::twin::isConvexSurface(mesh));
    for (double margin : {0.0, 0.002, 0.005}) {
      expectExactSubset(mesh, Eigen::Vector3d::Zero(), margin);
      expectExactSubset(mesh, Eigen::Vector3d(0.004, -0.003, 0.02), margin);
    }
  }
}

TEST(HullFacesAround, GeneralPathGivesTheFullHullsFacesAndIndices) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TriangleMesh cloud;  // no triangles: a point cloud
  for (int i = 0; i < 400; ++i) cloud.vertices.emplace_back(0.1 * u(rng), 0.05 * u(rng), 0.08 * u(rng));
  const std::vector<TriangleMesh> meshes = {groovedVase(40, 30), cloud};
  for (const auto& mesh : meshes) {
    ASSERT_FALSE(tandem::twin::isConvexSurface(mesh));
    for (double margin : {0.0, 0.005}) {
      expectExactSubset(mesh, Eigen::Vector3d::Zero(), margin);
      expectExactSubset(mesh, Eigen::Vector3d(0.01, 0.004, -0.01), margin);
    }
  }
}

TEST(HullFacesAround, FineVaseSelectsOnlyItsCaps) {
  ConvexHullWorkspace workspace;
  const TriangleMesh vase = tandem_test::vaseMesh(100, 100);
  const HullFaceSubset subset = hullFacesAround(vase, Eigen::Vector3d::Zero(), 0.005, 0.02, 1e-4, workspace);
  ASSERT_EQ(subset.hull.faces.size(), 2u);  // the side strips are ~1.9 mm wide
  for (const auto& f : subset.hull.faces) {
    EXPECT_NEAR(std::abs(f.normal.z()), 1.0, 1e-12);
    EXPECT_EQ(f.vertices.size(), 100u);
  }
  EXPECT_EQ(subset.hull.vertices.size(), 200u);  // only the caps' vertices
  const ConvexHull full = computeConvexHull(vase, 0.02, 1e-4, workspace);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(subset.hull.faces[i].normal, full.faces[static_cast<std::size_t>(subset.face_index[i])].normal);
  }
}

TEST(HullFacesAround, DegenerateSetsGiveNoFacesAndNonFiniteThrows) {
  ConvexHullWorkspace workspace;
  TriangleMesh flat;
  for (int i = 0; i < 10; ++i) flat.vertices.emplace_back(0.01 * i, 0.02 * (i % 3), 0.0);
  const HullFaceSubset none = hullFacesAround(flat, Eigen::Vector3d::Zero(), 0.0, 0.02, 1e-4, workspace);
  EXPECT_TRUE(none.hull.faces.empty());
  EXPECT_TRUE(none.face_index.empty());
  EXPECT_EQ(none.hull.volume, 0.0);

  TriangleMesh nan = tandem_test::boxMesh({0.1, 0.1, 0.1});
  nan.vertices[5].z() = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)hullFacesAround(nan, Eigen::Vector3d::Zero(), 0.0, 0.02, 1e-4, workspace);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos) << e.what();
  }
}

// Seeded 2D point sets of the kinds face polygons come in, and the kinds that
// break naive tests: generic, thin strips in any orientation (and exactly
// axis-aligned), near-collinear at every scale, needles, duplicates.
std::vector<std::vector<Eigen::Vector2d>> polygonCases() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::vector<Eigen::Vector2d>> cases;
  for (int i = 0; i < 300; ++i) {
    std::vector<Eigen::Vector2d> pts;
    const int n = 3 + static_cast<int>(rng() % 30);
    const int kind = i % 6;
    const double angle = kind == 2 ? 0.0 : std::numbers::pi * u(rng);
    const Eigen::Rotation2Dd R(angle);
    const double scale = std::pow(10.0, -18.0 + 16.0 * (0.5 + 0.5 * u(rng)));  // 1e-18 .. 1e-2
    const Eigen::Vector2d offset(0.1 * u(rng), 0.1 * u(rng));
    for (int k = 0; k < n; ++k) {
      Eigen::Vector2d p;
      switch (kind) {
        case 0: p = Eigen::Vector2d(0.05 * u(rng), 0.05 * u(rng)); break;                        // generic
        case 1:                                                                                  // a strip
        case 2: p = R * Eigen::Vector2d(0.002 * (k % 2), 0.02 * (k / 2)); break;                 // axis-aligned
        case 3: p = R * Eigen::Vector2d(0.05 * u(rng), scale * u(rng)); break;                   // near-collinear
        case 4: p = R * Eigen::Vector2d(k == 0 ? 0.05 : scale * u(rng), scale * u(rng)); break;  // a needle
        default: p = Eigen::Vector2d(0.01 * (k % 3), 0.01 * ((k / 3) % 2)); break;               // duplicates
      }
      pts.push_back(p + offset);
    }
    cases.push_back(pts);
  }
  return cases;
}

TEST(HullPolygonHelpers, SurelyPolygonNeverClaimsAFaceTheChainDrops) {
  const double eps = 1e-12 * 0.2 * 0.2;  // as for a 0.2 m mesh
  std::vector<int> order, chain;
  int proven = 0, faces = 0, generic = 0, generic_proven = 0;
  const auto cases = polygonCases();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& pts = cases[i];
    const std::size_t size = detail::convexHull2d(pts, eps).size();
    EXPECT_EQ(detail::hull2dSize(pts, eps, order, chain), size) << "case " << i;
    faces += size >= 3 ? 1 : 0;
    if (detail::surelyPolygon(pts, eps)) {
      ++proven;
      EXPECT_GE(size, 3u) << "case " << i;
    }
    if (i % 6 <= 2) {  // generic and strips: the common faces, nearly all proven without sorting
      ++generic;
      generic_proven += detail::surelyPolygon(pts, eps) ? 1 : 0;
    }
  }
  EXPECT_GT(faces, proven / 2);
  EXPECT_GE(generic_proven, generic * 95 / 100);
  // Exactly collinear points make no face, and the test never says they do.
  std::vector<Eigen::Vector2d> line;
  for (int k = 0; k < 10; ++k) line.emplace_back(0.01 * k, 0.02 * k);
  EXPECT_LT(detail::convexHull2d(line, eps).size(), 3u);
  EXPECT_FALSE(detail::surelyPolygon(line, eps));
  EXPECT_EQ(detail::hull2dSize(line, eps, order, chain), detail::convexHull2d(line, eps).size());
}

TEST(HullPolygonHelpers, BoxMayHoldNeedsTheMarginInsideOnBothAxes) {
  const Eigen::Vector2d lo(0.0, 0.0), hi(0.1, 0.05);
  EXPECT_TRUE(detail::boxMayHold(lo, hi, Eigen::Vector2d(0.05, 0.025), 0.02, 0.0));
  EXPECT_FALSE(detail::boxMayHold(lo, hi, Eigen::Vector2d(0.05, 0.025), 0.03, 0.0));  // 0.025 from y's sides
  EXPECT_FALSE(detail::boxMayHold(lo, hi, Eigen::Vector2d(0.11, 0.025), 0.0, 0.0));
  EXPECT_TRUE(detail::boxMayHold(lo, hi, Eigen::Vector2d(0.1, 0.05), 0.0, 1e-9));  // on the corner, within slack
}

// A unit cube whose edge at y = z = 1 is bevelled by a strip 5e-13 m wide
// (two triangles, each of doubled area 7e-13 m², above the fast path's
// degenerate bound 1e-14 extent² but below the polygon test's collinearity
// tolerance 1e-12 extent²): the strip's points lie on one line within that
// tolerance, so it keeps its seed triangle as its polygon rather than
// vanishing, and face indices still count every merged group.
TriangleMesh sliverCube() {
  const double d = 5e-13;
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0},     {1, 1, 0},     {0, 1, 0},     {0, 0, 1},
                {1, 0, 1}, {1, 1, 1 - d}, {0, 1, 1 - d}, {1, 1 - d, 1}, {0, 1 - d, 1}};
  m.triangles = {{0, 2, 1}, {0, 3, 2},             // bottom, z = 0
                 {0, 1, 5}, {0, 5, 4},             // y = 0
                 {0, 4, 9}, {0, 9, 7}, {0, 7, 3},  // x = 0
                 {1, 2, 6}, {1, 6, 8}, {1, 8, 5},  // x = 1
                 {4, 5, 8}, {4, 8, 9},             // top, z = 1
                 {3, 7, 6}, {3, 6, 2},             // y = 1
                 {7, 9, 8}, {7, 8, 6}};            // the bevel
  return m;
}

TEST(HullFacesAround, ASliverStripKeepsItsSeedTriangleAsItsFace) {
  const TriangleMesh cube = sliverCube();
  ASSERT_TRUE(tandem::twin::isConvexSurface(cube));
  ConvexHullWorkspace workspace;
  const ConvexHull hull = computeConvexHull(cube, 0.02, 1e-4, workspace);
  ASSERT_EQ(hull.faces.size(), 7u);  // six sides and the strip
  int strips = 0;
  for (const auto& f : hull.faces) {
    EXPECT_GE(f.vertices.size(), 3u);
    if (std::abs(f.normal.y() - std::sqrt(0.5)) < 1e-3 && std::abs(f.normal.z() - std::sqrt(0.5)) < 1e-3) {
      ++strips;
      EXPECT_EQ(f.vertices.size(), 3u);  // the seed triangle
      EXPECT_NEAR(f.offset, std::sqrt(2.0), 1e-9);
    }
  }
  EXPECT_EQ(strips, 1);
  // The indices of the faces around a point count the strip too.
  expectExactSubset(cube, Eigen::Vector3d(0.5, 0.5, 0.5), 0.0);
  expectExactSubset(cube, Eigen::Vector3d(0.5, 0.9, 0.9), 0.0);
}

}  // namespace
