// The on-disk ObjectKnowledge cache: the cost of a hit (key hash, read,
// validate, parse) against computing the knowledge, for the asset bottle with
// the default parameters. Target: a hit in at most 5 ms.
#include <tandem/planner/object/knowledge_cache.hpp>
#include <tandem/twin/loaders.hpp>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

namespace {

namespace fs = std::filesystem;

struct Fixture {
  tandem::twin::ObjectSpec object;
  tandem::planner::KnowledgeParams params;
  fs::path dir;

  Fixture() {
    object.name = "bottle";
    object.mesh = std::make_shared<const tandem::twin::TriangleMesh>(
        tandem::twin::loadMesh(TANDEM_SOURCE_DIR "/scenarios/assets/objects/bottle.obj"));
    object.com = tandem::twin::volumeProperties(*object.mesh).centroid;
    dir = fs::temp_directory_path() / ("tandem_bench_knowledge_cache_" + std::to_string(::getpid()));
  }
  ~Fixture() { fs::remove_all(dir); }
};

void BM_KnowledgeCacheHit(benchmark::State& state) {
  Fixture f;
  const tandem::planner::KnowledgeCache cache({f.dir.string(), true});
  tandem::planner::CacheOutcome o;
  (void)cache.getOrCompute(f.object, f.params, &o);  // warm: a miss that writes the file
  for (auto _ : state) {
    auto k = cache.getOrCompute(f.object, f.params, &o);
    benchmark::DoNotOptimize(k);
    if (o.status != tandem::planner::CacheStatus::hit) state.SkipWithError("not a cache hit");
  }
  state.counters["grasps"] = static_cast<double>(cache.getOrCompute(f.object, f.params).grasps.size());
}
BENCHMARK(BM_KnowledgeCacheHit)->Unit(benchmark::kMillisecond);

void BM_KnowledgeCacheKey(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) benchmark::DoNotOptimize(tandem::planner::knowledgeKey(*f.object.mesh, f.object.com, f.params));
}
BENCHMARK(BM_KnowledgeCacheKey)->Unit(benchmark::kMicrosecond);

void BM_KnowledgeCompute(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) benchmark::DoNotOptimize(tandem::planner::computeObjectKnowledge(f.object, f.params));
}
BENCHMARK(BM_KnowledgeCompute)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
