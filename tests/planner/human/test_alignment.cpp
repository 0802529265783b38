// Alignment angles from the human's eye (Pandey et al. 2012, §III-F, §III-G).
#include <tandem/planner/human/alignment.hpp>
#include <tandem/twin/human_body.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tandem::planner {
namespace {

using twin::makePose;
using twin::Pose;

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// An eye at (0, 0, 1.2) looking along +x, level (x forward, z up).
Pose levelEye() { return makePose({0.0, 0.0, 1.2}); }

// The completely aligned frame at p: x (the object's front) at the eye, z
// the eye's up made perpendicular to the line of sight.
Eigen::Matrix3d alignedFrame(const Eigen::Vector3d& p, const Pose& X_W_eye) {
  const Eigen::Vector3d x = (X_W_eye.translation() - p).normalized();
  const Eigen::Vector3d up = X_W_eye.linear().col(2);
  const Eigen::Vector3d z = (up - up.dot(x) * x).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

twin::ObjectSpec frontXTopZ() {
  twin::ObjectSpec o;  // front +x, top +z (the defaults)
  o.name = "o";
  return o;
}

TEST(Alignment, FrontFacingTheEyeWithTopUpIsZero) {
  // At eye height, 1 m ahead, turned to face the person (−x).
  const Pose X = makePose({1.0, 0.0, 1.2}, Eigen::Quaterniond(rot(std::numbers::pi, Eigen::Vector3d::UnitZ())));
  const AlignmentAngles a = objectAlignment(frontXTopZ(), X, levelEye());
  EXPECT_NEAR(a.front_angle, 0.0, 1e-9);
  EXPECT_NEAR(a.top_angle, 0.0, 1e-9);
  EXPECT_TRUE(a.within(AlignmentBounds{}));
}

TEST(Alignment, TurnsAboutTheTopAndTheFrontGiveTheirAngles) {
  const Eigen::Matrix3d facing = rot(std::numbers::pi, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d p{1.0, 0.0, 1.2};
  // 90° about the top: the front points sideways, the top stays up.
  AlignmentAngles a = objectAlignment(
      frontXTopZ(), makePose(p, Eigen::Quaterniond(facing * rot(90 * kDeg, Eigen::Vector3d::UnitZ()))), levelEye());
  EXPECT_NEAR(a.front_angle, 90 * kDeg, 1e-9);
  EXPECT_NEAR(a.top_angle, 0.0, 1e-9);
  EXPECT_FALSE(a.within(AlignmentBounds{}));
  // 90° about the front: lying on its side, the front still at the eye.
  a = objectAlignment(frontXTopZ(), makePose(p, Eigen::Quaterniond(facing * rot(90 * kDeg, Eigen::Vector3d::UnitX()))),
                      levelEye());
  EXPECT_NEAR(a.front_angle, 0.0, 1e-9);
  EXPECT_NEAR(a.top_angle, 90 * kDeg, 1e-9);
  // Turned away: the back faces the eye.
  a = objectAlignment(frontXTopZ(), makePose(p), levelEye());
  EXPECT_NEAR(a.front_angle, 180 * kDeg, 1e-9);
  // Upside down.
  a = objectAlignment(frontXTopZ(), makePose(p, Eigen::Quaterniond(facing * rot(180 * kDeg, Eigen::Vector3d::UnitX()))),
                      levelEye());
  EXPECT_NEAR(a.top_angle, 180 * kDeg, 1e-9);
}

TEST(Alignment, ThePapersTwoTurnsAreRecoveredExactly) {
  // ±Φ about V_T followed by ±θ about V_F, from the aligned frame, at eye
  // height and on a table below and beside the eye.
  const Pose eye = makePose({0.1, 0.2, 1.2}, Eigen::Quaterniond(rot(0.3, Eigen::Vector3d::UnitZ()) *
                                                                rot(20 * kDeg, Eigen::Vector3d::UnitY())));
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1.2, 0.5, 1.2), Eigen::Vector3d(0.9, -0.3, 0.75)}) {
    for (double phi : {-70.0, -30.0, 0.0, 15.0, 59.5}) {
      for (double theta : {-45.0, 0.0, 10.0, 59.5, 61.0}) {
        const Eigen::Matrix3d R = alignedFrame(p, eye) * rot(phi * kDeg, Eigen::Vector3d::UnitZ()) *
                                  rot(theta * kDeg, Eigen::Vector3d::UnitX());
        const AlignmentAngles a = objectAlignment(frontXTopZ(), makePose(p, Eigen::Quaterniond(R)), eye);
        EXPECT_NEAR(a.front_angle, std::abs(phi) * kDeg, 1e-9) << phi << " " << theta;
        EXPECT_NEAR(a.top_angle, std::abs(theta) * kDeg, 1e-9) << phi << " " << theta;
        const bool inside = std::abs(phi) <= 60.0 && std::abs(theta) <= 60.0;
        EXPECT_EQ(a.within(AlignmentBounds{}), inside) << phi << " " << theta;
      }
    }
  }
}

