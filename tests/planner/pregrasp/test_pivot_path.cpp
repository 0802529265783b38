// The pivot of a handled object about the vertical through its pivot point:
// every IK point holds the handle grasp exactly and keeps the pivot fixed.
#include <tandem/planner/pregrasp/pivot_path.hpp>
#include <tandem/planner/pregrasp/pivot_reach.hpp>
#include <tandem_test/pivot_fixtures.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace tandem::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(RotatedAboutPivot, TurnsAboutTheVerticalThroughThePivot) {
  twin::Pose X = twin::Pose::Identity();
  X.translation() = Eigen::Vector3d(0.5, 0.2, 0.1);
  const Eigen::Vector3d pivot(0.5, 0.1, 0.0);
  const twin::Pose Y = rotatedAboutPivot(X, pivot, 90.0 * kDeg);
  EXPECT_NEAR((Y.translation() - Eigen::Vector3d(0.4, 0.1, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(Y.linear()).angle(), 90.0 * kDeg, 1e-12);
  EXPECT_NEAR((Y.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(PivotPath, EveryIkPointHoldsTheHandleGraspAndThePivotStaysFixed) {
  tandem_test::KettlePivot k;
  twin::World world(k.scenario.scene);
  const double angle = -60.0 * kDeg;
  const auto found = k.findPivot(world, angle);
  ASSERT_TRUE(found.has_value()) << "no collision-free pivot of the kettle to -60 deg";
  const PivotPath& path = found->path;
  ASSERT_GE(path.track.waypoints.size(), 61u);  // one IK point per degree, ends included
  ASSERT_EQ(path.angles.size(), path.track.waypoints.size());
  EXPECT_NEAR(path.angles.front(), 0.0, 1e-12);
  EXPECT_NEAR(path.angles.back(), angle, 1e-12);
  const KinematicChain& chain = k.model.chain();
  // The pivot point in the object frame: it must map onto the pivot at every point.
  const Eigen::Vector3d pivot_in_object = k.X_base_object0.inverse() * k.pivot_base;
  double worst_position = 0.0, worst_orientation = 0.0, worst_pivot = 0.0, worst_tilt = 0.0, worst_step = 0.0;
  for (std::size_t i = 0; i < path.track.waypoints.size(); ++i) {
    const Eigen::VectorXd& q = path.track.waypoints[i];
    const twin::Pose X_tool = chain.toolPose(q);
    const twin::Pose X_handle =
        rotatedAboutPivot(k.X_base_object0, k.pivot_base, path.angles[i]) * found->grasp.X_object_tool;
    worst_position = std::max(worst_position, (X_tool.translation() - X_handle.translation()).norm());
    worst_orientation =
        std::max(worst_orientation, Eigen::AngleAxisd(X_handle.linear().transpose() * X_tool.linear()).angle());
    // The object the grasp implies: its pivot stays put and it stays upright.
    const twin::Pose X_object = X_tool * found->grasp.X_object_tool.inverse();
    worst_pivot = std::max(worst_pivot, (X_object * pivot_in_object - k.pivot_base).norm());
    worst_tilt = std::max(worst_tilt, std::acos(std::min(1.0, X_object.linear().col(2).z())));
    if (i > 0) worst_step = std::max(worst_step, (q - path.track.waypoints[i - 1]).cwiseAbs().maxCoeff());
    for (int j = 0; j < 7; ++j) {
      EXPECT_GE(q[j], k.model.lowerLimits()[j] - 1e-9);
      EXPECT_LE(q[j], k.model.upperLimits()[j] + 1e-9);
    }
  }
  EXPECT_LE(worst_position, 1e-6);
  EXPECT_LE(worst_orientation, 1e-6);
  EXPECT_LE(worst_pivot, 1e-6);
  EXPECT_LE(worst_tilt, 1e-6);
  EXPECT_LE(worst_step, PoseTrackOptions{}.max_joint_step);
  // Redundancy held where it was asked to be, except where the held q7 has no
  // solution near the previous posture (then the nearest over q7 is taken,
  // within the joint-step bound checked above).
  int on_schedule = 0;
  for (const auto& q : path.track.waypoints) {
    if (std::abs(q[6] - path.track.waypoints.front()[6]) < 1e-9) ++on_schedule;
  }
  EXPECT_GE(on_schedule, 2);
}

TEST(PivotPath, ScheduledRedundancyIsFollowedWhereFeasible) {
  tandem_test::KettlePivot k;
  twin::World world(k.scenario.scene);
  const auto found = k.findPivot(world, -30.0 * kDeg);
  ASSERT_TRUE(found.has_value());
  const Eigen::VectorXd q0 = found->path.track.waypoints.front();
  const double q7_to = q0[6] + 0.2;
  const PivotPath path = planPivotPath(k.ik, k.X_base_object0, k.pivot_base, found->grasp.X_object_tool, 0.0,
                                       -30.0 * kDeg, q0[6], q7_to, q0, [](const Eigen::VectorXd&) { return true; });
  ASSERT_TRUE(path.track.solved()) << path.track.reason;
  const std::size_t n = path.track.waypoints.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);
    EXPECT_NEAR(path.track.waypoints[i][6], q0[6] + s * 0.2, 1e-9) << "waypoint " << i;
  }
}

TEST(PivotPath, OutOfReachAngleFailsWithItsReason) {
  tandem_test::KettlePivot k;
  // The same handle grasp with the object 1.5 m away: nothing reaches it.
  twin::Pose far = k.X_base_object0;
  far.translation() += Eigen::Vector3d(1.5, 0.0, 0.0);
  const auto handles = k.handleGrasps();
  ASSERT_FALSE(handles.empty());
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(7);
  seed[3] = -1.5;
  const PivotPath path =
      planPivotPath(k.ik, far, k.pivot_base + Eigen::Vector3d(1.5, 0.0, 0.0), handles.front().X_object_tool, 0.0, 0.5,
                    0.0, 0.0, seed, [](const Eigen::VectorXd&) { return true; });
  EXPECT_EQ(path.track.status, PoseTrackStatus::no_ik);
  EXPECT_TRUE(path.track.waypoints.empty());
  EXPECT_NE(path.track.reason.find("no IK at pose 1 of"), std::string::npos) << path.track.reason;
}

TEST(PivotPath, CollidingPivotStopsAtTheFirstInvalidChord) {
  tandem_test::KettlePivot k;
  twin::World world(k.scenario.scene);
  const auto found = k.findPivot(world, -30.0 * kDeg);
  ASSERT_TRUE(found.has_value());
  const Eigen::VectorXd q0 = found->path.track.waypoints.front();
  // A validity that forbids joint 1 beyond the halfway configuration.
  const double mid = 0.5 * (q0[0] + found->path.track.waypoints.back()[0]);
  const bool increasing = found->path.track.waypoints.back()[0] > q0[0];
  const PivotPath path =
      planPivotPath(k.ik, k.X_base_object0, k.pivot_base, found->grasp.X_object_tool, 0.0, -30.0 * kDeg, q0[6], q0[6],
                    q0, [&](const Eigen::VectorXd& q) { return increasing ? q[0] <= mid : q[0] >= mid; });
  EXPECT_EQ(path.track.status, PoseTrackStatus::collision);
  EXPECT_GT(path.track.waypoints.size(), 1u);
  EXPECT_LT(path.track.waypoints.size(), found->path.track.waypoints.size());
  EXPECT_EQ(path.angles.size(), path.track.waypoints.size());
}

TEST(TrackStraightLine, RejectsANonPositiveStep) {
  tandem_test::KettlePivot k;
  EXPECT_THROW((void)trackStraightLine(
                   k.ik, twin::Pose::Identity(), twin::Pose::Identity(), Eigen::VectorXd::Zero(7),
                   [](const Eigen::VectorXd&) { return true; }, 0.0),
               std::invalid_argument);
}

// A turning grasp from straight above, on the pivot axis (Chang & Pollard
// §III-B-1): turning the object turns only the wrist. Every IK point holds
// the grasp exactly, joint 7 turns by minus the object's turn, and joints
// 1–6 stay where they are.
TEST(TurningPivot, AGraspFromAboveOnTheAxisTurnsTheWristAlone) {
  tandem_test::KettlePivot k;
  const Eigen::Vector3d axis_object = k.X_base_object0.inverse() * k.pivot_base;
  const twin::Pose X_object_tool =
      Eigen::Translation3d(axis_object.x(), axis_object.y(), 0.20) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  const twin::Pose X_base_tool0 = k.X_base_object0 * X_object_tool;
  // A start with room for joint 7 to turn +60°.
  std::optional<Eigen::VectorXd> q0;
  for (double q7 = -2.0; q7 <= 0.0 && !q0; q7 += 0.1) {
    const auto sols = k.ik.solve(X_base_tool0, q7);
    if (!sols.empty()) q0 = sols.front();
  }
  ASSERT_TRUE(q0.has_value()) << "no IK solution above the kettle";
  const double turn = -60.0 * kDeg;
  const PivotPath p = turningPivot(k.ik, k.X_base_object0, k.pivot_base, X_object_tool, 0.0, turn, *q0, 1.0 * kDeg);
  ASSERT_TRUE(p.track.solved()) << p.track.reason;
  ASSERT_EQ(p.angles.size(), p.track.waypoints.size());
  EXPECT_NEAR(p.angles.back(), turn, 1e-12);
  double worst_position = 0.0, worst_orientation = 0.0, worst_arm = 0.0;
  for (std::size_t i = 0; i < p.track.waypoints.size(); ++i) {
    const Eigen::VectorXd& q = p.track.waypoints[i];
    const twin::Pose X_tool = k.model.chain().toolPose(q);
    const twin::Pose X_want = rotatedAboutPivot(k.X_base_object0, k.pivot_base, p.angles[i]) * X_object_tool;
    worst_position = std::max(worst_position, (X_tool.translation() - X_want.translation()).norm());
    worst_orientation =
        std::max(worst_orientation, Eigen::AngleAxisd(X_want.linear().transpose() * X_tool.linear()).angle());
    worst_arm = std::max(worst_arm, (q.head<6>() - q0->head<6>()).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst_position, 1e-6);
  EXPECT_LE(worst_orientation, 1e-6);
  EXPECT_LE(worst_arm, 1e-6);
  EXPECT_NEAR(p.track.waypoints.back()[6] - (*q0)[6], -turn, 1e-6);
  EXPECT_THROW(
      (void)turningPivot(k.ik, k.X_base_object0, k.pivot_base, X_object_tool, 0.0, turn, q0->head<6>(), 1.0 * kDeg),
      std::invalid_argument);
  EXPECT_THROW((void)turningPivot(k.ik, k.X_base_object0, k.pivot_base, X_object_tool, 0.0, turn, *q0, 0.0),
               std::invalid_argument);
}

// The straight approach the task and the sweep share: from the grasp back
// along the tool's −z to the pre-grasp, each IK point on the line; a validity
// that rejects every state stops it with a collision.
TEST(ApproachToGrasp, RunsFromTheGraspBackAlongTheApproachAxis) {
  tandem_test::KettlePivot k;
  const twin::Pose X_base_tool =
      k.X_base_object0 * Eigen::Translation3d(0.0, 0.0, 0.20) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  std::vector<Eigen::VectorXd> sols;
  for (double q7 = -2.5; q7 <= 2.5 && sols.empty(); q7 += 0.1) sols = k.ik.solve(X_base_tool, q7);
  ASSERT_FALSE(sols.empty()) << "no IK solution above the kettle";
  const PoseTrackResult a = approachToGrasp(k.ik, X_base_tool, 0.10, sols.front(), {});
  ASSERT_TRUE(a.solved()) << a.reason;
  const Eigen::Vector3d pre = X_base_tool * Eigen::Vector3d(0.0, 0.0, -0.10);
  EXPECT_LE((k.model.chain().toolPose(a.waypoints.front()).translation() - X_base_tool.translation()).norm(), 1e-6);
  EXPECT_LE((k.model.chain().toolPose(a.waypoints.back()).translation() - pre).norm(), 1e-6);
  for (const auto& q : a.waypoints) {
    const Eigen::Vector3d p = k.model.chain().toolPose(q).translation();
    const Eigen::Vector3d d = p - X_base_tool.translation();
    EXPECT_LE((d - d.dot(X_base_tool.linear().col(2)) * X_base_tool.linear().col(2)).norm(), 1e-6);
  }
  const PoseTrackResult blocked =
      approachToGrasp(k.ik, X_base_tool, 0.10, sols.front(), [](const Eigen::VectorXd&) { return false; });
  EXPECT_EQ(blocked.status, PoseTrackStatus::collision);
}

}  // namespace
}  // namespace tandem::planner
