// The faces of a proven-convex mesh (see convex_mesh_hull.hpp): coplanar
// neighbours merged into groups, each group's polygon and plane, and the
// vertex list the faces keep.
#include "convex_mesh_hull.hpp"

#include "hull_geometry.hpp"

#include <limits>

namespace tandem::twin::detail {

// Adjacent triangles merged while their normals stay within the angle
// tolerance of the group's area-weighted plane and the vertex each joining
// triangle adds (the one off the edge it joins across) lies within the
// distance tolerance of it; calls on_group(seed, normal, members, box)
// for each group, seeds in triangle order, normal the group's unit normal,
// box the bounding box of its members' vertices (object frame, m).
template <class OnGroup>
void ConvexMeshHull::forEachGroup(OnGroup&& on_group) const {
  std::vector<int>& group_of = ws_.group_of;
  std::vector<int>& members = ws_.members;
  std::vector<int>& queue = ws_.queue;
  group_of.assign(triangleCount(), -1);
  const int* neighbour = neighbour_.data();
  const Eigen::Vector3d* normal = normals_.data();
  const double* area_of = areas_.data();
  int g = 0;
  for (std::size_t seed = 0; seed < triangleCount(); ++seed) {
    if (group_of[seed] >= 0) continue;
    Eigen::Vector3d area_normal = area_of[seed] * normal[seed];
    double area_offset = area_of[seed] * normal[seed].dot(at(corner(static_cast<int>(seed), 0)));
    double area = area_of[seed];
    // The plane n·x = offset, n = area_normal / length, offset =
    // area_offset / area, is tested without normalizing: the angle test
    // squared, the distance test scaled by length·area > 0.
    double length = area_normal.norm();
    const double cos2 = cos_tolerance_ * cos_tolerance_;
    Eigen::AlignedBox3d box;  // of the members' vertices
    for (int j = 0; j < 3; ++j) box.extend(at(corner(static_cast<int>(seed), j)));
    members.assign(1, static_cast<int>(seed));
    queue.assign(1, static_cast<int>(seed));
    group_of[seed] = g;
    while (!queue.empty()) {
      const int s = queue.back();
      queue.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int t = neighbour[3 * s + k];
        const auto ti = static_cast<std::size_t>(t);
        if (group_of[ti] >= 0) continue;
        const double along = area_normal.dot(normal[ti]);  // = length · cos(angle)
        if (along < 0.0 || along * along < cos2 * area_normal.squaredNorm()) continue;
        const double scaled_offset = length * area_offset;
        const double scaled_distance = coplanar_distance_ * length * area;
        // t shares the edge k of s, whose two vertices are in the group
        // already: only its third vertex is new (the XOR of t's three
        // vertices and the edge's two leaves it).
        const int far = corner(t, 0) ^ corner(t, 1) ^ corner(t, 2) ^ corner(s, k) ^
                        corner(s, static_cast<int>(kNext[static_cast<std::size_t>(k)]));
        const Eigen::Vector3d& x = at(far);
        if (!(std::abs(area * area_normal.dot(x) - scaled_offset) <= scaled_distance)) continue;
        group_of[ti] = g;
        box.extend(x);
        members.push_back(t);
        queue.push_back(t);
        area_normal += area_of[ti] * normal[ti];
        area_offset += area_of[ti] * normal[ti].dot(at(corner(t, 0)));
        area += area_of[ti];
        length = area_normal.norm();
      }
    }
    on_group(static_cast<int>(seed), members.size() == 1 ? normal[seed] : Eigen::Vector3d(area_normal / length),
             members, box);
    ++g;
  }
}

// The hull, or nullopt when the mesh is not provably convex.
std::optional<ConvexHull> ConvexMeshHull::build() {
  if (!convex()) return std::nullopt;
  ConvexHull hull;
  hull.volume = volume_;
  ws_.stamp.assign(mesh_.vertices.size(), -1);
  int groups = 0;
  forEachGroup([&](int seed, const Eigen::Vector3d& n, const std::vector<int>& members, const Eigen::AlignedBox3d&) {
    const int group = groups++;
    if (members.size() > 1) collectVertices(n, members, group);  // a single triangle is its own polygon
    hull.faces.push_back(faceOf(seed, n, members));
  });
  keepFaceVertices(hull);
  return hull;
}

// The faces of build() that may hold `point`'s projection `margin` inside
// (see hullFacesAround), or nullopt when the mesh is not provably convex.
std::optional<HullFaceSubset> ConvexMeshHull::facesAround(const Eigen::Vector3d& point, double margin) {
  if (!convex()) return std::nullopt;
  HullFaceSubset out;
  out.hull.volume = volume_;
  ws_.stamp.assign(mesh_.vertices.size(), -1);
  // Rounding allowance of the box test (m), far above the error of the
  // plane coordinates at the scale of the mesh and the point.
  const double slack = 1e-9 * (extent_ + magnitude_ + point.cwiseAbs().maxCoeff());
  int faces = 0;  // faces of build() so far: one per group
  forEachGroup(
      [&](int seed, const Eigen::Vector3d& n, const std::vector<int>& members, const Eigen::AlignedBox3d& box) {
        const int index = faces++;
        // First the plane-frame box of the members' bounding box, which holds
        // their vertices' plane coordinates: most groups end here, without
        // touching their vertices again.
        const Eigen::Vector3d u = n.unitOrthogonal();
        const Eigen::Vector3d w = n.cross(u);
        const Eigen::Vector3d centre = box.center();
        const Eigen::Vector3d half = 0.5 * box.sizes();
        const Eigen::Vector2d c(u.dot(centre), w.dot(centre));
        const Eigen::Vector2d r(u.cwiseAbs().dot(half), w.cwiseAbs().dot(half));
        const Eigen::Vector2d q(u.dot(point), w.dot(point));
        if (!detail::boxMayHold(c - r, c + r, q, margin, slack)) return;
        collectVertices(n, members, index);
        if (!detail::boxMayHold(ws_.lo, ws_.hi, q, margin, slack)) return;
        out.face_index.push_back(index);
        out.hull.faces.push_back(faceOf(seed, n, members));
      });
  keepFaceVertices(out.hull);
  return out;
}

