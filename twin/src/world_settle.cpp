// World::settle: the dynamics stepped until the judged objects come to rest.
//
// Rest is judged on the objects the caller names (SettleOptions::judge) and
// on the objects they touch, directly or through a chain of touching
// objects; a robot link (or the held object) that touches an object makes it
// judged too. The others are asleep (Bullet's ISLAND_SLEEPING): they are not
// integrated, and pairs of sleepers get no narrowphase, so the cost is that
// of the bodies in contact. Bullet wakes a sleeper whose bounding box merely
// overlaps a kinematic link's, so after every step a sleeper that was woken
// without a contact point is put back where it was and to sleep again.
// Objects never fall asleep on their own (their sleeping thresholds are zero,
// see World::Impl::addBody), so a judged object stays awake until the end.
#include "world_impl.hpp"

#include <cmath>
#include <stdexcept>

namespace tandem::twin {

namespace {

/// m: manifold points closer than this are a touch (Bullet keeps points
/// up to its contact breaking threshold, about 2 cm, after bodies part).
constexpr double kTouchDistance = 1e-3;
/// m: objects this close to a judged one when the settle starts are judged
/// from the first step (a release height is a few millimetres).
constexpr double kNearDistance = 5e-3;

bool isStill(const btRigidBody& body, const SettleOptions& options) {
  return body.getLinearVelocity().length() < options.linear_speed_tol &&
         body.getAngularVelocity().length() < options.angular_speed_tol;
}

bool touching(const btPersistentManifold& manifold) {
  for (int k = 0; k < manifold.getNumContacts(); ++k) {
    if (manifold.getContactPoint(k).getDistance() < kTouchDistance) return true;
  }
  return false;
}

}  // namespace

SettleReport World::settle(const SettleOptions& options) {
  Impl& m = *impl_;
  const std::size_t n = m.scene.objects.size();
  std::vector<bool> judged(n, options.judge.empty());
  for (const std::string& name : options.judge) judged[static_cast<std::size_t>(m.objectIndex(name))] = true;

  auto body = [&m](std::size_t i) {
    return btRigidBody::upcast(m.bodies[static_cast<std::size_t>(m.object_bodies[i])].object);
  };
  auto isHeld = [&m](std::size_t i) { return m.held && *m.held == static_cast<int>(i); };
  for (std::size_t i = 0; i < n; ++i) {
    if (isHeld(i)) judged[i] = false;  // kinematic: it follows its link
  }
  // Objects within kNearDistance of a judged one at the start are judged
  // from the start, through chains: waking them only when Bullet first
  // reports the touch leaves a stack rocking for seconds.
  if (!options.judge.empty()) {
    std::vector<std::size_t> queue;
    for (std::size_t i = 0; i < n; ++i) {
      if (judged[i]) queue.push_back(i);
    }
    while (!queue.empty()) {
      const std::size_t i = queue.back();
      queue.pop_back();
      for (const Contact& c : objectContacts(m.scene.objects[i].name, kNearDistance)) {
        const BodyRecord& rec = m.bodies[static_cast<std::size_t>(m.bodyIndex(c.body_b))];
        if (rec.kind != BodyKind::object) continue;
        const auto j = static_cast<std::size_t>(rec.index);
        if (judged[j] || isHeld(j)) continue;
        judged[j] = true;
        queue.push_back(j);
      }
    }
  }

  SettleReport report;
  std::vector<btTransform> start;
  start.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    start.push_back(body(i)->getWorldTransform());
    if (!isHeld(i)) body(i)->forceActivationState(judged[i] ? ACTIVE_TAG : ISLAND_SLEEPING);
  }

  // An object touched by a judged object, a robot link or the held object
  // becomes judged; repeated until no more join (a chain of touches).
  auto growJudged = [&]() {
    auto judging = [&](const btCollisionObject* o) {
      const BodyRecord& rec = m.bodies[static_cast<std::size_t>(o->getUserIndex())];
      if (rec.kind == BodyKind::robot_link) return true;
      if (rec.kind != BodyKind::object) return false;
      const auto i = static_cast<std::size_t>(rec.index);
      return judged[i] || isHeld(i);
    };
    auto objectOf = [&](const btCollisionObject* o) -> int {
      const BodyRecord& rec = m.bodies[static_cast<std::size_t>(o->getUserIndex())];
      return rec.kind == BodyKind::object ? rec.index : -1;
    };
    for (bool grew = true; grew;) {
      grew = false;
      for (int k = 0; k < m.dispatcher->getNumManifolds(); ++k) {
        const btPersistentManifold& manifold = *m.dispatcher->getManifoldByIndexInternal(k);
        if (!touching(manifold)) continue;
        const btCollisionObject* pair[2] = {manifold.getBody0(), manifold.getBody1()};
        for (int s = 0; s < 2; ++s) {
          const int other = objectOf(pair[1 - s]);
          if (other < 0 || judged[static_cast<std::size_t>(other)] || isHeld(static_cast<std::size_t>(other))) continue;
          if (!judging(pair[s])) continue;
          judged[static_cast<std::size_t>(other)] = true;
          grew = true;
        }
      }
    }
  };
  // A sleeper Bullet woke without a touch goes back where it was, asleep.
  auto resleep = [&]() {
    for (std::size_t i = 0; i < n; ++i) {
      btRigidBody& rb = *body(i);
      if (judged[i] || isHeld(i) || rb.getActivationState() == ISLAND_SLEEPING) continue;
      rb.setWorldTransform(start[i]);
      rb.setInterpolationWorldTransform(start[i]);
      rb.setLinearVelocity(btVector3(0, 0, 0));
      rb.setAngularVelocity(btVector3(0, 0, 0));
      rb.forceActivationState(ISLAND_SLEEPING);
    }
  };

  const double dt = m.options.time_step;
  const int max_steps = static_cast<int>(std::ceil(options.max_time / dt));
  const int min_steps = static_cast<int>(std::ceil(options.min_time / dt));
  ++m.state_version;
  for (int step = 1; step <= max_steps; ++step) {
    m.world->stepSimulation(dt, 0, dt);
    report.simulated_time = step * dt;
    if (!options.judge.empty()) {
      growJudged();
      resleep();
    }
    if (step < min_steps) continue;
    bool rest = true;
    for (std::size_t i = 0; i < n && rest; ++i) rest = !judged[i] || isStill(*body(i), options);
    if (rest) {
      report.at_rest = true;
      break;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = m.scene.objects[i].name;
    const Pose X_start =
        detail::fromBt(start[i]) * m.bodies[static_cast<std::size_t>(m.object_bodies[i])].X_body_shape.inverse();
    const Pose now = objectPose(name);
    report.displacement[name] = (now.translation() - X_start.translation()).norm();
    report.rotation[name] = Eigen::AngleAxisd(X_start.linear().transpose() * now.linear()).angle();
    if (!judged[i]) continue;
    report.judged.push_back(name);
    if (!isStill(*body(i), options)) report.moving.push_back(name);
  }
  // Every object leaves the settle awake, as other stepping (a physical
  // hold) expects; the ones that slept never moved.
  for (std::size_t i = 0; i < n; ++i) {
    if (!isHeld(i)) body(i)->forceActivationState(ACTIVE_TAG);
  }
  return report;
}

}  // namespace tandem::twin
