// The constraint hierarchy against the flat baseline on real tasks (the target,
// "the benchmark also runs the hierarchy against the flat
// baseline in the same run. Report the ratio of time and of expensive checks
// performed; the target is ≥ 5× faster"). Each case is one scenario step,
// planned by two Planners that differ only in PlannerOptions::search, with
// the same seeds 1…N (N = TANDEM_BENCH_FLAT_SEEDS or TANDEM_BENCH_PLAN_SEEDS,
// default 20; the ctest smoke run uses 1). Each planner plans the step once first (seed 0) so its
// object knowledge, never-colliding pairs and kept human maps are cached.
//
// The flat search applies every filter to the full candidate product, at
// every level, so on the default grids one flat plan takes minutes; each case
// therefore shrinks the candidate sets with the step params (grid_step,
// yaw_step, max_grasps), equally for BOTH searches.
//
// Counters: hierarchy_ms and flat_ms (median plan time), hierarchy_checks and
// flat_checks (median PlanResult::expensive_checks), time_ratio and
// checks_ratio (flat / hierarchy, of the medians), same_plan (the fraction of
// seeds whose two plans agree: same grasp, X_W_place within 1e-9).
//
// To add a case: append one row to kCases with its scenario, step index and
// a shrink function setting that task's params.
#include <tandem/behaviors/task_config.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

namespace tp = tandem::planner;

struct HierarchyCase {
  const char* scenario;              // under scenarios/
  std::size_t step;                  // index into its sequence
  void (*shrink)(tp::TaskRequest&);  // the candidate sets for both searches
};

void shrinkPlace(tp::TaskRequest& r) {
  r.place.grid_step = 0.08;
  r.place.yaw_step = M_PI / 2.0;
  r.place.motion.max_grasps = 4;
}

void shrinkMakeAccessible(tp::TaskRequest& r) {
  r.make_accessible.grid_step = 0.10;
  r.make_accessible.yaw_step = M_PI;
  r.make_accessible.motion.max_grasps = 4;
}

void shrinkHide(tp::TaskRequest& r) {
  r.hide.grid_step = 0.08;
  r.hide.yaw_step = M_PI / 2.0;
  r.hide.motion.max_grasps = 4;
}

// show and give search a box of hold points in front of the eye, the
// object's orientations in space and every gripper grasp.
void shrinkHold(tp::ShowParams& hold) {
  hold.grid_step = 0.10;
  hold.max_places = 3;
  hold.max_orientations = 4;
  hold.max_feasible = 2;
}
void shrinkShow(tp::TaskRequest& r) { shrinkHold(r.show); }
void shrinkGive(tp::TaskRequest& r) { shrinkHold(r.give.hold); }

// place: the mug on the box, the small box in a region of the table;
// make_accessible: the three objects of Fig. 9(e)-(h), each from the start;
// hide: Fig. 10's two objects (upright, then laid down); show: the toy horse
// (Fig. 7); give: the bottle (Fig. 8).
const HierarchyCase kCases[] = {
    {"place_on_box.yaml", 0, shrinkPlace},
    {"place_on_box.yaml", 1, shrinkPlace},
    {"make_accessible_three.yaml", 0, shrinkMakeAccessible},
    {"make_accessible_three.yaml", 1, shrinkMakeAccessible},
    {"make_accessible_three.yaml", 2, shrinkMakeAccessible},
    {"hide_two.yaml", 0, shrinkHide},
    {"hide_two.yaml", 1, shrinkHide},
    {"show_horse.yaml", 0, shrinkShow},
    {"give_bottle.yaml", 0, shrinkGive},
};

// TANDEM_BENCH_FLAT_SEEDS, else TANDEM_BENCH_PLAN_SEEDS, else 20.
int seedCount() {
  const char* v = std::getenv("TANDEM_BENCH_FLAT_SEEDS");
  if (v == nullptr) v = std::getenv("TANDEM_BENCH_PLAN_SEEDS");
  const int n = v != nullptr ? std::atoi(v) : 20;
  return std::max(1, n);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool samePlan(const tp::PlanResult& a, const tp::PlanResult& b) {
  if (!a.ok() || !b.ok()) return a.ok() == b.ok();
  return a.plan->grasp_index == b.plan->grasp_index && a.plan->X_W_place.isApprox(b.plan->X_W_place, 1e-9);
}

void BM_HierarchyVsFlatRealTasks(benchmark::State& state) {
  const HierarchyCase& c = kCases[static_cast<std::size_t>(state.range(0))];
  const tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/" + c.scenario, {});
  tandem::twin::World world(s.scene);
  world.settle();
  tp::TaskRequest request = tandem::behaviors::makeTaskRequest(s, c.step);
  c.shrink(request);
  tp::PlannerOptions flat_options;
  flat_options.search = tp::SearchMode::flat;
  tp::Planner hierarchy(s.scene);
  tp::Planner flat(s.scene, flat_options);
  request.seed = 0;
  (void)hierarchy.plan(request, world);  // caches knowledge, pairs and maps
  (void)flat.plan(request, world);
  const int seeds = seedCount();
  std::vector<double> h_ms, f_ms, h_checks, f_checks;
  int same = 0;
  int found = 0;
  for (auto _ : state) {
    h_ms.clear();
    f_ms.clear();
    h_checks.clear();
    f_checks.clear();
    same = 0;
    found = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      request.seed = static_cast<std::uint64_t>(seed);
      auto t0 = std::chrono::steady_clock::now();
      const tp::PlanResult h = hierarchy.plan(request, world);
      h_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      t0 = std::chrono::steady_clock::now();
      const tp::PlanResult f = flat.plan(request, world);
      f_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      h_checks.push_back(static_cast<double>(h.expensive_checks));
      f_checks.push_back(static_cast<double>(f.expensive_checks));
      same += samePlan(h, f) ? 1 : 0;
      found += h.ok() ? 1 : 0;
    }
  }
  const double hm = median(h_ms);
  const double fm = median(f_ms);
  const double hc = median(h_checks);
  const double fc = median(f_checks);
  state.counters["hierarchy_ms"] = hm;
  state.counters["flat_ms"] = fm;
  state.counters["hierarchy_checks"] = hc;
  state.counters["flat_checks"] = fc;
  state.counters["time_ratio"] = hm > 0.0 ? fm / hm : 0.0;
  state.counters["checks_ratio"] = hc > 0.0 ? fc / hc : 0.0;
  state.counters["same_plan"] = static_cast<double>(same) / seeds;
  state.counters["success"] = static_cast<double>(found) / seeds;
  state.SetLabel(request.task + " " + request.object);
}
BENCHMARK(BM_HierarchyVsFlatRealTasks)
    ->DenseRange(0, static_cast<int>(std::size(kCases)) - 1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
