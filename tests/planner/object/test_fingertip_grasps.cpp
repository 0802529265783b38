// Fingertip grasps: full-depth grasps backed off along their approach so the
// hand clears the support of a low object, ranked after the full-depth ones.
#include <tandem/planner/object/fingertip_grasps.hpp>
#include <tandem/planner/object/object_knowledge.hpp>
#include <tandem_test/mesh_fixtures.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>

namespace {

namespace tp = tandem::planner;
using tandem::twin::TriangleMesh;

// A hand whose TCP sits 2.5 cm behind its fingertips (deep between long
// pads): at full depth its fingers reach 2.5 cm below the contacts, so no
// top-down grasp of a 3 cm box keeps them 5 mm (the default clearance) off the table.
tp::GripperGeometry deepTcpHand() {
  tp::GripperGeometry g;
  g.tcp_to_tip = 0.025;
  g.pad_length = 0.045;
  return g;
}

// The lowest fingertip corner of the hand at X opened to `opening`, as its
// height (m) above the plane z = plane_z of the object frame: computed here
// from the documented finger boxes, not with the library's helpers.
double lowestFingertipAbove(const tp::GripperGeometry& g, const tandem::twin::Pose& X, double opening, double plane_z) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const double x : {-0.5 * g.finger_width, 0.5 * g.finger_width}) {
    for (const double side : {-1.0, 1.0}) {
      for (const double across : {0.5 * opening, 0.5 * opening + g.finger_thickness}) {
        lowest = std::min(lowest, (X * Eigen::Vector3d(x, side * across, g.tcp_to_tip)).z() - plane_z);
      }
    }
  }
  return lowest;
}

const tp::StablePlacement& restingOnBottom(const std::vector<tp::StablePlacement>& placements) {
  return *std::find_if(placements.begin(), placements.end(),
                       [](const tp::StablePlacement& p) { return p.contact_normal.z() < -0.999; });
}

class FingertipGraspsOfAFlatBox : public ::testing::Test {
 protected:
  const Eigen::Vector3d size_{0.06, 0.06, 0.03};  // m, lying on its 6 × 6 cm face
  const TriangleMesh box_ = tandem_test::boxMesh(size_);
  const tp::GripperGeometry hand_ = deepTcpHand();
  const tp::GraspOptions options_;
  const std::vector<tp::GripperGrasp> full_ = tp::computeGripperGrasps(box_, Eigen::Vector3d::Zero(), hand_, options_);
  const std::vector<tp::StablePlacement> placements_ = tp::computeStablePlacements(box_, Eigen::Vector3d::Zero());
};

}  // namespace

TEST_F(FingertipGraspsOfAFlatBox, NoFullDepthTopDownGraspKeepsTheClearanceFromTheTable) {
  const double bottom = -0.5 * size_.z();
  int top_down = 0;
  for (const auto& g : full_) {
    EXPECT_FALSE(g.fingertip);
    if (g.X_object_tool.linear().col(2).z() > -0.999) continue;
    ++top_down;
    EXPECT_LT(lowestFingertipAbove(hand_, g.X_object_tool, g.width + options_.clearance, bottom),
              options_.fingertip_clearance);
  }
  EXPECT_GT(top_down, 0);
}

TEST_F(FingertipGraspsOfAFlatBox, FingertipsStopTheClearanceAboveTheSupportWithThePadsOnTheBox) {
  const auto tips = tp::computeFingertipGrasps(box_, Eigen::Vector3d::Zero(), full_, placements_, hand_, options_);
  const double bottom = -0.5 * size_.z();
  const double spacing = hand_.pad_length / std::ceil(hand_.pad_length / options_.depth_step - 1e-9);
  int top_down = 0;
  for (const auto& f : tips) {
    EXPECT_TRUE(f.fingertip);
    EXPECT_GE(f.depth, options_.fingertip_min_depth);
    EXPECT_GT(f.antipodal_quality, 0.0);
    if (f.support_normal.z() > -0.999) continue;  // made for another resting face
    const Eigen::Vector3d approach = f.X_object_tool.linear().col(2);
    EXPECT_GT(approach.dot(f.support_normal), 0.0);
    const double above = lowestFingertipAbove(hand_, f.X_object_tool, f.width + options_.clearance, bottom);
    EXPECT_GE(above, options_.fingertip_clearance - 1e-9);
    EXPECT_NEAR(tp::handHeightAboveFacet(box_, restingOnBottom(placements_), hand_, f.X_object_tool,
                                         f.width + options_.clearance),
                options_.fingertip_clearance, 1e-9);
    if (approach.z() > -0.999) continue;
    ++top_down;
    // Straight down: the tips stop exactly 5 mm above the table, and the
    // pads lie along the box's side walls from there up to its top (2.5 cm,
    // to one probe row), pinching its 6 cm width.
    EXPECT_NEAR(above, options_.fingertip_clearance, 1e-9);
    EXPECT_NEAR(f.depth, size_.z() - options_.fingertip_clearance, spacing + 1e-9);
    EXPECT_NEAR(f.width, 0.06, 1e-9);
  }
  EXPECT_GT(top_down, 0);
  for (std::size_t i = 1; i < tips.size(); ++i) EXPECT_GE(tips[i - 1].score, tips[i].score);
}

