// Plan time per task over seeds (the target: "the median and p95 plan time per
// task, excluding the cached ObjectKnowledge"): each scenario step is planned
// once to compute and cache its object's knowledge, then once per seed
// 1…N with a steady clock around Planner::plan. N is 20, or
// TANDEM_BENCH_PLAN_SEEDS (the ctest smoke run uses 3). Counters: median_ms,
// p95_ms (nearest rank), max_ms and the fraction of seeds that found a plan.
#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/asset_resolver.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

namespace {

struct TaskStep {
  const char* scenario;  // under scenarios/
  std::size_t step;      // index into its sequence
};

// Every planned task's scenario step: make_accessible (three objects), place
// (two), hide (two: upright, then laid down), show (the toy horse, Fig. 7) and
// give (the bottle, Fig. 8).
const TaskStep kSteps[] = {{"make_accessible_three.yaml", 0},
                           {"make_accessible_three.yaml", 1},
                           {"make_accessible_three.yaml", 2},
                           {"place_on_box.yaml", 0},
                           {"place_on_box.yaml", 1},
                           {"hide_two.yaml", 0},
                           {"hide_two.yaml", 1},
                           {"show_horse.yaml", 0},
                           {"give_bottle.yaml", 0}};

tandem::twin::Scenario loadSteps(const std::string& name) {
  const std::string dir = std::string(TANDEM_SOURCE_DIR) + "/scenarios";
  return tandem::twin::loadScenario(dir + "/" + name, tandem::twin::AssetResolver({dir}));
}

int seedCount() {
  const char* v = std::getenv("TANDEM_BENCH_PLAN_SEEDS");
  const int n = v != nullptr ? std::atoi(v) : 20;
  return std::max(1, n);
}

void BM_TaskPlanTimes(benchmark::State& state) {
  const TaskStep& ts = kSteps[static_cast<std::size_t>(state.range(0))];
  const tandem::twin::Scenario s = loadSteps(ts.scenario);
  tandem::twin::World world(s.scene);
  world.settle();
  tandem::planner::Planner planner(s.scene);
  auto request = tandem::behaviors::makeTaskRequest(s, ts.step);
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
  const auto rank = [&](double q) { return ms[static_cast<std::size_t>(std::ceil(q * ms.size())) - 1]; };
  state.counters["median_ms"] = rank(0.5);
  state.counters["p95_ms"] = rank(0.95);
  state.counters["max_ms"] = ms.back();
  state.counters["success"] = static_cast<double>(found) / seeds;
  state.SetLabel(request.task + " " + request.object);
}
BENCHMARK(BM_TaskPlanTimes)
    ->DenseRange(0, static_cast<int>(std::size(kSteps)) - 1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
