// Grasping-posture optimization for pre-grasp rotation (Chang & Pollard,
// §III-C, §IV): the pivot geometry, the global selection over sampled object
// angles and the redundancy sweep, and the local gradient search in the
// (redundancy, object angle) subspace — the cost never increases and every
// visited posture satisfies the grasp constraint, for both cost functions.
#include <tandem/planner/pregrasp/pregrasp_posture.hpp>
#include <tandem/twin/loaders.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace tandem::planner;
using tandem::twin::Pose;

constexpr double kPi = std::numbers::pi;

const tandem::twin::RobotDescription& pandaDescription() {
  static const auto robot = tandem::twin::loadUrdf(
      std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/robots/panda/panda.urdf", tandem::twin::AssetResolver{});
  return robot;
}
const RobotModel& pandaModel() {
  static const RobotModel model(pandaDescription(), "panda_link0", "panda_hand_tcp");
  return model;
}
const PandaIk& pandaIk() {
  static const PandaIk ik(pandaModel());
  return ik;
}

Pose yaw(double angle, const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = t;
  return X;
}

/// A kettle-like object: its handle on the object's −x side at 7.5 cm
/// height, grasped horizontally towards +x (tool z), fingers closing along
/// y, in two rolls about the approach axis. The object stands `distance` m in
/// front of the arm base at base height, turned by `heading` about the
/// vertical (heading π puts the handle on the far side).
PivotSetup kettleSetup(double heading, double distance = 0.55, double mass = 1.2) {
  PivotSetup s;
  s.X_base_object = yaw(heading, {distance, 0.0, 0.0});
  s.pivot_base = s.X_base_object.translation();
  Pose grasp = Pose::Identity();
  grasp.linear().col(0) = Eigen::Vector3d(0, 0, -1);  // x_T = y_T × z_T
  grasp.linear().col(1) = Eigen::Vector3d(0, 1, 0);   // closing axis
  grasp.linear().col(2) = Eigen::Vector3d(1, 0, 0);   // approach
  grasp.translation() = Eigen::Vector3d(-0.125, 0.0, 0.075);
  s.handle_grasps.push_back(grasp);
  Pose rolled = grasp;
  rolled.linear() = grasp.linear() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.handle_grasps.push_back(rolled);
  s.object_mass = mass;
  s.com_object = Eigen::Vector3d(0.0, 0.0, 0.07);
  return s;
}

/// Position and orientation error of FK(q) against the held handle grasp.
std::pair<double, double> graspError(const PivotSetup& s, const GraspingPosture& p) {
  const Pose target = graspTarget(s, p.object_angle, p.grasp_index);
  const Pose X = pandaModel().chain().toolPose(p.q);
  const double dp = (X.translation() - target.translation()).norm();
  const double dr = Eigen::AngleAxisd(Eigen::Matrix3d(X.linear().transpose() * target.linear())).angle();
  return {dp, dr};
}

void expectOnManifold(const PivotSetup& s, const GraspingPosture& p, const std::string& what) {
  const auto [dp, dr] = graspError(s, p);
  EXPECT_LT(dp, 1e-6) << what << " at angle " << p.object_angle;
  EXPECT_LT(dr, 1e-6) << what << " at angle " << p.object_angle;
  EXPECT_NEAR(p.q(6), p.redundancy, 1e-12) << what;
  const auto& lo = pandaModel().lowerLimits();
  const auto& hi = pandaModel().upperLimits();
  for (int j = 0; j < 7; ++j) {
    EXPECT_GE(p.q(j), lo(j) - 1e-7) << what << " joint " << j;
    EXPECT_LE(p.q(j), hi(j) + 1e-7) << what << " joint " << j;
  }
}

/// Checks the search invariants on one result: cost never increases along
/// init → steps → refined, and every posture is on the constraint manifold
/// with its reported margin, limiting joint and cost recomputed independently.
void expectMonotoneOnManifold(const PivotSetup& s, const PregraspOptions& o, const PregraspResult& r) {
  ASSERT_TRUE(r.initial.has_value()) << r.reason;
  ASSERT_TRUE(r.refined.has_value());
  double previous = r.initial->cost;
  expectOnManifold(s, *r.initial, "initial");
  RobotData data = pandaModel().makeData();
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const GraspingPosture& p = r.steps[i];
    EXPECT_LE(p.cost, previous) << "step " << i;
    previous = p.cost;
    expectOnManifold(s, p, "step " + std::to_string(i));
    EXPECT_GE(p.object_angle, o.angle_min - 1e-12);
    EXPECT_LE(p.object_angle, o.angle_max + 1e-12);
    PayloadMarginOptions mo;
    mo.com_in_tool = s.handle_grasps[p.grasp_index].inverse() * s.com_object;
    const PayloadMargin m = payloadMargin(pandaModel(), data, p.q, mo);
    EXPECT_EQ(p.limiting_joint, m.limiting_joint) << "step " << i;
    EXPECT_NEAR(p.payload_margin_kg, m.mass - s.object_mass, 1e-9) << "step " << i;
    if (o.cost.kind == PostureCostKind::payload_margin) {
      EXPECT_NEAR(p.cost, -p.payload_margin_kg, 1e-12);
    } else {
      const JointTorqueCost c = singleJointTorqueCost(pandaModel(), data, p.q, o.cost.joint, s.object_mass, mo);
      EXPECT_NEAR(p.cost, c.cost, 1e-9) << "step " << i;
    }
  }
  EXPECT_LE(r.refined->cost, r.initial->cost);
  if (!r.steps.empty()) {
    EXPECT_EQ(r.refined->cost, r.steps.back().cost);
    EXPECT_LT(r.refined->cost, r.initial->cost);
  }
  expectOnManifold(s, *r.refined, "refined");
}

