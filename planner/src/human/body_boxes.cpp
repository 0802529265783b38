#include "body_boxes.hpp"

#include <tandem/twin/human_body.hpp>

#include <cmath>

namespace tandem::planner::detail {

namespace {

using Eigen::Vector3d;

// Grows `box` by a shape placed at X_W_shape (exact for boxes, spheres and
// cylinders; the vertices for meshes).
void extend(Eigen::AlignedBox3d& box, const twin::Shape& s, const twin::Pose& X) {
  const Eigen::Matrix3d& R = X.linear();
  const Vector3d c = X.translation();
  switch (s.kind) {
    case twin::Shape::Kind::box: {
      const Vector3d half = R.cwiseAbs() * (0.5 * s.box_size);
      box.extend(c - half);
      box.extend(c + half);
      break;
    }
    case twin::Shape::Kind::sphere:
      box.extend(c - Vector3d::Constant(s.radius));
      box.extend(c + Vector3d::Constant(s.radius));
      break;
    case twin::Shape::Kind::cylinder: {
      Vector3d half;
      for (int a = 0; a < 3; ++a) {
        const double axial = R(a, 2);
        half[a] = std::abs(axial) * 0.5 * s.length + s.radius * std::sqrt(std::max(0.0, 1.0 - axial * axial));
      }
      box.extend(c - half);
      box.extend(c + half);
      break;
    }
    case twin::Shape::Kind::mesh:
      if (s.mesh) {
        for (const Vector3d& v : s.mesh->vertices) box.extend(X * v.cwiseProduct(s.mesh_scale));
      }
      break;
  }
}

BodyBox finish(std::string name, Eigen::AlignedBox3d box) {
  if (box.isEmpty()) box.extend(Vector3d::Zero());
  return {std::move(name), box.min() - Vector3d::Constant(kBodyBoxPad), box.max() + Vector3d::Constant(kBodyBoxPad)};
}

}  // namespace

BodyBox objectBox(const twin::World& world, const twin::ObjectSpec& object) {
  Eigen::AlignedBox3d box;
  const twin::Pose X = world.objectPose(object.name);
  if (object.mesh) {
    for (const Vector3d& v : object.mesh->vertices) box.extend(X * v);
  }
  return finish(twin::objectBody(object.name), box);
}

std::vector<BodyBox> bodyBoxes(const twin::World& world) {
  const twin::Scene& scene = world.scene();
  std::vector<BodyBox> out;
  // The twin's floor is a 20 m × 20 m slab whose top is the plane z = 0.
  out.push_back(finish("floor", Eigen::AlignedBox3d(Vector3d(-10.0, -10.0, -0.1), Vector3d(10.0, 10.0, 0.0))));
  if (scene.robot.description) {
    for (const twin::Link& link : scene.robot.description->links) {
      if (link.collisions.empty()) continue;
      const twin::Pose X_W_link = world.linkPose(link.name);
      Eigen::AlignedBox3d box;
      for (const twin::Geometry& g : link.collisions) extend(box, g.shape, X_W_link * g.origin);
      out.push_back(finish(twin::robotBody(link.name), box));
    }
  }
  for (const twin::SupportSpec& s : scene.supports) {
    Eigen::AlignedBox3d box;
    extend(box, s.geometry.shape, s.pose * s.geometry.origin);
    out.push_back(finish(twin::supportBody(s.name), box));
  }
  for (const twin::ObjectSpec& o : scene.objects) out.push_back(objectBox(world, o));
  for (const twin::HumanSpec& h : scene.humans) {
    twin::HumanSpec now = h;
    now.pose = world.humanPose(h.name);
    Eigen::AlignedBox3d box;
    for (const twin::Geometry& g : twin::humanBodyGeometry(now)) extend(box, g.shape, now.pose * g.origin);
    out.push_back(finish(twin::humanBody(h.name), box));
  }
  return out;
}

}  // namespace tandem::planner::detail
