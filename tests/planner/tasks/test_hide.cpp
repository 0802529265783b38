// hide (Pandey et al. 2012, §IV "Hide an object from the human",
// §V Fig. 10): the object on a support top where the human does not see it,
// upright when that hides it, else laid down ("upright" relaxed), searched
// with the constraint hierarchy. The scene is scenarios/hide_two.yaml: a
// child at the table, a low box between her and the robot.
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/asset_resolver.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

/// hide_two.yaml, loaded with the assets of scenarios/.
tt::Scenario hideScenario() {
  const std::string dir = std::string(TANDEM_SOURCE_DIR) + "/scenarios";
  return tt::loadScenario(dir + "/hide_two.yaml", tt::AssetResolver({dir}));
}

class HideTest : public ::testing::Test {
 protected:
  void SetUp() override { scenario_ = hideScenario(); }

  void build(tp::PlannerOptions options = {}) {
    world_ = std::make_unique<tt::World>(scenario_.scene);
    world_->settle();
    planner_ = std::make_unique<tp::Planner>(scenario_.scene, options);
  }

  static tp::TaskRequest request(const std::string& object) {
    tp::TaskRequest r;
    r.task = "hide";
    r.object = object;
    r.human = "alice";
    r.seed = 7;
    return r;
  }

  /// The object's visible fraction from alice's eye with it at X (world),
  /// rendered afresh in a world that has everything else where it is now.
  double visibleFractionAt(const std::string& object, const tt::Pose& X) const {
    tt::World probe(scenario_.scene);
    for (const auto& o : scenario_.scene.objects) probe.setObjectPose(o.name, world_->objectPose(o.name));
    probe.setObjectPose(object, X);
    tt::HumanSpec alice = *scenario_.scene.findHuman("alice");
    alice.pose = probe.humanPose("alice");
    tp::VisibilityScorer scorer(probe.drawList());
    return scorer.score(tp::visibilityTarget(scenario_.scene, object), X, tp::eyeCamera(alice)).visible_fraction;
  }

  /// rad between the object's top vector at X and world up.
  double topTilt(const std::string& object, const tt::Pose& X) const {
    const Eigen::Vector3d top = X.linear() * scenario_.scene.findObject(object)->top;
    return std::acos(std::clamp(top.z(), -1.0, 1.0));
  }

  static const tp::StageReport& stageNamed(const tp::PlanResult& r, const std::string& name) {
    for (const auto& s : r.stages) {
      if (s.name == name) return s;
    }
    throw std::runtime_error("no stage " + name);
  }

  tt::Scenario scenario_;
  std::unique_ptr<tt::World> world_;
  std::unique_ptr<tp::Planner> planner_;
};

const std::vector<std::string> kStages{"orientations_PO", "upright",           "places_PL",  "unseen_PL",
                                       "placement_poses", "visibility_render", "grasps_GL",  "ik_pick",
                                       "ik_place",        "path_approach",     "path_return"};

}  // namespace

