#include "sight_lines.hpp"

#include "body_boxes.hpp"

#include <tandem/twin/convex_hull.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::planner::detail {

namespace {

using Eigen::Vector3d;

// Hull faces (n, d), n·x ≤ d, of a point set, in the points' frame.
std::vector<Eigen::Vector4d> hullFaces(const std::vector<Vector3d>& points) {
  const twin::ConvexHull hull = twin::computeConvexHull(points);
  std::vector<Eigen::Vector4d> faces;
  for (const twin::HullFace& f : hull.faces) faces.emplace_back(f.normal.x(), f.normal.y(), f.normal.z(), f.offset);
  return faces;
}

// Faces placed at X and offset outwards by `grow` (m; negative shrinks).
Polytope placed(const std::vector<Eigen::Vector4d>& faces, const twin::Pose& X, double grow) {
  Polytope p;
  for (const Eigen::Vector4d& f : faces) {
    const Vector3d n = X.linear() * f.head<3>();
    p.planes.emplace_back(n.x(), n.y(), n.z(), f.w() + n.dot(X.translation()) + grow);
  }
  return p;
}

// Entry parameter of the segment from + t·dir into the polytope, or +inf
// when it misses it or starts inside it.
double entryInto(const Polytope& p, const Vector3d& from, const Vector3d& dir) {
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector4d& pl : p.planes) {
    const double denom = pl.x() * dir.x() + pl.y() * dir.y() + pl.z() * dir.z();
    const double num = pl.w() - (pl.x() * from.x() + pl.y() * from.y() + pl.z() * from.z());
    if (std::abs(denom) < 1e-15) {
      if (num < 0) return std::numeric_limits<double>::infinity();
      continue;
    }
    const double t = num / denom;
    if (denom < 0)
      t_in = std::max(t_in, t);
    else
      t_out = std::min(t_out, t);
    if (t_in >= t_out) return std::numeric_limits<double>::infinity();
  }
  return t_in > 0.0 ? t_in : std::numeric_limits<double>::infinity();
}

// True when the segment from + t·dir, t ∈ [0, t_max], meets the polytope.
bool segmentMeets(const Polytope& p, const Vector3d& from, const Vector3d& dir, double t_max) {
  double t_in = 0.0;
  double t_out = t_max;
  for (const Eigen::Vector4d& pl : p.planes) {
    const double denom = pl.x() * dir.x() + pl.y() * dir.y() + pl.z() * dir.z();
    const double num = pl.w() - (pl.x() * from.x() + pl.y() * from.y() + pl.z() * from.z());
    if (std::abs(denom) < 1e-15) {
      if (num < 0) return false;
      continue;
    }
    const double t = num / denom;
    if (denom < 0)
      t_in = std::max(t_in, t);
    else
      t_out = std::min(t_out, t);
    if (t_in > t_out) return false;
  }
  return true;
}

// The twin's floor: a 20 m × 20 m slab whose top is the plane z = 0, 0.1 m thick.
std::vector<Eigen::Vector4d> floorFaces() {
  return {{0, 0, 1, 0.0}, {0, 0, -1, 0.1}, {1, 0, 0, 10.0}, {-1, 0, 0, 10.0}, {0, 1, 0, 10.0}, {0, -1, 0, 10.0}};
}

