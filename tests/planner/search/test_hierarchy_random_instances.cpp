// The constraint-hierarchy search and its flat baseline on seeded random
// instances (synthetic stages, tandem_test/search_stages.hpp): the same inputs
// give the same answer and report, and the hierarchy, the flat baseline and a
// brute force agree.
#include <tandem/planner/search/constraint_hierarchy.hpp>
#include <tandem/planner/search/flat_search.hpp>
#include <tandem_test/search_stages.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>

namespace tp = tandem::planner;

namespace {

using tandem_test::filter;
using tandem_test::indices;
using tandem_test::Pick;
using tandem_test::stage;
using tandem_test::threeLists;

// A seeded random instance: level-dependent place counts, parent-dependent
// orientation counts, random acceptance tables, costs with ties.
struct RandomInstance {
  explicit RandomInstance(unsigned seed) {
    std::mt19937 rng(seed);
    auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    places = uni(1, 12);
    orients = uni(1, 6);
    grasps = uni(1, 10);
    const double p_place = uni(2, 9) / 10.0;
    const double p_ik = uni(0, 6) / 10.0;
    std::bernoulli_distribution keep_place(p_place), keep_upright(0.5), keep_pair(0.6), keep_ik(p_ik);
    for (int k = 0; k < places; ++k) {
      place_ok.push_back(keep_place(rng));
      place_effort.push_back(uni(0, 2));
      orient_count.push_back(uni(0, orients));
    }
    for (int k = 0; k < places * orients; ++k) upright_ok.push_back(keep_upright(rng));
    for (int k = 0; k < orients * grasps; ++k) pair_ok.push_back(keep_pair(rng));
    for (int k = 0; k < places * orients * grasps; ++k) {
      ik_ok.push_back(keep_ik(rng));
      cost.push_back(uni(0, 4));
    }
    max_feasible = static_cast<std::size_t>(uni(1, 6));
  }

  tp::Task<Pick> task() const {
    tp::Task<Pick> t;
    t.levels = {"arm", "torso", "whole_body"};
    t.stages.push_back(generator("places_PL", &Pick::place, [this](const Pick&, std::size_t level) {
      // Places needing effort `level` or less, in index order.
      int n = 0;
      while (n < places && place_effort[n] <= int(level)) ++n;
      return n;
    }));
    t.stages.push_back(filter("support", [this](const Pick& p, std::size_t) -> tp::Rejection {
      if (place_ok[p.place]) return tp::keep;
      return "is off the support";
    }));
    t.stages.push_back(generator("orientations_PO", &Pick::orient,
                                 [this](const Pick& p, std::size_t) { return orient_count[p.place]; }));
    t.stages.push_back(filter(
        "upright",
        [this](const Pick& p, std::size_t) -> tp::Rejection {
          if (upright_ok[p.place * orients + p.orient]) return tp::keep;
          return "is tilted";
        },
        false, "upright"));
    t.stages.push_back(generator("grasps_GL", &Pick::grasp, [this](const Pick&, std::size_t) { return grasps; }));
    t.stages.push_back(filter("grasp_orientation", [this](const Pick& p, std::size_t) -> tp::Rejection {
      if (pair_ok[p.orient * grasps + p.grasp]) return tp::keep;
      return "collides with the support";
    }));
    t.stages.push_back(filter(
        "ik",
        [this](const Pick& p, std::size_t) -> tp::Rejection {
          if (ik_ok[index(p)]) return tp::keep;
          return "has no IK solution";
        },
        true, "ik"));
    t.relax_order = {"ik", "upright"};
    return t;
  }

  tp::SearchOptions<Pick> options() const {
    tp::SearchOptions<Pick> o;
    o.max_feasible = max_feasible;
    o.better = [this](const Pick& a, const Pick& b) { return cost[index(a)] < cost[index(b)]; };
    return o;
  }

  std::size_t index(const Pick& p) const { return std::size_t((p.place * orients + p.orient) * grasps + p.grasp); }

  static tp::Stage<Pick> generator(std::string name, int Pick::*field,
                                   std::function<int(const Pick&, std::size_t)> count) {
    return indices(std::move(name), field, std::move(count));
  }

