#pragma once
// The human's effort levels of Pandey et al. 2012 (§III-E, Fig. 4), least first:
// none < arm|head < torso < whole_body < displacement.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::planner {

/// What an agent does: look (see) or stretch out a hand (reach).
enum class Ability : std::uint8_t { see = 0, reach = 1 };

/// One effort level. The same rank names "head" for seeing and "arm" for
/// reaching (DESIGN.md: see none, head, torso, whole_body, displacement;
/// reach arm, torso, whole_body, displacement — reaching has no "none").
enum class EffortLevel : std::uint8_t { none = 0, arm_or_head = 1, torso = 2, whole_body = 3, displacement = 4 };

inline constexpr std::size_t kEffortLevelCount = 5;
inline constexpr std::array<EffortLevel, kEffortLevelCount> kEffortLevels{EffortLevel::none, EffortLevel::arm_or_head,
                                                                          EffortLevel::torso, EffortLevel::whole_body,
                                                                          EffortLevel::displacement};

/// The levels an ability uses, least first: all five for see; reach starts at arm.
[[nodiscard]] std::vector<EffortLevel> levelsOf(Ability ability);

/// DESIGN.md's name of `level` for `ability`: "none", "head" or "arm", "torso",
/// "whole_body", "displacement".
[[nodiscard]] std::string_view effortName(Ability ability, EffortLevel level);
/// "see" or "reach".
[[nodiscard]] std::string_view abilityName(Ability ability);

}  // namespace tandem::planner
