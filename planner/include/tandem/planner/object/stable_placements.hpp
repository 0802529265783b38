#pragma once
// Stable placements of an object on a horizontal plane (Pandey et al. 2012,
// §III-C, Fig. 3(b)): a contact facet is a face of the object's convex hull,
// coplanar triangles merged, and a placement is stable when the centre of
// mass projects strictly inside it. Each placement is then turned about the
// vertical to enrich it (the paper's O_place,f); a real support's top filters
// the turned footprints at planning time.
#include <tandem/twin/convex_hull.hpp>
#include <tandem/twin/mesh.hpp>

#include <vector>

namespace tandem::planner {

struct StablePlacementOptions {
  /// m: the COM's projection must lie at least this far inside every facet
  /// edge. Rejects knife-edge balances a real object would not keep.
  double com_margin{0.005};
  /// rad: hull triangles whose normals differ by less than this merge into
  /// one facet.
  double coplanar_tolerance{0.02};
  /// m: and whose vertices lie this close to the merged facet's plane.
  double coplanar_distance{1e-4};
};

struct StablePlacement {
  /// Outward unit normal of the contact facet, object frame. Placed, it
  /// points along the plane's -z.
  Eigen::Vector3d contact_normal{-Eigen::Vector3d::UnitZ()};
  /// The object pose in the plane frame P (z up, the plane is z = 0): the
  /// facet lies on z = 0, the object is above it (z >= 0), and the COM
  /// projects onto P's origin. Yaw: the first of the object's +x, +y, +z axes
  /// not within ~25° of the facet normal is turned onto P's +x, so by
  /// convention (+x is the object's front) the front faces +x when possible.
  twin::Pose X_plane_object{twin::Pose::Identity()};
  /// The contact facet's polygon, xy in P (m), counter-clockwise seen from
  /// above (+z).
  std::vector<Eigen::Vector2d> footprint;
  /// rad: the tipping angle atan(d / h), d the least distance (m) from the
  /// COM's projection to a facet edge, h the COM's height (m) above the plane.
  double stability{0.0};
  /// Index of the contact facet in the convex hull's faces
  /// (twin::computeConvexHull(mesh, coplanar_tolerance, coplanar_distance)).
  int facet{-1};
  /// m: the COM's height above the plane.
  double com_height{0.0};
};

/// The stable placements of `mesh` (object frame, m) with centre of mass
/// `com` (object frame, m), sorted by stability descending (ties: facet
/// index ascending). Only facets whose COM projection lies inside with
/// `com_margin` to spare are kept.
/// The support geometry is the convex hull of the vertices (the triangles
/// only speed it up when the mesh is convex), so an open mesh, a point cloud (no triangles) or a mesh with zero-area
/// triangles gets the placements of its vertices' hull: that is the
/// fallback, by design. An empty or flat (or collinear) vertex set gives
/// none. A facet narrower than 2·com_margin (e.g. a side strip of a
/// tessellated cylinder, which would roll) is not reported; set com_margin
/// to 0 to get such "rolling" poses, ranked last by their small stability.
/// Throws std::invalid_argument if `com` is not finite or options are negative.
[[nodiscard]] std::vector<StablePlacement> computeStablePlacements(const twin::TriangleMesh& mesh,
                                                                   const Eigen::Vector3d& com,
                                                                   const StablePlacementOptions& options = {});

/// As above, reusing the hull's scratch memory from `workspace` (keep one
/// per thread when computing the placements of many meshes).
[[nodiscard]] std::vector<StablePlacement> computeStablePlacements(const twin::TriangleMesh& mesh,
                                                                   const Eigen::Vector3d& com,
                                                                   const StablePlacementOptions& options,
                                                                   twin::ConvexHullWorkspace& workspace);

/// The placement turned about the plane's vertical (through the COM's
/// projection) by `yaw` (rad, counter-clockwise seen from above): the
/// returned X_plane_object keeps the facet on z = 0.
[[nodiscard]] twin::Pose rotatedAboutVertical(const StablePlacement& p, double yaw);

/// The footprint of `p` turned by `yaw` (rad) about the vertical and then
/// moved so the COM's projection lands at `xy` (m), in the frame of `xy`.
[[nodiscard]] std::vector<Eigen::Vector2d> footprintAt(const StablePlacement& p, double yaw, const Eigen::Vector2d& xy);

/// Whether every point of a convex footprint (xy, m) lies inside the convex
/// `support_polygon` (xy, m, either winding) and at least `margin` (m) from
/// each of its edges. Because both are convex, testing the footprint's
/// vertices is exact. False for an empty footprint or a support polygon with
/// fewer than 3 vertices or no area.
[[nodiscard]] bool footprintInside(const std::vector<Eigen::Vector2d>& footprint_world_xy,
                                   const std::vector<Eigen::Vector2d>& support_polygon, double margin);

/// The angle (rad, in [0, π]) between the object's top vector `top_object`
/// (object frame, any length) and the plane's +z for this placement; it does
/// not depend on yaw. Throws std::invalid_argument for a zero vector.
[[nodiscard]] double uprightError(const StablePlacement& p, const Eigen::Vector3d& top_object);

}  // namespace tandem::planner
