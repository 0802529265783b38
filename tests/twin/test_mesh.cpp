// Tessellation, transforms and volume integrals of tandem::twin meshes.
#include <tandem/twin/mesh.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace tandem::twin {
namespace {

constexpr double kPi = std::numbers::pi;

// Every edge of a closed, consistently wound mesh is used exactly once in each
// direction.
bool isClosedAndConsistent(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    auto it = directed.find({edge.second, edge.first});
    if (it == directed.end() || it->second != 1) return false;
  }
  return true;
}

// For a convex mesh containing `inside`, every triangle's normal points away.
bool windsOutward(const TriangleMesh& m, const Eigen::Vector3d& inside) {
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
    if (n.dot((a + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0 - inside) <= 0.0) return false;
  }
  return true;
}

TEST(MeshBounds, EmptyMeshHasEmptyBounds) { EXPECT_TRUE(TriangleMesh{}.bounds().isEmpty()); }

TEST(MeshBounds, BoundsEnclosesVertices) {
  TriangleMesh m;
  m.vertices = {{1, -2, 3}, {-1, 4, 0.5}, {0, 0, -7}};
  m.triangles = {{0, 1, 2}};
  const auto b = m.bounds();
  EXPECT_TRUE(b.min().isApprox(Eigen::Vector3d(-1, -2, -7)));
  EXPECT_TRUE(b.max().isApprox(Eigen::Vector3d(1, 4, 3)));
}

TEST(Tessellate, UnitBoxHasTwelveTrianglesUnitVolumeAndCentredCentroid) {
  const TriangleMesh m = tessellate(Shape::box({1, 1, 1}));
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_TRUE(isClosedAndConsistent(m));
  EXPECT_TRUE(windsOutward(m, Eigen::Vector3d::Zero()));
  const auto p = volumeProperties(m);
  EXPECT_NEAR(p.volume, 1.0, 1e-9);
  EXPECT_NEAR(p.centroid.norm(), 0.0, 1e-12);
}

TEST(Tessellate, BoxExtentsAreFullSizes) {
  const TriangleMesh m = tessellate(Shape::box({0.2, 0.4, 1.0}));
  const auto b = m.bounds();
  EXPECT_TRUE(b.sizes().isApprox(Eigen::Vector3d(0.2, 0.4, 1.0), 1e-12));
  EXPECT_NEAR(b.center().norm(), 0.0, 1e-12);
  EXPECT_NEAR(volumeProperties(m).volume, 0.2 * 0.4 * 1.0, 1e-12);
}

TEST(Tessellate, CylinderVolumeMatchesInscribedPrismAndApproachesPiR2H) {
  const double r = 0.05, h = 0.3;
  for (int n : {8, 24, 64}) {
    const TriangleMesh m = tessellate(Shape::cylinder(r, h), n);
    EXPECT_TRUE(isClosedAndConsistent(m)) << n;
    EXPECT_TRUE(windsOutward(m, Eigen::Vector3d::Zero())) << n;
    const auto p = volumeProperties(m);
    // The n-gon inscribed in the circle has area n/2 r^2 sin(2 pi / n).
    const double prism = 0.5 * n * r * r * std::sin(2.0 * kPi / n) * h;
    EXPECT_NEAR(p.volume, prism, 1e-12) << n;
    // Its relative deficit against pi r^2 h is 1 - sin(2pi/n)/(2pi/n) <= (2pi/n)^2/6.
    const double exact = kPi * r * r * h;
    const double bound = std::pow(2.0 * kPi / n, 2) / 6.0;
    EXPECT_LT(p.volume, exact);
    EXPECT_LE((exact - p.volume) / exact, bound) << n;
    EXPECT_NEAR(p.centroid.norm(), 0.0, 1e-12) << n;
    const auto b = m.bounds();
    EXPECT_NEAR(b.min().z(), -h / 2, 1e-12);
    EXPECT_NEAR(b.max().z(), h / 2, 1e-12);
  }
}