  int places, orients, grasps;
  std::vector<bool> place_ok, upright_ok, pair_ok, ik_ok;
  std::vector<int> place_effort, orient_count, cost;
  std::size_t max_feasible;
};

void expectSameReport(const tp::HierarchyReport& a, const tp::HierarchyReport& b) {
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t s = 0; s < a.stages.size(); ++s) {
    EXPECT_EQ(a.stages[s].name, b.stages[s].name);
    EXPECT_EQ(a.stages[s].in, b.stages[s].in);
    EXPECT_EQ(a.stages[s].out, b.stages[s].out);
    EXPECT_EQ(a.stages[s].rejections, b.stages[s].rejections);
  }
  EXPECT_EQ(a.level, b.level);
  EXPECT_EQ(a.levels_tried, b.levels_tried);
  EXPECT_EQ(a.expensive_checks, b.expensive_checks);
  EXPECT_EQ(a.relaxed, b.relaxed);
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.failure, b.failure);
}

TEST(ConstraintHierarchy, SameInputsGiveTheSameAnswerAndReport) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RandomInstance inst(seed);
    const auto a = tp::hierarchySearch(inst.task(), inst.options());
    const RandomInstance again(seed);
    const auto b = tp::hierarchySearch(again.task(), again.options());
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(a.answer, b.answer);
    expectSameReport(a.report, b.report);
  }
}

// The reference answer by brute force: per round and level, every product
// candidate in index order, all filters evaluated.
std::optional<Pick> bruteForce(const RandomInstance& inst, std::vector<std::string>& relaxed, std::string& level) {
  const std::vector<std::string> levels{"arm", "torso", "whole_body"};
  const std::vector<std::string> order{"ik", "upright"};
  relaxed.clear();
  for (std::size_t round = 0; round <= order.size(); ++round) {
    if (round > 0) relaxed.push_back(order[round - 1]);
    const bool relax_ik = round >= 1, relax_upright = round >= 2;
    for (std::size_t l = 0; l < levels.size(); ++l) {
      std::vector<Pick> feasible;
      for (int p = 0; p < inst.places && inst.place_effort[p] <= int(l); ++p) {
        for (int o = 0; o < inst.orient_count[p]; ++o) {
          for (int g = 0; g < inst.grasps; ++g) {
            const Pick c{p, o, g};
            const bool ok = inst.place_ok[p] && (relax_upright || inst.upright_ok[p * inst.orients + o]) &&
                            inst.pair_ok[o * inst.grasps + g] && (relax_ik || inst.ik_ok[inst.index(c)]);
            if (ok) feasible.push_back(c);
          }
        }
      }
      if (feasible.empty()) continue;
      feasible.resize(std::min(feasible.size(), inst.max_feasible));
      Pick best = feasible[0];
      for (const Pick& c : feasible) {
        if (inst.cost[inst.index(c)] < inst.cost[inst.index(best)]) best = c;
      }
      level = levels[l];
      return best;
    }
  }
  level.clear();
  return std::nullopt;
}

TEST(ConstraintHierarchy, HierarchyAndFlatGiveTheSameAnswerOnRandomInstances) {
  std::size_t found = 0, relaxed_some = 0, fewer_checks = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    const RandomInstance inst(seed);
    const auto h = tp::hierarchySearch(inst.task(), inst.options());
    const auto f = tp::flatSearch(inst.task(), inst.options());
    std::vector<std::string> relaxed;
    std::string level;
    const std::optional<Pick> reference = bruteForce(inst, relaxed, level);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(h.answer, reference);
    EXPECT_EQ(f.answer, reference);
    EXPECT_EQ(h.report.level, level);
    EXPECT_EQ(f.report.level, level);
    EXPECT_EQ(h.report.relaxed, relaxed);
    EXPECT_EQ(f.report.relaxed, relaxed);
    EXPECT_GE(f.report.expensive_checks, h.report.expensive_checks);
    found += h.found();
    relaxed_some += !relaxed.empty();
    fewer_checks += h.report.expensive_checks < f.report.expensive_checks;
  }
  // The instances exercise every branch (169 found, 89 relaxed, 81 with
  // fewer expensive checks on these seeds).
  EXPECT_GT(found, 150u);
  EXPECT_LT(found, 200u);
  EXPECT_GT(relaxed_some, 50u);
  EXPECT_GT(fewer_checks, 60u);
}

}  // namespace
