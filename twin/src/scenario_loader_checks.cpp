// Value checks that the parts of loadScenario share.
#include <cmath>
#include <string>

#include "scenario_loader_parts.hpp"

namespace tandem::twin::scenario_loader {

double positive(const yaml::Value& v) {
  const double x = v.asNumber();
  if (x <= 0.0) v.fail("expected a number > 0");
  return x;
}

double nonNegative(const yaml::Value& v) {
  const double x = v.asNumber();
  if (x < 0.0) v.fail("expected a number >= 0");
  return x;
}

double angleInRange(const yaml::Value& v) {
  const double x = v.asAngle();
  if (!(x >= 0.0 && x <= M_PI)) v.fail("expected an angle in [0, 180deg], got " + yaml::formatNumber(x) + " rad");
  return x;
}

std::string sceneName(const yaml::Value& v, const Scene& scene, unsigned kinds, const char* expected) {
  const std::string name = v.asName();
  const bool found = ((kinds & kObject) && scene.findObject(name)) || ((kinds & kSupport) && scene.findSupport(name)) ||
                     ((kinds & kHuman) && scene.findHuman(name));
  if (!found) v.fail("unknown " + std::string(expected) + " \"" + name + "\"");
  return name;
}

}  // namespace tandem::twin::scenario_loader
