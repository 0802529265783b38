#include <tandem/planner/collision/collision_checker.hpp>

namespace tandem::planner {

CollisionChecker::CollisionChecker(const twin::World& world, const KinematicChain& chain,
                                   std::shared_ptr<const NeverCollidingPairs> pairs)
    : world_(world.clone()), chain_(std::make_unique<const KinematicChain>(chain)), pairs_(std::move(pairs)) {
  arm_ = std::make_unique<ArmChecker>(
      *world_, *chain_, pairs_ ? pairs_->linkPairs() : std::vector<std::pair<std::string, std::string>>{});
}

CollisionChecker::~CollisionChecker() = default;

std::unique_ptr<CollisionChecker> CollisionChecker::clone() const {
  auto copy = std::make_unique<CollisionChecker>(*world_, *chain_, pairs_);
  copy->arm_->setIgnored(arm_->ignored());
  copy->arm_->setMargin(arm_->margin());
  return copy;
}

}  // namespace tandem::planner
