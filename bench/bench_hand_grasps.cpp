// Human-hand grasps and simultaneous (hand-over) pairs on the bottle asset
// (1344 triangles): each benchmark repeats so the median is reported.
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/planner/object/human_hand_grasps.hpp>
#include <tandem/planner/object/simultaneous_grasps.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/mesh.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace tandem::planner;

tandem::twin::TriangleMesh bottle() {
  return tandem::twin::loadMesh(std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/objects/bottle.obj");
}

const Eigen::Vector3d kBottleCom(0.0, 0.0, 0.1);  // m, bottle frame (z up from the bottom)

void BM_HumanHandGraspsBottle(benchmark::State& state) {
  const auto mesh = bottle();
  std::size_t n = 0;
  for (auto _ : state) {
    const auto grasps = computeHumanHandGrasps(mesh, kBottleCom, HumanHandGeometry{});
    n = grasps.size();
    benchmark::DoNotOptimize(grasps.data());
  }
  state.counters["grasps"] = static_cast<double>(n);
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_HumanHandGraspsBottle)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);

// The 50 ms target's size: a 0.03 m × 0.15 m cylinder of 2000 triangles.
void BM_HumanHandGraspsCylinder2k(benchmark::State& state) {
  const auto mesh = tandem::twin::tessellate(tandem::twin::Shape::cylinder(0.03, 0.15), 500);
  for (auto _ : state) {
    const auto grasps = computeHumanHandGrasps(mesh, Eigen::Vector3d::Zero(), HumanHandGeometry{});
    benchmark::DoNotOptimize(grasps.data());
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_HumanHandGraspsCylinder2k)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);

void BM_SimultaneousGraspsBottle(benchmark::State& state) {
  const auto mesh = bottle();
  const auto gripper = computeGripperGrasps(mesh, kBottleCom, GripperGeometry{});
  const auto hand = computeHumanHandGrasps(mesh, kBottleCom, HumanHandGeometry{});
  std::size_t n = 0;
  for (auto _ : state) {
    const auto pairs = computeSimultaneousGrasps(gripper, GripperGeometry{}, hand, HumanHandGeometry{});
    n = pairs.size();
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(n);
  state.counters["candidates"] = static_cast<double>(gripper.size() * hand.size());
}
BENCHMARK(BM_SimultaneousGraspsBottle)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);

}  // namespace
