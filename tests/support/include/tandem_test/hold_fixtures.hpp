#pragma once
// Fixtures for the show and give tests (tests/planner/test_show.cpp,
// test_give.cpp): the scene of scenarios/show_horse.yaml or give_bottle.yaml,
// and the visible fraction of a held object re-rendered from the human's eye with
// the robot drawn at the hold configuration.
// Requires TANDEM_SOURCE_DIR (tests/CMakeLists.txt defines it).
#include <tandem/planner/collision/arm_checker.hpp>
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/planner/kinematics/kinematic_chain.hpp>
#include <tandem/planner/tasks/plan.hpp>
#include <tandem/twin/asset_resolver.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <gtest/gtest.h>

#include <string>

#ifndef TANDEM_SOURCE_DIR
#error "hold_fixtures.hpp needs TANDEM_SOURCE_DIR (set by tests/CMakeLists.txt)"
#endif

namespace tandem_test {

/// scenarios/<name>, with assets resolved from scenarios/.
inline tandem::twin::Scenario scenarioFile(const std::string& name) {
  const std::string dir = std::string(TANDEM_SOURCE_DIR) + "/scenarios";
  return tandem::twin::loadScenario(dir + "/" + name, tandem::twin::AssetResolver({dir}));
}

/// The scores of `plan`'s object where the plan leaves it, rendered from
/// `human`'s eye in a clone of `world` with the arm at plan.q_place, the
/// gripper closed to the grasp width and the object at plan.X_W_place.
inline tandem::planner::VisibilityScore heldObjectVisibility(const tandem::twin::World& world,
                                                             const tandem::planner::KinematicChain& chain,
                                                             const tandem::planner::Plan& plan,
                                                             const std::string& human) {
  std::unique_ptr<tandem::twin::World> w = world.clone();
  tandem::planner::ArmChecker arm(*w, chain);
  arm.setArm(plan.q_place);
  arm.setGripperWidth(plan.grasp_width);
  w->setObjectPose(plan.object, plan.X_W_place);
  tandem::planner::VisibilityScorer scorer(w->drawList());
  const tandem::twin::HumanSpec& h = *w->scene().findHuman(human);
  tandem::twin::HumanSpec at = h;
  at.pose = w->humanPose(human);
  return scorer.score(tandem::planner::visibilityTarget(w->scene(), plan.object), plan.X_W_place,
                      tandem::planner::eyeCamera(at));
}

}  // namespace tandem_test
