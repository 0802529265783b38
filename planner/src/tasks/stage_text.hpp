#pragma once
// The words the constraint-hierarchy tasks build their rejection reasons and
// failure sentences from (hierarchy_stage.hpp: "every <subject> <reason>").
// Private to the planner.
#include <cmath>
#include <sstream>
#include <string>

namespace tandem::planner::detail {

/// "45°": rad rounded to whole degrees.
inline std::string degreesText(double rad) {
  std::ostringstream out;
  out << std::lround(rad * 180.0 / M_PI) << "°";
  return out.str();
}

/// "4 cm": m in centimetres.
inline std::string centimetresText(double m) {
  std::ostringstream out;
  out << m * 100.0 << " cm";
  return out.str();
}

/// The name after "kind/" in a body name ("support/box" → "box").
inline std::string bodyLabel(const std::string& body) { return body.substr(body.find('/') + 1); }

}  // namespace tandem::planner::detail
