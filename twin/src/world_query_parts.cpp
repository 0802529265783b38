#include "world_query_parts.hpp"

#include <tandem/twin/convex_hull.hpp>

#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tandem::twin {

namespace {

// A held object's hull can carry hundreds of vertices, and GJK's support
// query on a btConvexHullShape scans them all: the proxy keeps at most this
// many, the extremes along evenly spread directions.
constexpr int kProxyDirections = 48;

}  // namespace

void collectParts(const btCollisionShape* shape, std::vector<QueryPart>& parts) {
  if (const auto* compound = dynamic_cast<const btCompoundShape*>(shape)) {
    for (int k = 0; k < compound->getNumChildShapes(); ++k) {
      const auto* child = compound->getChildShape(k);
      const std::size_t first = parts.size();
      collectParts(child, parts);
      for (std::size_t p = first; p < parts.size(); ++p) {
        parts[p].X_body_part = compound->getChildTransform(k) * parts[p].X_body_part;
      }
    }
    return;
  }
  const auto* convex = dynamic_cast<const btConvexShape*>(shape);
  if (!convex) throw std::logic_error("RobotCollisionQuery: a collision shape is not convex");
  QueryPart p;
  p.shape = convex;
  p.X_body_part.setIdentity();
  parts.push_back(p);
}

// A conservative stand-in for a large hull: the hull of its vertices that
// are extreme along kProxyDirections Fibonacci-sphere directions, with its
// collision margin grown by the farthest any dropped vertex lies outside that
// smaller hull. So the proxy contains the original shape (margins included):
// when the proxy is clear of a body, the shape is too, and only the (rare)
// near contacts pay for the full hull. nullptr when the hull is already small.
std::unique_ptr<btConvexHullShape> conservativeProxy(const btConvexHullShape& hull) {
  const int n = hull.getNumPoints();
  if (n <= kProxyDirections) return nullptr;
  const btVector3* points = hull.getUnscaledPoints();
  std::vector<int> keep;
  for (int k = 0; k < kProxyDirections; ++k) {
    // Fibonacci sphere: z evenly spaced in (−1, 1), golden-angle turns.
    const double z = 1.0 - (2.0 * k + 1.0) / kProxyDirections;
    const double r = std::sqrt(1.0 - z * z);
    const double a = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
    const btVector3 d(r * std::cos(a), r * std::sin(a), z);
    int best = 0;
    for (int i = 1; i < n; ++i) {
      if (points[i].dot(d) > points[best].dot(d)) best = i;
    }
    keep.push_back(best);
  }
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  std::vector<Eigen::Vector3d> kept;
  for (int i : keep) kept.emplace_back(points[i].x(), points[i].y(), points[i].z());
  const ConvexHull inner = computeConvexHull(kept, 0.0, 0.0);
  if (inner.faces.empty()) return nullptr;  // flat: keep the original
  double growth = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v(points[i].x(), points[i].y(), points[i].z());
    for (const auto& f : inner.faces) growth = std::max(growth, f.normal.dot(v) - f.offset);
  }
  auto proxy = std::make_unique<btConvexHullShape>();
  for (const auto& v : kept) proxy->addPoint(btVector3(v.x(), v.y(), v.z()), false);
  proxy->recalcLocalAabb();
  proxy->setLocalScaling(hull.getLocalScaling());
  proxy->setMargin(hull.getMargin() + static_cast<btScalar>(growth));
  return proxy;
}

void placeParts(QueryBody& b, const btTransform& X_W_body, double grow) {
  const btVector3 g(grow, grow, grow);
  for (std::size_t k = 0; k < b.parts.size(); ++k) {
    QueryPart& p = b.parts[k];
    p.X_W_part = X_W_body * p.X_body_part;
    p.shape->getAabb(p.X_W_part, p.lo, p.hi);
    p.lo -= g;
    p.hi += g;
    if (k == 0) {
      b.lo = p.lo;
      b.hi = p.hi;
    } else {
      b.lo.setMin(p.lo);
      b.hi.setMax(p.hi);
    }
  }
}

}  // namespace tandem::twin
