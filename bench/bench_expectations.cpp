// The cost of checking one object's expectations on the world after a run
// (behaviors::checkExpectations), in the demo scene (the table, the box, three
// objects, the Panda, alice). state.range(0) picks the keys checked on the mug:
//   0: max_top_tilt, held, min/max_grasp_offset (pose and hold only);
//   1: faces_eye (alignment and one render; the EGL context is made per
//      check, as a run's final check pays it);
//   2: hidden_from with hidden_effort: torso (one render and the human's
//      Mightability see map, built fresh).
// Wall time (UseRealTime): llvmpipe renders on worker threads.
#include <tandem/behaviors/expectations.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace tandem;

void BM_CheckExpectations(benchmark::State& state) {
  const twin::Scenario s =
      twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/make_accessible_three.yaml", {});
  const twin::World world(s.scene);
  twin::ObjectExpectation e;
  e.object = "mug";
  switch (state.range(0)) {
    case 0:
      e.max_top_tilt = 0.1;
      e.held = false;
      break;
    case 1: e.faces_eye = "alice"; break;
    default:
      e.hidden_from = "alice";
      e.hidden_effort = twin::SeeEffort::torso;
      break;
  }
  twin::Expectations expected;
  expected.objects.push_back(e);
  const behaviors::RunReport report;
  for (auto _ : state) {
    const auto results = behaviors::checkExpectations(expected, world, report);
    benchmark::DoNotOptimize(results.data());
  }
}
BENCHMARK(BM_CheckExpectations)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
