// Planning pregrasp_rotate on the kettle sweep (scenarios/kettle_sweep.yaml)
// at one initial orientation, end to end: heading 0° grasps the handle where
// it stands; heading 180° needs the turning-grasp search (which grasp, which
// IK start, the turning pivot, release, retreat and the free path) before the
// handle grasp. The difference is the cost of the turning grasp. Object
// knowledge and the never-colliding pairs are computed once, as in a sweep.
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

void BM_PregraspRotatePlan(benchmark::State& state) {
  tandem::twin::Scenario s =
      tandem::twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/kettle_sweep.yaml", {});
  tandem::twin::ObjectSpec& kettle = s.scene.objects.at(0);
  const double heading = static_cast<double>(state.range(0)) * M_PI / 180.0;
  const Eigen::Vector3d com_W = kettle.pose * kettle.com;
  kettle.pose = Eigen::Translation3d(com_W) * Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
                Eigen::Translation3d(-com_W) * kettle.pose;
  const tandem::twin::World world(s.scene);
  tandem::planner::Planner planner(s.scene);
  tandem::planner::TaskRequest request;
  request.task = "pregrasp_rotate";
  request.object = "kettle";
  request.seed = s.seed;
  (void)planner.plan(request, world);  // knowledge and never-colliding pairs, once
  bool ok = true;
  std::size_t turns = 0;
  for (auto _ : state) {
    const auto r = planner.plan(request, world);
    ok = ok && r.ok();
    turns = r.ok() ? r.plan->turning_grasps.size() : 0;
  }
  state.counters["success"] = ok ? 1 : 0;
  state.counters["turns"] = static_cast<double>(turns);
}
BENCHMARK(BM_PregraspRotatePlan)->ArgName("heading_deg")->Arg(0)->Arg(180)->Unit(benchmark::kMillisecond);

}  // namespace