// A group's face, after collectVertices(n, members, ...) for a group of
// more than one triangle (a single triangle is its own polygon). A group whose
// vertices lie on one line within the collinearity tolerance (a sliver
// strip) keeps its seed triangle as its polygon, so that every group is a
// face and a face's index is its group's: facesAround can then skip the
// groups far from its point without building their polygons.
HullFace ConvexMeshHull::faceOf(int seed, const Eigen::Vector3d& n, const std::vector<int>& members) const {
  HullFace face;
  const int* tri = tri_data_ + 3 * static_cast<std::size_t>(seed);
  face.normal = n;
  if (members.size() == 1) {
    face.offset = n.dot(at(tri[0]));
    face.vertices.assign(tri, tri + 3);
  } else {
    face.offset = supportAlong(n, members);
    face.vertices = polygonOfCollected();
    if (face.vertices.size() < 3) face.vertices.assign(tri, tri + 3);
  }
  return face;
}

// max over all vertices of n·v (m): the largest over the members' vertices,
// then climbing the vertex graph, which on a convex surface ends at the
// global maximum.
double ConvexMeshHull::supportAlong(const Eigen::Vector3d& n, const std::vector<int>& members) const {
  int best = corner(members.front(), 0);
  for (int t : members) {
    for (int k = 0; k < 3; ++k) {
      if (n.dot(at(corner(t, k))) > n.dot(at(best))) best = corner(t, k);
    }
  }
  for (bool climbed = true; climbed;) {
    climbed = false;
    for (int e = out_begin_[static_cast<std::size_t>(best)]; e < out_begin_[static_cast<std::size_t>(best) + 1]; ++e) {
      const int next = out_head_[static_cast<std::size_t>(e)];
      if (n.dot(at(next)) > n.dot(at(best))) {
        best = next;
        climbed = true;
        break;
      }
    }
  }
  return n.dot(at(best));
}

// The distinct vertices of a group (first seen first, walking the members
// in order) into ws_.ids, their coordinates in the plane frame (u, w) =
// (n.unitOrthogonal(), n × u) into ws_.points2d, and those coordinates'
// bounding box into ws_.lo and ws_.hi. `group` must differ from every
// earlier call's since ws_.stamp was reset.
void ConvexMeshHull::collectVertices(const Eigen::Vector3d& n, const std::vector<int>& members, int group) const {
  std::vector<int>& stamp = ws_.stamp;
  std::vector<int>& ids = ws_.ids;
  std::vector<Eigen::Vector2d>& pts = ws_.points2d;
  const Eigen::Vector3d u = n.unitOrthogonal();
  const Eigen::Vector3d w = n.cross(u);
  ids.clear();
  pts.clear();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (int t : members) {
    for (int k = 0; k < 3; ++k) {
      const int v = corner(t, k);
      if (stamp[static_cast<std::size_t>(v)] == group) continue;
      stamp[static_cast<std::size_t>(v)] = group;
      const Eigen::Vector2d p(u.dot(at(v)), w.dot(at(v)));
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      ids.push_back(v);
      pts.push_back(p);
    }
  }
  ws_.lo = lo;
  ws_.hi = hi;
}

// The 2D convex hull of the vertices collectVertices gathered last,
// counter-clockwise seen from outside, as mesh vertex indices.
std::vector<int> ConvexMeshHull::polygonOfCollected() const {
  std::vector<int> polygon;
  for (int k : detail::convexHull2d(ws_.points2d, collinearEps())) {
    polygon.push_back(ws_.ids[static_cast<std::size_t>(k)]);
  }
  return polygon;
}

// Faces index mesh vertices so far; keep only the vertices some face
// polygon uses (a flat cap's centre is on the hull but no corner of it),
// in mesh order, and renumber the faces.
void ConvexMeshHull::keepFaceVertices(ConvexHull& hull) const {
  std::vector<int>& index = ws_.index;
  index.assign(mesh_.vertices.size(), 0);
  for (const auto& f : hull.faces) {
    for (int v : f.vertices) index[static_cast<std::size_t>(v)] = 1;
  }
  int next = 0;
  for (std::size_t v = 0; v < index.size(); ++v) {
    if (index[v] == 0) continue;
    index[v] = next++;
    hull.vertices.push_back(mesh_.vertices[v]);
  }
  for (auto& f : hull.faces) {
    for (int& v : f.vertices) v = index[static_cast<std::size_t>(v)];
  }
}

}  // namespace tandem::twin::detail
