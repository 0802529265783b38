#pragma once
// Synthetic stages for the constraint-hierarchy tests (search module): a
// candidate is a triple of indices (place, orientation, grasp) chosen by
// three generators, and filters accept or reject it by its indices.
#include <tandem/planner/search/constraint_hierarchy.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tandem_test {

namespace tp = tandem::planner;

struct Pick {
  int place{-1};
  int orient{-1};
  int grasp{-1};
  bool operator==(const Pick&) const = default;
};

// A generator filling one index of the candidate with 0..n-1.
inline tp::Stage<Pick> indices(std::string name, int Pick::*field, std::function<int(const Pick&, std::size_t)> count) {
  tp::Stage<Pick> s;
  s.name = std::move(name);
  s.kind = tp::StageKind::generator;
  s.expand = [field, count](const Pick& parent, std::size_t level) {
    std::vector<Pick> out;
    for (int k = 0; k < count(parent, level); ++k) {
      Pick p = parent;
      p.*field = k;
      out.push_back(p);
    }
    return out;
  };
  return s;
}

inline tp::Stage<Pick> indices(std::string name, int Pick::*field, int n) {
  return indices(std::move(name), field, [n](const Pick&, std::size_t) { return n; });
}

inline tp::Stage<Pick> filter(std::string name, std::function<tp::Rejection(const Pick&, std::size_t)> check,
                              bool expensive = false, std::string relaxable = "") {
  tp::Stage<Pick> s;
  s.name = std::move(name);
  s.kind = tp::StageKind::filter;
  s.check = std::move(check);
  s.expensive = expensive;
  s.relaxable = std::move(relaxable);
  return s;
}

inline const tp::StageReport& stage(const tp::HierarchyReport& r, const std::string& name) {
  for (const tp::StageReport& s : r.stages) {
    if (s.name == name) return s;
  }
  throw std::out_of_range("no stage " + name);
}

// Places 0..9 (even ones pass), orientations 0..3 (0 and 1 pass), grasps 0..4;
// the expensive "ik" accepts what `ik_ok` says.
inline tp::Task<Pick> threeLists(std::function<bool(const Pick&)> ik_ok, std::vector<Pick>* ik_seen = nullptr) {
  tp::Task<Pick> task;
  task.levels = {"arm"};
  task.stages.push_back(indices("places_PL", &Pick::place, 10));
  task.stages.push_back(filter("place_support", [](const Pick& p, std::size_t) -> tp::Rejection {
    if (p.place % 2 == 0) return tp::keep;
    return "is off the support";
  }));
  task.stages.push_back(indices("orientations_PO", &Pick::orient, 4));
  task.stages.push_back(filter("upright", [](const Pick& p, std::size_t) -> tp::Rejection {
    if (p.orient < 2) return tp::keep;
    return "is not upright";
  }));
  task.stages.push_back(indices("grasps_GL", &Pick::grasp, 5));
  task.stages.push_back(filter(
      "ik",
      [ik_ok, ik_seen](const Pick& p, std::size_t) -> tp::Rejection {
        if (ik_seen) ik_seen->push_back(p);
        if (ik_ok(p)) return tp::keep;
        return "has no IK solution";
      },
      /*expensive=*/true));
  return task;
}

}  // namespace tandem_test