TEST(Alignment, TheObjectsOwnFrontAndTopVectorsAreUsed) {
  twin::ObjectSpec o;
  o.front = -Eigen::Vector3d::UnitY();  // this object's front is its −y
  o.top = Eigen::Vector3d::UnitX();     // and it stands on its −x face
  // Choose X so that −y_obj points at the eye (−x world) and x_obj up.
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitZ();  // x_obj = up
  R.col(1) = Eigen::Vector3d::UnitX();  // y_obj = away from the eye, so −y_obj faces it
  R.col(2) = R.col(0).cross(R.col(1));
  const AlignmentAngles a = objectAlignment(o, makePose({1.0, 0.0, 1.2}, Eigen::Quaterniond(R)), levelEye());
  EXPECT_NEAR(a.front_angle, 0.0, 1e-9);
  EXPECT_NEAR(a.top_angle, 0.0, 1e-9);
}

TEST(Alignment, AnUprightObjectOnATableFacingASeatedPerson) {
  // The eye 0.5 m above and 0.5 m before the object: the line of sight
  // dips 45°, so a level front and a vertical top are both 45° off.
  twin::HumanSpec h;
  h.name = "h";
  h.pose = makePose({1.5, 0.0, 0.0}, Eigen::Quaterniond(rot(std::numbers::pi, Eigen::Vector3d::UnitZ())));
  const Pose eye = twin::humanFrames(h).X_W_eye;
  const Eigen::Vector3d p = eye * Eigen::Vector3d(0.5, 0.0, -0.5);
  const AlignmentAngles a = objectAlignment(frontXTopZ(), makePose(p), eye);  // front +x: towards the person
  EXPECT_NEAR(a.front_angle, 45 * kDeg, 1e-9);
  EXPECT_NEAR(a.top_angle, 45 * kDeg, 1e-9);
}

TEST(Alignment, TheWristBySameRuleWithItsApproachAxisAsFront) {
  // TCP approach (z) at the eye, x up: aligned.
  Eigen::Matrix3d R;
  R.col(2) = -Eigen::Vector3d::UnitX();  // approach towards the eye at x = 0
  R.col(0) = Eigen::Vector3d::UnitZ();
  R.col(1) = R.col(2).cross(R.col(0));
  const Pose X_W_tcp = makePose({0.8, 0.0, 1.2}, Eigen::Quaterniond(R));
  AlignmentAngles a = wristAlignment(X_W_tcp, levelEye());
  EXPECT_NEAR(a.front_angle, 0.0, 1e-9);
  EXPECT_NEAR(a.top_angle, 0.0, 1e-9);
  // Pointing 80° away about the vertical: outside show's ±75° (its default
  // wrist_alignment, HumanPerspectiveParams in tasks/task_params.hpp).
  const AlignmentBounds show_wrist{75 * kDeg, 75 * kDeg};
  const Pose turned = makePose({0.8, 0.0, 1.2}, Eigen::Quaterniond(rot(80 * kDeg, Eigen::Vector3d::UnitZ()) * R));
  a = wristAlignment(turned, levelEye());
  EXPECT_NEAR(a.front_angle, 80 * kDeg, 1e-9);
  EXPECT_FALSE(a.within(show_wrist));
  const AlignmentAngles inside{70 * kDeg, 74 * kDeg};
  EXPECT_TRUE(inside.within(show_wrist));
}

TEST(Alignment, DegenerateInputsThrow) {
  EXPECT_THROW((void)alignmentAngles({0, 0, 1.2}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), levelEye()),
               std::invalid_argument);  // at the eye
  EXPECT_THROW((void)alignmentAngles({1, 0, 1.2}, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), levelEye()),
               std::invalid_argument);
  EXPECT_THROW((void)alignmentAngles({1, 0, 1.2}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Constant(NAN), levelEye()),
               std::invalid_argument);
  // Straight above the eye: H_z itself is the reference.
  const AlignmentAngles a =
      alignmentAngles({0, 0, 2.0}, -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), levelEye());
  EXPECT_NEAR(a.front_angle, 0.0, 1e-9);
  EXPECT_NEAR(a.top_angle, 90 * kDeg, 1e-9);
}

}  // namespace
}  // namespace tandem::planner