TEST(PregraspPivot, RotationKeepsThePivotAxisAndTurnsAboutTheVertical) {
  PivotSetup s = kettleSetup(0.3);
  s.pivot_base = Eigen::Vector3d(0.5, 0.1, 0.0);  // off the object origin
  const Pose X = rotatedObjectPose(s, kPi / 2);
  // The pivot axis is fixed; the object's height and its up axis are kept.
  const Eigen::Vector3d r0 = s.X_base_object.translation() - s.pivot_base;
  const Eigen::Vector3d r1 = X.translation() - s.pivot_base;
  EXPECT_NEAR(r1.z(), r0.z(), 1e-12);
  EXPECT_NEAR(r1.head<2>().norm(), r0.head<2>().norm(), 1e-12);
  EXPECT_NEAR(r1.x(), -r0.y(), 1e-12);  // +90° about +z: (x, y) -> (−y, x)
  EXPECT_NEAR(r1.y(), r0.x(), 1e-12);
  const double yaw_after = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
  EXPECT_NEAR(yaw_after, 0.3 + kPi / 2, 1e-12);
  EXPECT_NEAR(X.linear()(2, 2), 1.0, 1e-12);
  // The grasp target is the rotated object composed with the grasp.
  const Pose T = graspTarget(s, kPi / 2, 1);
  EXPECT_TRUE(T.isApprox(X * s.handle_grasps[1], 1e-12));
  EXPECT_THROW((void)graspTarget(s, 0.0, 2), std::invalid_argument);
}

TEST(PregraspGlobalSelection, FindsTheBestPosturePerSampledAngleOnTheManifold) {
  const PivotSetup s = kettleSetup(kPi / 2);
  PregraspOptions o;
  o.redundancy_step = 0.1;
  const auto candidates = selectGraspingPostures(pandaIk(), s, o);
  ASSERT_GE(candidates.size(), 5u);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    expectOnManifold(s, candidates[i], "candidate " + std::to_string(i));
    if (i > 0) { EXPECT_LE(candidates[i - 1].cost, candidates[i].cost); }
    // Angles are the samples −π + k·10°.
    const double k = (candidates[i].object_angle + kPi) / o.angle_step;
    EXPECT_NEAR(k, std::round(k), 1e-9);
    EXPECT_GT(candidates[i].payload_margin_kg, 0.0);  // a 1.2 kg object is liftable where reached
  }
  // One candidate per angle at most.
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    for (std::size_t j = i + 1; j < candidates.size(); ++j) {
      EXPECT_NE(candidates[i].object_angle, candidates[j].object_angle);
    }
  }
  // The optimizer's initial pick is the best candidate.
  o.max_steps = 0;
  const PregraspResult r = optimizePregraspPosture(pandaIk(), s, o);
  ASSERT_TRUE(r.initial.has_value());
  EXPECT_EQ(r.initial->cost, candidates.front().cost);
  EXPECT_EQ(r.initial->object_angle, candidates.front().object_angle);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_EQ(r.refined->cost, r.initial->cost);
}

