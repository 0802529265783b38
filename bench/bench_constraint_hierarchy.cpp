// The constraint hierarchy against the flat baseline on a synthetic but
// realistic pick-and-place instance (seeded): 200 grasps × 150 places × 8
// orientations, three effort levels (places reachable with effort ≤ level),
// cheap set filters that reject most (place on a support 50 %, stable
// orientation 3 of 8, grasp usable in that orientation 10 %), and one
// expensive check, a damped-least-squares IK of a 3-link planar arm
// (BM_ExpensiveIkCheck gives its cost, ≈ 20 µs), ranked by reach, best of 5.
// The places reachable with the human's arm alone are mostly beyond the
// robot's reach, so the hierarchy meets IK failures and a second level.
//   BM_ExpensiveIkCheck     one expensive check
//   BM_HierarchySearch      hierarchySearch()
//   BM_FlatSearch           flatSearch()
//   BM_HierarchyVsFlat      both in the same iteration: counters time_ratio
//                           (flat / hierarchy) and check_ratio (expensive checks,
//                           flat / hierarchy); errors if the answers differ
// Report medians (--benchmark_repetitions=N --benchmark_report_aggregates_only).
#include <tandem/planner/search/constraint_hierarchy.hpp>
#include <tandem/planner/search/flat_search.hpp>

#include <benchmark/benchmark.h>
#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <random>

namespace {

namespace tp = tandem::planner;

struct Pick {
  int place{-1};
  int orient{-1};
  int grasp{-1};
  bool operator==(const Pick&) const = default;
};

constexpr int kPlaces = 150;
constexpr int kOrients = 8;
constexpr int kGrasps = 200;
constexpr std::size_t kBestOf = 5;
constexpr int kIkIterations = 140;  // sets the expensive check's cost
constexpr unsigned kSeed = 6;

// Planar 3R arm, link lengths in m; reaches a pose (x, y, φ) within 1 mm and
// 1 mrad, from q = 0, by damped least squares with a fixed iteration count.
bool planarIk(const Eigen::Vector3d& target) {
  const Eigen::Vector3d l{0.45, 0.35, 0.2};
  Eigen::Vector3d q = Eigen::Vector3d::Constant(0.3);
  Eigen::Vector3d err = Eigen::Vector3d::Zero();
  for (int it = 0; it < kIkIterations; ++it) {
    const double a1 = q[0], a2 = q[0] + q[1], a3 = q[0] + q[1] + q[2];
    const Eigen::Vector3d x{l[0] * std::cos(a1) + l[1] * std::cos(a2) + l[2] * std::cos(a3),
                            l[0] * std::sin(a1) + l[1] * std::sin(a2) + l[2] * std::sin(a3), a3};
    err = target - x;
    err[2] = std::remainder(err[2], 2.0 * M_PI);
    Eigen::Matrix3d J;
    J(0, 2) = -l[2] * std::sin(a3);
    J(1, 2) = l[2] * std::cos(a3);
    J(0, 1) = J(0, 2) - l[1] * std::sin(a2);
    J(1, 1) = J(1, 2) + l[1] * std::cos(a2);
    J(0, 0) = J(0, 1) - l[0] * std::sin(a1);
    J(1, 0) = J(1, 1) + l[0] * std::cos(a1);
    J.row(2).setOnes();
    const Eigen::Matrix3d A = J * J.transpose() + 1e-3 * Eigen::Matrix3d::Identity();
    q += 0.5 * J.transpose() * A.ldlt().solve(err);
  }
  return err.head<2>().norm() < 1e-3 && std::abs(err[2]) < 1e-3;
}

struct Instance {
  Instance() {
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::discrete_distribution<int> effort({0.2, 0.4, 0.4});
    for (int p = 0; p < kPlaces; ++p) {
      place_effort.push_back(effort(rng));
      place_ok.push_back(unit(rng) < 0.5);
      // m; the arm reaches 1.0. The places the human reaches with the arm
      // alone are mostly on their side of the table, out of the robot's reach.
      place_radius.push_back(place_effort.back() == 0 ? 0.9 + 0.4 * unit(rng) : 0.35 + 0.75 * unit(rng));
      place_angle.push_back(M_PI * (unit(rng) - 0.5));
    }
    for (int o = 0; o < kOrients; ++o) orient_ok.push_back(o % 3 == 0);
    for (int k = 0; k < kOrients * kGrasps; ++k) pair_ok.push_back(unit(rng) < 0.1);
    for (int g = 0; g < kGrasps; ++g) grasp_offset.push_back(0.1 * (unit(rng) - 0.5));
    for (int l = 0; l < 3; ++l) {
      std::vector<int> ps;
      for (int p = 0; p < kPlaces; ++p) {
        if (place_effort[p] <= l) ps.push_back(p);
      }
      places_at.push_back(ps);
    }
  }

  Eigen::Vector3d target(const Pick& c) const {
    const double r = place_radius[c.place] + grasp_offset[c.grasp];
    const double a = place_angle[c.place];
    return {r * std::cos(a), r * std::sin(a), a + 0.4 * (c.orient - 3.5) / 3.5};
  }

