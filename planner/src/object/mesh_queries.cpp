// The planner's shared mesh queries: BVH construction, ray casts (slab test
// and Möller–Trumbore) and oriented-box overlap through the tree.
#include "mesh_queries.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace tandem::planner::detail {

namespace {
// Leaves hold at most this many triangles: small enough that box and ray
// queries test few triangles, large enough that the tree stays shallow.
constexpr int kLeafSize = 4;
// Traversal stack entries. A median split gives depth <= log2(n / leaf) + 1,
// and a depth-first walk holds at most one pending sibling per level, so 64
// is enough for any mesh that fits in memory; a fixed array keeps queries
// free of allocation.
constexpr int kStackSize = 64;

// Whether the axis-aligned box (centre c, half extents e; object frame)
// is separated from the oriented box along one of the oriented box's own
// axes. R_box_object rotates object-frame vectors into the box frame, t_box
// is the oriented box's centre (object frame), h its half extents.
bool separatedOnBoxAxes(const Eigen::Matrix3d& R_box_object, const Eigen::Matrix3d& abs_R, const Eigen::Vector3d& t_box,
                        const Eigen::Vector3d& h, const Eigen::Vector3d& c, const Eigen::Vector3d& e) {
  const Eigen::Vector3d d = R_box_object * (c - t_box);
  const Eigen::Vector3d r = abs_R * e;
  return (d.cwiseAbs() - r - h).maxCoeff() > 0.0;
}
}  // namespace

bool boxTriangleOverlapInBoxFrame(const Eigen::Vector3d& h, const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                                  const Eigen::Vector3d& v2) {
  // Separated along `axis` when the triangle's projection interval misses
  // the box's [-r, r]. A zero axis (parallel edges) separates nothing.
  auto separated = [&](const Eigen::Vector3d& axis) {
    const double p0 = axis.dot(v0);
    const double p1 = axis.dot(v1);
    const double p2 = axis.dot(v2);
    const double r = h.dot(axis.cwiseAbs());
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
  };
  // The box's face normals: the triangle's own AABB against [-h, h].
  const Eigen::Vector3d lo = v0.cwiseMin(v1).cwiseMin(v2);
  const Eigen::Vector3d hi = v0.cwiseMax(v1).cwiseMax(v2);
  if ((lo - h).maxCoeff() > 0.0 || (-h - hi).maxCoeff() > 0.0) return false;
  const std::array<Eigen::Vector3d, 3> e{v1 - v0, v2 - v1, v0 - v2};
  if (separated(e[0].cross(e[1]))) return false;  // the triangle's normal
  for (int i = 0; i < 3; ++i) {                   // box edges × triangle edges
    for (const auto& edge : e) {
      if (separated(Eigen::Vector3d::Unit(i).cross(edge))) return false;
    }
  }
  return true;
}

TriangleBvh::TriangleBvh(const twin::TriangleMesh& mesh) : mesh_(mesh) {
  const std::size_t n = mesh.triangles.size();
  order_.resize(n);
  centroids_.resize(n);
  boxes_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    order_[i] = static_cast<int>(i);
    const auto [a, b, c] = corners(static_cast<int>(i));
    centroids_[i] = (a + b + c) / 3.0;
    boxes_[i].extend(a);
    boxes_[i].extend(b);
    boxes_[i].extend(c);
  }
  if (n > 0) build(0, static_cast<int>(n));
}

std::pair<double, int> TriangleBvh::raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min,
                                            int skip) const {
  std::pair<double, int> best{std::numeric_limits<double>::infinity(), -1};
  if (nodes_.empty()) return best;
  const Eigen::Vector3d inv = dir.cwiseInverse();
  std::array<int, kStackSize> stack{};
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!slab(node.box, origin, inv, best.first)) continue;
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int t = order_[static_cast<std::size_t>(k)];
        if (t == skip) continue;
        const double hit = rayTriangle(origin, dir, t);
        if (hit > t_min && hit < best.first) best = {hit, t};
      }
    } else {
      assert(top + 2 <= kStackSize);
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return best;
}

