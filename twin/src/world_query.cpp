// RobotCollisionQuery: the planner's lean collision path. The pair list and
// every static part's world box are fixed at build time; a call runs one
// forward-kinematics pass over the tree, moves only the robot's parts, and
// calls GJK (EPA when penetrating) on the part pairs whose boxes overlap.
#include "world_impl.hpp"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <tandem/twin/convex_hull.hpp>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace tandem::twin {

namespace {

/// One convex part of a body, placed in the world.
struct Part {
  const btConvexShape* shape{nullptr};
  /// A small hull containing `shape`, tried first: when it is clear, so is
  /// the shape (see conservativeProxy); nullptr = none.
  const btConvexShape* proxy{nullptr};
  btTransform X_body_part{btTransform::getIdentity()};  ///< constant, in the body's Bullet frame
  btTransform X_W_part{btTransform::getIdentity()};     ///< current
  btVector3 lo{0, 0, 0}, hi{0, 0, 0};                   ///< current world box, grown by the margin
  std::size_t id{0};                                    ///< index of the part over all bodies
};

/// A body seen by the query: its parts and, for moving bodies, where its
/// Bullet frame sits on a robot link.
struct QueryBody {
  int body{-1};                                         ///< World::Impl::bodies index
  int link{-1};                                         ///< index into links of the link it rides on; -1 = static
  btTransform X_link_body{btTransform::getIdentity()};  ///< moving bodies: Bullet frame in the link frame
  std::vector<Part> parts;
  btVector3 lo{0, 0, 0}, hi{0, 0, 0};  ///< union of the parts' boxes
};

/// One joint of the flattened tree, parent before child.
struct TreeJoint {
  int parent{-1};  ///< link index
  int child{-1};
  Pose origin{Pose::Identity()};
  JointType type{JointType::fixed};
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  int q_index{-1};         ///< into the query's q, or -1 for a constant value
  double multiplier{1.0};  ///< value = multiplier·q(q_index) + offset, or offset when constant
  double offset{0.0};
};

/// For a yes/no answer at a margin ≥ 0, overlapping cores need no depth:
/// GJK hands deep overlaps to this "solver", which reports a 1 nm
/// penetration instead of running EPA (the costly part of a query).
class OverlapOnly : public btConvexPenetrationDepthSolver {
 public:
  bool calcPenDepth(btSimplexSolverInterface&, const btConvexShape*, const btConvexShape*, const btTransform& transA,
                    const btTransform&, btVector3& v, btVector3& pa, btVector3& pb, btIDebugDraw*) override {
    v.setValue(0, 0, 1);
    pa = transA.getOrigin();
    pb = pa + btVector3(0, 0, 1e-9);
    return true;
  }
};

void collectParts(const btCollisionShape* shape, std::vector<Part>& parts) {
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
  Part p;
  p.shape = convex;
  p.X_body_part.setIdentity();
  parts.push_back(p);
}

// A held object's hull can carry hundreds of vertices, and GJK's support
// query on a btConvexHullShape scans them all: the proxy keeps at most this
// many, the extremes along evenly spread directions.
constexpr int kProxyDirections = 48;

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
    Part& p = b.parts[k];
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

}  // namespace

struct RobotCollisionQuery::Impl {
  const World::Impl& world;
  RobotCollisionQuerySpec spec;
  std::uint64_t built_version{~std::uint64_t{0}};

  // Tree (built once; constant joint values refreshed on rebuild).
  std::vector<std::string> link_names;  ///< URDF order
  std::vector<TreeJoint> tree;          ///< topological order
  int root{0};
  std::vector<Pose> X_W_link;  ///< scratch, per link

  // Bodies and pairs (rebuilt when the world's state changes).
  std::vector<QueryBody> bodies;                 ///< robot links first, then the held object, then static bodies
  std::size_t robot_count{0};                    ///< moving bodies: robot links (+ held object)
  std::vector<std::pair<int, int>> pairs;        ///< into bodies
  std::vector<std::pair<int, int>> robot_pairs;  ///< robot-link pairs World checks, for allSelfContacts
  std::vector<int> link_of_robot_body;           ///< bodies[i] (i < robot link count) → link index
  /// Conservative small hulls standing in for the held object's large ones.
  std::vector<std::unique_ptr<btConvexHullShape>> held_proxies;

  /// GJK's last separating axis per part pair (id_a · part_count + id_b):
  /// consecutive queries along a path start from it and converge in a few
  /// iterations, which matters for hulls of hundreds of vertices.
  std::vector<btVector3> warm_axes;
  std::size_t part_count{0};

  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;  ///< depth, for a negative margin
  OverlapOnly overlap;                 ///< no depth, for a margin ≥ 0

  Impl(const World::Impl& w, RobotCollisionQuerySpec s) : world(w), spec(std::move(s)) { buildTree(); }

