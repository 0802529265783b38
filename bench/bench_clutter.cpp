// make_accessible on cluttered tables (tandem_test/clutter_scene.hpp): the
// demo scene with 3, 10, 20 and 40 objects on a 1.0 × 1.8 m table, the mug
// nearest the robot made accessible to alice. The target: the plan time at
// 40 objects at most 3× that at 3, because collision queries, the settle
// and the Mightability maps work on the bodies near the query. Timed over
// seeds as BM_TaskPlanTimes (plan_timing.hpp).
#include "plan_timing.hpp"

#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/world.hpp>
#include <tandem_test/clutter_scene.hpp>

#include <string>

#include <benchmark/benchmark.h>

namespace {

void BM_ClutterMakeAccessible(benchmark::State& state) {
  const tandem::twin::Scenario s = tandem_test::clutteredScenario(static_cast<int>(state.range(0)));
  tandem::twin::World world(s.scene);
  world.settle();
  tandem::planner::Planner planner(s.scene);
  tandem_bench::timePlanOverSeeds(state, planner, tandem::behaviors::makeTaskRequest(s, 0), world);
  state.SetLabel(std::to_string(s.scene.objects.size()) + " objects");
}
BENCHMARK(BM_ClutterMakeAccessible)->Arg(3)->Arg(10)->Arg(20)->Arg(40)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
