#pragma once
// Helpers shared by the scene-check tests (tests/twin/test_scene_checks*.cpp).
#include <tandem/twin/scene_checks.hpp>

#include <string>
#include <vector>

namespace tandem::twin::scene_check_test {

/// The issues of one kind, in order.
inline std::vector<SceneIssue> ofKind(const std::vector<SceneIssue>& issues, SceneIssueKind kind) {
  std::vector<SceneIssue> out;
  for (const auto& i : issues) {
    if (i.kind == kind) out.push_back(i);
  }
  return out;
}

/// Every message, one a line, for a failure's explanation.
inline std::string messages(const std::vector<SceneIssue>& issues) {
  std::string out;
  for (const auto& i : issues) out += i.message + "\n";
  return out;
}

}  // namespace tandem::twin::scene_check_test