  int linkIndex(const std::string& name) const {
    for (std::size_t i = 0; i < link_names.size(); ++i) {
      if (link_names[i] == name) return static_cast<int>(i);
    }
    throw std::invalid_argument("RobotCollisionQuery: unknown link '" + name + "'");
  }

  int queryJoint(const std::string& name) const {
    for (std::size_t i = 0; i < spec.joints.size(); ++i) {
      if (spec.joints[i] == name) return static_cast<int>(i);
    }
    return -1;
  }

  void buildTree() {
    const RobotDescription& robot = *world.scene.robot.description;
    for (const auto& l : robot.links) link_names.push_back(l.name);
    for (const auto& name : spec.joints) {
      const Joint* j = robot.findJoint(name);
      if (!j || !j->movable() || j->mimic) {
        throw std::invalid_argument("RobotCollisionQuery: '" + name + "' is not an active joint of the robot");
      }
    }
    for (const auto& [a, b] : spec.skipped_link_pairs) {
      (void)linkIndex(a);
      (void)linkIndex(b);
    }
    root = linkIndex(robot.root_link);
    std::vector<int> frontier{root};
    while (!frontier.empty()) {
      const int parent = frontier.back();
      frontier.pop_back();
      for (const auto& j : robot.joints) {
        if (j.parent_link != link_names[static_cast<std::size_t>(parent)]) continue;
        TreeJoint t;
        t.parent = parent;
        t.child = linkIndex(j.child_link);
        t.origin = j.origin;
        t.type = j.type;
        t.axis = j.axis.normalized();
        tree.push_back(t);
        frontier.push_back(t.child);
      }
    }
    X_W_link.assign(link_names.size(), Pose::Identity());
  }

  /// The joint sources: q entries for query joints, the world's values for the rest.
  void refreshJointValues() {
    const RobotDescription& robot = *world.scene.robot.description;
    for (const auto& j : robot.joints) {
      // tree holds the same joints in another order: find by child link.
      TreeJoint* t = nullptr;
      const int child = linkIndex(j.child_link);
      for (auto& tj : tree) {
        if (tj.child == child) t = &tj;
      }
      if (!t) continue;  // not reachable from the root
      const std::string& leader = j.mimic ? j.mimic->joint : j.name;
      t->multiplier = j.mimic ? j.mimic->multiplier : 1.0;
      const double base_offset = j.mimic ? j.mimic->offset : 0.0;
      t->q_index = queryJoint(leader);
      if (t->q_index >= 0) {
        t->offset = base_offset;
      } else {
        const auto it = world.q.find(leader);
        t->offset = t->multiplier * (it == world.q.end() ? 0.0 : it->second) + base_offset;
      }
    }
  }

  void forward(const Eigen::VectorXd& q) {
    X_W_link[static_cast<std::size_t>(root)] = world.scene.robot.base_pose;
    for (const TreeJoint& t : tree) {
      const double value = t.q_index >= 0 ? t.multiplier * q[t.q_index] + t.offset : t.offset;
      Pose X = X_W_link[static_cast<std::size_t>(t.parent)] * t.origin;
      switch (t.type) {
        case JointType::revolute:
        case JointType::continuous:
          X.linear() = X.linear() * Eigen::AngleAxisd(value, t.axis).toRotationMatrix();
          break;
        case JointType::prismatic: X.translation() += X.linear() * (value * t.axis); break;
        default: break;
      }
      X_W_link[static_cast<std::size_t>(t.child)] = X;
    }
  }

  /// Links of the gripper that holds the object (as World::robotContacts).
  std::set<int> gripperBodies() const {
    std::set<int> out;
    const RobotDescription& robot = *world.scene.robot.description;
    std::string gripper_root = world.held_link;
    if (!world.scene.robot.gripper.finger_joints.empty()) {
      if (const Joint* fj = robot.findJoint(world.scene.robot.gripper.finger_joints.front())) {
        gripper_root = fj->parent_link;
      }
    }
    for (const auto& lb : world.links) {
      if (lb.body < 0) continue;
      std::string link = lb.link;
      bool in_gripper = link == gripper_root || link == world.held_link;
      while (!in_gripper) {
        const Joint* j = robot.parentJoint(link);
        if (!j) break;
        link = j->parent_link;
        in_gripper = link == gripper_root;
      }
      if (in_gripper) out.insert(lb.body);
    }
    return out;
  }

