#include <tandem/planner/collision/arm_checker.hpp>

#include <algorithm>

namespace tandem::planner {

ArmChecker::ArmChecker(twin::World& world, const KinematicChain& chain,
                       std::vector<std::pair<std::string, std::string>> skipped_link_pairs)
    : world_(world), chain_(chain), skipped_(std::move(skipped_link_pairs)) {}

ArmChecker::~ArmChecker() = default;

void ArmChecker::setArm(const Eigen::VectorXd& q) { world_.setJointPositions(chain_.toJointPositions(q)); }

void ArmChecker::setGripperWidth(double width) {
  const twin::GripperSpec& g = world_.scene().robot.gripper;
  const double w = std::clamp(width, 0.0, g.max_width);
  twin::JointPositions fingers;
  // Each finger joint moves one pad by half the opening.
  for (const auto& name : g.finger_joints) fingers[name] = 0.5 * w;
  if (!fingers.empty()) world_.setJointPositions(fingers);
}

void ArmChecker::setIgnored(std::set<std::string> bodies) {
  if (bodies == ignored_) return;
  ignored_ = std::move(bodies);
  query_.reset();
}

void ArmChecker::setMargin(double margin) {
  if (margin == margin_) return;
  margin_ = margin;
  query_.reset();
}

twin::RobotCollisionQuery& ArmChecker::query() {
  if (!query_) {
    twin::RobotCollisionQuerySpec spec;
    spec.joints = chain_.jointNames();
    spec.skipped_link_pairs = skipped_;
    spec.ignore = ignored_;
    spec.margin = margin_;
    query_ = std::make_unique<twin::RobotCollisionQuery>(world_, std::move(spec));
  }
  return *query_;
}

bool ArmChecker::valid(const Eigen::VectorXd& q) {
  if (!chain_.withinLimits(q, 1e-6)) return false;
  return !query().inCollision(q);
}

std::optional<std::pair<std::string, std::string>> ArmChecker::firstCollision(const Eigen::VectorXd& q) {
  if (!chain_.withinLimits(q, 1e-6)) {
    for (int i = 0; i < chain_.dof(); ++i) {
      if (q[i] < chain_.lowerLimits()[i] - 1e-6 || q[i] > chain_.upperLimits()[i] + 1e-6) {
        return std::make_pair(std::string("limits"), chain_.jointNames()[static_cast<std::size_t>(i)]);
      }
    }
    return std::make_pair(std::string("limits"), std::string("dimension"));
  }
  return query().firstCollision(q);
}

std::vector<twin::Contact> ArmChecker::contacts(const Eigen::VectorXd& q) {
  setArm(q);
  return world_.robotContacts(margin_, ignored_);
}

}  // namespace tandem::planner
