// The visibility score per candidate pose (Pandey et al. 2012, §III-I) at
// 160x120 from the person's eye in the demo scene (the table, the box, three
// objects, the Panda, alice): candidate poses of an object over the table,
// scored in batches of state.range(0) through VisibilityScorer, which is how
// a planner calls it. state.range(1) picks the object: 0 the mug (1248
// triangles), 2 the small box (12): the cost grows with the object's
// triangles, which llvmpipe transforms and sets up once per candidate. Target: ≤ 0.5 ms per candidate. Wall time
// (UseRealTime): llvmpipe rasterises on worker threads; the CPU column is
// the whole process's (MeasureProcessCPUTime), those threads included. The counter
// ms_per_candidate is the wall time of one batch divided by its size.
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <string>

namespace {

using namespace tandem;

std::vector<twin::Pose> candidates(const twin::World& world, const std::string& object, std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.1, 0.8), y(-0.5, 0.5), yaw(-M_PI, M_PI);
  const double z = world.objectPose(object).translation().z();
  std::vector<twin::Pose> poses;
  for (std::size_t k = 0; k < n; ++k) {
    poses.push_back(
        twin::makePose({x(rng), y(rng), z}, Eigen::Quaterniond(Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()))));
  }
  return poses;
}

void BM_VisibilityScore(benchmark::State& state) {
  const twin::Scenario s =
      twin::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/make_accessible_three.yaml", {});
  const twin::World world(s.scene);
  twin::HumanSpec alice = *s.scene.findHuman("alice");
  alice.pose = world.humanPose("alice");
  const twin::Camera eye = planner::eyeCamera(alice);  // 160x120
  const std::string object = s.scene.objects.at(static_cast<std::size_t>(state.range(1))).name;
  const planner::VisibilityTarget target = planner::visibilityTarget(s.scene, object);
  planner::VisibilityScorer scorer(world.drawList());
  const auto batch = static_cast<std::size_t>(state.range(0));
  const std::vector<twin::Pose> poses = candidates(world, object, batch);
  (void)scorer.score(target, poses, eye);  // uploads the meshes, sizes the atlas
  double visible = 0.0;
  for (auto _ : state) {
    const std::vector<planner::VisibilityScore> scores = scorer.score(target, poses, eye);
    visible = scores.front().visible_fraction;
    benchmark::DoNotOptimize(scores.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * batch));
  state.counters["ms_per_candidate"] = benchmark::Counter(static_cast<double>(state.iterations() * batch) * 1e-3,
                                                          benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["first_visible_fraction"] = visible;
  state.SetLabel(object);
}
BENCHMARK(BM_VisibilityScore)
    ->Args({1, 0})
    ->Args({16, 0})
    ->Args({64, 0})
    ->Args({256, 0})
    ->Args({64, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
