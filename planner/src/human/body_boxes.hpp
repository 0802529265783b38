#pragma once
// Conservative world boxes of the twin's collision bodies, from the scene's
// geometry and the world's current poses. Private to the planner.
#include <tandem/twin/world.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tandem::planner::detail {

/// A world-frame box holding one collision body (m).
struct BodyBox {
  std::string name;  ///< as twin::World names it: "floor", "support/<n>", ...
  Eigen::Vector3d lo{Eigen::Vector3d::Zero()};
  Eigen::Vector3d hi{Eigen::Vector3d::Zero()};
};

/// m added to every box: more than the twin's 1 mm collision margin on
/// hulls (boxes, cylinders and spheres keep their true surface in Bullet), so
/// a segment that misses a box cannot hit its body in World::castRay.
inline constexpr double kBodyBoxPad = 0.002;

/// The floor (a slab under z = 0), every robot link with collision geometry,
/// support, object and human, at the world's current state, in that order.
[[nodiscard]] std::vector<BodyBox> bodyBoxes(const twin::World& world);

/// The box of one object at its current pose.
[[nodiscard]] BodyBox objectBox(const twin::World& world, const twin::ObjectSpec& object);

}  // namespace tandem::planner::detail
