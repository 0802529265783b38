// The first make_accessible planner on the demo scene.
#include <tandem/planner/human/alignment.hpp>
#include <tandem/planner/human/mightability_map.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <gtest/gtest.h>

#include <set>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

class MakeAccessibleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = tt::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/make_accessible_three.yaml", {});
    world_ = std::make_unique<tt::World>(scenario_.scene);
    world_->settle();
    planner_ = std::make_unique<tp::Planner>(scenario_.scene);
  }

  tp::TaskRequest request(const std::string& object) const {
    tp::TaskRequest r;
    r.task = "make_accessible";
    r.object = object;
    r.human = "alice";
    r.seed = 7;
    return r;
  }

  tt::HumanFrames alice() const { return tt::humanFrames(*scenario_.scene.findHuman("alice")); }

  tt::Scenario scenario_;
  std::unique_ptr<tt::World> world_;
  std::unique_ptr<tp::Planner> planner_;
};

}  // namespace

TEST_F(MakeAccessibleTest, PlacesTheMugWithinReachOnASupportTop) {
  const tp::PlanResult r = planner_->plan(request("mug"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  const tp::Plan& p = *r.plan;
  const tt::ObjectSpec& mug = *scenario_.scene.findObject("mug");
  const Eigen::Vector3d com = p.X_W_place * mug.com;
  const tt::HumanFrames f = alice();
  EXPECT_LE(std::min((f.shoulders[0] - com).norm(), (f.shoulders[1] - com).norm()), f.arm_length);
  EXPECT_NEAR(p.reach_distance, std::min((f.shoulders[0] - com).norm(), (f.shoulders[1] - com).norm()), 1e-9);
  // The top stays upright within the task's tolerance.
  EXPECT_GT((p.X_W_place.linear() * mug.top).z(), std::cos(10.0 * M_PI / 180.0));
  // It stands just above the top of the support it names.
  bool on_named_top = false;
  for (const auto& top : world_->supportTops()) {
    if (top.body != p.support) continue;
    tt::World probe(scenario_.scene);
    probe.setObjectPose("mug", p.X_W_place);
    on_named_top = on_named_top || std::abs(probe.objectBottomZ("mug") - top.z) < 0.005;
  }
  EXPECT_TRUE(on_named_top) << p.support;
}

TEST_F(MakeAccessibleTest, ConfigurationsPutTheToolOnTheGrasp) {
  const tp::PlanResult r = planner_->plan(request("mug"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  const tp::Plan& p = *r.plan;
  const tt::Pose X_W_base = world_->linkPose(planner_->chain().baseLink());
  const tt::Pose at_place = X_W_base * planner_->chain().toolPose(p.q_place);
  const tt::Pose wanted = p.X_W_place * p.X_object_tool;
  EXPECT_LT((at_place.translation() - wanted.translation()).norm(), 1e-3);
  const tt::Pose at_grasp = X_W_base * planner_->chain().toolPose(p.q_grasp);
  const tt::Pose grasp_wanted = world_->objectPose("mug") * p.X_object_tool;
  EXPECT_LT((at_grasp.translation() - grasp_wanted.translation()).norm(), 1e-3);
  EXPECT_TRUE(planner_->chain().withinLimits(p.q_place, 1e-9));
}

TEST_F(MakeAccessibleTest, ReportsEveryStageInHierarchyOrder) {
  const tp::PlanResult r = planner_->plan(request("bottle"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  // The constraint hierarchy's stages, in search order (places outermost,
  // so the first feasible plan is the least-stretch place of the least
  // effort level); ik_pick is its own stage, path_carry follows ik_place
  // since both come from one placement-motion check, and the physics settle
  // comes before the last paths.
  std::vector<std::string> names;
  for (const auto& s : r.stages) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"support_grid", "places_PL", "orientations_PO", "upright",
                                             "placement_poses", "grasps_GL", "ik_pick", "ik_place", "path_carry",
                                             "settle", "path_approach", "path_return"}));
  const std::set<std::string> generators{"support_grid", "orientations_PO", "grasps_GL"};
  for (const auto& s : r.stages) {
    if (!generators.count(s.name)) { EXPECT_LE(s.out, s.in) << s.name; }
    EXPECT_GT(s.in, 0u) << s.name;  // the answer passed every stage
  }
  // The answering level is the plan's effort; the expensive checks are counted.
  EXPECT_EQ(r.plan->effort, "arm");
  EXPECT_GE(r.expensive_checks, 4u);
  // Actions in the order the paper's pick-and-place consists of.
  std::vector<std::string> actions;
  for (const auto& a : r.plan->actions) actions.push_back(a.name);
  EXPECT_EQ(actions, (std::vector<std::string>{"open", "approach", "grasp", "lift", "carry", "place", "release",
                                               "retreat", "return"}));
}

TEST_F(MakeAccessibleTest, SameSeedSamePlan) {
  const tp::PlanResult a = planner_->plan(request("small_box"), *world_);
  tp::Planner fresh(scenario_.scene);
  const tp::PlanResult b = fresh.plan(request("small_box"), *world_);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(a.plan->X_W_place.isApprox(b.plan->X_W_place, 1e-12));
  EXPECT_EQ(a.plan->q_grasp, b.plan->q_grasp);
  EXPECT_EQ(a.plan->q_place, b.plan->q_place);
}

TEST_F(MakeAccessibleTest, TheBeliefWorldIsNotChangedByPlanning) {
  const tt::Snapshot before = world_->snapshot();
  (void)planner_->plan(request("mug"), *world_);
  const tt::Snapshot after = world_->snapshot();
  EXPECT_EQ(before.joints, after.joints);
  for (const auto& [name, X] : before.objects) EXPECT_TRUE(X.isApprox(after.objects.at(name), 1e-12)) << name;
}

TEST_F(MakeAccessibleTest, AHumanOutOfReachIsExplainedNotThrown) {
  tt::Pose far = world_->humanPose("alice");
  far.translation().x() += 3.0;
  world_->setHumanPose("alice", far);
  const tp::PlanResult r = planner_->plan(request("mug"), *world_);
  EXPECT_FALSE(r.ok());
  // The failure sentence names the places the human's map rejects...
  EXPECT_NE(r.reason.find("every place on a support top at effort 'arm' is out of the human's reach"),
            std::string::npos)
      << r.reason;
  // ...and the report shows places_PL as the stage that emptied: it received
  // every grid place, kept none, and no later stage ran.
  ASSERT_EQ(r.stages.size(), 12u);
  ASSERT_EQ(r.stages[1].name, "places_PL");
  EXPECT_GT(r.stages[1].in, 0u);
  EXPECT_EQ(r.stages[1].out, 0u);
  EXPECT_GT(r.stages[1].rejections.at("is out of the human's reach"), 0u);
  for (std::size_t k = 2; k < r.stages.size(); ++k) EXPECT_EQ(r.stages[k].in, 0u) << r.stages[k].name;
  EXPECT_EQ(r.expensive_checks, 0u);
}

// Every task the scenario loader accepts has a planner; another name is misuse.
TEST_F(MakeAccessibleTest, UnknownTaskIsMisuse) {
  tp::TaskRequest r = request("mug");
  r.task = "juggle";
  try {
    (void)planner_->plan(r, *world_);
    FAIL() << "an unknown task must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown task 'juggle'"), std::string::npos) << e.what();
  }
}

TEST_F(MakeAccessibleTest, UnknownObjectIsMisuse) {
  EXPECT_THROW((void)planner_->plan(request("teapot"), *world_), std::invalid_argument);
}

TEST_F(MakeAccessibleTest, ThePlaceIsSeenAndReachedAtTheEffortThePlanNames) {
  const tp::PlanResult r = planner_->plan(request("mug"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.plan->effort, "arm");
  // The human's map (the mug itself ignored: it is the object being moved)
  // says the mug's centre of mass at its new place is seen with at most a
  // head turn and reached with the arm alone.
  tp::MightabilityOptions o;
  o.ignore = {tt::objectBody("mug")};
  const auto map = tp::MightabilityMap::forHuman(*world_, "alice", {}, o);
  const Eigen::Vector3d com = r.plan->X_W_place * scenario_.scene.findObject("mug")->com;
  ASSERT_TRUE(map.leastAt(tp::Ability::see, com).has_value());
  EXPECT_LE(*map.leastAt(tp::Ability::see, com), tp::EffortLevel::arm_or_head);
  EXPECT_EQ(map.leastAt(tp::Ability::reach, com), tp::EffortLevel::arm_or_head);
  // The plan names both levels as the map gives them.
  EXPECT_EQ(r.plan->effort_see, tp::effortName(tp::Ability::see, *map.leastAt(tp::Ability::see, com)));
  EXPECT_EQ(r.plan->effort_reach, "arm");
}

TEST_F(MakeAccessibleTest, AHumanSittingBackNeedsTheTorso) {
  // 45 cm further back, the arm alone reaches no place on the table, but
  // leaning forward does: the least effort is the torso.
  tt::Pose back = world_->humanPose("alice");
  back.translation().x() += 0.45;
  world_->setHumanPose("alice", back);
  const tp::PlanResult r = planner_->plan(request("mug"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.plan->effort, "torso");
  const tt::HumanFrames f = tt::humanFrames([&] {
    tt::HumanSpec h = *scenario_.scene.findHuman("alice");
    h.pose = back;
    return h;
  }());
  EXPECT_GT(r.plan->reach_distance, f.arm_length);  // out of the seated arm's reach
}

TEST_F(MakeAccessibleTest, FailureNamesTheEffortLevelsTried) {
  tt::Pose far = world_->humanPose("alice");
  far.translation().x() += 3.0;
  world_->setHumanPose("alice", far);
  const tp::PlanResult r = planner_->plan(request("mug"), *world_);
  ASSERT_FALSE(r.ok());
  // One clause per effort level, least first, each naming its level.
  std::size_t at = 0;
  for (const char* level : {"'arm'", "'torso'", "'whole_body'", "'displacement'"}) {
    const std::size_t next = r.reason.find(std::string("at effort ") + level + " is out of the human's reach", at);
    ASSERT_NE(next, std::string::npos) << level << ": " << r.reason;
    at = next;
  }
}

TEST_F(MakeAccessibleTest, ACrowdedLevelIsExplainedByThePosesItRejects) {
  // Every other body within 2 m: no placement pose at any level keeps the
  // clearance, so the sentence names the placement poses and the level.
  tp::TaskRequest req = request("mug");
  req.make_accessible.min_clearance = 2.0;
  const tp::PlanResult r = planner_->plan(req, *world_);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("every upright pose of the mug at a place accessible with 'arm' effort is too close to "),
            std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("(under 200 cm)"), std::string::npos) << r.reason;
  EXPECT_EQ(r.expensive_checks, 0u);  // no motion was planned
}

TEST_F(MakeAccessibleTest, MaxTripletsCapsThePosesTriedPerLevel) {
  // The default plan's pose is the n-th that passed placement_poses at its
  // level (the lazy search stops there), so a cap of n keeps the plan...
  const tp::PlanResult all = planner_->plan(request("mug"), *world_);
  ASSERT_TRUE(all.ok()) << all.reason;
  ASSERT_EQ(all.plan->effort, "arm");  // the first level: its counts are the report's
  const auto poses = [](const tp::PlanResult& r) {
    for (const auto& s : r.stages) {
      if (s.name == "placement_poses") return s;
    }
    return tp::StageReport("missing");
  };
  const std::size_t n = poses(all).out;
  ASSERT_GE(n, 2u);  // the scene makes the first pose fail the motion checks
  tp::TaskRequest req = request("mug");
  req.make_accessible.max_triplets = n;
  const tp::PlanResult capped = planner_->plan(req, *world_);
  ASSERT_TRUE(capped.ok()) << capped.reason;
  EXPECT_EQ(capped.plan->X_W_place.matrix(), all.plan->X_W_place.matrix());
  EXPECT_EQ(capped.plan->grasp_index, all.plan->grasp_index);
  // ...and a cap of n - 1 cuts it off at that level: the n-th pose is rejected.
  req.make_accessible.max_triplets = n - 1;
  const tp::PlanResult cut = planner_->plan(req, *world_);
  const std::string beyond = "is beyond max_triplets (" + std::to_string(n - 1) + " poses kept at this effort)";
  EXPECT_GT(poses(cut).rejections.count(beyond), 0u);
  if (cut.ok()) { EXPECT_FALSE(cut.plan->X_W_place.isApprox(all.plan->X_W_place, 1e-9)); }
  // With none allowed on to the motion checks, nothing is planned at any level.
  req.make_accessible.max_triplets = 0;
  const tp::PlanResult none = planner_->plan(req, *world_);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.reason.find("is beyond max_triplets (0 poses kept at this effort)"), std::string::npos) << none.reason;
  EXPECT_EQ(none.expensive_checks, 0u);
}

TEST_F(MakeAccessibleTest, ThePhysicsSettleRejectsAPlacementThatMoves) {
  // The default plan's placement settles (it is released 2 mm above the top,
  // so it drops that far)...
  const tp::PlanResult all = planner_->plan(request("mug"), *world_);
  ASSERT_TRUE(all.ok()) << all.reason;
  const auto stageOf = [](const tp::PlanResult& r, const std::string& name) {
    for (const auto& s : r.stages) {
      if (s.name == name) return s;
    }
    return tp::StageReport("missing");
  };
  EXPECT_EQ(stageOf(all, "settle").out, 1u);
  // ...but not with no motion allowed. Only the poses up to the default
  // plan's go on (max_triplets), so the search stays short.
  tp::TaskRequest req = request("mug");
  req.make_accessible.max_triplets = stageOf(all, "placement_poses").out;
  req.make_accessible.max_settle_motion = 0.0;
  const tp::PlanResult none = planner_->plan(req, *world_);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.reason.find("every placement of the mug accessible with 'arm' effort moves "), std::string::npos)
      << none.reason;
  EXPECT_NE(none.reason.find(" when released (physics settle, limit 0 cm)"), std::string::npos) << none.reason;
  const tp::StageReport settle = stageOf(none, "settle");
  EXPECT_GT(settle.in, 0u);
  EXPECT_EQ(settle.out, 0u);
}

