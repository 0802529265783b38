#pragma once
// What a driver observes of the world: the only input the twin syncs from.
#include <tandem/twin/types.hpp>

#include <map>
#include <optional>
#include <string>

namespace tandem::twin {

struct Observation {
  double stamp{0.0};                       ///< s, driver clock
  JointPositions joints;                   ///< measured joint positions
  double gripper_width{0.0};               ///< m between the finger pads
  std::map<std::string, Pose> objects;     ///< X_W_object, perceived
  std::map<std::string, Pose> humans;      ///< X_W_human, perceived
  std::optional<std::string> held_object;  ///< object in the gripper, if any
};

}  // namespace tandem::twin
