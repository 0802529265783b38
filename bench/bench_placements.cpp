// Object knowledge cost: the convex hull, the stable placements on a plane
// and the parallel-jaw grasps of a ~2k-triangle bottle, and the stable
// placements of a 10k-vertex vase (the size target).
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/planner/object/stable_placements.hpp>
#include <tandem/twin/convex_hull.hpp>
#include <tandem_test/mesh_fixtures.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

namespace {

// A lathed bottle along z (m), 0.25 m tall and centred: body, shoulder,
// neck; `segments` around, a centre vertex per cap (16 rings).
tandem::twin::TriangleMesh latheBottle(int segments) {
  const double profile[][2] = {{0.032, 0.00}, {0.033, 0.01},  {0.033, 0.04},  {0.033, 0.07},
                               {0.033, 0.10}, {0.033, 0.13},  {0.032, 0.15},  {0.029, 0.17},
                               {0.024, 0.19}, {0.019, 0.205}, {0.015, 0.215}, {0.013, 0.22},
                               {0.013, 0.23}, {0.013, 0.24},  {0.014, 0.245}, {0.013, 0.25}};
  std::vector<Eigen::Vector2d> rings;
  for (const auto& r : profile) rings.emplace_back(r[0], r[1] - 0.125);
  return tandem_test::latheMesh(rings, segments);
}

// 64 segments, 16 rings: 2048 triangles.
constexpr int kSegments = 64;

const Eigen::Vector3d kCom(0.0, 0.0, -0.04);  // m, object frame: a part-filled bottle

void BM_ConvexHull(benchmark::State& state) {
  const auto bottle = latheBottle(kSegments);
  for (auto _ : state) benchmark::DoNotOptimize(tandem::twin::computeConvexHull(bottle.vertices));
  state.counters["triangles"] = static_cast<double>(bottle.triangles.size());
}
BENCHMARK(BM_ConvexHull)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_StablePlacements(benchmark::State& state) {
  const auto bottle = latheBottle(kSegments);
  std::size_t n = 0;
  for (auto _ : state) {
    const auto p = tandem::planner::computeStablePlacements(bottle, kCom);
    n = p.size();
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["placements"] = static_cast<double>(n);
}
BENCHMARK(BM_StablePlacements)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Runs computeStablePlacements on `mesh` (COM at the origin) per iteration,
// with `workspace` when given, a fresh one per call otherwise.
void runPlacements(benchmark::State& state, const tandem::twin::TriangleMesh& mesh,
                   tandem::twin::ConvexHullWorkspace* workspace) {
  std::size_t n = 0;
  for (auto _ : state) {
    const auto p = workspace != nullptr
                       ? tandem::planner::computeStablePlacements(mesh, Eigen::Vector3d::Zero(), {}, *workspace)
                       : tandem::planner::computeStablePlacements(mesh, Eigen::Vector3d::Zero());
    n = p.size();
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["vertices"] = static_cast<double>(mesh.vertices.size());
  state.counters["placements"] = static_cast<double>(n);
}

// The size target: a 10k-vertex mesh (100 segments x 100 rings + 2),
// convex, with the hull workspace kept between calls as a caller computing
// many meshes keeps it.
void BM_StablePlacements10k(benchmark::State& state) {
  tandem::twin::ConvexHullWorkspace workspace;
  runPlacements(state, tandem_test::vaseMesh(100, 100), &workspace);
}
BENCHMARK(BM_StablePlacements10k)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The whole hull of the same convex vase (every merged facet polygon built),
// with the workspace kept: what the placements no longer pay for, since they
// build only the faces the COM may stand over (twin::hullFacesAround).
void BM_ConvexMeshHull10k(benchmark::State& state) {
  const auto vase = tandem_test::vaseMesh(100, 100);
  tandem::twin::ConvexHullWorkspace workspace;
  std::size_t faces = 0;
  for (auto _ : state) {
    const auto hull = tandem::twin::computeConvexHull(vase, 0.02, 1e-4, workspace);
    faces = hull.faces.size();
    benchmark::DoNotOptimize(hull.faces.data());
  }
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_ConvexMeshHull10k)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The same, one call at a time with fresh scratch memory: the cost of a
// single cold call, page faults included.
void BM_StablePlacements10kFreshWorkspace(benchmark::State& state) {
  runPlacements(state, tandem_test::vaseMesh(100, 100), nullptr);
}
BENCHMARK(BM_StablePlacements10kFreshWorkspace)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The same vase with a 1 mm groove every tenth ring: no longer convex, so
// the hull takes the general path (Bullet's hull, then facet clustering),
// while nearly every vertex is still on the hull.
void BM_StablePlacements10kNonConvex(benchmark::State& state) {
  auto vase = tandem_test::vaseMesh(100, 100);
  for (int r = 5; r < 100; r += 10) {
    for (int s = 0; s < 100; ++s) {
      auto& v = vase.vertices[static_cast<std::size_t>(r * 100 + s)];
      const double radius = std::hypot(v.x(), v.y());
      v.x() *= (radius - 0.001) / radius;
      v.y() *= (radius - 0.001) / radius;
    }
  }
  tandem::twin::ConvexHullWorkspace workspace;
  runPlacements(state, vase, &workspace);
}
BENCHMARK(BM_StablePlacements10kNonConvex)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Arg: surface samples (each tried at 8 rolls).
void BM_GripperGrasps(benchmark::State& state) {
  tandem::planner::GraspOptions options;
  options.surface_samples = static_cast<int>(state.range(0));
  const auto bottle = latheBottle(kSegments);
  std::size_t n = 0;
  for (auto _ : state) {
    const auto g = tandem::planner::computeGripperGrasps(bottle, kCom, tandem::planner::GripperGeometry{}, options);
    n = g.size();
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["grasps"] = static_cast<double>(n);
}
BENCHMARK(BM_GripperGrasps)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