TEST(PregraspRefinement, PayloadMarginNeverIncreasesAndStaysOnTheManifold) {
  for (const double heading : {0.0, kPi / 2, kPi, -2.0}) {
    SCOPED_TRACE("heading " + std::to_string(heading));
    const PivotSetup s = kettleSetup(heading);
    PregraspOptions o;
    o.angle_step = 30.0 * kPi / 180.0;  // coarse, so refinement has room
    o.redundancy_step = 0.3;
    const PregraspResult r = optimizePregraspPosture(pandaIk(), s, o);
    expectMonotoneOnManifold(s, o, r);
    EXPECT_FALSE(r.steps.empty());
    EXPECT_GT(r.refined->payload_margin_kg, r.initial->payload_margin_kg);
  }
}

TEST(PregraspRefinement, SingleJointTorqueNeverIncreasesAndStaysOnTheManifold) {
  for (const int joint : {1, 4, 5}) {  // the paper's joints 2, 5 and 6
    SCOPED_TRACE("joint index " + std::to_string(joint));
    const PivotSetup s = kettleSetup(kPi / 3);
    PregraspOptions o;
    o.angle_step = 30.0 * kPi / 180.0;
    o.redundancy_step = 0.3;
    o.cost = {PostureCostKind::joint_torque, joint};
    const PregraspResult r = optimizePregraspPosture(pandaIk(), s, o);
    expectMonotoneOnManifold(s, o, r);
    EXPECT_FALSE(r.steps.empty());
  }
}

TEST(PregraspRefinement, EndsAtALocalOptimumOfTheSubspace) {
  const PivotSetup s = kettleSetup(kPi / 2);
  PregraspOptions o;
  o.angle_step = 30.0 * kPi / 180.0;
  o.redundancy_step = 0.3;
  o.max_steps = 500;
  const PregraspResult r = optimizePregraspPosture(pandaIk(), s, o);
  ASSERT_TRUE(r.refined.has_value());
  // No nearby subspace point on the same IK branch is clearly better.
  const GraspingPosture& best = *r.refined;
  PandaSolutions sols;
  for (const double da : {-0.01, 0.0, 0.01}) {
    for (const double dr : {-0.01, 0.0, 0.01}) {
      pandaIk().solve(graspTarget(s, best.object_angle + da, best.grasp_index), best.redundancy + dr, sols);
      int nearest = -1;
      double d = 1e9;
      for (int k = 0; k < sols.count; ++k) {
        if ((sols.q[k] - best.q).norm() < d) {
          d = (sols.q[k] - best.q).norm();
          nearest = k;
        }
      }
      if (nearest < 0 || d > 0.1) continue;
      const auto p = evaluateGraspingPosture(pandaIk(), s, o, best.object_angle + da, best.grasp_index,
                                             Eigen::VectorXd(sols.q[nearest]));
      ASSERT_TRUE(p.has_value());
      EXPECT_GE(p->cost, best.cost - 2e-3) << "da " << da << " dr " << dr;
    }
  }
}

TEST(PregraspRefinement, DirectGraspingKeepsTheObjectAngleAtZero) {
  const PivotSetup s = kettleSetup(kPi / 2);
  PregraspOptions o;
  o.angle_min = o.angle_max = 0.0;
  o.redundancy_step = 0.3;
  const PregraspResult r = optimizePregraspPosture(pandaIk(), s, o);
  expectMonotoneOnManifold(s, o, r);
  EXPECT_EQ(r.initial->object_angle, 0.0);
  for (const auto& p : r.steps) EXPECT_EQ(p.object_angle, 0.0);
  EXPECT_EQ(r.refined->object_angle, 0.0);
}

