// Headless EGL rendering: id buffers checked against the pinhole projection,
// occlusion, camera conventions, the colour image and the mesh cache.
//
// These tests construct a real Renderer. If EGL cannot make a context they
// fail (the constructor throws); they are never skipped, because the project
// requires Mesa's surfaceless platform to work in CI.
#include <tandem/twin/renderer.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <set>

namespace tandem::twin {
namespace {

MeshPtr boxMesh(const Eigen::Vector3d& size) {
  return std::make_shared<const TriangleMesh>(tessellate(Shape::box(size)));
}

DrawItem item(MeshPtr mesh, const Eigen::Vector3d& xyz, std::uint32_t id,
              const Rgba& rgba = Rgba(0.7f, 0.7f, 0.7f, 1.0f)) {
  DrawItem d;
  d.mesh = std::move(mesh);
  d.X_W_item = makePose(xyz);
  d.id = id;
  d.rgba = rgba;
  return d;
}

Camera camera(int width, int height) {
  Camera c;  // at the world origin, looking along world +x, z up
  c.width = width;
  c.height = height;
  return c;
}

// Focal length in pixels of the pinhole model behind Camera.
double focalPx(const Camera& c) { return 0.5 * c.height / std::tan(0.5 * c.vertical_fov); }

// Pixel (column, row from the top) where a world point lands; pixel centres
// are at half-integers, so the pixel index is floor() of this.
Eigen::Vector2d project(const Camera& c, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = c.X_W_camera.inverse() * p_W;  // x forward, y left, z up
  const double f = focalPx(c);
  return {0.5 * c.width - f * p.y() / p.x(), 0.5 * c.height - f * p.z() / p.x()};
}

std::uint32_t at(const IdImage& img, const Eigen::Vector2d& px) {
  const int x = static_cast<int>(std::floor(px.x()));
  const int y = static_cast<int>(std::floor(px.y()));
  return img.ids.at(static_cast<std::size_t>(y) * img.width + x);
}

struct Coverage {
  std::size_t count{0};
  Eigen::Vector2d mean{Eigen::Vector2d::Zero()};  // pixel centre, column and row from the top
};

Coverage coverage(const IdImage& img, std::uint32_t id) {
  Coverage c;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.ids[static_cast<std::size_t>(y) * img.width + x] == id) {
        ++c.count;
        c.mean += Eigen::Vector2d(x + 0.5, y + 0.5);
      }
    }
  }
  if (c.count > 0) c.mean /= static_cast<double>(c.count);
  return c;
}

TEST(Renderer, IdImageHasCameraSizeAndEmptySceneIsBackground) {
  Renderer r;
  const IdImage img = r.renderIds({}, camera(64, 48));
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
  ASSERT_EQ(img.ids.size(), 64u * 48u);
  EXPECT_EQ(coverage(img, 0).count, img.ids.size());
}

TEST(Renderer, CubeStraightAheadCoversPinholePixelCount) {
  Renderer r;
  const Camera c = camera(640, 480);
  const double side = 0.5, distance = 2.0;  // m, to the cube centre
  const IdImage img = r.renderIds({item(boxMesh({side, side, side}), {distance, 0, 0}, 7)}, c);
  // Only the front face is visible (the camera lies between the side faces'
  // planes); it is a square at distance - side/2.
  const double side_px = focalPx(c) * side / (distance - 0.5 * side);
  const Coverage cov = coverage(img, 7);
  EXPECT_NEAR(static_cast<double>(cov.count), side_px * side_px, 0.03 * side_px * side_px);
  EXPECT_NEAR(cov.mean.x(), 320.0, 0.5);
  EXPECT_NEAR(cov.mean.y(), 240.0, 0.5);
  EXPECT_EQ(coverage(img, 0).count + cov.count, img.ids.size());
}

TEST(Renderer, PixelCountScalesWithInverseSquareDistance) {
  Renderer r;
  const Camera c = camera(320, 240);
  const MeshPtr cube = boxMesh({0.3, 0.3, 0.3});
  const double near_count = static_cast<double>(coverage(r.renderIds({item(cube, {1.5, 0, 0}, 1)}, c), 1).count);
  const double far_count = static_cast<double>(coverage(r.renderIds({item(cube, {3.0, 0, 0}, 1)}, c), 1).count);
  const double expected_ratio = std::pow((3.0 - 0.15) / (1.5 - 0.15), 2);
  EXPECT_NEAR(near_count / far_count, expected_ratio, 0.06 * expected_ratio);
}

