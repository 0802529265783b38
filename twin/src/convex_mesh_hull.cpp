// The convex hull of a mesh that is already convex: the mesh is its own
// hull, so the work is to prove it convex and to merge coplanar neighbours,
// both in one linear pass over its edges. The general path (Bullet's hull,
// then clustering) takes over for anything else.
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
#include <tandem/twin/convex_hull.hpp>

#include "hull_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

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

ConvexHullWorkspace::ConvexHullWorkspace() : buffers_(std::make_unique<Buffers>()) {}
ConvexHullWorkspace::~ConvexHullWorkspace() = default;
ConvexHullWorkspace::ConvexHullWorkspace(ConvexHullWorkspace&&) noexcept = default;
ConvexHullWorkspace& ConvexHullWorkspace::operator=(ConvexHullWorkspace&&) noexcept = default;

namespace {

// An edge counts as convex when the neighbour's far vertex lies at most this
// fraction of the mesh extent above the triangle's plane: float-precision
// files put coplanar triangles this far off their common plane. A dent this
// shallow is kept as if it were on the hull, an error far below the
// coplanar merge distance.
constexpr double kConcavityRatio = 1e-6;

// A triangle whose doubled area is below this fraction of extent² has no
// reliable normal.
constexpr double kDegenerateAreaRatio = 1e-14;

// An outward-wound mesh's triangles are read in place, as 3 ints each.
static_assert(sizeof(Eigen::Vector3i) == 3 * sizeof(int));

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
  std::optional<ConvexHull> build() {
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
  std::optional<HullFaceSubset> facesAround(const Eigen::Vector3d& point, double margin) {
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

 private:
  [[nodiscard]] const Eigen::Vector3d& at(int v) const { return mesh_.vertices[static_cast<std::size_t>(v)]; }
  // Vertex k of triangle t, outward wound.
  [[nodiscard]] int corner(int t, int k) const { return tri_data_[3 * static_cast<std::size_t>(t) + k]; }
  [[nodiscard]] std::size_t triangleCount() const { return mesh_.triangles.size(); }
  // Collinearity threshold of the face polygons' 2D hulls (m²).
  [[nodiscard]] double collinearEps() const { return 1e-12 * extent_ * extent_; }

  // Finite vertices, valid indices, positive volume (flipping an
  // inward-wound mesh), and a usable normal on every triangle.
  bool orient() {
    const int nv = static_cast<int>(mesh_.vertices.size());
    if (nv < 4 || mesh_.triangles.size() < 4) return false;
    Eigen::AlignedBox3d box;
    // The coordinates' sum is finite only if every coordinate is (a NaN or
    // an infinity never cancels), so one pass gives the box and the check.
    double sum = 0.0;
    for (const auto& p : mesh_.vertices) {
      box.extend(p);
      sum += p.sum();
    }
    if (!std::isfinite(sum)) return false;
    extent_ = box.diagonal().maxCoeff();
    if (!(extent_ > 0.0)) return false;
    magnitude_ = std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());

    // One pass: indices, doubled-area normals N = (b − a) × (c − a), and six
    // times the signed volume, Σ (a − o)·N (the divergence theorem).
    const std::size_t nt = mesh_.triangles.size();
    normals_.resize(nt);
    areas_.resize(nt);
    out_begin_.assign(static_cast<std::size_t>(nv) + 1, 0);
    int* count = out_begin_.data() + 1;  // corners per vertex, shifted by one for buildStars
    const Eigen::Vector3d* vertex = mesh_.vertices.data();
    const Eigen::Vector3d& o = vertex[0];
    const double min_doubled_area = kDegenerateAreaRatio * extent_ * extent_;
    const auto unsigned_nv = static_cast<unsigned>(nv);
    double six_volume = 0.0;
    for (std::size_t t = 0; t < nt; ++t) {
      const Eigen::Vector3i& tri = mesh_.triangles[t];
      // One unsigned compare per index rejects both negative and too large.
      if (static_cast<unsigned>(tri[0]) >= unsigned_nv || static_cast<unsigned>(tri[1]) >= unsigned_nv ||
          static_cast<unsigned>(tri[2]) >= unsigned_nv) {
        return false;
      }
      ++count[tri[0]];
      ++count[tri[1]];
      ++count[tri[2]];
      const Eigen::Vector3d& a = vertex[tri[0]];
      const Eigen::Vector3d N = (vertex[tri[1]] - a).cross(vertex[tri[2]] - a);
      const double doubled = N.norm();
      if (!(doubled > min_doubled_area)) return false;
      six_volume += (a - o).dot(N);
      normals_[t] = N / doubled;
      areas_[t] = 0.5 * doubled;
    }
    volume_ = std::abs(six_volume) / 6.0;
    if (volume_ <= detail::kFlatVolumeRatio * extent_ * extent_ * extent_) return false;
    if (six_volume < 0.0) {  // wound inward: turn every triangle over
      tris_.resize(nt);
      for (std::size_t t = 0; t < nt; ++t) {
        const Eigen::Vector3i& tri = mesh_.triangles[t];
        tris_[t] = {tri[0], tri[2], tri[1]};
      }
      tri_data_ = tris_.data()->data();
      for (auto& n : normals_) n = -n;
    } else {
      tri_data_ = mesh_.triangles.data()->data();  // already outward: no copy
    }
    return true;
  }

  // Each vertex's star: its corners as a list (CSR, in triangle order) of
  // their triangle, the corner (3t + k), the next vertex (the head of the
  // corner's edge, corner k → k+1) and the previous one. Fails if a vertex
  // is unused (it may lie outside the surface).
  bool buildStars() {
    const std::size_t nv = mesh_.vertices.size();
    const std::size_t nc = 3 * triangleCount();
    int* begin = out_begin_.data();  // the corner counts, from orient()
    const int* corners = tri_data_;  // corner c's vertex: corners[c]
    for (std::size_t v = 0; v < nv; ++v) {
      if (begin[v + 1] == 0) return false;
      begin[v + 1] += begin[v];
    }
    out_corner_.resize(nc);
    out_tri_.resize(nc);
    out_head_.resize(nc);
    out_prev_.resize(nc);
    int* out_corner = out_corner_.data();
    int* out_tri = out_tri_.data();
    int* out_head = out_head_.data();
    int* out_prev = out_prev_.data();
    std::vector<int>& fill_buffer = ws_.fill;
    fill_buffer.assign(out_begin_.begin(), out_begin_.end() - 1);
    int* fill = fill_buffer.data();
    for (std::size_t t = 0; t < triangleCount(); ++t) {
      const int* tri = corners + 3 * t;
      for (int k = 0; k < 3; ++k) {
        const int slot = fill[tri[k]]++;
        out_corner[slot] = static_cast<int>(3 * t) + k;
        out_tri[slot] = static_cast<int>(t);
        out_head[slot] = tri[kNext[k]];
        out_prev[slot] = tri[kPrev[k]];
      }
    }
    return true;
  }

  // One pass over the vertex stars for two tests.
  //
  // Edges: every directed edge v→b has exactly one reverse b→v, which pairs
  // the edges one-to-one: closed, edge-manifold, consistently wound. Each
  // edge v→b with v < b takes the first b→v of v's star (the corner whose
  // previous vertex is b) as its partner; the pairing is complete only if
  // every corner gets one, and a repeated directed edge leaves one unpaired
  // (its copies all find the same first reverse, or a reverse finds only the
  // first copy). Each pair records the neighbour triangle across it, and the
  // edge must be convex: the neighbour's far vertex not above the plane of
  // the triangle of the lower corner (convexity is symmetric, so once).
  //
  // Vertices: every star faces its mean normal m (area-weighted, summed in
  // triangle order) and its ring of neighbours turns once about m. With
  // every incident triangle facing m, each step b→c of the ring, projected
  // onto the plane normal to m, turns counter-clockwise about v (its turn is
  // N·m > 0), so the ring's winding number is the count of steps that cross
  // a fixed half-plane through v upwards: those with w·(b − v) ≤ 0 < w·(c − v),
  // w any unit vector normal to m.
  bool starsConvexAndLinked() {
    const std::size_t nv = mesh_.vertices.size();
    const std::size_t nc = 3 * triangleCount();
    const int* begin = out_begin_.data();
    const int* out_corner = out_corner_.data();
    const int* out_tri = out_tri_.data();
    const int* out_head = out_head_.data();
    const int* out_prev = out_prev_.data();
    const Eigen::Vector3d* vertex = mesh_.vertices.data();
    const Eigen::Vector3d* normal = normals_.data();
    const double* area = areas_.data();
    neighbour_.assign(nc, -1);
    int* neighbour = neighbour_.data();
    const double concavity_tolerance = kConcavityRatio * extent_;
    std::size_t pairs = 0;
    for (std::size_t v = 0; v < nv; ++v) {
      const int first = begin[v];
      const int last = begin[v + 1];
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int e = first; e < last; ++e) {
        const int t = out_tri[e];
        const Eigen::Vector3d weighted = area[t] * normal[t];
        mean += weighted;
      }
      // Any non-zero vector normal to the mean serves: only the signs of w·x
      // are used, so it is not normalized (a square root and a division per
      // vertex, a tenth of the whole hull's time on a 10k-vertex mesh).
      const Eigen::Vector3d w = std::abs(mean.z()) < std::max(std::abs(mean.x()), std::abs(mean.y()))
                                    ? Eigen::Vector3d(-mean.y(), mean.x(), 0.0)
                                    : Eigen::Vector3d(0.0, -mean.z(), mean.y());
      const Eigen::Vector3d& p = vertex[v];
      const double w_offset = w.dot(p);  // w·v
      int winding = 0;
      for (int e = first; e < last; ++e) {
        const int t = out_tri[e];
        if (!(normal[t].dot(mean) > 0.0)) return false;
        const int b = out_head[e];
        const double wb = w.dot(vertex[b]) - w_offset;
        const double wc = w.dot(vertex[out_prev[e]]) - w_offset;
        winding += (wb <= 0.0 && wc > 0.0) ? 1 : 0;
        if (static_cast<int>(v) > b) continue;  // paired from b's star
        int r = first;
        while (r < last && out_prev[r] != b) ++r;
        if (r == last) return false;  // a boundary edge
        const int tr = out_tri[r];
        const int kr = out_corner[r] - 3 * tr;  // v's corner in tr; b→v leaves corner kPrev[kr]
        const int c = out_corner[e];
        const int reverse = 3 * tr + kPrev[kr];
        if (neighbour[reverse] >= 0) return false;  // a repeated edge
        neighbour[c] = tr;
        neighbour[reverse] = t;
        ++pairs;
        const bool convex = c < reverse ? !(normal[t].dot(vertex[out_head[r]] - p) > concavity_tolerance)
                                        : !(normal[tr].dot(vertex[out_prev[e]] - vertex[b]) > concavity_tolerance);
        if (!convex) return false;
      }
      if (winding != 1) return false;
    }
    return 2 * pairs == nc;
  }