  void rebuild() {
    refreshJointValues();
    bodies.clear();
    pairs.clear();
    robot_pairs.clear();
    link_of_robot_body.clear();
    const double grow = std::max(0.0, spec.margin);
    auto ignored = [&](int body) { return spec.ignore.count(world.bodies[static_cast<std::size_t>(body)].name) > 0; };

    // Robot links.
    std::vector<int> robot_index_of_body(world.bodies.size(), -1);
    for (const auto& lb : world.links) {
      if (lb.body < 0) continue;
      QueryBody qb;
      qb.body = lb.body;
      qb.link = linkIndex(lb.link);
      qb.X_link_body.setIdentity();
      collectParts(world.bodies[static_cast<std::size_t>(lb.body)].object->getCollisionShape(), qb.parts);
      robot_index_of_body[static_cast<std::size_t>(lb.body)] = static_cast<int>(bodies.size());
      link_of_robot_body.push_back(qb.link);
      bodies.push_back(std::move(qb));
    }
    const int link_count = static_cast<int>(bodies.size());
    // The held object rides on its link.
    int held = -1;
    if (world.held) {
      const int body = world.object_bodies[static_cast<std::size_t>(*world.held)];
      const BodyRecord& rec = world.bodies[static_cast<std::size_t>(body)];
      QueryBody qb;
      qb.body = body;
      qb.link = linkIndex(world.held_link);
      qb.X_link_body = detail::toBt(world.X_link_held * rec.X_body_shape);
      collectParts(rec.object->getCollisionShape(), qb.parts);
      held_proxies.clear();
      for (Part& part : qb.parts) {
        const auto* hull = dynamic_cast<const btConvexHullShape*>(part.shape);
        if (hull == nullptr) continue;
        if (auto proxy = conservativeProxy(*hull)) {
          part.proxy = proxy.get();
          held_proxies.push_back(std::move(proxy));
        }
      }
      held = static_cast<int>(bodies.size());
      bodies.push_back(std::move(qb));
    }
    robot_count = bodies.size();
    // Everything else is static for the query.
    for (std::size_t b = 0; b < world.bodies.size(); ++b) {
      const BodyRecord& rec = world.bodies[b];
      if (rec.kind == BodyKind::robot_link ||
          static_cast<int>(b) == (held >= 0 ? bodies[static_cast<std::size_t>(held)].body : -1))
        continue;
      if (ignored(static_cast<int>(b))) continue;
      QueryBody qb;
      qb.body = static_cast<int>(b);
      collectParts(rec.object->getCollisionShape(), qb.parts);
      placeParts(qb, rec.object->getWorldTransform(), grow);
      bodies.push_back(std::move(qb));
    }

    // Pairs, with robotContacts' rules.
    std::set<std::pair<int, int>> skipped;
    for (const auto& [a, b] : spec.skipped_link_pairs) {
      const int la = linkIndex(a);
      const int lb = linkIndex(b);
      for (int i = 0; i < link_count; ++i) {
        for (int k = 0; k < link_count; ++k) {
          if (link_of_robot_body[static_cast<std::size_t>(i)] == la &&
              link_of_robot_body[static_cast<std::size_t>(k)] == lb) {
            skipped.emplace(std::min(i, k), std::max(i, k));
          }
        }
      }
    }
    for (int a = 0; a < link_count; ++a) {
      for (int b = a + 1; b < link_count; ++b) {
        if (!world.pairAllowed(bodies[static_cast<std::size_t>(a)].body, bodies[static_cast<std::size_t>(b)].body) &&
            !skipped.count({a, b})) {
          robot_pairs.emplace_back(a, b);
        }
      }
    }
    for (int a = 0; a < link_count; ++a) {
      const int body_a = bodies[static_cast<std::size_t>(a)].body;
      if (ignored(body_a)) continue;
      const bool mounted = world.mounted_links.count(body_a) > 0;
      for (int b = a + 1; b < link_count; ++b) {
        const int body_b = bodies[static_cast<std::size_t>(b)].body;
        if (ignored(body_b) || world.pairAllowed(body_a, body_b) || skipped.count({a, b})) continue;
        pairs.emplace_back(a, b);
      }
      if (mounted) continue;  // a mounted link touches its stand
      for (std::size_t s = robot_count; s < bodies.size(); ++s) pairs.emplace_back(a, static_cast<int>(s));
    }
    if (held >= 0) {
      const std::set<int> gripper = gripperBodies();
      for (int a = 0; a < link_count; ++a) {
        const int body_a = bodies[static_cast<std::size_t>(a)].body;
        if (!gripper.count(body_a) && !ignored(body_a)) pairs.emplace_back(a, held);
      }
      for (std::size_t s = robot_count; s < bodies.size(); ++s) pairs.emplace_back(held, static_cast<int>(s));
    }
    part_count = 0;
    for (QueryBody& b : bodies) {
      for (Part& p : b.parts) p.id = part_count++;
    }
    warm_axes.assign(part_count * part_count, btVector3(0, 1, 0));
    built_version = world.state_version;
  }

