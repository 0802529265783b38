#pragma once
// The convex hull of a mesh that is already convex: the mesh is its own
// hull, so the work is to prove it convex and to merge coplanar neighbours,
// both in one linear pass over its edges. The general path (Bullet's hull,
// then clustering) takes over for anything else. Private to the twin library.
//
// Why this is sound: a closed, connected, immersed surface that is locally
// convex at every point bounds a convex body (van Heijenoort, "On locally
// convex manifolds", Comm. Pure Appl. Math. 5, 1952). For a triangle mesh,
// local convexity holds on a triangle trivially, across an edge when the
// neighbour's far vertex is not above the triangle's plane, and at a vertex
// when its star is the graph of a convex function over the plane normal to
// the vertex's mean normal: every incident triangle faces that normal, and
// the ring of neighbours turns once about it. Genus 0 (V − E + F = 2) rules
// out locally convex tori, which cannot close up anyway, cheaply, and with
// the local tests it also proves the mesh connected (see isGenusZero).
//
// The proof is in convex_mesh_proof.cpp, the coplanar groups and the faces
// built from them in convex_mesh_faces.cpp, the public entry points in
// convex_mesh_hull.cpp.
#include <tandem/twin/convex_hull.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace tandem::twin {

// Every array the fast path needs, kept between calls so that a reused
// workspace touches no fresh pages.
struct ConvexHullWorkspace::Buffers {
  std::vector<std::array<int, 3>> tris;
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> areas;
  std::vector<int> out_begin, out_corner, out_head, out_tri, out_prev, neighbour, fill;
  std::vector<int> group_of, members, queue, ids, index, stamp;
  std::vector<Eigen::Vector2d> points2d;
  Eigen::Vector2d lo, hi;  // the bounding box of its points2d
};

namespace detail {

// The next and the previous corner of a triangle's corner k.
constexpr std::array<int, 3> kNext{1, 2, 0};
constexpr std::array<int, 3> kPrev{2, 0, 1};

class ConvexMeshHull {
 public:
  ConvexMeshHull(const TriangleMesh& mesh, double coplanar_tolerance_rad, double coplanar_distance,
                 ConvexHullWorkspace::Buffers& workspace)
      : mesh_(mesh),
        // Clamped at 0 (a tolerance of at most 90°), so the merge's angle test
        // may compare squares; adjacent faces further apart never merge.
        cos_tolerance_(std::max(0.0, std::cos(coplanar_tolerance_rad))),
        coplanar_distance_(coplanar_distance),
        ws_(workspace) {}

  // Whether the mesh is provably convex (see the file comment).
  bool convex() { return orient() && isGenusZero() && buildStars() && starsConvexAndLinked(); }

  // The hull, or nullopt when the mesh is not provably convex.
  std::optional<ConvexHull> build();

  // The faces of build() that may hold `point`'s projection `margin` inside
  // (see hullFacesAround), or nullopt when the mesh is not provably convex.
  std::optional<HullFaceSubset> facesAround(const Eigen::Vector3d& point, double margin);

 private:
  [[nodiscard]] const Eigen::Vector3d& at(int v) const { return mesh_.vertices[static_cast<std::size_t>(v)]; }
  // Vertex k of triangle t, outward wound.
  [[nodiscard]] int corner(int t, int k) const { return tri_data_[3 * static_cast<std::size_t>(t) + k]; }
  [[nodiscard]] std::size_t triangleCount() const { return mesh_.triangles.size(); }
  // Collinearity threshold of the face polygons' 2D hulls (m²).
  [[nodiscard]] double collinearEps() const { return 1e-12 * extent_ * extent_; }

  // The convexity proof (convex_mesh_proof.cpp).
  bool orient();
  bool buildStars();
  bool starsConvexAndLinked();
  [[nodiscard]] bool isGenusZero() const;

  // Coplanar groups and their faces (convex_mesh_faces.cpp).
  template <class OnGroup>
  void forEachGroup(OnGroup&& on_group) const;
  [[nodiscard]] HullFace faceOf(int seed, const Eigen::Vector3d& n, const std::vector<int>& members) const;
  [[nodiscard]] double supportAlong(const Eigen::Vector3d& n, const std::vector<int>& members) const;
  void collectVertices(const Eigen::Vector3d& n, const std::vector<int>& members, int group) const;
  [[nodiscard]] std::vector<int> polygonOfCollected() const;
  void keepFaceVertices(ConvexHull& hull) const;

  const TriangleMesh& mesh_;
  double cos_tolerance_;
  double coplanar_distance_;
  double extent_{0.0};
  double magnitude_{0.0};  // m: the largest |coordinate| of a vertex
  double volume_{0.0};
  ConvexHullWorkspace::Buffers& ws_;
  std::vector<std::array<int, 3>>& tris_ = ws_.tris;  // outward-wound copies, for an inward-wound mesh
  const int* tri_data_{nullptr};  // 3 vertex indices per triangle, outward wound: the mesh's own, or tris_
  std::vector<Eigen::Vector3d>& normals_ = ws_.normals;  // unit, outward
  std::vector<double>& areas_ = ws_.areas;               // m²
  std::vector<int>& out_begin_ = ws_.out_begin;          // CSR offsets, per vertex
  std::vector<int>& out_corner_ = ws_.out_corner;        // the vertex's corners (3t + k)
  std::vector<int>& out_head_ = ws_.out_head;            // the vertex each of those edges points to
  std::vector<int>& out_tri_ = ws_.out_tri;              // the triangle of each of those corners
  std::vector<int>& out_prev_ = ws_.out_prev;            // the third vertex of that triangle
  std::vector<int>& neighbour_ = ws_.neighbour;          // per corner: the triangle across its edge
};

}  // namespace detail

}  // namespace tandem::twin