TEST(Tessellate, SphereVerticesOnSurfaceAndVolumeConverges) {
  const double r = 0.1;
  double previous_error = 1.0;
  for (int n : {8, 24, 64}) {
    const TriangleMesh m = tessellate(Shape::sphere(r), n);
    EXPECT_TRUE(isClosedAndConsistent(m)) << n;
    EXPECT_TRUE(windsOutward(m, Eigen::Vector3d::Zero())) << n;
    for (const auto& v : m.vertices) EXPECT_NEAR(v.norm(), r, 1e-12);
    const auto p = volumeProperties(m);
    const double exact = 4.0 / 3.0 * kPi * r * r * r;
    const double error = (exact - p.volume) / exact;
    EXPECT_GT(error, 0.0) << n;  // inscribed polyhedron
    EXPECT_LT(error, previous_error) << n;
    previous_error = error;
    EXPECT_NEAR(p.centroid.norm(), 0.0, 1e-12) << n;
  }
  EXPECT_LT(previous_error, 0.01);  // 64 meridians, 32 stacks: well under 1 %
}

TEST(Tessellate, MeshShapeAppliesScale) {
  auto unit = std::make_shared<TriangleMesh>(tessellate(Shape::box({1, 1, 1})));
  const TriangleMesh m = tessellate(Shape::fromMesh(unit, {2.0, 3.0, 0.5}));
  EXPECT_TRUE(m.bounds().sizes().isApprox(Eigen::Vector3d(2.0, 3.0, 0.5), 1e-12));
  EXPECT_NEAR(volumeProperties(m).volume, 3.0, 1e-12);
}

TEST(Tessellate, MirroringScaleKeepsOutwardWinding) {
  auto unit = std::make_shared<TriangleMesh>(tessellate(Shape::box({1, 1, 1})));
  const TriangleMesh m = tessellate(Shape::fromMesh(unit, {-1.0, 1.0, 1.0}));
  EXPECT_TRUE(windsOutward(m, Eigen::Vector3d::Zero()));
  EXPECT_NEAR(volumeProperties(m).volume, 1.0, 1e-12);
}

TEST(Shape, FactoriesRejectNegativeOrNullInput) {
  EXPECT_THROW((void)Shape::box({1, -1, 1}), std::invalid_argument);
  EXPECT_THROW((void)Shape::cylinder(-0.1, 1), std::invalid_argument);
  EXPECT_THROW((void)Shape::sphere(std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)Shape::fromMesh(nullptr), std::invalid_argument);
  EXPECT_THROW((void)tessellate(Shape::cylinder(1, 1), 2), std::invalid_argument);
}

TEST(VolumeProperties, OffsetBoxCentroidFollowsTranslation) {
  const Pose X =
      makePose({10.0, -4.0, 2.5}, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())));
  const TriangleMesh m = transformed(tessellate(Shape::box({0.3, 0.2, 0.1})), X);
  const auto p = volumeProperties(m);
  EXPECT_NEAR(p.volume, 0.3 * 0.2 * 0.1, 1e-12);
  EXPECT_NEAR((p.centroid - X.translation()).norm(), 0.0, 1e-9);
}

TEST(VolumeProperties, TetrahedronCentroidIsVertexMean) {
  // The corner tetrahedron of the unit cube: not centred on the origin.
  TriangleMesh tet;
  tet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const auto p = volumeProperties(tet);
  EXPECT_NEAR(p.volume, 1.0 / 6.0, 1e-12);
  EXPECT_TRUE(p.centroid.isApprox(Eigen::Vector3d(0.25, 0.25, 0.25), 1e-12));
}

TEST(VolumeProperties, InvertedWindingGivesNegativeVolume) {
  TriangleMesh m = tessellate(Shape::box({1, 1, 1}));
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(volumeProperties(m).volume, -1.0, 1e-9);
}

TEST(VolumeProperties, EmptyMeshIsZero) {
  const auto p = volumeProperties(TriangleMesh{});
  EXPECT_EQ(p.volume, 0.0);
  EXPECT_TRUE(p.centroid.isZero());
}

TEST(Transformed, MapsVerticesAndKeepsTriangles) {
  const TriangleMesh m = tessellate(Shape::box({1, 1, 1}));
  const Pose X = makePose({1, 2, 3});
  const TriangleMesh t = transformed(m, X);
  ASSERT_EQ(t.vertices.size(), m.vertices.size());
  EXPECT_EQ(t.triangles, m.triangles);
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    EXPECT_TRUE(t.vertices[i].isApprox(m.vertices[i] + Eigen::Vector3d(1, 2, 3)));
  }
}

}  // namespace
}  // namespace tandem::twin
