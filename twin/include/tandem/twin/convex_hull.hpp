#pragma once
// Convex hulls of point sets, with coplanar triangles merged into planar faces.
#include <tandem/twin/mesh.hpp>
#include <tandem/twin/types.hpp>

#include <memory>
#include <vector>

namespace tandem::twin {

/// A planar face of a convex hull: a convex polygon, counter-clockwise seen
/// from outside, with its outward unit normal.
struct HullFace {
  std::vector<int> vertices;  ///< indices into ConvexHull::vertices
  Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
  double offset{0.0};  ///< plane: normal·x = offset (m)
};

struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;  ///< hull vertices (m)
  std::vector<HullFace> faces;
  double volume{0.0};  ///< m^3; zero for a flat or degenerate point set

  /// Points of face f, in order.
  [[nodiscard]] std::vector<Eigen::Vector3d> facePolygon(const HullFace& f) const;
};

/// Computes the convex hull of `points`. Triangles whose normals differ by
/// less than `coplanar_tolerance_rad` and that share a plane within
/// `coplanar_distance` (m) are merged into one face. A degenerate set
/// (fewer than 4 non-coplanar points) gives a hull with volume 0 and no faces.
[[nodiscard]] ConvexHull computeConvexHull(const std::vector<Eigen::Vector3d>& points,
                                           double coplanar_tolerance_rad = 0.02, double coplanar_distance = 1e-4);

struct HullFaceSubset;

/// Scratch memory for computeConvexHull(const TriangleMesh&, ...). A caller
/// that computes many hulls (one object after another, or one benchmark loop)
/// keeps one and passes it in, so the large per-vertex and per-edge arrays
/// are reused instead of being allocated, page-faulted and freed on every
/// call (on a 10k-vertex mesh that costs more than the hull itself). One per
/// thread: a workspace must not be used by two calls at once.
class ConvexHullWorkspace {
 public:
  ConvexHullWorkspace();
  ~ConvexHullWorkspace();
  ConvexHullWorkspace(ConvexHullWorkspace&&) noexcept;
  ConvexHullWorkspace& operator=(ConvexHullWorkspace&&) noexcept;
  ConvexHullWorkspace(const ConvexHullWorkspace&) = delete;
  ConvexHullWorkspace& operator=(const ConvexHullWorkspace&) = delete;

  struct Buffers;  ///< defined with the algorithm

 private:
  std::unique_ptr<Buffers> buffers_;
  friend bool isConvexSurface(const TriangleMesh&);
  friend ConvexHull computeConvexHull(const TriangleMesh&, double, double, ConvexHullWorkspace&);
  friend HullFaceSubset hullFacesAround(const TriangleMesh&, const Eigen::Vector3d&, double, double, double,
                                        ConvexHullWorkspace&);
};

/// Whether `mesh` is the closed surface of a convex body, by the test that
/// computeConvexHull(const TriangleMesh&, ...) uses for its fast path (below).
/// False for any mesh with a non-finite vertex.
[[nodiscard]] bool isConvexSurface(const TriangleMesh& mesh);

/// The convex hull of a triangle mesh's vertices, with the same faces (within
/// the tolerances) as computeConvexHull(mesh.vertices, ...).
///
/// When the mesh is itself convex it is its own hull, and the faces come from
/// merging adjacent coplanar triangles in one pass over the mesh: linear time,
/// about 20 times faster than the general path on a 10k-vertex scan whose
/// vertices are all on the hull. "Convex" is checked, not assumed: the mesh
/// must be closed, edge-manifold and consistently wound, connected, of genus 0
/// (V − E + F = 2), with every vertex used, no zero-area triangle, every edge
/// convex (the far vertex of each neighbour lies at most 1e-6·extent above a
/// triangle's plane), and every vertex star turning once about its mean normal.
/// Such a surface bounds a convex body (van Heijenoort, 1952). Any other mesh
/// (open, non-convex, a point cloud) takes the general path. Either winding is
/// accepted; normals come out outward. Throws as computeConvexHull does.
[[nodiscard]] ConvexHull computeConvexHull(const TriangleMesh& mesh, double coplanar_tolerance_rad = 0.02,
                                           double coplanar_distance = 1e-4);

/// As above, with the fast path's scratch memory taken from `workspace`.
[[nodiscard]] ConvexHull computeConvexHull(const TriangleMesh& mesh, double coplanar_tolerance_rad,
                                           double coplanar_distance, ConvexHullWorkspace& workspace);

/// Some faces of a convex hull, each with its place in the full hull's face
/// list.
struct HullFaceSubset {
  /// The selected faces, in the full hull's order; `vertices` holds only the
  /// vertices they use (m); `volume` is the full hull's (m^3).
  ConvexHull hull;
  /// Per selected face: its index in computeConvexHull(...).faces.
  std::vector<int> face_index;
};

/// The faces of computeConvexHull(mesh, coplanar_tolerance_rad,
/// coplanar_distance, workspace) (same normal, offset, polygon and index) that
/// may hold the orthogonal projection of `point` (object frame, m) at least
/// `margin` (m, >= 0) inside each edge: every face that holds it is returned; a few
/// that do not may be too (the caller tests them exactly). Cheaper than the
/// whole hull on a finely tessellated mesh, because the other faces'
/// polygons are not built: a face holds such a point only if the bounding
/// box of its vertices, in its plane, does. A non-finite `point` selects no
/// face. Throws as computeConvexHull does.
[[nodiscard]] HullFaceSubset hullFacesAround(const TriangleMesh& mesh, const Eigen::Vector3d& point, double margin,
                                             double coplanar_tolerance_rad, double coplanar_distance,
                                             ConvexHullWorkspace& workspace);

}  // namespace tandem::twin
