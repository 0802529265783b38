// Stable placements from the merged convex-hull facets (Pandey 2012 §III-C).
#include <tandem/planner/object/stable_placements.hpp>

#include <tandem/twin/convex_hull.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tandem::planner {

namespace {

// An object axis with |axis·n| above this (cos 25°) is too close to the
// facet normal for its projection to define the yaw reliably.
constexpr double kYawAxisMaxCos = 0.906;

// Signed distance (m) of q from the line through a→b, positive on the left
// (inside for a counter-clockwise polygon).
double leftDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
  const Eigen::Vector2d e = b - a;
  const double len = e.norm();
  if (len <= 0.0) return std::numeric_limits<double>::infinity();  // repeated vertex: no constraint
  return (e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x())) / len;
}

// The least distance (m) from q, a point on the face's plane, to the face's
// edges, positive inside; it stops at the first edge closer than `stop`
// (returning that edge's distance). Face vertices wind counter-clockwise
// seen from outside, so the inside of edge a→b is along n × (b − a).
double insideDistance(const twin::ConvexHull& hull, const twin::HullFace& face, const Eigen::Vector3d& q, double stop) {
  double d_min = std::numeric_limits<double>::infinity();
  const std::size_t m = face.vertices.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(face.vertices[i])];
    const Eigen::Vector3d& b = hull.vertices[static_cast<std::size_t>(face.vertices[(i + 1) % m])];
    const Eigen::Vector3d e = b - a;
    const double inward = face.normal.cross(e).dot(q - a);  // = distance · |e|
    if (inward <= 0.0) return inward;                       // outside (or on) this edge: no sqrt needed
    const double len = e.norm();
    if (len <= 0.0) continue;  // repeated vertex: no constraint
    d_min = std::min(d_min, inward / len);
    if (d_min <= stop) return d_min;
  }
  return d_min;
}

double signedArea(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

}  // namespace

std::vector<StablePlacement> computeStablePlacements(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                                                     const StablePlacementOptions& options) {
  twin::ConvexHullWorkspace workspace;
  return computeStablePlacements(mesh, com, options, workspace);
}

std::vector<StablePlacement> computeStablePlacements(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                                                     const StablePlacementOptions& options,
                                                     twin::ConvexHullWorkspace& workspace) {
  if (!com.allFinite()) throw std::invalid_argument("computeStablePlacements: the centre of mass is not finite");
  if (options.com_margin < 0.0 || options.coplanar_tolerance < 0.0 || options.coplanar_distance < 0.0) {
    throw std::invalid_argument(
        "computeStablePlacements: com_margin, coplanar_tolerance and coplanar_distance must be >= 0");
  }
  // Only the hull faces the COM may stand over: the others' polygons are
  // never built. Each keeps its index in the full hull's face list.
  const twin::HullFaceSubset subset = twin::hullFacesAround(mesh, com, options.com_margin, options.coplanar_tolerance,
                                                            options.coplanar_distance, workspace);
  const twin::ConvexHull& hull = subset.hull;

  std::vector<StablePlacement> out;
  for (std::size_t f = 0; f < hull.faces.size(); ++f) {
    const twin::HullFace& face = hull.faces[f];
    const Eigen::Vector3d& n = face.normal;
    const double h = face.offset - n.dot(com);   // COM height above the facet plane (m)
    if (!(h > 0.0)) continue;                    // COM on or outside this facet's plane: not a support
    const Eigen::Vector3d c_proj = com + h * n;  // COM projected onto the facet plane, object frame
    // "Strictly inside": the margin must be exceeded, so margin 0 still
    // rejects a COM exactly over an edge. Tested in 3D before any frame is
    // built, since on a finely tessellated hull nearly every facet fails at
    // its first edges.
    const double d_min = insideDistance(hull, face, c_proj, options.com_margin);
    if (!(d_min > options.com_margin)) continue;

    // Plane frame axes in the object frame: z_P = -n (the object sits above
    // the plane), x_P = the chosen object axis projected onto the facet.
    Eigen::Vector3d x_axis = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = Eigen::Vector3d::Unit(k);
      if (std::abs(a.dot(n)) < kYawAxisMaxCos) {
        x_axis = (a - a.dot(n) * n).normalized();
        break;
      }
    }
    Eigen::Matrix3d R_object_plane;
    R_object_plane.col(2) = -n;
    R_object_plane.col(0) = x_axis;
    R_object_plane.col(1) = R_object_plane.col(2).cross(x_axis);

    StablePlacement p;
    p.contact_normal = n;
    p.facet = subset.face_index[f];
    p.com_height = h;
    p.X_plane_object.linear() = R_object_plane.transpose();
    p.X_plane_object.translation() = -(R_object_plane.transpose() * c_proj);

    // Face vertices wind counter-clockwise seen from outside, i.e. from
    // below once placed; reversed they are counter-clockwise from above.
    for (auto it = face.vertices.rbegin(); it != face.vertices.rend(); ++it) {
      const Eigen::Vector3d q = p.X_plane_object * hull.vertices[static_cast<std::size_t>(*it)];
      p.footprint.emplace_back(q.x(), q.y());
    }
    p.stability = std::atan2(d_min, h);
    out.push_back(std::move(p));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const StablePlacement& a, const StablePlacement& b) { return a.stability > b.stability; });
  return out;
}

twin::Pose rotatedAboutVertical(const StablePlacement& p, double yaw) {
  return twin::Pose(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * p.X_plane_object;
}

std::vector<Eigen::Vector2d> footprintAt(const StablePlacement& p, double yaw, const Eigen::Vector2d& xy) {
  const Eigen::Rotation2Dd R(yaw);
  std::vector<Eigen::Vector2d> out;
  out.reserve(p.footprint.size());
  for (const auto& v : p.footprint) out.push_back(R * v + xy);
  return out;
}

bool footprintInside(const std::vector<Eigen::Vector2d>& footprint_world_xy,
                     const std::vector<Eigen::Vector2d>& support_polygon, double margin) {
  if (footprint_world_xy.empty() || support_polygon.size() < 3) return false;
  const double area = signedArea(support_polygon);
  if (area == 0.0) return false;
  const double sign = area > 0.0 ? 1.0 : -1.0;  // clockwise polygons: inside is on the right
  const std::size_t n = support_polygon.size();
  for (const auto& q : footprint_world_xy) {
    for (std::size_t i = 0; i < n; ++i) {
      if (sign * leftDistance(support_polygon[i], support_polygon[(i + 1) % n], q) < margin) return false;
    }
  }
  return true;
}

double uprightError(const StablePlacement& p, const Eigen::Vector3d& top_object) {
  const double len = top_object.norm();
  if (!(len > 0.0) || !std::isfinite(len)) {
    throw std::invalid_argument("uprightError: the top vector must be non-zero and finite");
  }
  const Eigen::Vector3d t = p.X_plane_object.linear() * (top_object / len);
  return std::acos(std::clamp(t.z(), -1.0, 1.0));
}

}  // namespace tandem::planner
