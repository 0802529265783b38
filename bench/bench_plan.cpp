// Planning one step of a scenario, end to end, with one Planner for all
// iterations, so the object knowledge is computed once and kept, as in a run:
// make_accessible on the demo's three objects (scenarios/
// make_accessible_three.yaml), and place (scenarios/place_on_box.yaml: arg 0
// the mug onto the box, arg 1 the small box into a region of the table).
#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

// Plans step state.range(0) of scenarios/<scenario> per iteration.
void planStep(benchmark::State& state, const std::string& scenario) {
  const tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/" + scenario, {});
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
  state.SetLabel(request.support.empty() ? request.object : request.object + " on " + request.support);
}

void BM_PlanMakeAccessible(benchmark::State& state) { planStep(state, "make_accessible_three.yaml"); }
BENCHMARK(BM_PlanMakeAccessible)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_PlanPlace(benchmark::State& state) { planStep(state, "place_on_box.yaml"); }
BENCHMARK(BM_PlanPlace)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
