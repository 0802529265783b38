#pragma once
// Small closed triangle meshes built in code, for tests and benchmarks that
// must not depend on mesh loading or on twin::tessellate. All meshes are in
// their own frame, centred on the origin, in metres, with triangles wound
// counter-clockwise seen from outside.
#include <tandem/twin/mesh.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace tandem_test {

/// A box with full extents `size` (m), 12 triangles.
inline tandem::twin::TriangleMesh boxMesh(const Eigen::Vector3d& size) {
  tandem::twin::TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  // Quads as (a, b, c, d), CCW from outside; corner index bits are (x, y, z).
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

/// A cylinder of `radius` and `length` (m) along z, centred, with `segments`
/// sides. Each cap is a fan around a centre vertex (so a hull must merge
/// `segments` coplanar triangles per cap); 4·segments triangles in all.
inline tandem::twin::TriangleMesh cylinderMesh(double radius, double length, int segments) {
  tandem::twin::TriangleMesh m;
  const double hz = 0.5 * length;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -hz);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), hz);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, -hz);
  const int top = bottom + 1;
  m.vertices.emplace_back(0.0, 0.0, hz);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom, b1, b0);
    m.triangles.emplace_back(top, t0, t1);
  }
  return m;
}

/// A closed surface of revolution about z (m): one ring of `segments`
/// vertices per (radius, z) entry of `profile`, bottom to top, plus a centre
/// vertex per cap. segments·rings + 2 vertices, 2·segments·rings triangles.
inline tandem::twin::TriangleMesh latheMesh(const std::vector<Eigen::Vector2d>& profile, int segments) {
  tandem::twin::TriangleMesh m;
  const int rings = static_cast<int>(profile.size());
  for (const auto& ring : profile) {
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * std::numbers::pi * s / segments;
      m.vertices.emplace_back(ring.x() * std::cos(a), ring.x() * std::sin(a), ring.y());
    }
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, profile.front().y());
  m.vertices.emplace_back(0.0, 0.0, profile.back().y());
  auto at = [&](int r, int s) { return r * segments + (s % segments); };
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      m.triangles.emplace_back(at(r, s), at(r, s + 1), at(r + 1, s + 1));
      m.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r + 1, s));
    }
  }
  for (int s = 0; s < segments; ++s) {
    m.triangles.emplace_back(bottom, at(0, s + 1), at(0, s));
    m.triangles.emplace_back(bottom + 1, at(rings - 1, s), at(rings - 1, s + 1));
  }
  return m;
}

/// A smooth convex vase along z (m), 0.2 m tall, centred: `rings` rings of
/// `segments` vertices whose radius bulges as 0.03 + 0.01·sin(π·t), t the
/// ring's height fraction, plus a centre vertex per cap. No two rings are
/// coplanar, so nearly every vertex is on the hull: the worst case for a
/// hull of a finely tessellated (scanned) object.
inline tandem::twin::TriangleMesh vaseMesh(int segments, int rings) {
  std::vector<Eigen::Vector2d> profile;
  for (int r = 0; r < rings; ++r) {
    const double t = static_cast<double>(r) / (rings - 1);
    profile.emplace_back(0.03 + 0.01 * std::sin(std::numbers::pi * t), 0.2 * t - 0.1);
  }
  return latheMesh(profile, segments);
}

}  // namespace tandem_test