TEST_F(HideTest, HidesTheFlatBoxUprightBehindTheLowBox) {
  build();
  const tp::PlanResult r = planner_->plan(request("small_box"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  const tp::Plan& p = *r.plan;
  EXPECT_EQ(p.task, "hide");
  EXPECT_EQ(p.support, "support/table");
  EXPECT_TRUE(p.relaxed.empty());
  EXPECT_LT(topTilt("small_box", p.X_W_place), 10.0 * M_PI / 180.0 + 1e-9);
  EXPECT_NEAR(p.upright_error, topTilt("small_box", p.X_W_place), 1e-6);
  // Behind the box (x 0.585…0.705, y ±0.20) as seen from alice (x 1.35).
  EXPECT_LT(p.X_W_place.translation().x(), 0.585);
  EXPECT_LT(std::abs(p.X_W_place.translation().y()), 0.20);
  // Hidden in a fresh render, as the plan says.
  ASSERT_TRUE(p.visible_fraction.has_value());
  const double rendered = visibleFractionAt("small_box", p.X_W_place);
  EXPECT_LE(rendered, 0.05);
  EXPECT_NEAR(rendered, *p.visible_fraction, 0.02);
  ASSERT_TRUE(p.visibility_score.has_value());
  EXPECT_LE(*p.visibility_score, *p.visible_fraction);  // N_obj / N_FOV ≤ N_obj / N_alone
  // The map does not see its centre of mass at effort none.
  EXPECT_NE(p.effort_see, "none");
  std::vector<std::string> names;
  for (const auto& s : r.stages) names.push_back(s.name);
  EXPECT_EQ(names, kStages);
  EXPECT_FALSE(p.actions.empty());
  EXPECT_GT(r.expensive_checks, 0u);
}

TEST_F(HideTest, LaysTheStandingBookDownWhenNoUprightPlacementHidesIt) {
  build();
  const tp::PlanResult r = planner_->plan(request("book"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  const tp::Plan& p = *r.plan;
  EXPECT_EQ(p.relaxed, std::vector<std::string>{"upright"});
  EXPECT_GT(topTilt("book", p.X_W_place), 45.0 * M_PI / 180.0);
  EXPECT_LE(visibleFractionAt("book", p.X_W_place), 0.05);
  // Standing, the book (10 cm) shows over the 7.5 cm box everywhere the map
  // hides its centre of mass: the render rejected every upright pose.
  const tp::StageReport& upright = stageNamed(r, "upright");
  EXPECT_GT(upright.rejections.at("tilts its top more than 10° from upright"), 0u);
  const tp::StageReport& render = stageNamed(r, "visibility_render");
  EXPECT_GT(render.rejections.at("shows more than 0.05 of the object to alice's eye"), 0u);
}

TEST_F(HideTest, NowhereToHideNamesTheHumanAndTheMapStage) {
  // Without the box and the book nothing on the table blocks alice's view.
  std::erase_if(scenario_.scene.supports, [](const tt::SupportSpec& s) { return s.name == "box"; });
  std::erase_if(scenario_.scene.objects, [](const tt::ObjectSpec& o) { return o.name == "book"; });
  build();
  const tp::PlanResult r = planner_->plan(request("small_box"), *world_);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("every place on table is seen by alice at effort none"), std::string::npos) << r.reason;
  const tp::StageReport& unseen = stageNamed(r, "unseen_PL");
  EXPECT_GT(unseen.in, 0u);
  EXPECT_EQ(unseen.out, 0u);
  EXPECT_EQ(stageNamed(r, "visibility_render").in, 0u);  // nothing was rendered
}

TEST_F(HideTest, AHigherEffortLevelHidesFromMore) {
  build();
  tp::TaskRequest req = request("small_box");
  const tp::PlanResult none = planner_->plan(req, *world_);
  req.hide.effort = tp::EffortLevel::displacement;
  const tp::PlanResult all = planner_->plan(req, *world_);
  ASSERT_TRUE(none.ok()) << none.reason;
  // Walking about, alice sees every place on the table but a few cells
  // hugging the box, and those are within min_clearance of it.
  ASSERT_FALSE(all.ok());
  EXPECT_NE(all.reason.find("every place hidden from alice at effort displacement is too close to box"),
            std::string::npos)
      << all.reason;
  EXPECT_GT(stageNamed(all, "unseen_PL").rejections.size(), 0u);
  EXPECT_GT(stageNamed(all, "unseen_PL").in - stageNamed(all, "unseen_PL").out,
            stageNamed(none, "unseen_PL").in - stageNamed(none, "unseen_PL").out);
}

TEST_F(HideTest, FlatSearchGivesTheSamePlan) {
  tp::TaskRequest req = request("small_box");
  req.hide.grid_step = 0.08;
  req.hide.yaw_step = M_PI;
  req.hide.motion.max_grasps = 4;
  build();
  const tp::PlanResult staged = planner_->plan(req, *world_);
  tp::PlannerOptions flat_options;
  flat_options.search = tp::SearchMode::flat;
  build(flat_options);
  const tp::PlanResult flat = planner_->plan(req, *world_);
  ASSERT_TRUE(staged.ok()) << staged.reason;
  ASSERT_TRUE(flat.ok()) << flat.reason;
  EXPECT_TRUE(staged.plan->X_W_place.isApprox(flat.plan->X_W_place, 1e-12));
  EXPECT_TRUE(staged.plan->X_object_tool.isApprox(flat.plan->X_object_tool, 1e-12));
  EXPECT_EQ(staged.plan->relaxed, flat.plan->relaxed);
  EXPECT_EQ(*staged.plan->visible_fraction, *flat.plan->visible_fraction);
  EXPECT_GT(flat.expensive_checks, staged.expensive_checks);
}

// The visible-fraction bands of the tasks, on the two ends of the scale the
// human module measures (a cube behind a wall: 0; in plain view: 1,
// VisibilityScore.VisibleFractionIsZeroBehindABoxAndOneInPlainView).
TEST(VisibleFractionBands, HideAcceptsAHiddenObjectAndMakeAccessibleOnlyASeenOne) {
  const tp::VisibleFractionBands bands;
  EXPECT_TRUE(bands.hide.contains(0.0));
  EXPECT_FALSE(bands.hide.contains(1.0));
  EXPECT_FALSE(bands.make_accessible.contains(0.0));
  EXPECT_TRUE(bands.make_accessible.contains(1.0));
}
