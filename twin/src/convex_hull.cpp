// Convex hull: Bullet's btConvexHullComputer gives the hull topology; the
// planar faces are then rebuilt here so that nearly coplanar facets (the
// triangles of a tessellated flat cap, or a scanned table-top face) merge into
// one polygon. Stable placements rely on these merged faces: an unmerged cap
// would split its support polygon and make the COM test fail spuriously.
//
// Accuracy: Bullet snaps the input to an integer grid of roughly 1e-4 of the
// set's extent (observed: ~5e-5 m misses on a 0.4 m set). Points closer than
// that to the hull surface may be dropped from its topology. The face planes
// below are therefore re-fitted to support every input point exactly, so a
// face's polygon vertices lie on its plane to within max(coplanar_distance,
// that grid resolution), never outside it.
#include <tandem/twin/convex_hull.hpp>

#include "hull_geometry.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace tandem::twin {

namespace {

// A facet of Bullet's hull: its vertex loop (indices into hull vertices,
// counter-clockwise seen from outside), outward unit normal and area (m^2).
struct RawFace {
  std::vector<int> loop;
  Eigen::Vector3d normal{Eigen::Vector3d::Zero()};
  double area{0.0};
};

// Points per leaf of the support-query tree: a leaf is scanned linearly.
constexpr int kSupportLeafSize = 32;

// A bounding-box tree over a point set answering support queries
// max_i n·p_i. Built once per hull; each query descends only into boxes whose
// own support exceeds the best value found so far. Seeded with the hull
// vertices' support, almost every box prunes at the root's children, so a
// query costs O(log n) instead of the O(n) scan over all input points.
class SupportTree {
 public:
  explicit SupportTree(const std::vector<Eigen::Vector3d>& points) : points_(points), order_(points.size()) {
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
    nodes_.reserve(2 * (points.size() / kSupportLeafSize + 1));
    if (!points.empty()) build(0, static_cast<int>(points.size()));
  }

  // max(seed, max_i n·p_i): the supporting plane offset along n (m).
  [[nodiscard]] double support(const Eigen::Vector3d& n, double seed) const {
    double best = seed;
    if (nodes_.empty()) return best;
    std::array<int, 64> stack{};
    int top = 0;
    stack[top++] = 0;
    const Eigen::Vector3d a = n.cwiseAbs();
    while (top > 0) {
      const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
      if (n.dot(node.centre) + a.dot(node.half) <= best) continue;
      if (node.count > 0) {
        for (int k = node.first; k < node.first + node.count; ++k) {
          best = std::max(best, n.dot(points_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])]));
        }
      } else {
        stack[top++] = node.left;
        stack[top++] = node.right;
      }
    }
    return best;
  }

 private:
  struct Node {
    Eigen::Vector3d centre;
    Eigen::Vector3d half;
    int first{0};
    int count{0};  // > 0 for a leaf
    int left{-1};
    int right{-1};
  };

  int build(int first, int last) {
    Eigen::AlignedBox3d box;
    for (int k = first; k < last; ++k)
      box.extend(points_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])]);
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back({box.center(), 0.5 * box.sizes(), first, 0, -1, -1});
    // Median split along the widest axis: depth <= log2(n / leaf) + 1, far
    // below the query stack's 64 entries for any realistic mesh.
    if (last - first <= kSupportLeafSize) {
      nodes_[static_cast<std::size_t>(index)].count = last - first;
      return index;
    }
    int axis = 0;
    box.sizes().maxCoeff(&axis);
    const int mid = first + (last - first) / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + last, [&](int l, int r) {
      const double pl = points_[static_cast<std::size_t>(l)][axis];
      const double pr = points_[static_cast<std::size_t>(r)][axis];
      return pl < pr || (pl == pr && l < r);
    });
    const int left = build(first, mid);
    const int right = build(mid, last);
    nodes_[static_cast<std::size_t>(index)].left = left;
    nodes_[static_cast<std::size_t>(index)].right = right;
    return index;
  }

  const std::vector<Eigen::Vector3d>& points_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// The cell of a unit normal on a cubic grid of cell size `cell` over
