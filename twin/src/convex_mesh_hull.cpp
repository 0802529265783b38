// The public entry points of the convex-mesh fast path (see
// convex_mesh_hull.hpp), each falling back to the general path when the mesh
// is not provably convex.
#include <tandem/twin/convex_hull.hpp>

#include "convex_mesh_hull.hpp"
#include "hull_geometry.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace tandem::twin {

ConvexHullWorkspace::ConvexHullWorkspace() : buffers_(std::make_unique<Buffers>()) {}
ConvexHullWorkspace::~ConvexHullWorkspace() = default;
ConvexHullWorkspace::ConvexHullWorkspace(ConvexHullWorkspace&&) noexcept = default;
ConvexHullWorkspace& ConvexHullWorkspace::operator=(ConvexHullWorkspace&&) noexcept = default;

namespace {

void requireFinite(const TriangleMesh& mesh) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      throw std::invalid_argument("computeConvexHull: vertex " + std::to_string(i) +
                                  " is not finite (NaN or infinity)");
    }
  }
}

}  // namespace

bool isConvexSurface(const TriangleMesh& mesh) {
  ConvexHullWorkspace workspace;
  return detail::ConvexMeshHull(mesh, 0.0, 0.0, *workspace.buffers_).convex();
}

ConvexHull computeConvexHull(const TriangleMesh& mesh, double coplanar_tolerance_rad, double coplanar_distance,
                             ConvexHullWorkspace& workspace) {
  // The fast path takes only finite meshes, so the check is needed on the
  // general path alone.
  if (auto hull =
          detail::ConvexMeshHull(mesh, coplanar_tolerance_rad, coplanar_distance, *workspace.buffers_).build()) {
    return *std::move(hull);
  }
  requireFinite(mesh);
  return computeConvexHull(mesh.vertices, coplanar_tolerance_rad, coplanar_distance);
}

HullFaceSubset hullFacesAround(const TriangleMesh& mesh, const Eigen::Vector3d& point, double margin,
                               double coplanar_tolerance_rad, double coplanar_distance,
                               ConvexHullWorkspace& workspace) {
  if (auto subset = detail::ConvexMeshHull(mesh, coplanar_tolerance_rad, coplanar_distance, *workspace.buffers_)
                        .facesAround(point, margin)) {
    return *std::move(subset);
  }
  requireFinite(mesh);
  return detail::hullFacesAround(mesh.vertices, point, margin, coplanar_tolerance_rad, coplanar_distance);
}

ConvexHull computeConvexHull(const TriangleMesh& mesh, double coplanar_tolerance_rad, double coplanar_distance) {
  ConvexHullWorkspace workspace;
  return computeConvexHull(mesh, coplanar_tolerance_rad, coplanar_distance, workspace);
}

}  // namespace tandem::twin
