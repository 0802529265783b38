// Renderer::countIds: cropped, batched id counts against full id renders.
#include <tandem/twin/renderer.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <random>

namespace tandem::twin {
namespace {

MeshPtr boxMesh(const Eigen::Vector3d& size) {
  return std::make_shared<const TriangleMesh>(tessellate(Shape::box(size)));
}

DrawItem item(MeshPtr mesh, const Pose& X_W, std::uint32_t id) {
  DrawItem d;
  d.mesh = std::move(mesh);
  d.X_W_item = X_W;
  d.id = id;
  return d;
}

// A camera at the origin looking along +x, and a few boxes and a sphere in
// front of it, overlapping on screen.
DrawList scene() {
  DrawList items;
  items.push_back(item(boxMesh({0.3, 0.3, 0.3}), makePose({2.0, 0.1, 0.0}), 1));
  items.push_back(item(boxMesh({0.2, 0.6, 0.1}),
                       makePose({1.5, 0.0, 0.05}, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()))),
                       2));
  items.push_back(
      item(std::make_shared<const TriangleMesh>(tessellate(Shape::sphere(0.15))), makePose({2.5, -0.3, -0.1}), 3));
  items.push_back(item(boxMesh({0.1, 0.1, 0.1}), makePose({-1.0, 0.0, 0.0}), 4));  // behind the camera
  return items;
}

Camera camera(int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  return c;
}

std::int64_t countInRect(const IdImage& img, const PixelRect& r, std::uint32_t id) {
  std::int64_t n = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    for (int x = r.x; x < r.x + r.width; ++x) n += img.ids[static_cast<std::size_t>(y) * img.width + x] == id;
  }
  return n;
}

std::vector<IdDraw> allDraws(const DrawList& items) {
  std::vector<IdDraw> draws;
  for (std::size_t i = 0; i < items.size(); ++i) draws.push_back({i, items[i].X_W_item});
  return draws;
}

TEST(RendererCountIds, CroppedCountsEqualTheFullIdImageInsideTheCrop) {
  Renderer renderer;
  const DrawList items = scene();
  const Camera cam = camera(160, 120);
  const IdImage full = renderer.renderIds(items, cam);
  const std::vector<PixelRect> crops = {{0, 0, 160, 120}, {40, 30, 50, 40}, {70, 50, 13, 7}, {150, 110, 40, 40}};
  std::vector<IdCountView> views;
  for (const PixelRect& crop : crops) {
    for (std::uint32_t id : {1u, 2u, 3u, 0u}) views.push_back({cam, crop, allDraws(items), id});
  }
  const std::vector<IdCount> counts = renderer.countIds(items, views);
  ASSERT_EQ(counts.size(), views.size());
  std::int64_t total_nonzero = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    PixelRect clipped = views[v].crop;
    clipped.width = std::min(clipped.width, cam.width - clipped.x);
    clipped.height = std::min(clipped.height, cam.height - clipped.y);
    const std::int64_t expected = countInRect(full, clipped, views[v].counted_id);
    // Same pixel centres; only float rounding at triangle edges may differ.
    EXPECT_NEAR(static_cast<double>(counts[v].id_pixels), static_cast<double>(expected), 2.0)
        << "view " << v << " id " << views[v].counted_id;
    EXPECT_EQ(counts[v].coverage_pixels, 0);  // no coverage draw asked for
    if (views[v].counted_id != 0) total_nonzero += counts[v].id_pixels;
  }
  EXPECT_GT(total_nonzero, 500);  // the scene is really in view
}

TEST(RendererCountIds, ViewsBeyondOneAtlasAreAllCounted) {
  Renderer renderer;
  const DrawList items = scene();
  const Camera cam = camera(320, 240);
  const IdImage full = renderer.renderIds(items, cam);
  const std::int64_t expected = countInRect(full, {0, 0, 320, 240}, 2);
  ASSERT_GT(expected, 100);
  // 60 full 320x240 tiles need several 1024x1024 atlas batches (12 per batch).
  std::vector<IdCountView> views(60, IdCountView{cam, {0, 0, 320, 240}, allDraws(items), 2});
  const std::vector<IdCount> counts = renderer.countIds(items, views);
  for (std::size_t v = 0; v < counts.size(); ++v) {
    EXPECT_NEAR(static_cast<double>(counts[v].id_pixels), expected, 2.0) << v;
  }
}