// [-1, 1]^3, and the hash key of a cell; neighbouring cells differ by ±1 per
// axis.
Eigen::Vector3i normalCell(const Eigen::Vector3d& n, double cell) {
  return ((n.array() + 1.0) / cell).floor().cast<int>().matrix();
}
std::int64_t cellKey(const Eigen::Vector3i& c) {
  constexpr std::int64_t kStride = 1 << 20;
  return (static_cast<std::int64_t>(c.x()) * kStride + c.y()) * kStride + c.z();
}

}  // namespace

std::vector<Eigen::Vector3d> ConvexHull::facePolygon(const HullFace& f) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(f.vertices.size());
  for (int i : f.vertices) out.push_back(vertices.at(static_cast<std::size_t>(i)));
  return out;
}

namespace {

// A group of Bullet's facets sharing one plane within the tolerances.
struct Group {
  Eigen::Vector3d area_normal{Eigen::Vector3d::Zero()};  // Σ area·normal
  double area_offset{0.0};                               // Σ area·offset
  double area{0.0};
  std::vector<std::size_t> members;  // indices into ClusteredHull::raw
  // The plane, cached: refreshed whenever a member is added.
  Eigen::Vector3d n{Eigen::Vector3d::UnitZ()};
  double off{0.0};
};

// Bullet's hull with its facets grouped by plane, groups in creation order.
struct ClusteredHull {
  std::vector<Eigen::Vector3d> verts;  // hull vertices, input coordinates (m)
  std::vector<RawFace> raw;
  std::vector<Group> groups;
  double volume{0.0};     // m^3
  double extent{0.0};     // m: the largest side of the input's bounding box
  double magnitude{0.0};  // m: the largest |coordinate| of an input point
};

// Collinearity threshold on the 2D cross product (m^2), scaled to the set.
double collinearEps(double extent) { return 1e-12 * extent * extent; }

// Bullet's hull of `points` with its facets clustered into planar groups;
// false when the set is degenerate (fewer than 4 points, flat, or too few
// hull facets), leaving the hull without faces.
bool clusteredHull(const std::vector<Eigen::Vector3d>& points, double coplanar_tolerance_rad, double coplanar_distance,
                   ClusteredHull& out) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("computeConvexHull: point " + std::to_string(i) + " is not finite (NaN or infinity)");
    }
  }
  if (points.size() < 4) return false;

  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  const double extent = box.diagonal().maxCoeff();
  if (!(extent > 0.0)) return false;

  // Bullet reads a packed xyz array; Eigen::Vector3d is three contiguous
  // doubles but copy anyway so the layout assumption is explicit.
  std::vector<double> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer computer;
  computer.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(points.size()), 0.0, 0.0);
  if (computer.vertices.size() < 4 || computer.faces.size() < 4) return false;

  // Use the input coordinates of the hull vertices (Bullet's own copies went
  // through its integer-grid scaling and may differ in the last bits).
  std::vector<Eigen::Vector3d>& verts = out.verts;
  verts.resize(static_cast<std::size_t>(computer.vertices.size()));
  for (int i = 0; i < computer.vertices.size(); ++i) {
    const int original = computer.original_vertex_index[i];
    verts[static_cast<std::size_t>(i)] = points[static_cast<std::size_t>(original)];
  }

  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : verts) centroid += v;
  centroid /= static_cast<double>(verts.size());

  // Bullet's facets, and the volume from their fan triangles (signed
  // tetrahedra against the vertex centroid: the divergence theorem).
  std::vector<RawFace>& raw = out.raw;
  raw.reserve(static_cast<std::size_t>(computer.faces.size()));
  double volume = 0.0;
  for (int f = 0; f < computer.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    RawFace face;
    do {
      face.loop.push_back(e->getSourceVertex());
      e = e->getNextEdgeOfFace();
    } while (e != first && face.loop.size() <= verts.size());
    if (face.loop.size() < 3) continue;
    Eigen::Vector3d a = detail::areaVector(verts, face.loop);
    const Eigen::Vector3d& o = verts[face.loop.front()];
    for (std::size_t i = 1; i + 1 < face.loop.size(); ++i) {
      volume += (o - centroid).dot((verts[face.loop[i]] - centroid).cross(verts[face.loop[i + 1]] - centroid)) / 6.0;
    }
    face.area = a.norm();
    if (face.area <= 0.0) continue;
    face.normal = a / face.area;
    // Bullet lists face edges counter-clockwise from outside; guard anyway,
    // since everything downstream trusts the outward normal.
    if (face.normal.dot(o - centroid) < 0.0) {
      face.normal = -face.normal;
      std::reverse(face.loop.begin(), face.loop.end());
    }
    raw.push_back(std::move(face));
  }
  volume = std::abs(volume);
  if (volume <= detail::kFlatVolumeRatio * extent * extent * extent) return false;

  // Greedy plane clustering, largest facets first so each group's plane is
  // anchored by its dominant facet. Deterministic: ties keep Bullet's order.
  std::vector<std::size_t> order(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return raw[a].area > raw[b].area; });
  std::vector<Group>& groups = out.groups;
  const double cos_tol = std::cos(coplanar_tolerance_rad);
  // Candidate groups come from a hash of their founding facet's normal on a
  // grid of cells no smaller than the angle tolerance, so a facet is compared
  // with the groups in its own and the neighbouring cells only, not with all
  // of them (quadratic on a finely tessellated hull). A group's normal can
  // drift from its founder's by at most the tolerance (every member lies
  // within it), which the 3x3x3 neighbourhood at cell >= 2 x tolerance
  // covers.
  const double cell = std::max(2.0 * coplanar_tolerance_rad, 1e-3);
  std::unordered_map<std::int64_t, std::vector<std::size_t>> groups_by_cell;
  std::vector<std::size_t> candidates;
  for (std::size_t idx : order) {
    const RawFace& face = raw[idx];
    double offset = 0.0;
    for (int v : face.loop) offset += face.normal.dot(verts[v]);
    offset /= static_cast<double>(face.loop.size());
    candidates.clear();
    const Eigen::Vector3i home = normalCell(face.normal, cell);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = groups_by_cell.find(cellKey(home + Eigen::Vector3i(dx, dy, dz)));
          if (it != groups_by_cell.end()) candidates.insert(candidates.end(), it->second.begin(), it->second.end());
        }
      }
    }
    // The first matching group in creation order, as a scan over all groups
    // would find.
    std::sort(candidates.begin(), candidates.end());
    Group* target = nullptr;
    for (std::size_t gi : candidates) {
      Group& g = groups[gi];
      const Eigen::Vector3d& n = g.n;
      if (n.dot(face.normal) < cos_tol) continue;
      // Distance of this facet's vertices from the group's plane.
      bool close = true;
      for (int v : face.loop) {
        if (std::abs(n.dot(verts[v]) - g.off) > coplanar_distance) {
          close = false;
          break;
        }
      }
      if (close) {
        target = &g;
        break;
      }
    }
    if (target == nullptr) {
      groups_by_cell[cellKey(home)].push_back(groups.size());
      target = &groups.emplace_back();
    }
    target->area_normal += face.area * face.normal;
    target->area_offset += face.area * offset;
    target->area += face.area;
    target->members.push_back(idx);
    target->n = target->area_normal.normalized();
    target->off = target->area_offset / target->area;
  }
  out.volume = volume;
  out.extent = extent;
  out.magnitude = std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());
  return true;
}

