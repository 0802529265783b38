// Grasping-posture optimization for pre-grasp rotation (Chang & Pollard,
// planner/pregrasp_posture.hpp) on the heavy-kettle scenario: the global
// selection (36 object angles × the kettle's handle grasps × a q7 sweep every
// 0.05 rad, analytic IK and the payload margin of every solution) and one
// local refinement (the gradient search in the (q7, object angle) subspace)
// from the best posture of each sampled angle in turn. No collision filter:
// these time the optimizer itself.
#include <tandem/planner/object/object_knowledge.hpp>
#include <tandem/planner/pregrasp/pregrasp_setup.hpp>
#include <tandem/twin/loaders.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace tandem::planner;

struct PregraspBench {
  tandem::twin::Scenario scenario = tandem::twin::loadScenario(
      std::string(TANDEM_SOURCE_DIR) + "/scenarios/kettle_heavy.yaml", tandem::twin::AssetResolver{});
  RobotModel model{*scenario.scene.robot.description, scenario.scene.robot.arm_base_link,
                   scenario.scene.robot.arm_tip_link, scenario.scene.robot.tool_offset};
  PandaIk ik{model};
  ScenePivotSetup setup;
  std::vector<GraspingPosture> candidates;

  PregraspBench() {
    const tandem::twin::ObjectSpec& kettle = *scenario.scene.findObject("kettle");
    const ObjectKnowledge knowledge = computeObjectKnowledge(kettle, KnowledgeParams{});
    setup = makeScenePivotSetup(scenario.scene, kettle, knowledge.grasps, GripperGeometry{});
    candidates = selectGraspingPostures(ik, setup.setup, options());
  }
  [[nodiscard]] PregraspOptions options(PostureCost cost = {}) const {
    PregraspOptions o;
    o.cost = cost;
    o.gravity = setup.gravity_base;
    return o;
  }
};

const PregraspBench& bench() {
  static const PregraspBench b;  // read-only after construction
  return b;
}

void BM_PregraspGlobalSelection(benchmark::State& state) {
  const PregraspBench& b = bench();
  const PregraspOptions o = b.options();
  std::size_t found = 0;
  for (auto _ : state) {
    const auto c = selectGraspingPostures(b.ik, b.setup.setup, o);
    found = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["angles_reached"] = static_cast<double>(found);
  state.counters["handle_grasps"] = static_cast<double>(b.setup.setup.handle_grasps.size());
}
BENCHMARK(BM_PregraspGlobalSelection)->Unit(benchmark::kMillisecond);

void refinement(benchmark::State& state, PostureCost cost) {
  const PregraspBench& b = bench();
  const PregraspOptions o = b.options(cost);
  std::size_t k = 0;
  double steps = 0.0;
  double gain = 0.0;      // cost units
  double postures = 0.0;  // IK-mapped subspace points, counted through the filter
  const PostureFilter count = [&postures](const Eigen::VectorXd&) {
    postures += 1.0;
    return true;
  };
  for (auto _ : state) {
    const PregraspResult r = refinePregraspPosture(b.ik, b.setup.setup, o, b.candidates[k], count);
    steps += static_cast<double>(r.steps.size());
    gain += r.initial->cost - r.refined->cost;
    benchmark::DoNotOptimize(r.refined);
    k = (k + 1) % b.candidates.size();
  }
  state.counters["steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
  state.counters["cost_gain"] = benchmark::Counter(gain, benchmark::Counter::kAvgIterations);
  state.counters["ik_maps"] = benchmark::Counter(postures, benchmark::Counter::kAvgIterations);
  // Time per accepted gradient step, in the benchmark's time unit.
  state.counters["per_step"] = benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_PregraspRefinement(benchmark::State& state) { refinement(state, {PostureCostKind::payload_margin, -1}); }
BENCHMARK(BM_PregraspRefinement)->Unit(benchmark::kMicrosecond);

void BM_PregraspRefinementJointTorque(benchmark::State& state) {
  refinement(state, {PostureCostKind::joint_torque, 5});
}
BENCHMARK(BM_PregraspRefinementJointTorque)->Unit(benchmark::kMicrosecond);

}  // namespace