TEST_F(MakeAccessibleTest, AKeptMapPlansAsAFreshOne) {
  // The planner keeps alice's map for the mug from this plan...
  const tp::PlanResult first = planner_->plan(request("mug"), *world_);
  ASSERT_TRUE(first.ok()) << first.reason;
  // ...then objects move on the table (the grid, from the scene's bounds,
  // stays the same, so the kept map is updated rather than rebuilt).
  const Eigen::AlignedBox3d bounds = tp::sceneBounds(*world_);
  tt::Pose bottle = world_->objectPose("bottle");
  bottle.translation() += Eigen::Vector3d(0.20, -0.10, 0.0);
  world_->setObjectPose("bottle", bottle);
  tt::Pose box = world_->objectPose("small_box");
  box.translation() += Eigen::Vector3d(0.25, 0.05, 0.0);
  world_->setObjectPose("small_box", box);
  ASSERT_EQ(tp::sceneBounds(*world_).min(), bounds.min());
  ASSERT_EQ(tp::sceneBounds(*world_).max(), bounds.max());
  const tp::PlanResult kept = planner_->plan(request("mug"), *world_);
  tp::Planner fresh_planner(scenario_.scene);
  const tp::PlanResult fresh = fresh_planner.plan(request("mug"), *world_);
  ASSERT_TRUE(kept.ok() && fresh.ok()) << kept.reason << " / " << fresh.reason;
  EXPECT_EQ(kept.plan->X_W_place.matrix(), fresh.plan->X_W_place.matrix());
  EXPECT_EQ(kept.plan->support, fresh.plan->support);
  EXPECT_EQ(kept.plan->effort, fresh.plan->effort);
  EXPECT_EQ(kept.plan->q_grasp, fresh.plan->q_grasp);
  EXPECT_EQ(kept.plan->q_place, fresh.plan->q_place);
  ASSERT_EQ(kept.stages.size(), fresh.stages.size());
  for (std::size_t k = 0; k < kept.stages.size(); ++k) {
    EXPECT_EQ(kept.stages[k].name, fresh.stages[k].name);
    EXPECT_EQ(kept.stages[k].in, fresh.stages[k].in) << kept.stages[k].name;
    EXPECT_EQ(kept.stages[k].out, fresh.stages[k].out) << kept.stages[k].name;
  }
  // Moving the person rebuilds the kept map: still the fresh planner's plan.
  tt::Pose alice_pose = world_->humanPose("alice");
  alice_pose.translation().y() += 0.10;
  world_->setHumanPose("alice", alice_pose);
  const tp::PlanResult moved_kept = planner_->plan(request("mug"), *world_);
  const tp::PlanResult moved_fresh = tp::Planner(scenario_.scene).plan(request("mug"), *world_);
  ASSERT_EQ(moved_kept.ok(), moved_fresh.ok()) << moved_kept.reason << " / " << moved_fresh.reason;
  if (moved_kept.ok()) {
    EXPECT_EQ(moved_kept.plan->X_W_place.matrix(), moved_fresh.plan->X_W_place.matrix());
    EXPECT_EQ(moved_kept.plan->q_place, moved_fresh.plan->q_place);
  }
}