  // V − E + F = 2, with E = 3F/2 on a closed mesh. No separate connectivity
  // test is needed: once every edge and vertex passes the local tests, each
  // connected component is a convex sphere (χ = 2), so χ = 2 leaves one.
  bool isGenusZero() const {
    const long nv = static_cast<long>(mesh_.vertices.size());
    const long nf = static_cast<long>(triangleCount());
    return 2 * nv - nf == 4;
  }

  // Adjacent triangles merged while their normals stay within the angle
  // tolerance of the group's area-weighted plane and the vertex each joining
  // triangle adds (the one off the edge it joins across) lies within the
  // distance tolerance of it; calls on_group(seed, normal, members, box)
  // for each group, seeds in triangle order, normal the group's unit normal,
  // box the bounding box of its members' vertices (object frame, m).
  template <class OnGroup>
  void forEachGroup(OnGroup&& on_group) const {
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

  // A group's face, after collectVertices(n, members, ...) for a group of
  // more than one triangle (a single triangle is its own polygon). A group whose
  // vertices lie on one line within the collinearity tolerance (a sliver
  // strip) keeps its seed triangle as its polygon, so that every group is a
  // face and a face's index is its group's: facesAround can then skip the
  // groups far from its point without building their polygons.
  [[nodiscard]] HullFace faceOf(int seed, const Eigen::Vector3d& n, const std::vector<int>& members) const {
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
  [[nodiscard]] double supportAlong(const Eigen::Vector3d& n, const std::vector<int>& members) const {
    int best = corner(members.front(), 0);
    for (int t : members) {
      for (int k = 0; k < 3; ++k) {
        if (n.dot(at(corner(t, k))) > n.dot(at(best))) best = corner(t, k);
      }
    }
    for (bool climbed = true; climbed;) {
      climbed = false;
      for (int e = out_begin_[static_cast<std::size_t>(best)]; e < out_begin_[static_cast<std::size_t>(best) + 1];
           ++e) {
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
  void collectVertices(const Eigen::Vector3d& n, const std::vector<int>& members, int group) const {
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
  [[nodiscard]] std::vector<int> polygonOfCollected() const {
    std::vector<int> polygon;
    for (int k : detail::convexHull2d(ws_.points2d, collinearEps())) {
      polygon.push_back(ws_.ids[static_cast<std::size_t>(k)]);
    }
    return polygon;
  }

  // Faces index mesh vertices so far; keep only the vertices some face
  // polygon uses (a flat cap's centre is on the hull but no corner of it),
  // in mesh order, and renumber the faces.
  void keepFaceVertices(ConvexHull& hull) const {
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

}  // namespace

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
  return ConvexMeshHull(mesh, 0.0, 0.0, *workspace.buffers_).convex();
}

ConvexHull computeConvexHull(const TriangleMesh& mesh, double coplanar_tolerance_rad, double coplanar_distance,
                             ConvexHullWorkspace& workspace) {
  // The fast path takes only finite meshes, so the check is needed on the
  // general path alone.
  if (auto hull = ConvexMeshHull(mesh, coplanar_tolerance_rad, coplanar_distance, *workspace.buffers_).build()) {
    return *std::move(hull);
  }
  requireFinite(mesh);
  return computeConvexHull(mesh.vertices, coplanar_tolerance_rad, coplanar_distance);
}

HullFaceSubset hullFacesAround(const TriangleMesh& mesh, const Eigen::Vector3d& point, double margin,
                               double coplanar_tolerance_rad, double coplanar_distance,
                               ConvexHullWorkspace& workspace) {
  if (auto subset = ConvexMeshHull(mesh, coplanar_tolerance_rad, coplanar_distance, *workspace.buffers_)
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
