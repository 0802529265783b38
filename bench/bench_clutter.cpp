// make_accessible on cluttered tables (tandem_test/clutter_scene.hpp): the
// demo scene with 3, 10, 20 and 40 objects on a 1.0 × 1.8 m table, the mug
// nearest the robot made accessible to alice. The target: the plan time at
// 40 objects at most 3× that at 3, because collision queries, the settle
// and the Mightability maps work on the bodies near the query. As in
// BM_TaskPlanTimes, the object's knowledge is computed once first, then the
// plan is timed once per seed 1…N (N = 20, or TANDEM_BENCH_PLAN_SEEDS).
// Counters: median_ms, max_ms, success (fraction of seeds with a plan).
#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/world.hpp>
#include <tandem_test/clutter_scene.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

namespace {

int seedCount() {
  const char* v = std::getenv("TANDEM_BENCH_PLAN_SEEDS");
  const int n = v != nullptr ? std::atoi(v) : 20;
  return std::max(1, n);
}

void BM_ClutterMakeAccessible(benchmark::State& state) {
  const tandem::twin::Scenario s = tandem_test::clutteredScenario(static_cast<int>(state.range(0)));
  tandem::twin::World world(s.scene);
  world.settle();
  tandem::planner::Planner planner(s.scene);
  auto request = tandem::behaviors::makeTaskRequest(s, 0);
  (void)planner.plan(request, world);  // computes and caches the object knowledge
  const int seeds = seedCount();
  std::vector<double> ms;
  int found = 0;
  for (auto _ : state) {
    ms.clear();
    found = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      request.seed = static_cast<std::uint64_t>(seed);
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = planner.plan(request, world);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      found += r.ok() ? 1 : 0;
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[(ms.size() - 1) / 2];
  state.counters["max_ms"] = ms.back();
  state.counters["success"] = static_cast<double>(found) / seeds;
  state.SetLabel(std::to_string(s.scene.objects.size()) + " objects");
}
BENCHMARK(BM_ClutterMakeAccessible)->Arg(3)->Arg(10)->Arg(20)->Arg(40)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
