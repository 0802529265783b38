#pragma once
// The parts of checkScene (scene_checks.cpp) shared between its files.
#include <tandem/twin/scene_checks.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tandem::twin::scene_checks {

/// m: how far apart two bodies may be for World::distance() to measure them.
/// It must be above 0: with a 0 reach Bullet's box–box test reports nothing,
/// overlapping or not.
inline constexpr double kQueryReach = 0.01;

/// "1.2 cm" for 0.012 m.
[[nodiscard]] std::string centimetres(double metres);
/// "90°" for π/2 rad, rounded to the degree.
[[nodiscard]] std::string degrees(double radians);

/// The tool-frame warning (SceneIssueKind::tool_frame_axis) when the tool
/// frame's z axis is more than `max_angle` (rad) from the flange's outward
/// direction; nullopt when it is not, or when the arm chain has no revolute
/// joint (scene_checks_tool.cpp says how both are found).
[[nodiscard]] std::optional<SceneIssue> toolFrameIssue(const World& world, double max_angle);

/// A support overlapping a person's body (scene_checks_people.cpp says which
/// parts of a seated person count).
struct SupportPersonOverlap {
  std::string support;   ///< "support/<name>"
  std::string human;     ///< "human/<name>"
  double distance{0.0};  ///< m, negative: the deepest overlap of the counted parts
};
/// Every support–person pair whose counted parts overlap, in scene order.
[[nodiscard]] std::vector<SupportPersonOverlap> supportPersonOverlaps(const World& world);

}  // namespace tandem::twin::scene_checks