TEST(Renderer, IdsDecodeExactly) {
  Renderer r;
  const Camera c = camera(320, 240);
  const std::uint32_t ids[] = {1u, 0x01020304u, 0xDEADBEEFu, 0xFF000001u, 0x80808080u, 0xFFFFFFFFu};
  const MeshPtr cube = boxMesh({0.15, 0.15, 0.15});
  DrawList items;
  std::map<std::uint32_t, Eigen::Vector3d> centres;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d p(3.0, 1.0 - 0.4 * i, 0.0);  // a row from left to right
    items.push_back(item(cube, p, ids[i]));
    centres[ids[i]] = p;
  }
  const IdImage img = r.renderIds(items, c);
  for (const auto& [id, p] : centres) { EXPECT_EQ(at(img, project(c, p)), id) << std::hex << id; }
  std::set<std::uint32_t> seen(img.ids.begin(), img.ids.end());
  std::set<std::uint32_t> expected(std::begin(ids), std::end(ids));
  expected.insert(0);
  EXPECT_EQ(seen, expected);  // no blended or rounded values anywhere
}

TEST(Renderer, NearerItemOccludesFartherRegardlessOfDrawOrder) {
  Renderer r;
  const Camera c = camera(320, 240);
  const DrawItem near_item = item(boxMesh({0.2, 0.2, 0.2}), {2.0, 0, 0}, 1);
  const DrawItem far_item = item(boxMesh({1.0, 1.0, 1.0}), {4.0, 0, 0}, 2);
  for (const DrawList& items : {DrawList{near_item, far_item}, DrawList{far_item, near_item}}) {
    const IdImage img = r.renderIds(items, c);
    EXPECT_EQ(at(img, {160.0, 120.0}), 1u);
    // The far cube's rim shows around the near one.
    EXPECT_EQ(at(img, project(c, {3.5, 0.4, 0.0})), 2u);
    EXPECT_GT(coverage(img, 2).count, coverage(img, 1).count);
  }
}

TEST(Renderer, LeftOfCameraIsLeftOfImageAndUpIsTop) {
  Renderer r;
  const Camera c = camera(320, 240);
  const MeshPtr cube = boxMesh({0.2, 0.2, 0.2});
  const Coverage left = coverage(r.renderIds({item(cube, {2.0, 0.6, 0.0}, 1)}, c), 1);
  ASSERT_GT(left.count, 0u);
  EXPECT_LT(left.mean.x(), 160.0);
  EXPECT_NEAR(left.mean.y(), 120.0, 1.0);
  const Coverage up = coverage(r.renderIds({item(cube, {2.0, 0.0, 0.6}, 1)}, c), 1);
  ASSERT_GT(up.count, 0u);
  EXPECT_LT(up.mean.y(), 120.0);
  EXPECT_NEAR(up.mean.x(), 160.0, 1.0);
  // A point straight behind the camera is not drawn.
  EXPECT_EQ(coverage(r.renderIds({item(cube, {-2.0, 0.0, 0.0}, 1)}, c), 1).count, 0u);
}

TEST(Renderer, ProjectedCentreMatchesPinholeForRotatedCamera) {
  Renderer r;
  // Looking along world +y from above: the camera's left is world -x.
  Camera c = lookAt({0.0, -1.0, 1.0}, {0.0, 2.0, 0.5}, 400, 300);
  const MeshPtr cube = boxMesh({0.1, 0.1, 0.1});
  const Eigen::Vector3d p(-0.5, 2.0, 0.8);
  const Coverage cov = coverage(r.renderIds({item(cube, p, 5)}, c), 5);
  ASSERT_GT(cov.count, 0u);
  const Eigen::Vector2d expected = project(c, p);
  EXPECT_LT(expected.x(), 200.0);  // world -x is the camera's left
  EXPECT_NEAR(cov.mean.x(), expected.x(), 1.5);
  EXPECT_NEAR(cov.mean.y(), expected.y(), 1.5);
}