// The polygon of group g: the 2D convex hull of its vertices in the group
// plane, counter-clockwise seen from outside, as hull vertex indices.
std::vector<int> groupPolygon(const ClusteredHull& c, const Group& g) {
  std::vector<int> ids;
  for (std::size_t m : g.members) ids.insert(ids.end(), c.raw[m].loop.begin(), c.raw[m].loop.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  // In-plane basis (u, v, n) right-handed, so CCW in (u, v) is CCW seen
  // from outside (looking along -n).
  const Eigen::Vector3d u = g.n.unitOrthogonal();
  const Eigen::Vector3d w = g.n.cross(u);
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(ids.size());
  for (int i : ids) pts.emplace_back(u.dot(c.verts[i]), w.dot(c.verts[i]));
  std::vector<int> polygon;
  for (int k : detail::convexHull2d(pts, collinearEps(c.extent))) polygon.push_back(ids[static_cast<std::size_t>(k)]);
  return polygon;
}

// The face of group g: the 2D convex hull of its vertices in the group
// plane (it may have fewer than 3 vertices, then no face). The plane is
// pushed out to the farthest INPUT point so it supports the whole set
// (every input point satisfies normal·x <= offset). Considering the input
// and not only the hull vertices matters: Bullet snaps coordinates to an
// integer grid and silently drops points within ~1e-4·extent outside its
// hull. A support tree over the input, seeded with the hull vertices'
// support, finds those few points without a faces × points scan.
HullFace groupFace(const ClusteredHull& c, const Group& g, const SupportTree& tree) {
  HullFace face;
  face.normal = g.n;
  double offset = -std::numeric_limits<double>::infinity();
  for (std::size_t m : g.members) {
    for (int v : c.raw[m].loop) offset = std::max(offset, face.normal.dot(c.verts[static_cast<std::size_t>(v)]));
  }
  face.offset = tree.support(face.normal, offset);
  face.vertices = groupPolygon(c, g);
  return face;
}

}  // namespace

