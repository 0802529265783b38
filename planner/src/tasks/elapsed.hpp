#pragma once
// Wall time of a stage (StageReport::ms, PlanResult::total_ms) and the angle
// text of the pre-grasp tasks' reasons. Private to the tasks module.
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

namespace tandem::planner::detail {

using Clock = std::chrono::steady_clock;

/// ms from t0 to now.
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// rad as degrees in fixed notation with `digits` decimals ("12.5"), no unit.
inline std::string degreesFixed(double rad, int digits = 1) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << rad * 180.0 / M_PI;
  return s.str();
}

}  // namespace tandem::planner::detail