bool TriangleBvh::overlaps(const OrientedBox& box) const {
  if (nodes_.empty()) return false;
  // Two culls per node: the oriented box's object-frame AABB (cheap, loose
  // for a rolled box), then the oriented box's own three face axes (tight).
  // Only triangles whose AABB passes both reach the full SAT, done in the box
  // frame with the box's inverse computed once per query.
  const Eigen::Matrix3d R_box_object = box.X_object_box.linear().transpose();
  const Eigen::Matrix3d abs_R = R_box_object.cwiseAbs();
  const Eigen::Vector3d& t_box = box.X_object_box.translation();
  const Eigen::Vector3d& h = box.half_size;
  const Eigen::Vector3d extent = abs_R.transpose() * h;
  const Eigen::AlignedBox3d query(t_box - extent, t_box + extent);
  std::array<int, kStackSize> stack{};
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!node.box.intersects(query)) continue;
    if (separatedOnBoxAxes(R_box_object, abs_R, t_box, h, node.box.center(), 0.5 * node.box.sizes())) continue;
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int t = order_[static_cast<std::size_t>(k)];
        if (!boxes_[static_cast<std::size_t>(t)].intersects(query)) continue;
        const auto [a, b, c] = corners(t);
        if (boxTriangleOverlapInBoxFrame(h, R_box_object * (a - t_box), R_box_object * (b - t_box),
                                         R_box_object * (c - t_box))) {
          return true;
        }
      }
    } else {
      assert(top + 2 <= kStackSize);
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return false;
}

int TriangleBvh::build(int begin, int end) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d centre_box;
  for (int k = begin; k < end; ++k) {
    const auto t = static_cast<std::size_t>(order_[static_cast<std::size_t>(k)]);
    box.extend(boxes_[t]);
    centre_box.extend(centroids_[t]);
  }
  nodes_[static_cast<std::size_t>(index)].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[static_cast<std::size_t>(index)].first = begin;
    nodes_[static_cast<std::size_t>(index)].count = end - begin;
    return index;
  }
  int axis = 0;
  centre_box.sizes().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  // Ties broken by triangle index so the tree (and so the results) is
  // deterministic whatever nth_element does with equal keys.
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
    const double ka = centroids_[static_cast<std::size_t>(a)][axis];
    const double kb = centroids_[static_cast<std::size_t>(b)][axis];
    return ka != kb ? ka < kb : a < b;
  });
  const int left = build(begin, mid);
  const int right = build(mid, end);
  Node& node = nodes_[static_cast<std::size_t>(index)];
  node.left = left;
  node.right = right;
  return index;
}

// Slab test: does the ray meet the box before t_max?
bool TriangleBvh::slab(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o, const Eigen::Vector3d& inv,
                       double t_max) {
  double t0 = 0.0;
  double t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    double a = (box.min()[i] - o[i]) * inv[i];
    double b = (box.max()[i] - o[i]) * inv[i];
    if (std::isnan(a) || std::isnan(b)) {  // dir[i] == 0 and origin on the slab boundary
      if (o[i] < box.min()[i] || o[i] > box.max()[i]) return false;
      continue;
    }
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

// Möller–Trumbore: the ray parameter of the hit, or -inf for a miss.
double TriangleBvh::rayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, int t) const {
  const auto [a, b, c] = corners(t);
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return -std::numeric_limits<double>::infinity();
  const double inv_det = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) * inv_det;
  if (u < 0.0 || u > 1.0) return -std::numeric_limits<double>::infinity();
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv_det;
  if (v < 0.0 || u + v > 1.0) return -std::numeric_limits<double>::infinity();
  return e2.dot(q) * inv_det;
}

Eigen::Vector3d triangleNormal(const TriangleBvh& bvh, int t) {
  const auto [a, b, c] = bvh.corners(t);
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

std::vector<AntipodalContact> sampleAntipodalContacts(const TriangleBvh& bvh, const twin::TriangleMesh& mesh,
                                                      int samples, double friction, std::uint64_t seed) {
  // Area-weighted triangle choice by the cumulative area.
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [a, b, c] = bvh.corners(static_cast<int>(t));
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[t] = total;
  }
  std::vector<AntipodalContact> contacts;
  if (!(total > 0.0)) return contacts;
  Eigen::AlignedBox3d bounds;
  for (const auto& v : mesh.vertices) bounds.extend(v);
  const double t_min = 1e-9 * bounds.diagonal().norm();  // m: ignores the ray's own start surface
  const double cos_cone = std::cos(std::atan(friction));

  std::mt19937_64 rng(seed);
  contacts.reserve(static_cast<std::size_t>(samples) / 2);
  for (int s = 0; s < samples; ++s) {
    // Draw all three numbers first so the stream does not depend on which
    // samples get rejected.
    const double u_tri = uniform01(rng) * total;
    const double r1 = std::sqrt(uniform01(rng));
    const double r2 = uniform01(rng);
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u_tri);
    const int t = static_cast<int>(
        std::min<std::ptrdiff_t>(it - cumulative.begin(), static_cast<std::ptrdiff_t>(cumulative.size()) - 1));
    const Eigen::Vector3d n1 = triangleNormal(bvh, t);
    if (n1.isZero()) continue;
    const auto [a, b, c] = bvh.corners(t);
    const Eigen::Vector3d p1 = (1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c;  // uniform on the triangle

    // The opposite contact: straight through the object along -n1, so the
    // first contact's force is exactly on its normal.
    const Eigen::Vector3d axis = -n1;
    const auto [width, t2] = bvh.raycast(p1, axis, t_min, t);
    if (t2 < 0) continue;
    const double cos_dev = axis.dot(triangleNormal(bvh, t2));  // the far contact pushes along -axis into -n2
    if (cos_dev < cos_cone) continue;                          // outside the friction cone (or an entering hit)
    const double quality = cos_cone < 1.0 ? (cos_dev - cos_cone) / (1.0 - cos_cone) : 1.0;
    contacts.push_back({p1 + 0.5 * width * axis, axis, width, quality});
  }
  return contacts;
}