TEST_F(MakeAccessibleTest, ThePlanNamesItsGraspAndTheObjectsAlignmentFromTheEye) {
  const tp::PlanResult r = planner_->plan(request("mug"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  const tt::ObjectSpec& mug = *scenario_.scene.findObject("mug");
  const tp::ObjectKnowledge& k = planner_->knowledge(mug);
  ASSERT_TRUE(r.plan->grasp_index.has_value());
  ASSERT_LT(*r.plan->grasp_index, k.grasps.size());
  EXPECT_EQ(k.grasps[*r.plan->grasp_index].X_object_tool.matrix(), r.plan->X_object_tool.matrix());
  EXPECT_NEAR(r.plan->grasp_center_offset, (r.plan->X_object_tool.translation() - mug.com).norm(), 1e-12);
  // The angles are those of the placed mug seen from alice's eye.
  const tt::HumanSpec& alice = *scenario_.scene.findHuman("alice");
  const tp::AlignmentAngles a = tp::objectAlignment(mug, r.plan->X_W_place, tt::humanFrames(alice).X_W_eye);
  ASSERT_TRUE(r.plan->front_angle.has_value() && r.plan->top_angle.has_value());
  EXPECT_NEAR(*r.plan->front_angle, a.front_angle, 1e-12);
  EXPECT_NEAR(*r.plan->top_angle, a.top_angle, 1e-12);
  // Upright within 10°: the top is at most that far from the eye's up seen
  // at the object, plus the line of sight's tilt (alice sits, the mug is low).
  EXPECT_LT(*r.plan->top_angle, 60.0 * M_PI / 180.0);
  EXPECT_FALSE(r.plan->visibility_score.has_value());  // make_accessible does not render
}