TEST_F(FingertipGraspsOfAFlatBox, EachIsAFullDepthGraspBackedOffAlongItsApproach) {
  const auto tips = tp::computeFingertipGrasps(box_, Eigen::Vector3d::Zero(), full_, placements_, hand_, options_);
  ASSERT_FALSE(tips.empty());
  for (const auto& f : tips) {
    const bool found = std::any_of(full_.begin(), full_.end(), [&](const tp::GripperGrasp& g) {
      if (!g.X_object_tool.linear().isApprox(f.X_object_tool.linear(), 1e-12)) return false;
      const Eigen::Vector3d back = g.X_object_tool.translation() - f.X_object_tool.translation();
      const Eigen::Vector3d approach = g.X_object_tool.linear().col(2);
      return back.dot(approach) > 0.0 && (back - back.dot(approach) * approach).norm() < 1e-12;
    });
    EXPECT_TRUE(found);
  }
}

TEST_F(FingertipGraspsOfAFlatBox, TooLittlePadOnTheBoxIsRejected) {
  tp::GraspOptions strict = options_;
  strict.fingertip_min_depth = 0.03;  // more than the 2.5 cm the box leaves above the clearance
  EXPECT_TRUE(tp::computeFingertipGrasps(box_, Eigen::Vector3d::Zero(), full_, placements_, hand_, strict).empty());
  strict.fingertip_min_depth = 0.02;
  EXPECT_FALSE(tp::computeFingertipGrasps(box_, Eigen::Vector3d::Zero(), full_, placements_, hand_, strict).empty());
}

TEST(FingertipGrasps, KnowledgeRanksEveryFullDepthGraspBeforeAnyFingertipGrasp) {
  for (const double height : {0.15, 0.03}) {
    tandem::twin::ObjectSpec box;
    box.name = "box";
    box.mesh = std::make_shared<const TriangleMesh>(tandem_test::boxMesh({0.06, 0.06, height}));
    tp::KnowledgeParams params;
    params.gripper = deepTcpHand();
    const tp::ObjectKnowledge k = tp::computeObjectKnowledge(box, params);
    ASSERT_FALSE(k.grasps.empty()) << height;
    ASSERT_EQ(tp::pickGraspCount(k), k.grasps.size() + k.fingertip_grasps.size());
    for (std::size_t i = 0; i < tp::pickGraspCount(k); ++i) {
      EXPECT_EQ(tp::graspForPick(k, i).fingertip, i >= k.grasps.size()) << height << " " << i;
    }
    // Standing 15 cm tall, a top-down full-depth grasp clears the table; at
    // 3 cm none does, and fingertip grasps made for the bottom face exist.
    const auto clears = [&](const tp::GripperGrasp& g) {
      return g.X_object_tool.linear().col(2).z() < -0.999 &&
             tp::handHeightAboveFacet(*box.mesh, restingOnBottom(k.placements), params.gripper, g.X_object_tool,
                                      g.width + params.grasps.clearance) >= params.grasps.fingertip_clearance;
    };
    const bool tall = height > 0.1;
    EXPECT_EQ(std::any_of(k.grasps.begin(), k.grasps.end(), clears), tall) << height;
    EXPECT_EQ(std::any_of(k.fingertip_grasps.begin(), k.fingertip_grasps.end(),
                          [](const tp::GripperGrasp& g) { return g.support_normal.z() < -0.999; }),
              !tall)
        << height;
  }
}

TEST(FingertipGrasps, BadOptionsThrow) {
  tp::GraspOptions o;
  o.depth_step = 0.0;
  const auto box = tandem_test::boxMesh({0.06, 0.06, 0.03});
  EXPECT_THROW((void)tp::computeFingertipGrasps(box, Eigen::Vector3d::Zero(), {}, {}, tp::GripperGeometry{}, o),
               std::invalid_argument);
}
