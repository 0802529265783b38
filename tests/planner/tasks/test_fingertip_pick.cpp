// make_accessible picks and places low objects: a 3 cm box and a 2.5 cm slab
// with the Panda hand, and a 2 cm box with a hand whose TCP sits deep between
// its pads, which only a fingertip grasp can take off the table.
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

constexpr double kTableTop = 0.74;  // m, the demo scene's table

class FingertipPickTest : public ::testing::Test {
 protected:
  // The demo scene (a seated alice, the table and the box support) with one
  // box-shaped object of `size` (m) lying on the table where the demo's
  // small box stands, its long side along world y; the robot's TCP at
  // X_tip_tool from its tip link (the demo's: the identity).
  void build(const Eigen::Vector3d& size, tp::PlannerOptions options = {},
             const tt::Pose& X_tip_tool = tt::Pose::Identity()) {
    scenario_ = tandem_test::demoScenario();
    tt::Scene& scene = scenario_.scene;
    scene.robot.tool_offset = X_tip_tool;
    scene.objects = {tandem_test::boxObject(
        "flat", size, 0.1,
        tt::makePose({0.45, -0.02, kTableTop + 0.5 * size.z() + 0.001},
                     Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()))))};
    world_ = std::make_unique<tt::World>(scene);
    world_->settle();
    planner_ = std::make_unique<tp::Planner>(scene, std::move(options));
  }

  tp::PlanResult plan() {
    tp::TaskRequest r;
    r.task = "make_accessible";
    r.object = "flat";
    r.human = "alice";
    r.seed = 7;
    return planner_->plan(r, *world_);
  }

  // As the make_accessible tests check: alice reaches the COM with her arm
  // alone, the top stays upright, and the object rests on the support the plan names.
  void expectAccessible(const tp::Plan& p) const {
    const tt::ObjectSpec& obj = scenario_.scene.objects.front();
    const tt::HumanFrames f = tt::humanFrames(*scenario_.scene.findHuman("alice"));
    const Eigen::Vector3d com = p.X_W_place * obj.com;
    EXPECT_LE(std::min((f.shoulders[0] - com).norm(), (f.shoulders[1] - com).norm()), f.arm_length);
    EXPECT_GT((p.X_W_place.linear() * obj.top).z(), std::cos(10.0 * M_PI / 180.0));
    bool on_named_top = false;
    for (const auto& top : world_->supportTops()) {
      if (top.body != p.support) continue;
      tt::World probe(scenario_.scene);
      probe.setObjectPose("flat", p.X_W_place);
      on_named_top = on_named_top || std::abs(probe.objectBottomZ("flat") - top.z) < 0.005;
    }
    EXPECT_TRUE(on_named_top) << p.support;
  }

  tt::Scenario scenario_;
  std::unique_ptr<tt::World> world_;
  std::unique_ptr<tp::Planner> planner_;
};

// The Panda with its TCP moved 2 cm back into the hand, 2.9 cm behind the
// fingertips (the URDF's panda_hand_tcp is 0.9 cm behind them), as on hands
// whose TCP is the middle of long pads; the grasps' hand model says so.
const tt::Pose kDeepTcp = tt::makePose({0.0, 0.0, -0.02});
// 2 cm high: even from 45° above its top edge the deep TCP's full-depth
// fingers reach 2.05 cm down, through the table.
const Eigen::Vector3d kLowBox{0.06, 0.06, 0.02};
tp::PlannerOptions deepTcpOptions() {
  tp::PlannerOptions o;
  o.gripper.tcp_to_tip = 0.029;
  return o;
}

// m, world: the lowest fingertip corner of the box-model hand (GripperGeometry)
// at X_W_tool, opened to `opening` (m).
double lowestFingertipZ(const tp::GripperGeometry& g, const tt::Pose& X_W_tool, double opening) {
  double lowest = 1e9;
  for (const double x : {-0.5 * g.finger_width, 0.5 * g.finger_width}) {
    for (const double y :
         {-0.5 * opening - g.finger_thickness, -0.5 * opening, 0.5 * opening, 0.5 * opening + g.finger_thickness}) {
      lowest = std::min(lowest, (X_W_tool * Eigen::Vector3d(x, y, g.tcp_to_tip)).z());
    }
  }
  return lowest;
}

}  // namespace

