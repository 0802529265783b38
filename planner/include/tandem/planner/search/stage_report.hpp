#pragma once
// One stage's account in a search: candidates in and out, time, and why the
// rejected ones were rejected. The constraint hierarchy fills it; a Plan
// carries one per stage.
#include <cstddef>
#include <map>
#include <string>

namespace tandem::planner {

/// One stage of the constraint hierarchy: how many candidates came in, how
/// many survived, how long it took, and why the others were rejected.
struct StageReport {
  StageReport() = default;
  explicit StageReport(std::string stage_name) : name(std::move(stage_name)) {}

  std::string name;
  std::size_t in{0};
  std::size_t out{0};
  double ms{0.0};
  std::map<std::string, std::size_t> rejections;  ///< reason → count

  void reject(const std::string& reason, std::size_t count = 1) { rejections[reason] += count; }
};

}  // namespace tandem::planner
