// Placement verification by a physics settle in a cloned world.
#include <tandem/twin/placement_check.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>

namespace tandem::twin {

PlacementCheck verifyPlacementBySettle(const World& world, const std::string& object, const Pose& X_W_object,
                                       const PlacementCheckOptions& options) {
  if (!(options.max_displacement >= 0.0) || !(options.max_rotation >= 0.0)) {
    throw std::invalid_argument("verifyPlacementBySettle: max_displacement and max_rotation must be >= 0");
  }
  const auto& objects = world.scene().objects;
  if (std::none_of(objects.begin(), objects.end(), [&](const ObjectSpec& o) { return o.name == object; })) {
    throw std::invalid_argument("verifyPlacementBySettle: no object named '" + object + "' in the world");
  }
  // A clone per check: the caller's world (the planner's belief) must not
  // move, and checks of different candidates must not see each other.
  const std::unique_ptr<World> copy = world.clone();
  copy->setObjectPose(object, X_W_object);
  SettleOptions settle = options.settle;
  settle.judge = {object};
  const SettleReport report = copy->settle(settle);

  PlacementCheck out;
  out.X_W_settled = copy->objectPose(object);
  out.displacement = (out.X_W_settled.translation() - X_W_object.translation()).norm();
  out.rotation = Eigen::AngleAxisd(X_W_object.linear().transpose() * out.X_W_settled.linear()).angle();
  out.at_rest = report.at_rest;
  out.stayed = out.at_rest && out.displacement < options.max_displacement && out.rotation < options.max_rotation;
  return out;
}

}  // namespace tandem::twin