// The slab test of segmentHitsBox with the direction's inverse precomputed
// (±inf for a zero component, which the comparisons handle).
inline bool hitsBox(const Vector3d& from, const Vector3d& inv, double t_max, const Vector3d& lo, const Vector3d& hi) {
  double t0 = 0.0;
  double t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (std::isinf(inv[a])) {
      if (from[a] < lo[a] || from[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - from[a]) * inv[a];
    double tb = (hi[a] - from[a]) * inv[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

bool Polytope::contains(const Eigen::Vector3d& p) const {
  for (const Eigen::Vector4d& pl : planes) {
    if (pl.head<3>().dot(p) > pl.w()) return false;
  }
  return !planes.empty();
}

bool segmentHitsBox(const Vector3d& from, const Vector3d& dir, double t_max, const Vector3d& lo, const Vector3d& hi) {
  double t0 = 0.0;
  double t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-15) {
      if (from[a] < lo[a] || from[a] > hi[a]) return false;
      continue;
    }
    const double inv = 1.0 / dir[a];
    double ta = (lo[a] - from[a]) * inv;
    double tb = (hi[a] - from[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

SightLines::SightLines(const twin::World& world, std::set<std::string> ignore, double solid_shrink)
    : ignore_(std::move(ignore)), shrink_(solid_shrink) {
  for (const twin::ObjectSpec& o : world.scene().objects) {
    object_hulls_.push_back(o.mesh ? hullFaces(o.mesh->vertices) : std::vector<Eigen::Vector4d>{});
  }
  for (const twin::SupportSpec& s : world.scene().supports) {
    support_hulls_.push_back(hullFaces(twin::tessellate(s.geometry.shape).vertices));
  }
  refresh(world);
}

void SightLines::refresh(const twin::World& world) {
  const twin::Scene& scene = world.scene();
  occluders_.clear();
  const twin::Pose I = twin::Pose::Identity();
  // Hulls are grown by the pad of the body boxes: more than the 1 mm
  // collision margin Bullet adds around hull shapes.
  const double grow = kBodyBoxPad;
  for (const BodyBox& b : bodyBoxes(world)) {
    if (ignore_.count(b.name)) continue;
    Occluder o{b.name, b.lo, b.hi, {}, {}, false};
    if (b.name == "floor") {
      o.solids.push_back(placed(floorFaces(), I, -shrink_));
      o.outer.push_back(placed(floorFaces(), I, grow));
    }
    for (std::size_t i = 0; i < scene.supports.size(); ++i) {
      const twin::SupportSpec& s = scene.supports[i];
      if (twin::supportBody(s.name) != b.name) continue;
      o.is_support = true;
      // Curved primitives are tessellated with their vertices on the
      // surface: the polyhedron lies inside the shape (a solid), but only
      // boxes and meshes are bounded by it from outside.
      const std::vector<Eigen::Vector4d>& faces = support_hulls_[i];
      const twin::Pose X = s.pose * s.geometry.origin;
      o.solids.push_back(placed(faces, X, -shrink_));
      if (s.geometry.shape.kind == twin::Shape::Kind::box || s.geometry.shape.kind == twin::Shape::Kind::mesh) {
        o.outer.push_back(placed(faces, X, grow));
      }
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      if (twin::objectBody(scene.objects[i].name) != b.name || object_hulls_[i].empty()) continue;
      const twin::Pose X = world.objectPose(scene.objects[i].name);
      o.solids.push_back(placed(object_hulls_[i], X, -shrink_));
      o.outer.push_back(placed(object_hulls_[i], X, grow));
    }
    occluders_.push_back(std::move(o));
  }
  hit_scratch_.assign(occluders_.size(), 0);
  last_blocker_ = 0;
}

std::vector<const Occluder*> SightLines::supports() const {
  std::vector<const Occluder*> out;
  for (const Occluder& o : occluders_) {
    if (o.is_support) out.push_back(&o);
  }
  return out;
}

bool SightLines::clear(const twin::World& world, const Vector3d& eye, const Vector3d& centre, double half,
                       MightabilityStats& stats) const {
  const Vector3d dir = centre - eye;
  // Where the segment enters the target cell: hits from there on are the
  // cell's own contents.
  double f_in = 0.0;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-15) continue;
    const double t = (dir[a] > 0 ? centre[a] - half - eye[a] : centre[a] + half - eye[a]) / dir[a];
    f_in = std::max(f_in, t);
  }
  if (f_in <= 0.0) return true;  // the eye is inside the cell
  Vector3d inv;
  for (int a = 0; a < 3; ++a) {
    inv[a] = std::abs(dir[a]) < 1e-15 ? std::numeric_limits<double>::infinity() : 1.0 / dir[a];
  }
  // First the solids of every body whose box the segment crosses (most
  // segments that are not clear are blocked), starting with the body that
  // blocked the last segment; then their outer bounds. The outcome does not
  // depend on the order.
  std::size_t hit_count = 0;
  const std::size_t n = occluders_.size();
  const std::size_t first = last_blocker_ < n ? last_blocker_ : 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = first + k < n ? first + k : first + k - n;
    const Occluder& o = occluders_[i];
    if (!hitsBox(eye, inv, f_in, o.lo, o.hi)) continue;
    for (const Polytope& p : o.solids) {
      if (entryInto(p, eye, dir) < f_in) {
        last_blocker_ = i;
        ++stats.rays_blocked;
        return false;
      }
    }
    hit_scratch_[hit_count++] = i;
  }
  bool maybe = false;
  for (std::size_t k = 0; k < hit_count && !maybe; ++k) {
    const Occluder& o = occluders_[hit_scratch_[k]];
    maybe = o.outer.empty() || std::any_of(o.outer.begin(), o.outer.end(),
                                           [&](const Polytope& p) { return segmentMeets(p, eye, dir, f_in); });
  }
  if (!maybe) {
    ++stats.rays_clear;
    return true;
  }
  ++stats.rays_cast;
  const twin::RayHit hit = world.castRay(eye, centre, ignore_);
  return !hit.hit() || hit.fraction >= f_in - 1e-12;
}

}  // namespace tandem::planner::detail
