#include <tandem/planner/human/effort_level.hpp>

namespace tandem::planner {

std::vector<EffortLevel> levelsOf(Ability ability) {
  if (ability == Ability::see) return {kEffortLevels.begin(), kEffortLevels.end()};
  return {kEffortLevels.begin() + 1, kEffortLevels.end()};
}

std::string_view effortName(Ability ability, EffortLevel level) {
  switch (level) {
    case EffortLevel::none: return "none";
    case EffortLevel::arm_or_head: return ability == Ability::see ? "head" : "arm";
    case EffortLevel::torso: return "torso";
    case EffortLevel::whole_body: return "whole_body";
    case EffortLevel::displacement: return "displacement";
  }
  return "unknown";
}

std::string_view abilityName(Ability ability) { return ability == Ability::see ? "see" : "reach"; }

}  // namespace tandem::planner
