// The physics settle of a released object, judged on the object and the
// bodies it touches.
#include "settle_verdict.hpp"

#include "pick_place_motion.hpp"
#include "stage_text.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::planner::detail {

namespace {

twin::SettleReport settleOnly(twin::World& world, const std::string& object) {
  twin::SettleOptions options;
  options.judge = {object};
  return world.settle(options);
}

// "the bottle" or "the bottle and the mug".
std::string theObjects(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) text += k + 1 == names.size() ? " and " : ", ";
    text += "the " + names[k];
  }
  return text;
}

std::string secondsText(double s) { return std::to_string(static_cast<int>(std::lround(s))) + " s"; }

}  // namespace

Rejection settleRejection(twin::World& world, const std::string& object, const twin::Pose& X_W_object,
                          double max_motion) {
  const WorldGuard guard(world);
  world.setObjectPose(object, X_W_object);
  const twin::SettleReport r = settleOnly(world, object);
  const std::string limit = " (physics settle, limit " + centimetresText(max_motion) + ")";
  if (!r.at_rest) {
    const bool self = std::find(r.moving.begin(), r.moving.end(), object) != r.moving.end();
    if (self)
      return "does not come to rest when released (physics settle, still moving after " +
             secondsText(r.simulated_time) + ")";
    return "leaves " + theObjects(r.moving) + " moving when released (physics settle, after " +
           secondsText(r.simulated_time) + ")";
  }
  const double d = r.displacement.at(object);
  if (d > max_motion) return "moves " + centimetresText(d) + " when released" + limit;
  for (const std::string& other : r.judged) {
    if (other == object) continue;
    const double pushed = r.displacement.at(other);
    if (pushed > max_motion) return "pushes the " + other + " " + centimetresText(pushed) + " when released" + limit;
  }
  return keep;
}

Rejection restlessWhereItStands(twin::World& world, const std::string& object) {
  const WorldGuard guard(world);
  const twin::SettleReport r = settleOnly(world, object);
  if (r.at_rest) return keep;
  return "the " + object + ", released where it stands now, does not come to rest either (" + theObjects(r.moving) +
         " still moving after " + secondsText(r.simulated_time) + ")";
}

}  // namespace tandem::planner::detail
