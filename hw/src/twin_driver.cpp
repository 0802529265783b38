#include <tandem/hw/twin_driver.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>

namespace tandem::hw {

namespace {

DriverInfo makeInfo(const twin::Scene& scene) {
  DriverInfo info;
  info.name = "twin";
  info.protocol_version = "tandem.hw.v1";
  info.gripper = scene.robot.gripper;
  const std::set<std::string> fingers(scene.robot.gripper.finger_joints.begin(),
                                      scene.robot.gripper.finger_joints.end());
  const twin::RobotDescription& robot = *scene.robot.description;
  for (const auto& name : robot.activeJointNames()) {
    if (fingers.count(name)) continue;
    const twin::Joint* j = robot.findJoint(name);
    JointInfo ji;
    ji.name = name;
    ji.lower = j->type == twin::JointType::continuous ? -1e9 : j->limits.lower;
    ji.upper = j->type == twin::JointType::continuous ? 1e9 : j->limits.upper;
    ji.max_velocity = j->limits.velocity;
    info.joints.push_back(ji);
  }
  return info;
}

}  // namespace

TwinDriver::TwinDriver(const twin::Scene& scene, TwinDriverOptions options)
    : options_(std::move(options)),
      world_(std::make_unique<twin::World>(scene, options_.world)),
      info_(makeInfo(scene)) {
  // gripper() opens each listed finger joint by half the width (the other
  // finger may be a mimic joint that is not listed), so the width between the
  // pads is twice the listed joints' mean, not their sum.
  double finger_sum = 0.0;
  int fingers = 0;
  for (const auto& name : scene.robot.gripper.finger_joints) {
    auto it = world_->jointPositions().find(name);
    if (it == world_->jointPositions().end()) continue;
    finger_sum += it->second;
    ++fingers;
  }
  gripper_width_ = fingers > 0 ? 2.0 * finger_sum / fingers : 0.0;
  // Objects start where the scene says, then rest under gravity, as they would.
  world_->settle(options_.settle);
}

TwinDriver::~TwinDriver() = default;

DriverInfo TwinDriver::info() const { return info_; }

ObserveResult TwinDriver::observe() {
  ObserveResult r;
  twin::Observation& o = r.observation;
  o.stamp = clock_;
  o.joints = world_->jointPositions();
  o.gripper_width = gripper_width_;
  for (const auto& obj : world_->scene().objects) o.objects[obj.name] = world_->objectPose(obj.name);
  for (const auto& h : world_->scene().humans) o.humans[h.name] = world_->humanPose(h.name);
  o.held_object = world_->heldObject();
  return r;
}

namespace {

/// Ends a physical hold however execute() returns: the object is held rigidly again.
class PhysicalHoldGuard {
 public:
  PhysicalHoldGuard(twin::World& world, bool active, const twin::PhysicalHoldOptions& options)
      : world_(world), active_(active) {
    if (active_) world_.beginPhysicalHold(options);
  }
  ~PhysicalHoldGuard() {
    if (active_) world_.endPhysicalHold();
  }
  PhysicalHoldGuard(const PhysicalHoldGuard&) = delete;
  PhysicalHoldGuard& operator=(const PhysicalHoldGuard&) = delete;
  [[nodiscard]] bool active() const { return active_; }

