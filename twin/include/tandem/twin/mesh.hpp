#pragma once
// Triangle meshes and collision/visual shapes: plain data, no engine types.
#include <tandem/twin/types.hpp>

#include <memory>
#include <vector>

namespace tandem::twin {

/// An indexed triangle mesh in its own frame. Vertices in metres; triangles
/// wind counter-clockwise seen from outside (when the source mesh does).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;

  [[nodiscard]] bool empty() const { return vertices.empty() || triangles.empty(); }
  /// Axis-aligned bounds of the vertices; an empty box for an empty mesh.
  [[nodiscard]] Eigen::AlignedBox3d bounds() const;
};

using MeshPtr = std::shared_ptr<const TriangleMesh>;

/// A geometric primitive or a mesh, centred on its own frame.
struct Shape {
  enum class Kind { box, cylinder, sphere, mesh };
  Kind kind{Kind::box};
  Eigen::Vector3d box_size{Eigen::Vector3d::Zero()};    ///< full extents (m), box only
  double radius{0.0};                                   ///< m, cylinder and sphere
  double length{0.0};                                   ///< m, cylinder, along its z axis
  MeshPtr mesh;                                         ///< mesh only
  Eigen::Vector3d mesh_scale{Eigen::Vector3d::Ones()};  ///< per-axis scale applied to mesh

  static Shape box(const Eigen::Vector3d& size);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);
  static Shape fromMesh(MeshPtr mesh, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());
};

/// A shape placed in a parent frame (a link, a support, an object).
struct Geometry {
  Shape shape;
  Pose origin{Pose::Identity()};  ///< X_parent_shape
  Rgba rgba{0.7f, 0.7f, 0.7f, 1.0f};
};

/// Triangulates a shape (primitives get `segments` facets around their axis),
/// with mesh_scale applied. The result is in the shape's frame.
[[nodiscard]] TriangleMesh tessellate(const Shape& shape, int segments = 24);

/// Volume (m^3) and volume centroid (mesh frame) of a closed mesh, by signed
/// tetrahedra. An open or inconsistently wound mesh gives a wrong or
/// non-positive volume; callers fall back to the convex hull then.
struct VolumeProperties {
  double volume{0.0};
  Eigen::Vector3d centroid{Eigen::Vector3d::Zero()};
};
[[nodiscard]] VolumeProperties volumeProperties(const TriangleMesh& mesh);

/// The same mesh with every vertex mapped through X.
[[nodiscard]] TriangleMesh transformed(const TriangleMesh& mesh, const Pose& X);

}  // namespace tandem::twin