TEST(RendererCountIds, PerViewPosesOverrideTheListAndDoNotLeakBetweenTiles) {
  Renderer renderer;
  const DrawList items = {item(boxMesh({0.2, 0.2, 0.2}), makePose({2.0, 0.0, 0.0}), 7)};
  const Camera cam = camera(160, 120);
  std::vector<IdCountView> views;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> lateral(-0.6, 0.6), depth(1.5, 4.0);
  std::vector<Pose> poses;
  for (int k = 0; k < 20; ++k) {
    poses.push_back(makePose({depth(rng), lateral(rng), 0.5 * lateral(rng)}));
    views.push_back({cam, {0, 0, 160, 120}, {{0, poses.back()}}, 7});
  }
  const std::vector<IdCount> counts = renderer.countIds(items, views);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    DrawList moved = items;
    moved[0].X_W_item = poses[k];
    const IdImage img = renderer.renderIds(moved, cam);
    EXPECT_NEAR(static_cast<double>(counts[k].id_pixels), static_cast<double>(countInRect(img, {0, 0, 160, 120}, 7)),
                2.0)
        << k;
  }
}

TEST(RendererCountIds, TheCoverageDrawCountsWhatItCoversAloneWhateverHidesIt) {
  Renderer renderer;
  const DrawList items = scene();
  const Camera cam = camera(160, 120);
  // Item 0 (the cube at 2 m) is partly hidden by the slab (item 1) in front of it.
  const IdImage full = renderer.renderIds(items, cam);
  const IdImage alone = renderer.renderIds({items[0]}, cam);
  const PixelRect whole{0, 0, 160, 120};
  const std::int64_t visible = countInRect(full, whole, 1);
  const std::int64_t covered = countInRect(alone, whole, 1);
  ASSERT_LT(visible, covered);  // the case really has occlusion
  ASSERT_GT(visible, 0);
  // The coverage draw first, last or in the middle: the same counts.
  for (int order = 0; order < 3; ++order) {
    IdCountView view{cam, whole, {}, 1};
    std::vector<std::size_t> sequence = {1, 2, 3};
    sequence.insert(sequence.begin() + order, 0);
    for (std::size_t i : sequence) {
      if (i == 0) view.coverage_draw = static_cast<int>(view.draws.size());
      view.draws.push_back({i, items[i].X_W_item});
    }
    const IdCount n = renderer.countIds(items, {view}).front();
    EXPECT_NEAR(static_cast<double>(n.id_pixels), static_cast<double>(visible), 2.0) << order;
    EXPECT_NEAR(static_cast<double>(n.coverage_pixels), static_cast<double>(covered), 2.0) << order;
  }
}

TEST(RendererCountIds, EmptyOrOffImageCropsCountZero) {
  Renderer renderer;
  const DrawList items = scene();
  const Camera cam = camera(160, 120);
  const std::vector<IdCountView> views = {{cam, {0, 0, 0, 10}, allDraws(items), 1},
                                          {cam, {200, 0, 20, 20}, allDraws(items), 1},
                                          {cam, {-50, -50, 20, 20}, allDraws(items), 1}};
  for (const IdCount& n : renderer.countIds(items, views)) {
    EXPECT_EQ(n.id_pixels, 0);
    EXPECT_EQ(n.coverage_pixels, 0);
  }
  EXPECT_TRUE(renderer.countIds(items, {}).empty());
}

TEST(RendererCountIds, AnItemIndexOutsideTheListThrows) {
  Renderer renderer;
  const DrawList items = scene();
  const std::vector<IdCountView> views = {{camera(160, 120), {0, 0, 160, 120}, {{items.size(), Pose::Identity()}}, 1}};
  EXPECT_THROW((void)renderer.countIds(items, views), std::invalid_argument);
  Camera bad = camera(160, 120);
  bad.vertical_fov = 0.0;
  EXPECT_THROW((void)renderer.countIds(items, {{bad, {0, 0, 10, 10}, {}, 1}}), std::invalid_argument);
  IdCountView coverage_outside{camera(160, 120), {0, 0, 160, 120}, allDraws(items), 1};
  coverage_outside.coverage_draw = static_cast<int>(items.size());
  EXPECT_THROW((void)renderer.countIds(items, {coverage_outside}), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::twin
