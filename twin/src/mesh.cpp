// Triangle meshes and primitive shapes: tessellation, transforms and volume
// integrals. Pure geometry; no engine types.
#include <tandem/twin/mesh.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace tandem::twin {

namespace {

// Shapes come from loaders and scenario files; a negative or non-finite
// dimension is a caller's mistake, so the factories refuse it.
void requireDimension(double value, const char* what) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("Shape: ") + what + " must be finite and >= 0, got " +
                                std::to_string(value));
  }
}

TriangleMesh boxMesh(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = 0.5 * size;
  TriangleMesh m;
  // Vertex i has coordinate sign bits (x: bit 0, y: bit 1, z: bit 2).
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  m.triangles = {
      {0, 2, 3}, {0, 3, 1},  // -z
      {4, 5, 7}, {4, 7, 6},  // +z
      {0, 1, 5}, {0, 5, 4},  // -y
      {2, 6, 7}, {2, 7, 3},  // +y
      {0, 4, 6}, {0, 6, 2},  // -x
      {1, 3, 7}, {1, 7, 5},  // +x
  };
  return m;
}

// A prism with `segments` sides approximating a cylinder along z, centred on
// the origin. Vertices lie on the true circle (an inscribed polygon).
TriangleMesh cylinderMesh(double radius, double length, int segments) {
  TriangleMesh m;
  const double hz = 0.5 * length;
  for (int ring = 0; ring < 2; ++ring) {
    const double z = ring == 0 ? -hz : hz;
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / segments;
      m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    }
  }
  const int bottom_centre = 2 * segments;
  const int top_centre = bottom_centre + 1;
  m.vertices.emplace_back(0.0, 0.0, -hz);
  m.vertices.emplace_back(0.0, 0.0, hz);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = i, b1 = j, t0 = segments + i, t1 = segments + j;
    m.triangles.emplace_back(b0, b1, t1);  // side, outward
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom_centre, b1, b0);  // bottom cap faces -z
    m.triangles.emplace_back(top_centre, t0, t1);     // top cap faces +z
  }
  return m;
}

// A UV sphere: `segments` meridians, segments/2 (at least 2) stacks, single
// vertices at the poles. Vertices lie on the sphere (inscribed polyhedron).
TriangleMesh sphereMesh(double radius, int segments) {
  const int stacks = std::max(2, segments / 2);
  TriangleMesh m;
  m.vertices.emplace_back(0.0, 0.0, radius);  // north pole, index 0
  for (int s = 1; s < stacks; ++s) {
    const double polar = std::numbers::pi * s / stacks;
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / segments;
      m.vertices.emplace_back(radius * std::sin(polar) * std::cos(a), radius * std::sin(polar) * std::sin(a),
                              radius * std::cos(polar));
    }
  }
  const int south = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, -radius);
  auto ring = [segments](int s, int i) { return 1 + (s - 1) * segments + (i % segments); };
  for (int i = 0; i < segments; ++i) {
    m.triangles.emplace_back(0, ring(1, i), ring(1, i + 1));
    for (int s = 1; s + 1 < stacks; ++s) {
      // Ring s is above ring s+1; angle increases counter-clockwise about +z.
      m.triangles.emplace_back(ring(s, i), ring(s + 1, i), ring(s + 1, i + 1));
      m.triangles.emplace_back(ring(s, i), ring(s + 1, i + 1), ring(s, i + 1));
    }
    m.triangles.emplace_back(south, ring(stacks - 1, i + 1), ring(stacks - 1, i));
  }
  return m;
}

}  // namespace

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;  // default-constructed: empty
  for (const auto& v : vertices) box.extend(v);
  return box;
}

Shape Shape::box(const Eigen::Vector3d& size) {
  for (int i = 0; i < 3; ++i) requireDimension(size[i], "box size");
  Shape s;
  s.kind = Kind::box;
  s.box_size = size;
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  requireDimension(radius, "cylinder radius");
  requireDimension(length, "cylinder length");
  Shape s;
  s.kind = Kind::cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::sphere(double radius) {
  requireDimension(radius, "sphere radius");
  Shape s;
  s.kind = Kind::sphere;
  s.radius = radius;
  return s;
}

Shape Shape::fromMesh(MeshPtr mesh, const Eigen::Vector3d& scale) {
  if (!mesh) throw std::invalid_argument("Shape::fromMesh: mesh is null");
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(scale[i])) throw std::invalid_argument("Shape::fromMesh: scale not finite");
  }
  Shape s;
  s.kind = Kind::mesh;
  s.mesh = std::move(mesh);
  s.mesh_scale = scale;
  return s;
}

TriangleMesh tessellate(const Shape& shape, int segments) {
  switch (shape.kind) {
    case Shape::Kind::box: return boxMesh(shape.box_size);
    case Shape::Kind::cylinder:
      if (segments < 3) throw std::invalid_argument("tessellate: cylinder needs segments >= 3");
      return cylinderMesh(shape.radius, shape.length, segments);
    case Shape::Kind::sphere:
      if (segments < 3) throw std::invalid_argument("tessellate: sphere needs segments >= 3");
      return sphereMesh(shape.radius, segments);
    case Shape::Kind::mesh: {
      if (!shape.mesh) return {};
      TriangleMesh m = *shape.mesh;
      for (auto& v : m.vertices) v = v.cwiseProduct(shape.mesh_scale);
      // A mirroring scale (odd number of negative factors) turns the mesh
      // inside out; swap two indices so triangles still wind outward.
      if (shape.mesh_scale.prod() < 0.0) {
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
      }
      return m;
    }
  }
  return {};
}

VolumeProperties volumeProperties(const TriangleMesh& mesh) {
  VolumeProperties out;
  if (mesh.empty()) return out;
  // Tetrahedra from a reference point near the mesh instead of the frame
  // origin: same result for a closed mesh, less cancellation when the mesh is
  // far from its origin.
  const Eigen::Vector3d ref = mesh.bounds().center();
  const auto n = static_cast<int>(mesh.vertices.size());
  double six_volume = 0.0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();  // sum of 6V_i * (a+b+c) (relative to ref)
  for (const auto& t : mesh.triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
      throw std::invalid_argument("volumeProperties: triangle index out of range");
    }
    const Eigen::Vector3d a = mesh.vertices[t[0]] - ref;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - ref;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - ref;
    const double v6 = a.dot(b.cross(c));
    six_volume += v6;
    weighted += v6 * (a + b + c);  // tetra centroid is (a+b+c+0)/4
  }
  out.volume = six_volume / 6.0;
  // A degenerate (flat or open) mesh has no meaningful centroid; fall back to
  // the bounds centre so callers never see NaN.
  if (std::abs(six_volume) > 1e-300) {
    out.centroid = ref + weighted / (4.0 * six_volume);
  } else {
    out.centroid = ref;
  }
  return out;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Pose& X) {
  TriangleMesh out;
  out.triangles = mesh.triangles;
  out.vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) out.vertices.push_back(X * v);
  return out;
}

}  // namespace tandem::twin
