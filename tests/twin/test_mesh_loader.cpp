// loadMesh: STL, OBJ and DAE unit cubes come out with the right bounds in
// metres; node transforms, Collada units and axes; bad files throw InputError.
#include <gtest/gtest.h>

#include <string>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>

namespace tandem::twin {
namespace {

constexpr double kTol = 1e-6;  // m; the files are written with 6 digits at most

std::string meshPath(const std::string& name) { return std::string(TANDEM_TEST_DATA_DIR) + "/meshes/" + name; }

Eigen::AlignedBox3d boundsOf(const TriangleMesh& m) {
  Eigen::AlignedBox3d b;
  for (const auto& v : m.vertices) b.extend(v);
  return b;
}

void expectBounds(const TriangleMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::AlignedBox3d b = boundsOf(m);
  EXPECT_TRUE(b.min().isApprox(lo, kTol)) << "min " << b.min().transpose();
  EXPECT_TRUE(b.max().isApprox(hi, kTol)) << "max " << b.max().transpose();
}

// Each triangle's normal points away from the centre of a convex mesh.
void expectOutwardWinding(const TriangleMesh& m) {
  const Eigen::Vector3d centre = boundsOf(m).center();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = m.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    EXPECT_GT(n.dot((a + b + c) / 3.0 - centre), 0.0);
  }
}

void expectInputErrorNaming(const std::string& path, const std::string& fragment) {
  try {
    (void)loadMesh(path);
    FAIL() << "expected an InputError for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

const Eigen::Vector3d kHalf(0.5, 0.5, 0.5);

TEST(MeshLoaderTest, AsciiStlCubeIsWeldedWithUnitBounds) {
  const TriangleMesh m = loadMesh(meshPath("cube.stl"));
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);  // STL repeats corners per facet; they are joined
  expectBounds(m, -kHalf, kHalf);
  expectOutwardWinding(m);
}

TEST(MeshLoaderTest, ObjCubeHasUnitBounds) {
  const TriangleMesh m = loadMesh(meshPath("cube.obj"));
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);
  expectBounds(m, -kHalf, kHalf);
  expectOutwardWinding(m);
}

TEST(MeshLoaderTest, DaeCubeAppliesNodeTransformAndKeepsZUp) {
  // The node lifts the cube by 0.5 m along the file's z (its up axis). Assimp
  // would turn it to y up by default; Bullet and ROS keep the file's axes.
  const TriangleMesh m = loadMesh(meshPath("cube.dae"));
  EXPECT_EQ(m.triangles.size(), 12u);
  expectBounds(m, Eigen::Vector3d(-0.5, -0.5, 0.0), Eigen::Vector3d(0.5, 0.5, 1.0));
  expectOutwardWinding(m);
}

TEST(MeshLoaderTest, DaeInCentimetresComesOutInMetres) {
  // 10 x 20 x 30 cm box, offset 100 cm along x by its node.
  const TriangleMesh m = loadMesh(meshPath("box_cm_zup.dae"));
  expectBounds(m, Eigen::Vector3d(0.95, -0.1, -0.15), Eigen::Vector3d(1.05, 0.1, 0.15));
}

TEST(MeshLoaderTest, DaeWithYUpKeepsTheFileAxes) {
  const TriangleMesh m = loadMesh(meshPath("box_yup.dae"));
  expectBounds(m, Eigen::Vector3d(-0.5, -1.0, -1.5), Eigen::Vector3d(0.5, 1.0, 1.5));
}

TEST(MeshLoaderTest, MeshesOfAFileAreMerged) {
  const TriangleMesh m = loadMesh(meshPath("two_cubes.obj"));
  EXPECT_EQ(m.triangles.size(), 24u);
  EXPECT_EQ(m.vertices.size(), 16u);
  expectBounds(m, -kHalf, Eigen::Vector3d(3.5, 0.5, 0.5));
  for (const auto& t : m.triangles) {
    EXPECT_GE(t.minCoeff(), 0);
    EXPECT_LT(t.maxCoeff(), 16);
  }
}

TEST(MeshLoaderTest, FlatSquareLoads) {
  // A surface with no volume is still a mesh; rejecting it is the caller's call.
  const TriangleMesh m = loadMesh(meshPath("flat_square.obj"));
  EXPECT_EQ(m.triangles.size(), 2u);
  expectBounds(m, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0));
}

TEST(MeshLoaderTest, MissingFileThrows) { expectInputErrorNaming(meshPath("no_such_mesh.stl"), "not found"); }

TEST(MeshLoaderTest, DirectoryThrows) {
  expectInputErrorNaming(std::string(TANDEM_TEST_DATA_DIR) + "/meshes", "not found");
}

TEST(MeshLoaderTest, GarbageBytesThrow) { expectInputErrorNaming(meshPath("garbage.stl"), "cannot read mesh"); }

TEST(MeshLoaderTest, FileWithoutTrianglesThrows) { expectInputErrorNaming(meshPath("empty.obj"), "no triangles"); }

}  // namespace
}  // namespace tandem::twin