TEST(Renderer, ColorImageShowsBackgroundWhereNothingIs) {
  Renderer r;
  const Camera c = camera(160, 120);
  const ColorImage empty = r.renderColor({}, c);
  ASSERT_EQ(empty.rgb.size(), 160u * 120u * 3u);
  const std::uint8_t bg[3] = {empty.rgb[0], empty.rgb[1], empty.rgb[2]};
  for (std::size_t i = 0; i < empty.rgb.size(); i += 3) {
    ASSERT_EQ(empty.rgb[i], bg[0]);
    ASSERT_EQ(empty.rgb[i + 1], bg[1]);
    ASSERT_EQ(empty.rgb[i + 2], bg[2]);
  }
  // Light grey-blue: bright, with blue at least as strong as red.
  EXPECT_GT(bg[0], 150);
  EXPECT_GE(bg[2], bg[0]);

  // A red cube turned so three faces show with different shading.
  DrawItem cube = item(boxMesh({0.5, 0.5, 0.5}), {2.5, 0, 0}, 1, Rgba(0.9f, 0.1f, 0.1f, 1.0f));
  cube.X_W_item.linear() =
      (Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  const ColorImage img = r.renderColor({cube}, c);
  ASSERT_EQ(img.width, 160);
  ASSERT_EQ(img.height, 120);
  auto pixel = [&](int x, int y) {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * img.width + x);
    return Eigen::Vector3i(img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]);
  };
  const Eigen::Vector3i background(bg[0], bg[1], bg[2]);
  EXPECT_EQ(pixel(0, 0), background);
  EXPECT_EQ(pixel(159, 119), background);
  const Eigen::Vector3i centre = pixel(80, 60);
  EXPECT_NE(centre, background);
  EXPECT_GT(centre.x(), 2 * centre.y());  // reddish
  std::set<int> reds;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const Eigen::Vector3i p = pixel(x, y);
      if (p != background) reds.insert(p.x());
    }
  }
  EXPECT_GE(reds.size(), 2u);  // faces at different angles shade differently
}

