// Plan time per task over seeds (the target: "the median and p95 plan time per
// task, excluding the cached ObjectKnowledge"), for every planned task's
// scenario step; the timing and counters are plan_timing.hpp's.
#include "plan_timing.hpp"

#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/asset_resolver.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

#include <iterator>
#include <string>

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

void BM_TaskPlanTimes(benchmark::State& state) {
  const TaskStep& ts = kSteps[static_cast<std::size_t>(state.range(0))];
  const tandem::twin::Scenario s = loadSteps(ts.scenario);
  tandem::twin::World world(s.scene);
  world.settle();
  tandem::planner::Planner planner(s.scene);
  const auto request = tandem::behaviors::makeTaskRequest(s, ts.step);
  tandem_bench::timePlanOverSeeds(state, planner, request, world);
  state.SetLabel(request.task + " " + request.object);
}
BENCHMARK(BM_TaskPlanTimes)
    ->DenseRange(0, static_cast<int>(std::size(kSteps)) - 1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