TEST(PregraspRefinement, RotationBeatsTheBestDirectGraspOfAHeavyKettle) {
  const PivotSetup s = kettleSetup(kPi / 2, 0.55, 2.5);
  PregraspOptions direct;
  direct.angle_min = direct.angle_max = 0.0;
  const PregraspResult d = optimizePregraspPosture(pandaIk(), s, direct);
  const PregraspResult r = optimizePregraspPosture(pandaIk(), s, PregraspOptions{});
  ASSERT_TRUE(r.refined.has_value()) << r.reason;
  if (d.refined) { EXPECT_GT(r.refined->payload_margin_kg, d.refined->payload_margin_kg + 0.1); }
  EXPECT_NE(r.refined->object_angle, 0.0);
}

TEST(PregraspRefinement, RespectsTheAdmissibilityFilter) {
  const PivotSetup s = kettleSetup(kPi / 2);
  PregraspOptions o;
  o.redundancy_step = 0.2;
  // Accept only postures with the shoulder turned to the right (q1 ≤ 0).
  const auto right_only = [](const Eigen::VectorXd& q) { return q(0) <= 0.0; };
  const PregraspResult r = optimizePregraspPosture(pandaIk(), s, o, right_only);
  expectMonotoneOnManifold(s, o, r);
  EXPECT_LE(r.initial->q(0), 0.0);
  for (const auto& p : r.steps) EXPECT_LE(p.q(0), 0.0);
  const PregraspResult none = optimizePregraspPosture(pandaIk(), s, o, [](const Eigen::VectorXd&) { return false; });
  EXPECT_FALSE(none.initial.has_value());
  EXPECT_FALSE(none.refined.has_value());
  EXPECT_NE(none.reason.find("admissible"), std::string::npos) << none.reason;
}

TEST(PregraspRefinement, ReportsWhyNothingIsReachable) {
  const PivotSetup far = kettleSetup(0.0, 3.0);
  const PregraspResult r = optimizePregraspPosture(pandaIk(), far, PregraspOptions{});
  EXPECT_FALSE(r.initial.has_value());
  EXPECT_NE(r.reason.find("no handle grasp is reachable at any of 36 sampled object angles"), std::string::npos)
      << r.reason;
  PivotSetup empty = kettleSetup(0.0);
  empty.handle_grasps.clear();
  EXPECT_EQ(optimizePregraspPosture(pandaIk(), empty, PregraspOptions{}).reason, "no handle grasps to choose from");
}

TEST(PregraspOptionsCheck, BadOptionsAndSetupThrowNamingTheField) {
  const PivotSetup s = kettleSetup(0.0);
  const auto message = [&](PregraspOptions o, PivotSetup setup) {
    try {
      (void)optimizePregraspPosture(pandaIk(), setup, o);
    } catch (const std::invalid_argument& e) { return std::string(e.what()); }
    return std::string("no throw");
  };
  PregraspOptions o;
  o.angle_step = 0.0;
  EXPECT_NE(message(o, s).find("angle_step"), std::string::npos);
  o = {};
  o.angle_min = 1.0;
  o.angle_max = 0.0;
  EXPECT_NE(message(o, s).find("angle_min"), std::string::npos);
  o = {};
  o.redundancy_step = -1.0;
  EXPECT_NE(message(o, s).find("redundancy_step"), std::string::npos);
  o = {};
  o.cost = {PostureCostKind::joint_torque, 7};
  EXPECT_NE(message(o, s).find("PostureCost::joint 7 is out of range [0, 7)"), std::string::npos);
  o = {};
  o.max_steps = -1;
  EXPECT_NE(message(o, s).find("max_steps"), std::string::npos);
  PivotSetup heavy = s;
  heavy.object_mass = -1.0;
  EXPECT_NE(message(PregraspOptions{}, heavy).find("object_mass"), std::string::npos);
  GraspingPosture bad;
  bad.q = Eigen::VectorXd::Zero(3);
  EXPECT_THROW((void)refinePregraspPosture(pandaIk(), s, PregraspOptions{}, bad), std::invalid_argument);
  bad.q = Eigen::VectorXd::Zero(7);
  bad.grasp_index = 5;
  EXPECT_THROW((void)refinePregraspPosture(pandaIk(), s, PregraspOptions{}, bad), std::invalid_argument);
}

}  // namespace