TEST(Renderer, ColorAndIdsAgreeOnSilhouette) {
  Renderer r;
  const Camera c = camera(160, 120);
  const DrawList items{item(boxMesh({0.4, 0.3, 0.2}), {2.0, 0.2, -0.1}, 3)};
  const ColorImage empty = r.renderColor({}, c);
  const ColorImage color = r.renderColor(items, c);
  const IdImage ids = r.renderIds(items, c);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < ids.ids.size(); ++i) {
    const bool covered = color.rgb[3 * i] != empty.rgb[3 * i] || color.rgb[3 * i + 1] != empty.rgb[3 * i + 1] ||
                         color.rgb[3 * i + 2] != empty.rgb[3 * i + 2];
    if (covered != (ids.ids[i] == 3u)) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(Renderer, ResizingBetweenFramesGivesConsistentImages) {
  Renderer r;
  const DrawList items{item(boxMesh({0.3, 0.3, 0.3}), {2.0, 0.1, 0.1}, 9)};
  const IdImage a = r.renderIds(items, camera(320, 240));
  const IdImage small = r.renderIds(items, camera(64, 48));
  const IdImage b = r.renderIds(items, camera(320, 240));
  EXPECT_EQ(small.width, 64);
  EXPECT_EQ(small.ids.size(), 64u * 48u);
  EXPECT_EQ(a.ids, b.ids);
  EXPECT_GT(coverage(small, 9).count, 0u);
}

TEST(Renderer, MeshCacheNeverServesAFreedMesh) {
  Renderer r;
  const Camera c = camera(320, 240);
  std::size_t big_count = 0;
  {
    MeshPtr big = boxMesh({0.6, 0.6, 0.6});
    big_count = coverage(r.renderIds({item(big, {2.0, 0, 0}, 1)}, c), 1).count;
  }
  // The allocator may well hand the freed mesh's address to the next one.
  for (int i = 0; i < 8; ++i) {
    MeshPtr small = boxMesh({0.1, 0.1, 0.1});
    const std::size_t count = coverage(r.renderIds({item(small, {2.0, 0, 0}, 1)}, c), 1).count;
    EXPECT_LT(count * 10, big_count) << i;
  }
}

TEST(Renderer, TwoRenderersCoexistAndOutliveEachOther) {
  const Camera c = camera(64, 48);
  const DrawList items{item(boxMesh({0.4, 0.4, 0.4}), {2.0, 0, 0}, 4)};
  auto first = std::make_unique<Renderer>();
  Renderer second;
  const IdImage a = first->renderIds(items, c);
  const IdImage b = second.renderIds(items, c);
  EXPECT_EQ(a.ids, b.ids);
  first.reset();
  EXPECT_EQ(second.renderIds(items, c).ids, a.ids);
}

TEST(Renderer, SkipsNullAndEmptyMeshes) {
  Renderer r;
  DrawItem null_mesh;
  null_mesh.id = 3;
  const DrawList items{null_mesh, item(std::make_shared<const TriangleMesh>(), {1, 0, 0}, 4)};
  EXPECT_EQ(coverage(r.renderIds(items, camera(32, 24)), 0).count, 32u * 24u);
}

TEST(Renderer, BadMeshThrowsAndRendererRecovers) {
  Renderer r;
  const Camera c = camera(64, 48);
  const DrawItem cube = item(boxMesh({0.4, 0.4, 0.4}), {2.0, 0, 0}, 4, Rgba(0.5f, 0.5f, 0.9f, 0.5f));
  auto broken = std::make_shared<TriangleMesh>();
  broken->vertices = {{0, 0, 0}, {0, 1, 0}};
  broken->triangles = {{0, 1, 2}};  // index 2 does not exist
  const DrawItem bad = item(broken, {2.0, 0, 0}, 5, Rgba(0.5f, 0.5f, 0.5f, 0.5f));
  const DrawItem behind = item(boxMesh({1.0, 1.0, 1.0}), {4.0, 0, 0}, 6);
  const std::size_t expected = coverage(r.renderIds({cube, behind}, c), 4).count;
  ASSERT_GT(expected, 0u);
  // Throws inside the translucent pass of the colour image, which turns depth
  // writes off; the next frames must still resolve occlusion.
  EXPECT_THROW((void)r.renderColor({cube, bad}, c), std::invalid_argument);
  for (int i = 0; i < 2; ++i) { EXPECT_EQ(coverage(r.renderIds({cube, behind}, c), 4).count, expected) << i; }
}

TEST(Renderer, RejectsInvalidCamera) {
  Renderer r;
  Camera c = camera(0, 48);
  EXPECT_THROW((void)r.renderIds({}, c), std::invalid_argument);
  c = camera(64, 48);
  c.near_plane = 0.0;
  EXPECT_THROW((void)r.renderColor({}, c), std::invalid_argument);
  c = camera(64, 48);
  c.vertical_fov = 0.0;
  EXPECT_THROW((void)r.renderIds({}, c), std::invalid_argument);
}

TEST(LookAt, FrameIsOrthonormalForwardAtTargetAndZUp) {
  const Eigen::Vector3d eye(1.0, 2.0, 1.5), target(3.0, -1.0, 0.5);
  const Camera c = lookAt(eye, target, 320, 200);
  EXPECT_EQ(c.width, 320);
  EXPECT_EQ(c.height, 200);
  const Eigen::Matrix3d R = c.X_W_camera.linear();
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(R.col(0).isApprox((target - eye).normalized(), 1e-12));
  EXPECT_NEAR(R.col(1).z(), 0.0, 1e-12);  // left stays horizontal
  EXPECT_GT(R.col(2).z(), 0.0);           // up is up
  EXPECT_TRUE(c.X_W_camera.translation().isApprox(eye));
}

TEST(LookAt, StraightDownIsValidAndCoincidentPointsThrow) {
  const Camera c = lookAt({0, 0, 2}, {0, 0, 0});
  const Eigen::Matrix3d R = c.X_W_camera.linear();
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  EXPECT_THROW((void)lookAt({1, 1, 1}, {1, 1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::twin
