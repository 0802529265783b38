// Headless rendering cost per frame: the visibility stage renders one id
// buffer per candidate, so this is the per-candidate price of that check.
// Wall time (UseRealTime): llvmpipe rasterises on worker threads the CPU
// timer of the calling thread does not see.
#include <tandem/twin/renderer.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace tandem::twin;

// ~20 items on and around a table in front of the camera: boxes, cylinders
// and spheres, the mix a scene with a robot, a human and objects produces.
DrawList tableScene() {
  const auto box = std::make_shared<const TriangleMesh>(tessellate(Shape::box({0.12, 0.08, 0.2})));
  const auto cylinder = std::make_shared<const TriangleMesh>(tessellate(Shape::cylinder(0.04, 0.3)));
  const auto sphere = std::make_shared<const TriangleMesh>(tessellate(Shape::sphere(0.06)));
  const auto table = std::make_shared<const TriangleMesh>(tessellate(Shape::box({1.2, 0.8, 0.05})));
  DrawList items;
  DrawItem top;
  top.mesh = table;
  top.X_W_item = makePose({1.5, 0.0, 0.7});
  top.id = 1;
  items.push_back(top);
  const MeshPtr meshes[] = {box, cylinder, sphere};
  for (int i = 0; i < 19; ++i) {
    DrawItem d;
    d.mesh = meshes[i % 3];
    const double a = 0.33 * i;
    d.X_W_item = makePose({1.5 + 0.45 * std::cos(a), 0.3 * std::sin(a) + 0.02 * i - 0.2, 0.85 + 0.03 * (i % 4)},
                          Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())));
    d.id = static_cast<std::uint32_t>(i + 2);
    items.push_back(d);
  }
  return items;
}

void BM_RenderIds(benchmark::State& state) {
  Renderer renderer;
  const DrawList items = tableScene();
  Camera camera =
      lookAt({0.2, 0.0, 1.4}, {1.5, 0.0, 0.8}, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  (void)renderer.renderIds(items, camera);  // uploads meshes, allocates the FBO
  for (auto _ : state) {
    IdImage img = renderer.renderIds(items, camera);
    benchmark::DoNotOptimize(img.ids.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderIds)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderColor(benchmark::State& state) {
  Renderer renderer;
  const DrawList items = tableScene();
  Camera camera =
      lookAt({0.2, 0.0, 1.4}, {1.5, 0.0, 0.8}, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  (void)renderer.renderColor(items, camera);
  for (auto _ : state) {
    ColorImage img = renderer.renderColor(items, camera);
    benchmark::DoNotOptimize(img.rgb.data());
  }
}
BENCHMARK(BM_RenderColor)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
