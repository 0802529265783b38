// Renderer::countIds culls the hidden faces of closed, consistently wound
// meshes; these cases check that the counts stay those of renderIds (which
// draws both sides) wherever culling would be wrong: inward winding, an eye
// inside the mesh, a mesh cut by the near plane, open or inconsistently
// wound meshes.
#include <tandem/twin/renderer.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <utility>

namespace tandem::twin {
namespace {

// An axis-aligned box with 8 shared corners and 12 triangles wound
// counter-clockwise seen from outside; `inward` reverses every triangle,
// `drop_face` (0..5) leaves that face's two triangles out (an open box) and
// `flip_one` reverses only the first triangle (inconsistent winding).
struct BoxOptions {
  bool inward{false};
  int drop_face{-1};
  bool flip_one{false};
};
MeshPtr cornerBox(const Eigen::Vector3d& size, BoxOptions options = {}) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int k = 0; k < 8; ++k) {
    m.vertices.emplace_back((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
  }
  // Faces -x, +x, -y, +y, -z, +z as two outward counter-clockwise triangles.
  const int faces[6][6] = {{0, 4, 6, 0, 6, 2}, {1, 3, 7, 1, 7, 5}, {0, 1, 5, 0, 5, 4},
                           {2, 6, 7, 2, 7, 3}, {0, 2, 3, 0, 3, 1}, {4, 5, 7, 4, 7, 6}};
  for (int f = 0; f < 6; ++f) {
    if (f == options.drop_face) continue;
    for (int t = 0; t < 2; ++t) {
      Eigen::Vector3i tri(faces[f][3 * t], faces[f][3 * t + 1], faces[f][3 * t + 2]);
      if (options.inward) std::swap(tri[1], tri[2]);
      m.triangles.push_back(tri);
    }
  }
  if (options.flip_one) std::swap(m.triangles[0][1], m.triangles[0][2]);
  return std::make_shared<const TriangleMesh>(std::move(m));
}

DrawItem item(MeshPtr mesh, const Pose& X_W, std::uint32_t id) {
  DrawItem d;
  d.mesh = std::move(mesh);
  d.X_W_item = X_W;
  d.id = id;
  return d;
}

Camera camera() {  // at the origin looking along +x
  Camera c;
  c.width = 160;
  c.height = 120;
  return c;
}

std::int64_t count(const IdImage& img, std::uint32_t id) {
  std::int64_t n = 0;
  for (std::uint32_t v : img.ids) n += v == id;
  return n;
}

// countIds of the whole image with every item drawn and `coverage` as the
// coverage draw, against renderIds of everything and of that item alone.
void expectCountsOfTheFullRender(Renderer& renderer, const DrawList& items, std::uint32_t counted_id, int coverage,
                                 const char* what) {
  const Camera cam = camera();
  IdCountView view{cam, {0, 0, cam.width, cam.height}, {}, counted_id, coverage};
  for (std::size_t i = 0; i < items.size(); ++i) view.draws.push_back({i, items[i].X_W_item});
  const IdCount n = renderer.countIds(items, {view}).front();
  const std::int64_t visible = count(renderer.renderIds(items, cam), counted_id);
  const std::int64_t alone = count(renderer.renderIds({items[static_cast<std::size_t>(coverage)]}, cam),
                                   items[static_cast<std::size_t>(coverage)].id);
  ASSERT_GT(alone, 50) << what;  // the case really is in view
  EXPECT_NEAR(static_cast<double>(n.id_pixels), static_cast<double>(visible), 2.0) << what;
  EXPECT_NEAR(static_cast<double>(n.coverage_pixels), static_cast<double>(alone), 2.0) << what;
}

TEST(RendererCountIdsCulling, ClosedBoxesWoundEitherWayCountAsTheFullRender) {
  Renderer renderer;
  // A thin slab in front of the box and one stuck through its middle (which
  // the box's near faces hide, its far faces would not).
  for (bool inward : {false, true}) {
    const DrawList items = {
        item(cornerBox({0.1, 0.2, 0.2}, {inward}), makePose({1.2, 0.15, 0.0}), 2),
        item(cornerBox({0.04, 0.3, 0.7}, {inward}), makePose({2.5, -0.2, 0.0}), 3),
        item(cornerBox({0.4, 0.5, 0.3}, {inward}),
             makePose({2.5, 0.0, 0.1}, Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()))), 1)};
    expectCountsOfTheFullRender(renderer, items, 1, 2, inward ? "inward" : "outward");
  }
}

