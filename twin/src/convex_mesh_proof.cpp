// The proof that a mesh is convex (see convex_mesh_hull.hpp): orientation
// and validity, the vertex stars, and one pass over them that pairs every
// edge, tests it for convexity and tests each vertex's ring.
#include "convex_mesh_hull.hpp"

#include "hull_geometry.hpp"

#include <cmath>

namespace tandem::twin::detail {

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

}  // namespace

// Finite vertices, valid indices, positive volume (flipping an
// inward-wound mesh), and a usable normal on every triangle.
bool ConvexMeshHull::orient() {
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
bool ConvexMeshHull::buildStars() {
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
bool ConvexMeshHull::starsConvexAndLinked() {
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
bool ConvexMeshHull::isGenusZero() const {
  const long nv = static_cast<long>(mesh_.vertices.size());
  const long nf = static_cast<long>(triangleCount());
  return 2 * nv - nf == 4;
}

}  // namespace tandem::twin::detail
