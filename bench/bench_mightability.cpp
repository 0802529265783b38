// Mightability maps on the demo scene (make_accessible_three): a 40³ grid
// with every effort level for one human, and the incremental update after
// one object moves (targets: ≤ 30 ms and ≤ 5 ms).
#include <tandem/planner/human/mightability_map.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

namespace {

namespace tp = tandem::planner;
namespace tt = tandem::twin;

tt::Scenario demo() {
  return tt::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/make_accessible_three.yaml", {});
}

tp::MightabilityOptions fortyCubed(const tt::World& world) {
  tp::MightabilityOptions o;
  o.bounds = tp::sceneBounds(world);
  o.size = std::array<int, 3>{40, 40, 40};
  return o;
}

void BM_Mightability40Cubed(benchmark::State& state) {
  const tt::Scenario s = demo();
  tt::World world(s.scene);
  const tp::MightabilityOptions o = fortyCubed(world);
  tp::MightabilityStats stats;
  for (auto _ : state) {
    const auto map = tp::MightabilityMap::forHuman(world, "alice", {}, o);
    stats = map.stats();
    benchmark::DoNotOptimize(map.cells(tp::Ability::see).data());
  }
  state.counters["cells"] = 64000;
  state.counters["rays_cast"] = static_cast<double>(stats.rays_cast);
  state.counters["rays_clear"] = static_cast<double>(stats.rays_clear);
  state.counters["rays_blocked"] = static_cast<double>(stats.rays_blocked);
}
BENCHMARK(BM_Mightability40Cubed)->Unit(benchmark::kMillisecond);

void BM_MightabilityIncremental(benchmark::State& state) {
  const tt::Scenario s = demo();
  tt::World world(s.scene);
  auto map = tp::MightabilityMap::forHuman(world, "alice", {}, fortyCubed(world));
  // The mug goes back and forth between its start and a place across the table.
  const tt::Pose a = world.objectPose("mug");
  tt::Pose b = a;
  b.translation() += Eigen::Vector3d(0.25, 0.45, 0.0);
  bool at_a = true;
  tp::MightabilityStats stats;
  for (auto _ : state) {
    world.setObjectPose("mug", at_a ? b : a);
    at_a = !at_a;
    stats = map.update(world);
  }
  state.counters["cells_recomputed"] = static_cast<double>(stats.cells_evaluated);
  state.counters["rays_cast"] = static_cast<double>(stats.rays_cast);
}
BENCHMARK(BM_MightabilityIncremental)->Unit(benchmark::kMillisecond);

}  // namespace