PadContact padContact(const TriangleBvh& bvh, const GripperGeometry& gripper, const twin::Pose& X_object_tool,
                      double opening, double friction, double depth_step) {
  const Eigen::Vector3d o = X_object_tool.translation();
  const Eigen::Vector3d y = X_object_tool.linear().col(1);
  const Eigen::Vector3d z = X_object_tool.linear().col(2);
  const double half = 0.5 * opening;
  const double pad = std::min(gripper.pad_length, gripper.finger_length);
  // (1e-9: a pad an exact multiple of depth_step long gets no extra row.)
  const int rows = std::max(1, static_cast<int>(std::ceil(pad / depth_step - 1e-9)));
  const double spacing = pad / rows;
  const double cos_cone = std::cos(std::atan(friction));
  PadContact c;
  // Per pad (0: at +y_T moving −y_T, 1: at −y_T moving +y_T): the nearest
  // touch over the rows and the surface normal there.
  std::array<double, 2> first{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::array<Eigen::Vector3d, 2> normal;
  int met = 0;
  for (int r = 0; r < rows; ++r) {
    const Eigen::Vector3d p = o + (gripper.tcp_to_tip - (r + 0.5) * spacing) * z;
    int sides = 0;
    for (int s = 0; s < 2; ++s) {
      const Eigen::Vector3d dir = s == 0 ? Eigen::Vector3d(-y) : Eigen::Vector3d(y);
      const Eigen::Vector3d from = p - half * dir;
      const auto [t, tri] = bvh.raycast(from, dir, 0.0, -1);
      if (tri < 0 || t > 2.0 * half) continue;
      const Eigen::Vector3d n = triangleNormal(bvh, tri);
      if (n.dot(dir) >= 0.0) return c;  // an exit: the open pad starts inside the object
      ++sides;
      if (t < first[s]) {
        first[s] = t;
        normal[s] = n;
      }
    }
    if (sides == 2) ++met;
  }
  if (met == 0) return c;
  c.on_object = true;
  c.depth = met * spacing;
  c.width = std::max(0.0, 2.0 * half - first[0] - first[1]);
  // Pad 0 pushes along −y_T, so its touch's outward normal should be +y_T.
  const double worse = std::min(normal[0].dot(y), -normal[1].dot(y));
  c.antipodal = worse >= cos_cone;
  c.quality = c.antipodal ? (cos_cone < 1.0 ? (worse - cos_cone) / (1.0 - cos_cone) : 1.0) : 0.0;
  return c;
}

twin::Pose rolledFrame(const AntipodalContact& contact, int k, int count) {
  constexpr double kParallelCos = 0.99;  // the axis counts as vertical beyond this
  const Eigen::Vector3d& axis = contact.axis;
  Eigen::Vector3d base = -Eigen::Vector3d::UnitZ();
  if (std::abs(base.dot(axis)) > kParallelCos) base = -Eigen::Vector3d::UnitX();
  base = (base - base.dot(axis) * axis).normalized();
  const Eigen::Vector3d side = axis.cross(base);
  const double roll = 2.0 * std::numbers::pi / count * k;
  const Eigen::Vector3d z = std::cos(roll) * base + std::sin(roll) * side;
  twin::Pose X = twin::Pose::Identity();
  X.linear().col(0) = axis.cross(z);
  X.linear().col(1) = axis;
  X.linear().col(2) = z;
  X.translation() = contact.centre;
  return X;
}

}  // namespace tandem::planner::detail
