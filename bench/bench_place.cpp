// Plan time of place (scenarios/place_on_box.yaml): arg 0 the mug onto the
// box, arg 1 the small box into a region of the table. One Planner for all
// iterations, so the object knowledge is computed once and kept, as in
// BM_PlanMakeAccessible.
#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

namespace {

void BM_PlanPlace(benchmark::State& state) {
  const tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/place_on_box.yaml", {});
  tandem::twin::World world(s.scene);
  world.settle();
  tandem::planner::Planner planner(s.scene);
  const auto request = tandem::behaviors::makeTaskRequest(s, static_cast<std::size_t>(state.range(0)));
  bool ok = true;
  for (auto _ : state) {
    const auto r = planner.plan(request, world);
    ok = ok && r.ok();
  }
  state.counters["success"] = ok ? 1 : 0;
  state.SetLabel(request.object + " on " + request.support);
}
BENCHMARK(BM_PlanPlace)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