  tp::Task<Pick> task() const {
    tp::Task<Pick> t;
    t.levels = {"arm", "torso", "whole_body"};
    tp::Stage<Pick> places;
    places.name = "places_PL";
    places.kind = tp::StageKind::generator;
    places.expand = [this](const Pick&, std::size_t level) {
      std::vector<Pick> out;
      for (int p : places_at[level]) out.push_back({p, -1, -1});
      return out;
    };
    t.stages.push_back(places);
    t.stages.push_back(filter(
        "place_support", [this](const Pick& c) { return place_ok[c.place]; }, "is off the support"));
    tp::Stage<Pick> orients;
    orients.name = "orientations_PO";
    orients.kind = tp::StageKind::generator;
    orients.expand = [](const Pick& parent, std::size_t) {
      std::vector<Pick> out;
      for (int o = 0; o < kOrients; ++o) out.push_back({parent.place, o, -1});
      return out;
    };
    t.stages.push_back(orients);
    t.stages.push_back(filter(
        "stable", [this](const Pick& c) { return orient_ok[c.orient]; }, "is not stable"));
    tp::Stage<Pick> grasps;
    grasps.name = "grasps_GL";
    grasps.kind = tp::StageKind::generator;
    grasps.expand = [](const Pick& parent, std::size_t) {
      std::vector<Pick> out;
      for (int g = 0; g < kGrasps; ++g) out.push_back({parent.place, parent.orient, g});
      return out;
    };
    t.stages.push_back(grasps);
    t.stages.push_back(filter(
        "grasp_orientation", [this](const Pick& c) { return pair_ok[c.orient * kGrasps + c.grasp]; },
        "is blocked by the support"));
    t.stages.push_back(filter(
        "ik", [this](const Pick& c) { return planarIk(target(c)); }, "has no IK solution"));
    t.stages.back().expensive = true;
    return t;
  }

  tp::SearchOptions<Pick> options() const {
    tp::SearchOptions<Pick> o;
    o.max_feasible = kBestOf;
    o.better = [this](const Pick& a, const Pick& b) { return target(a).head<2>().norm() < target(b).head<2>().norm(); };
    return o;
  }

  static tp::Stage<Pick> filter(std::string name, std::function<bool(const Pick&)> ok, std::string why) {
    tp::Stage<Pick> s;
    s.name = std::move(name);
    s.kind = tp::StageKind::filter;
    s.check = [ok = std::move(ok), why = std::move(why)](const Pick& c, std::size_t) -> tp::Rejection {
      if (ok(c)) return tp::keep;
      return why;
    };
    return s;
  }

  std::vector<int> place_effort;
  std::vector<bool> place_ok, orient_ok, pair_ok;
  std::vector<double> place_radius, place_angle, grasp_offset;
  std::vector<std::vector<int>> places_at;
};

void BM_ExpensiveIkCheck(benchmark::State& state) {
  const Instance inst;
  int k = 0;
  for (auto _ : state) {
    const Pick c{k % kPlaces, 0, k % kGrasps};
    benchmark::DoNotOptimize(planarIk(inst.target(c)));
    ++k;
  }
}
BENCHMARK(BM_ExpensiveIkCheck)->Unit(benchmark::kMicrosecond);

// Runs `search` (hierarchySearch or flatSearch) on the instance per
// iteration and reports its expensive checks.
template <class Search>
void runSearch(benchmark::State& state, Search search) {
  const Instance inst;
  const tp::Task<Pick> task = inst.task();
  const tp::SearchOptions<Pick> options = inst.options();
  std::size_t checks = 0;
  for (auto _ : state) {
    auto r = search(task, options);
    checks = r.report.expensive_checks;
    benchmark::DoNotOptimize(r);
  }
  state.counters["expensive_checks"] = static_cast<double>(checks);
}

void BM_HierarchySearch(benchmark::State& state) {
  runSearch(state, [](const auto& task, const auto& options) { return tp::hierarchySearch(task, options); });
}
BENCHMARK(BM_HierarchySearch)->Unit(benchmark::kMillisecond);

void BM_FlatSearch(benchmark::State& state) {
  runSearch(state, [](const auto& task, const auto& options) { return tp::flatSearch(task, options); });
}
BENCHMARK(BM_FlatSearch)->Unit(benchmark::kMillisecond);

void BM_HierarchyVsFlat(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  const Instance inst;
  const tp::Task<Pick> task = inst.task();
  const tp::SearchOptions<Pick> options = inst.options();
  double hierarchy_ms = 0.0, flat_ms = 0.0;
  double hierarchy_checks = 0.0, flat_checks = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const auto h = tp::hierarchySearch(task, options);
    const auto t1 = Clock::now();
    const auto f = tp::flatSearch(task, options);
    const auto t2 = Clock::now();
    if (!h.found() || h.answer != f.answer || h.report.level != f.report.level) {
      state.SkipWithError("hierarchy and flat search disagree");
      return;
    }
    hierarchy_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    flat_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
    hierarchy_checks += static_cast<double>(h.report.expensive_checks);
    flat_checks += static_cast<double>(f.report.expensive_checks);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["hierarchy_ms"] = hierarchy_ms / n;
  state.counters["flat_ms"] = flat_ms / n;
  state.counters["time_ratio"] = flat_ms / hierarchy_ms;
  state.counters["hierarchy_checks"] = hierarchy_checks / n;
  state.counters["flat_checks"] = flat_checks / n;
  state.counters["check_ratio"] = flat_checks / hierarchy_checks;
}
BENCHMARK(BM_HierarchyVsFlat)->Unit(benchmark::kMillisecond);

}  // namespace
