// A held object driven by physics: the grasp is a force-limited spring, so a
// pivot on a support is simulated with the object's weight and friction.
#include "world_impl.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tandem::twin {

namespace {

/// The rotation vector (axis · angle, rad) taking orientation A to B, in the world.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R_from, const Eigen::Matrix3d& R_to) {
  const Eigen::AngleAxisd aa(R_to * R_from.transpose());
  return aa.axis() * aa.angle();
}

Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector3d(v * (limit / n)) : v;
}

Pose interpolate(const Pose& A, const Pose& B, double s) {
  Pose X = Pose::Identity();
  X.translation() = (1.0 - s) * A.translation() + s * B.translation();
  X.linear() = Eigen::Quaterniond(A.linear()).slerp(s, Eigen::Quaterniond(B.linear())).toRotationMatrix();
  return X;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

bool World::inPhysicalHold() const { return impl_->physical_hold.has_value(); }

void World::beginPhysicalHold(const PhysicalHoldOptions& options) {
  Impl& m = *impl_;
  if (!m.held) throw std::logic_error("World::beginPhysicalHold: no object is held");
  if (m.physical_hold) return;
  const int i = *m.held;
  const ObjectSpec& obj = m.scene.objects[static_cast<std::size_t>(i)];
  Impl::PhysicalHold hold;
  hold.options = options;
  hold.top_start = objectPose(obj.name).linear() * obj.top;
  hold.X_W_target_prev = m.link_poses.at(m.held_link) * m.X_link_held;
  m.setHeldKinematic(i, false);
  auto* rb =
      btRigidBody::upcast(m.bodies[static_cast<std::size_t>(m.object_bodies[static_cast<std::size_t>(i)])].object);
  // The fingers hold it: the dynamics never push it against the robot.
  for (const auto& lb : m.links) {
    if (lb.body >= 0) rb->setIgnoreCollisionCheck(m.bodies[static_cast<std::size_t>(lb.body)].object, true);
  }
  rb->setLinearVelocity(btVector3(0, 0, 0));
  rb->setAngularVelocity(btVector3(0, 0, 0));
  rb->activate(true);
  m.physical_hold = hold;
}

PhysicalHoldState World::stepPhysicalHold(double duration) {
  Impl& m = *impl_;
  if (!m.physical_hold) throw std::logic_error("World::stepPhysicalHold: not in a physical hold");
  Impl::PhysicalHold& hold = *m.physical_hold;
  const PhysicalHoldOptions& o = hold.options;
  const int i = *m.held;
  const ObjectSpec& obj = m.scene.objects[static_cast<std::size_t>(i)];
  const BodyRecord& rec = m.bodies[static_cast<std::size_t>(m.object_bodies[static_cast<std::size_t>(i)])];
  auto* rb = btRigidBody::upcast(rec.object);

  const double dt = m.options.time_step;
  const int steps = std::max(1, static_cast<int>(std::lround(duration / dt)));
  const Pose X_W_target = m.link_poses.at(m.held_link) * m.X_link_held;
  const Pose& X_W_from = hold.X_W_target_prev;
  // The grasp moves from its previous pose to the new one over these steps;
  // its velocity is the spring's damping reference.
  const double span = steps * dt;
  const Eigen::Vector3d v_target = (X_W_target.translation() - X_W_from.translation()) / span;
  const Eigen::Vector3d w_target = rotationVector(X_W_from.linear(), X_W_target.linear()) / span;
  const double w = o.natural_frequency;
  const double mass = obj.mass;
  ++m.state_version;
  for (int k = 1; k <= steps; ++k) {
    // The spring acts on the body frame (the centre of mass) of the target.
    const Pose X_W_goal = interpolate(X_W_from, X_W_target, static_cast<double>(k) / steps) * rec.X_body_shape;
    const Pose X_W_body = detail::fromBt(rb->getWorldTransform());
    const Eigen::Vector3d v = detail::fromBt(rb->getLinearVelocity());
    const Eigen::Vector3d omega = detail::fromBt(rb->getAngularVelocity());
    const Eigen::Vector3d e = X_W_goal.translation() - X_W_body.translation();
    const Eigen::Vector3d e_rot = rotationVector(X_W_body.linear(), X_W_goal.linear());
    // Critically damped in each direction: a = ω²e + 2ω(v_ref − v), scaled
    // by the mass (and the world-frame inertia for the rotation).
    const btMatrix3x3 inv_I = rb->getInvInertiaTensorWorld();
    Eigen::Matrix3d I_inv;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) I_inv(r, c) = inv_I[r][c];
    }
    const Eigen::Matrix3d I = I_inv.inverse();
    const Eigen::Vector3d force = clampNorm(mass * (w * w * e + 2.0 * w * (v_target - v)), o.max_force);
    const Eigen::Vector3d torque = clampNorm(I * (w * w * e_rot + 2.0 * w * (w_target - omega)), o.max_torque);
    rb->activate(true);
    rb->applyCentralForce(detail::toBt(force));
    rb->applyTorque(detail::toBt(torque));
    m.world->stepSimulation(dt, 0, dt);
  }
  hold.X_W_target_prev = X_W_target;

  PhysicalHoldState& st = hold.state;
  const Pose X_W_object = objectPose(obj.name);
  st.offset = (X_W_object.translation() - X_W_target.translation()).norm();
  st.rotation = Eigen::AngleAxisd(X_W_target.linear().transpose() * X_W_object.linear()).angle();
  const Eigen::Vector3d top = X_W_object.linear() * obj.top;
  st.tilt = std::acos(std::clamp(top.dot(hold.top_start), -1.0, 1.0));
  if (st.failure.empty()) {
    if (st.tilt > o.tip_angle) {
      st.failure =
          "tip-over: '" + obj.name + "' tilted " + fixed(st.tilt, 3) + " rad > " + fixed(o.tip_angle, 3) + " rad";
    } else if (st.offset > o.slip_distance) {
      st.failure = "slip: '" + obj.name + "' moved " + fixed(st.offset, 4) + " m in the grasp > " +
                   fixed(o.slip_distance, 4) + " m";
    } else if (st.rotation > o.slip_angle) {
      st.failure = "slip: '" + obj.name + "' turned " + fixed(st.rotation, 3) + " rad in the grasp > " +
                   fixed(o.slip_angle, 3) + " rad";
    }
  }
  return st;
}

void World::endPhysicalHold() {
  Impl& m = *impl_;
  if (!m.physical_hold) return;
  const int i = *m.held;
  auto* rb =
      btRigidBody::upcast(m.bodies[static_cast<std::size_t>(m.object_bodies[static_cast<std::size_t>(i)])].object);
  for (const auto& lb : m.links) {
    if (lb.body >= 0) rb->setIgnoreCollisionCheck(m.bodies[static_cast<std::size_t>(lb.body)].object, false);
  }
  m.physical_hold.reset();
  // Held rigidly again where it is now: a slip in the grasp is kept.
  m.X_link_held =
      m.link_poses.at(m.held_link).inverse() * objectPose(m.scene.objects[static_cast<std::size_t>(i)].name);
  m.setHeldKinematic(i, true);
}

}  // namespace tandem::twin