ConvexHull computeConvexHull(const std::vector<Eigen::Vector3d>& points, double coplanar_tolerance_rad,
                             double coplanar_distance) {
  ConvexHull hull;
  ClusteredHull c;
  if (!clusteredHull(points, coplanar_tolerance_rad, coplanar_distance, c)) return hull;
  hull.vertices = c.verts;
  hull.volume = c.volume;
  const SupportTree tree(points);
  for (const auto& g : c.groups) {
    HullFace face = groupFace(c, g, tree);
    if (face.vertices.size() >= 3) hull.faces.push_back(std::move(face));
  }
  return hull;
}

namespace detail {

HullFaceSubset hullFacesAround(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& point, double margin,
                               double coplanar_tolerance_rad, double coplanar_distance) {
  HullFaceSubset out;
  ClusteredHull c;
  if (!clusteredHull(points, coplanar_tolerance_rad, coplanar_distance, c)) return out;
  out.hull.volume = c.volume;
  std::optional<SupportTree> tree;  // built for the first candidate only
  std::vector<int> stamp(c.verts.size(), -1);
  std::vector<Eigen::Vector2d> pts;
  std::vector<int> used;  // hull vertices of the selected faces
  std::vector<int> order, chain;
  const double eps = collinearEps(c.extent);
  // Rounding allowance of the box test (m), far above the error of the plane
  // coordinates at the scale of the set and the point.
  const double slack = 1e-9 * (c.extent + c.magnitude + point.cwiseAbs().maxCoeff());
  int faces = 0;  // faces of computeConvexHull(points, ...) so far
  for (std::size_t gi = 0; gi < c.groups.size(); ++gi) {
    const Group& g = c.groups[gi];
    // The group's distinct vertices in the plane frame groupFace uses.
    const Eigen::Vector3d u = g.n.unitOrthogonal();
    const Eigen::Vector3d w = g.n.cross(u);
    pts.clear();
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (std::size_t m : g.members) {
      for (int v : c.raw[m].loop) {
        if (stamp[static_cast<std::size_t>(v)] == static_cast<int>(gi)) continue;
        stamp[static_cast<std::size_t>(v)] = static_cast<int>(gi);
        const Eigen::Vector3d& x = c.verts[static_cast<std::size_t>(v)];
        const Eigen::Vector2d p(u.dot(x), w.dot(x));
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        pts.push_back(p);
      }
    }
    if (boxMayHold(lo, hi, Eigen::Vector2d(u.dot(point), w.dot(point)), margin, slack)) {
      if (!tree) tree.emplace(points);
      HullFace face = groupFace(c, g, *tree);
      if (face.vertices.size() < 3) continue;
      out.face_index.push_back(faces++);
      used.insert(used.end(), face.vertices.begin(), face.vertices.end());
      out.hull.faces.push_back(std::move(face));
    } else if (surelyPolygon(pts, lo, hi, eps) || hull2dSize(pts, eps, order, chain) >= 3) {
      ++faces;  // kept by computeConvexHull, not selected
    }
  }
  // Keep only the selected faces' vertices, in hull order, and renumber.
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (int v : used) out.hull.vertices.push_back(c.verts[static_cast<std::size_t>(v)]);
  for (auto& f : out.hull.faces) {
    for (int& v : f.vertices) v = static_cast<int>(std::lower_bound(used.begin(), used.end(), v) - used.begin());
  }
  return out;
}

}  // namespace detail

}  // namespace tandem::twin