TEST(RendererCountIdsCulling, AnEyeInsideAClosedBoxSeesItsInsideEverywhere) {
  Renderer renderer;
  for (bool inward : {false, true}) {
    const DrawList items = {item(cornerBox({4.0, 4.0, 4.0}, {inward}), makePose({0.5, 0.2, 0.0}), 3)};
    const IdCountView view{camera(), {0, 0, 160, 120}, {{0, items[0].X_W_item}}, 3, 0};
    const IdCount n = renderer.countIds(items, {view}).front();
    EXPECT_EQ(n.id_pixels, 160 * 120) << inward;
    EXPECT_EQ(n.coverage_pixels, 160 * 120) << inward;
  }
}

TEST(RendererCountIdsCulling, ABoxCutOpenByTheNearPlaneShowsItsInsideFaces) {
  Renderer renderer;
  // A wall-like box in front of the eye from depth 0.01 m (nearer than the
  // 0.02 m near plane, which so clips its facing side away) to 1.0 m: the eye
  // is outside it but sees its far inside faces over the whole image.
  for (bool inward : {false, true}) {
    const DrawList items = {item(cornerBox({0.99, 1.0, 1.0}, {inward}), makePose({0.505, 0.0, 0.0}), 4)};
    const IdCountView view{camera(), {0, 0, 160, 120}, {{0, items[0].X_W_item}}, 4, 0};
    const IdCount n = renderer.countIds(items, {view}).front();
    EXPECT_EQ(n.id_pixels, 160 * 120) << inward;
    EXPECT_EQ(n.coverage_pixels, 160 * 120) << inward;
    EXPECT_EQ(count(renderer.renderIds(items, camera()), 4), 160 * 120) << inward;
  }
}

TEST(RendererCountIdsCulling, OpenOrInconsistentlyWoundMeshesDrawBothSides) {
  Renderer renderer;
  // Open towards the camera (the -x face left out): only inside faces show.
  const Pose X_W = makePose({2.0, 0.0, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
  expectCountsOfTheFullRender(renderer, {item(cornerBox({0.5, 0.5, 0.5}, {false, 0}), X_W, 5)}, 5, 0, "open box");
  // One triangle of the -x face (which faces the camera) wound the other way.
  expectCountsOfTheFullRender(renderer, {item(cornerBox({0.5, 0.5, 0.5}, {false, -1, true}), X_W, 6)}, 6, 0,
                              "one flipped triangle");
  // Reversed as a whole with one triangle flipped back: inconsistent too.
  expectCountsOfTheFullRender(renderer, {item(cornerBox({0.5, 0.5, 0.5}, {true, -1, true}), X_W, 7)}, 7, 0,
                              "inward with one flipped triangle");
}

TEST(RendererCountIdsCulling, ManyTilesOfClosedMeshesMatchOneViewAtATime) {
  Renderer renderer;
  const DrawList items = {item(cornerBox({0.1, 0.3, 0.3}), makePose({1.4, 0.05, 0.0}), 2),
                          item(cornerBox({0.3, 0.3, 0.3}, {true}), makePose({2.2, 0.0, 0.0}), 1)};
  std::vector<IdCountView> views;
  for (int k = 0; k < 40; ++k) {
    const Pose X = makePose({2.0 + 0.05 * k, -0.4 + 0.02 * k, 0.01 * (k % 7)},
                            Eigen::Quaterniond(Eigen::AngleAxisd(0.15 * k, Eigen::Vector3d::UnitZ())));
    views.push_back({camera(), {20 + k, 10 + k / 2, 90, 80}, {{0, items[0].X_W_item}, {1, X}}, 1, 1});
  }
  const std::vector<IdCount> batch = renderer.countIds(items, views);
  ASSERT_EQ(batch.size(), views.size());
  std::int64_t seen = 0;
  for (std::size_t k = 0; k < views.size(); ++k) {
    const IdCount one = renderer.countIds(items, {views[k]}).front();
    EXPECT_EQ(batch[k].id_pixels, one.id_pixels) << k;
    EXPECT_EQ(batch[k].coverage_pixels, one.coverage_pixels) << k;
    seen += one.coverage_pixels;
  }
  EXPECT_GT(seen, 1000);
}

}  // namespace
}  // namespace tandem::twin