TEST_F(FingertipPickTest, PandaPicksAndPlacesAThreeCentimetreBox) {
  build({0.06, 0.06, 0.03});
  const tp::PlanResult r = plan();
  ASSERT_TRUE(r.ok()) << r.reason;
  expectAccessible(*r.plan);
}

TEST_F(FingertipPickTest, PandaPicksAndPlacesASlabLyingFlat) {
  build({0.14, 0.07, 0.025});  // the 7 cm side fits the 8 cm opening
  const tp::PlanResult r = plan();
  ASSERT_TRUE(r.ok()) << r.reason;
  expectAccessible(*r.plan);
  EXPECT_NEAR(r.plan->grasp_width, 0.07, 1e-6);
}

TEST_F(FingertipPickTest, ADeepTcpHandTakesATwoCentimetreBoxByItsFingertips) {
  const tp::PlannerOptions options = deepTcpOptions();
  build(kLowBox, options, kDeepTcp);
  const tp::PlanResult r = plan();
  ASSERT_TRUE(r.ok()) << r.reason;
  const tp::Plan& p = *r.plan;
  expectAccessible(p);
  // The grasp is one of the knowledge's fingertip grasps, with at least the
  // minimum of pad on the box, and at most its 2 cm height less the
  // clearance (to one probe row, depth_step).
  const tp::ObjectKnowledge& k = planner_->knowledge(scenario_.scene.objects.front());
  const auto it = std::find_if(k.fingertip_grasps.begin(), k.fingertip_grasps.end(), [&](const tp::GripperGrasp& g) {
    return g.X_object_tool.isApprox(p.X_object_tool, 1e-12);
  });
  ASSERT_NE(it, k.fingertip_grasps.end());
  // The plan says so: the index past the full-depth grasps, the pad depth.
  EXPECT_TRUE(p.grasp_fingertip);
  ASSERT_TRUE(p.grasp_index.has_value());
  EXPECT_EQ(*p.grasp_index, k.grasps.size() + static_cast<std::size_t>(it - k.fingertip_grasps.begin()));
  ASSERT_TRUE(p.grasp_depth.has_value());
  EXPECT_DOUBLE_EQ(*p.grasp_depth, it->depth);
  EXPECT_GE(it->depth, options.grasps.fingertip_min_depth);
  EXPECT_LE(it->depth, kLowBox.z() - options.grasps.fingertip_clearance + options.grasps.depth_step);
  // Its fingertips stay the clearance above the table at the pick (to 1 mm:
  // the box settled on the table), and above the support at the placement.
  const double opening = p.grasp_width + options.grasps.clearance;
  const double tips_at_pick = lowestFingertipZ(options.gripper, world_->objectPose("flat") * p.X_object_tool, opening);
  EXPECT_GE(tips_at_pick, kTableTop + options.grasps.fingertip_clearance - 1e-3);
  double support_z = -1.0;
  for (const auto& top : world_->supportTops()) {
    if (top.body == p.support) support_z = top.z;
  }
  EXPECT_GE(lowestFingertipZ(options.gripper, p.X_W_place * p.X_object_tool, opening),
            support_z + options.grasps.fingertip_clearance - 1e-3);
}

TEST_F(FingertipPickTest, WithoutFingertipGraspsTheDeepTcpHandCannotPickIt) {
  tp::PlannerOptions options = deepTcpOptions();
  options.grasps.fingertip_min_depth = 1.0;  // m: no grasp has a metre of pad on the box
  build(kLowBox, options, kDeepTcp);
  EXPECT_TRUE(planner_->knowledge(scenario_.scene.objects.front()).fingertip_grasps.empty());
  const tp::PlanResult r = plan();
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("collision at the grasp"), std::string::npos) << r.reason;
}