  void update(const Eigen::VectorXd& q) {
    if (q.size() != static_cast<Eigen::Index>(spec.joints.size())) {
      throw std::invalid_argument("RobotCollisionQuery: q has " + std::to_string(q.size()) + " values for " +
                                  std::to_string(spec.joints.size()) + " joints");
    }
    if (built_version != world.state_version) rebuild();
    forward(q);
    const double grow = std::max(0.0, spec.margin);
    for (std::size_t i = 0; i < robot_count; ++i) {
      QueryBody& b = bodies[i];
      placeParts(b, detail::toBt(X_W_link[static_cast<std::size_t>(b.link)]) * b.X_link_body, grow);
    }
  }

  bool partsCollide(const Part& a, const Part& b) {
    if (!TestAabbAgainstAabb2(a.lo, a.hi, b.lo, b.hi)) return false;
    if (a.proxy != nullptr || b.proxy != nullptr) {
      const btConvexShape* pa = a.proxy != nullptr ? a.proxy : a.shape;
      const btConvexShape* pb = b.proxy != nullptr ? b.proxy : b.shape;
      if (!shapesCollide(a, pa, b, pb)) return false;  // the proxies contain the shapes
    }
    return shapesCollide(a, a.shape, b, b.shape);
  }

  // GJK on two convex shapes placed as parts a and b.
  bool shapesCollide(const Part& a, const btConvexShape* shape_a, const Part& b, const btConvexShape* shape_b) {
    btGjkPairDetector gjk(shape_a, shape_b, &simplex,
                          spec.margin >= 0.0 ? static_cast<btConvexPenetrationDepthSolver*>(&overlap) : &epa);
    btVector3& axis = warm_axes[a.id * part_count + b.id];
    gjk.setCachedSeparatingAxis(axis);
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    input.m_transformA = a.X_W_part;
    input.m_transformB = b.X_W_part;
    input.m_maximumDistanceSquared = BT_LARGE_FLOAT;
    btPointCollector out;
    gjk.getClosestPoints(input, out, nullptr);
    if (gjk.getCachedSeparatingAxis().length2() > 1e-20) axis = gjk.getCachedSeparatingAxis();
    return out.m_hasResult && out.m_distance < spec.margin;
  }

  bool bodiesCollide(const QueryBody& a, const QueryBody& b) {
    if (!TestAabbAgainstAabb2(a.lo, a.hi, b.lo, b.hi)) return false;
    for (const Part& pa : a.parts) {
      for (const Part& pb : b.parts) {
        if (partsCollide(pa, pb)) return true;
      }
    }
    return false;
  }

  std::string name(int i) const {
    return world.bodies[static_cast<std::size_t>(bodies[static_cast<std::size_t>(i)].body)].name;
  }
};

RobotCollisionQuery::RobotCollisionQuery(const World& world, RobotCollisionQuerySpec spec)
    : impl_(std::make_unique<Impl>(*world.impl_, std::move(spec))) {}

RobotCollisionQuery::~RobotCollisionQuery() = default;

const RobotCollisionQuerySpec& RobotCollisionQuery::spec() const { return impl_->spec; }

bool RobotCollisionQuery::inCollision(const Eigen::VectorXd& q) {
  Impl& m = *impl_;
  m.update(q);
  for (const auto& [a, b] : m.pairs) {
    if (m.bodiesCollide(m.bodies[static_cast<std::size_t>(a)], m.bodies[static_cast<std::size_t>(b)])) return true;
  }
  return false;
}

std::optional<std::pair<std::string, std::string>> RobotCollisionQuery::firstCollision(const Eigen::VectorXd& q) {
  Impl& m = *impl_;
  m.update(q);
  for (const auto& [a, b] : m.pairs) {
    if (m.bodiesCollide(m.bodies[static_cast<std::size_t>(a)], m.bodies[static_cast<std::size_t>(b)])) {
      return std::make_pair(m.name(a), m.name(b));
    }
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> RobotCollisionQuery::allSelfContacts(const Eigen::VectorXd& q) {
  Impl& m = *impl_;
  m.update(q);
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [a, b] : m.robot_pairs) {
    if (m.bodiesCollide(m.bodies[static_cast<std::size_t>(a)], m.bodies[static_cast<std::size_t>(b)])) {
      out.emplace_back(m.link_names[static_cast<std::size_t>(m.link_of_robot_body[static_cast<std::size_t>(a)])],
                       m.link_names[static_cast<std::size_t>(m.link_of_robot_body[static_cast<std::size_t>(b)])]);
    }
  }
  return out;
}

std::vector<std::string> RobotCollisionQuery::collisionLinks() const {
  std::vector<std::string> out;
  for (const auto& lb : impl_->world.links) {
    if (lb.body >= 0) out.push_back(lb.link);
  }
  return out;
}

std::size_t RobotCollisionQuery::pairCount() {
  if (impl_->built_version != impl_->world.state_version) impl_->rebuild();
  return impl_->pairs.size();
}

}  // namespace tandem::twin