 private:
  twin::World& world_;
  bool active_;
};

}  // namespace

Status TwinDriver::execute(const twin::JointTrajectory& t, const FeedbackFn& feedback, const CancelToken* cancel) {
  if (Status s = validateTrajectory(t, info_); !s.ok()) return s;
  // A pivot: the held object is pushed over its support by physics.
  const PhysicalHoldGuard physical(*world_, t.held_object_on_support && world_->heldObject().has_value(),
                                   options_.physical_hold);
  const double duration = t.duration();
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / options_.control_period)));
  std::size_t segment = 0;
  for (int k = 0; k <= steps; ++k) {
    if (cancel && cancel->cancelled()) return Status::failure(ErrorCode::aborted, "cancelled by the client");
    const double time = t.time_from_start.front() + (duration - t.time_from_start.front()) * k / steps;
    while (segment + 1 < t.positions.size() - 1 && t.time_from_start[segment + 1] < time) ++segment;
    Eigen::VectorXd q = t.positions[segment];
    if (t.positions.size() > 1) {
      const double t0 = t.time_from_start[segment];
      const double t1 = t.time_from_start[segment + 1];
      const double a = std::clamp((time - t0) / (t1 - t0), 0.0, 1.0);
      q = (1.0 - a) * t.positions[segment] + a * t.positions[segment + 1];
    }
    twin::JointPositions command;
    for (std::size_t j = 0; j < t.joint_names.size(); ++j) command[t.joint_names[j]] = q[static_cast<Eigen::Index>(j)];
    world_->setJointPositions(command);
    clock_ += k == 0 ? 0.0 : duration / steps;
    if (physical.active() && k > 0) {
      const twin::PhysicalHoldState held = world_->stepPhysicalHold(duration / steps);
      if (!held.ok()) {
        return Status::failure(ErrorCode::aborted, held.failure + " at t = " + std::to_string(time) + " s");
      }
    }
    const auto contacts = world_->robotContacts(-options_.collision_abort_depth);
    if (!contacts.empty()) {
      return Status::aborted(AbortCause::collision, "collision between " + contacts.front().body_a + " and " +
                                                        contacts.front().body_b + " at t = " + std::to_string(time) +
                                                        " s");
    }
    if (feedback) feedback({time, world_->jointPositions()});
  }
  return Status::success();
}

void TwinDriver::slip(const std::string& object) {
  twin::Pose X_W_object = world_->objectPose(object);
  const double a = options_.release_slip_azimuth;
  X_W_object.translation() += options_.release_slip_distance * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  world_->setObjectPose(object, X_W_object);
  clock_ += world_->settle(options_.settle).simulated_time;
}

Status TwinDriver::gripper(const twin::GripperCommand& command) {
  const twin::GripperSpec& spec = world_->scene().robot.gripper;
  auto setWidth = [&](double width) {
    gripper_width_ = std::clamp(width, 0.0, spec.max_width);
    twin::JointPositions fingers;
    for (const auto& name : spec.finger_joints) fingers[name] = 0.5 * gripper_width_;
    if (!fingers.empty()) world_->setJointPositions(fingers);
  };
  if (!std::isfinite(command.width) || command.width < 0.0) {
    return Status::failure(ErrorCode::rejected, "gripper width must be a finite, non-negative number of metres");
  }
  if (command.kind == twin::GripperCommand::Kind::open) {
    const std::optional<std::string> released = world_->heldObject();
    world_->detachObject();
    setWidth(command.width);
    if (released) {
      const twin::SettleReport settle = world_->settle(options_.settle);
      clock_ += settle.simulated_time;
      if (options_.release_slip_distance != 0.0) slip(*released);
    }
    return Status::success();
  }
  // Close: whatever lies across the TCP between the fingers is grasped.
  const std::string& tip = world_->scene().robot.arm_tip_link;
  const twin::Pose X_W_tcp = world_->linkPose(tip) * world_->scene().robot.tool_offset;
  const Eigen::Vector3d across = X_W_tcp.linear().col(1) * (0.5 * spec.max_width + options_.grasp_capture_distance);
  const twin::RayHit hit =
      world_->castRay(X_W_tcp.translation() + across, X_W_tcp.translation() - across, world_->robotBodyNames());
  const std::string prefix = "object/";
  if (hit.hit() && hit.body.rfind(prefix, 0) == 0) {
    world_->attachObject(hit.body.substr(prefix.size()), tip);
    setWidth(command.width);
  } else {
    setWidth(0.0);  // closed on nothing
  }
  return Status::success();
}

}  // namespace tandem::hw
