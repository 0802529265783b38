#pragma once
// Plan time over seeds, shared by the task benchmarks: the task is planned
// once to compute and cache its object's knowledge, then once per seed 1…N
// with a steady clock around Planner::plan. N is 20, or
// TANDEM_BENCH_PLAN_SEEDS (the ctest smoke run uses 3). Counters: median_ms,
// p95_ms (nearest rank), max_ms and success, the fraction of seeds that
// found a plan.
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/world.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace tandem_bench {

inline int planSeedCount() {
  const char* v = std::getenv("TANDEM_BENCH_PLAN_SEEDS");
  const int n = v != nullptr ? std::atoi(v) : 20;
  return std::max(1, n);
}

/// Times `request` over the seeds (after one untimed plan) and sets the
/// counters on `state`.
inline void timePlanOverSeeds(benchmark::State& state, tandem::planner::Planner& planner,
                              tandem::planner::TaskRequest request, const tandem::twin::World& world) {
  (void)planner.plan(request, world);  // computes and caches the object knowledge
  const int seeds = planSeedCount();
  std::vector<double> ms;
  int found = 0;
  for (auto _ : state) {
    ms.clear();
    found = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      request.seed = static_cast<std::uint64_t>(seed);
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = planner.plan(request, world);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      found += r.ok() ? 1 : 0;
    }
  }
  std::sort(ms.begin(), ms.end());
  const auto rank = [&](double q) { return ms[static_cast<std::size_t>(std::ceil(q * ms.size())) - 1]; };
  state.counters["median_ms"] = rank(0.5);
  state.counters["p95_ms"] = rank(0.95);
  state.counters["max_ms"] = ms.back();
  state.counters["success"] = static_cast<double>(found) / seeds;
}

}  // namespace tandem_bench
