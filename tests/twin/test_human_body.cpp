// humanFrames and humanBodyGeometry: eye, shoulder and seat heights from the
// Drillis & Contini fractions for standing and sitting people, the frames
// following the human's pose and eye pitch, and a body that stands on the
// floor (with a chair only when seated).
#include <tandem/twin/human_body.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numbers>

namespace tandem::twin {
namespace {

constexpr double kTol = 1e-9;
constexpr double kDeg = std::numbers::pi / 180.0;

HumanSpec person(Posture posture, double stature, const Pose& pose = Pose::Identity(), double eye_pitch = 0.0) {
  HumanSpec h;
  h.name = "p";
  h.posture = posture;
  h.stature = stature;
  h.pose = pose;
  h.eye_pitch = eye_pitch;
  return h;
}

Pose yawPose(double x, double y, double yaw) {
  return makePose({x, y, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
}

// --- heights and sizes -----------------------------------------------------

TEST(HumanFramesTest, StandingEyeHeightIs0936OfStature) {
  for (const double H : {1.55, 1.70, 1.90}) {
    const HumanFrames f = humanFrames(person(Posture::standing, H));
    EXPECT_NEAR(f.X_W_eye.translation().z(), 0.936 * H, kTol) << "H = " << H;
    EXPECT_NEAR(f.seat_height, 0.0, kTol);
  }
}

TEST(HumanFramesTest, SittingEyeHeightIsSeatPlusTrunk) {
  for (const double H : {1.55, 1.70, 1.90}) {
    const HumanFrames f = humanFrames(person(Posture::sitting, H));
    EXPECT_NEAR(f.X_W_eye.translation().z(), (0.285 + 0.936 - 0.530) * H, kTol) << "H = " << H;
    EXPECT_NEAR(f.seat_height, 0.285 * H, kTol);
  }
}

TEST(HumanFramesTest, ShouldersAreShoulderWidthApartAtShoulderHeight) {
  const double H = 1.70;
  const HumanFrames standing = humanFrames(person(Posture::standing, H));
  EXPECT_NEAR((standing.shoulders[0] - standing.shoulders[1]).norm(), 0.259 * H, kTol);
  EXPECT_NEAR(standing.shoulders[0].z(), 0.818 * H, kTol);
  EXPECT_NEAR(standing.shoulders[1].z(), 0.818 * H, kTol);

  const HumanFrames sitting = humanFrames(person(Posture::sitting, H));
  EXPECT_NEAR((sitting.shoulders[0] - sitting.shoulders[1]).norm(), 0.259 * H, kTol);
  EXPECT_NEAR(sitting.shoulders[0].z(), (0.285 + 0.818 - 0.530) * H, kTol);
}

TEST(HumanFramesTest, LeftShoulderIsOnTheHumansPlusYSide) {
  const HumanFrames f = humanFrames(person(Posture::standing, 1.70));
  EXPECT_NEAR(f.shoulders[0].y(), 0.5 * 0.259 * 1.70, kTol);
  EXPECT_NEAR(f.shoulders[1].y(), -0.5 * 0.259 * 1.70, kTol);
  EXPECT_NEAR(f.shoulders[0].x(), 0.0, kTol);
}

TEST(HumanFramesTest, ArmLengthIsUpperArmForearmAndHalfAHand) {
  for (const Posture posture : {Posture::standing, Posture::sitting}) {
    const HumanFrames f = humanFrames(person(posture, 1.80));
    EXPECT_NEAR(f.arm_length, (0.186 + 0.146 + 0.054) * 1.80, kTol);
  }
}

TEST(HumanFramesTest, CustomAnthropometryIsUsed) {
  Anthropometry t;
  t.eye_height = 0.9;
  t.shoulder_width = 0.3;
  const HumanFrames f = humanFrames(person(Posture::standing, 2.0), t);
  EXPECT_NEAR(f.X_W_eye.translation().z(), 1.8, kTol);
  EXPECT_NEAR((f.shoulders[0] - f.shoulders[1]).norm(), 0.6, kTol);
}

// --- frames follow the pose ------------------------------------------------

TEST(HumanFramesTest, EyeLooksForwardFromInFrontOfTheBodyCentre) {
  const HumanFrames f = humanFrames(person(Posture::sitting, 1.70));
  const Eigen::Vector3d eye = f.X_W_eye.translation();
  EXPECT_GT(eye.x(), 0.0);   // in front of the pelvis centre
  EXPECT_LT(eye.x(), 0.15);  // but within the head
  EXPECT_NEAR(eye.y(), 0.0, kTol);
  EXPECT_LT((f.X_W_eye.linear() - Eigen::Matrix3d::Identity()).norm(), kTol);
}

TEST(HumanFramesTest, FramesFollowTranslationAndYaw) {
  const double H = 1.70;
  const HumanFrames local = humanFrames(person(Posture::sitting, H));
  const double eye_forward = local.X_W_eye.translation().x();

  // Facing −x from (1.2, 0, 0), as alice in the demo scenario: the eye sits at
  // x = 1.2 − forward offset, and the left shoulder (human +y) at world −y.
  const HumanFrames turned = humanFrames(person(Posture::sitting, H, yawPose(1.2, 0.0, 180 * kDeg)));
  EXPECT_NEAR(turned.X_W_eye.translation().x(), 1.2 - eye_forward, kTol);
  EXPECT_NEAR(turned.X_W_eye.translation().y(), 0.0, kTol);
  EXPECT_NEAR(turned.X_W_eye.translation().z(), local.X_W_eye.translation().z(), kTol);
  EXPECT_LT((turned.X_W_eye.linear().col(0) - Eigen::Vector3d(-1, 0, 0)).norm(), kTol);
  EXPECT_NEAR(turned.shoulders[0].y(), -0.5 * 0.259 * H, kTol);
  EXPECT_NEAR(turned.shoulders[0].x(), 1.2, kTol);

  // Facing +y from (0.5, −0.3): the eye is forward along +y; left is −x.
  const HumanFrames quarter = humanFrames(person(Posture::standing, H, yawPose(0.5, -0.3, 90 * kDeg)));
  EXPECT_NEAR(quarter.X_W_eye.translation().x(), 0.5, kTol);
  EXPECT_NEAR(quarter.X_W_eye.translation().y(), -0.3 + eye_forward, kTol);
  EXPECT_NEAR(quarter.shoulders[0].x(), 0.5 - 0.5 * 0.259 * H, kTol);
  EXPECT_NEAR(quarter.shoulders[1].x(), 0.5 + 0.5 * 0.259 * H, kTol);
}

TEST(HumanFramesTest, PositiveEyePitchTurnsTheViewingAxisDown) {
  const double pitch = 25 * kDeg;
  const HumanFrames f = humanFrames(person(Posture::sitting, 1.70, Pose::Identity(), pitch));
  const Eigen::Vector3d x = f.X_W_eye.linear().col(0);
  EXPECT_NEAR(x.x(), std::cos(pitch), kTol);
  EXPECT_NEAR(x.y(), 0.0, kTol);
  EXPECT_NEAR(x.z(), -std::sin(pitch), kTol);
  EXPECT_NEAR(f.X_W_eye.linear().col(2).z(), std::cos(pitch), kTol);  // z still points up-ish
  // Pitch does not move the eye.
  const HumanFrames level = humanFrames(person(Posture::sitting, 1.70));
  EXPECT_LT((f.X_W_eye.translation() - level.X_W_eye.translation()).norm(), kTol);

  // Turned 180°, the pitched axis points down and towards −x.
  const HumanFrames turned = humanFrames(person(Posture::sitting, 1.70, yawPose(1.2, 0.0, 180 * kDeg), pitch));
  const Eigen::Vector3d xt = turned.X_W_eye.linear().col(0);
  EXPECT_NEAR(xt.x(), -std::cos(pitch), kTol);
  EXPECT_NEAR(xt.z(), -std::sin(pitch), kTol);
}

// --- body geometry ---------------------------------------------------------

struct Extent {
  double min_z{std::numeric_limits<double>::infinity()};
  double max_z{-std::numeric_limits<double>::infinity()};
  Eigen::AlignedBox3d box;
};

Extent extentOf(const Geometry& g) {
  Extent e;
  const TriangleMesh m = transformed(tessellate(g.shape), g.origin);
  for (const auto& v : m.vertices) {
    e.min_z = std::min(e.min_z, v.z());
    e.max_z = std::max(e.max_z, v.z());
    e.box.extend(v);
  }
  return e;
}

// A seat: a part whose top is at seat height and that lies under the pelvis
// (its footprint contains the human's origin).
bool hasSeatUnderPelvis(const std::vector<Geometry>& parts, double seat_height) {
  return std::any_of(parts.begin(), parts.end(), [&](const Geometry& g) {
    const Extent e = extentOf(g);
    return std::abs(e.max_z - seat_height) < 1e-6 && e.box.min().x() < 0.0 && e.box.max().x() > 0.0 &&
           e.box.min().y() < 0.0 && e.box.max().y() > 0.0;
  });
}

TEST(HumanBodyGeometryTest, ChairOnlyWhenSitting) {
  const double H = 1.70;
  const auto sitting = humanBodyGeometry(person(Posture::sitting, H));
  const auto standing = humanBodyGeometry(person(Posture::standing, H));
  EXPECT_TRUE(hasSeatUnderPelvis(sitting, 0.285 * H));
  EXPECT_FALSE(hasSeatUnderPelvis(standing, 0.285 * H));
  EXPECT_FALSE(hasSeatUnderPelvis(standing, 0.530 * H));
  // The chair's parts are extra: a seated body has more parts.
  EXPECT_GT(sitting.size(), standing.size());
}

TEST(HumanBodyGeometryTest, NothingIsBelowTheFloor) {
  for (const Posture posture : {Posture::standing, Posture::sitting}) {
    for (const double H : {1.50, 1.70, 1.95}) {
      const auto parts = humanBodyGeometry(person(posture, H));
      ASSERT_FALSE(parts.empty());
      double lowest = std::numeric_limits<double>::infinity();
      for (const auto& g : parts) lowest = std::min(lowest, extentOf(g).min_z);
      EXPECT_GE(lowest, -1e-9) << "H = " << H;
      EXPECT_LT(lowest, 0.01) << "H = " << H;  // the feet (or chair legs) reach the floor
    }
  }
}

TEST(HumanBodyGeometryTest, StandingBodyIsAboutStatureTall) {
  const double H = 1.70;
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& g : humanBodyGeometry(person(Posture::standing, H))) top = std::max(top, extentOf(g).max_z);
  EXPECT_NEAR(top, H, 0.03 * H);
}

TEST(HumanBodyGeometryTest, SeatedBodyIsLowerByTheHipToSeatDrop) {
  const double H = 1.70;
  double standing_top = -std::numeric_limits<double>::infinity();
  double sitting_top = standing_top;
  for (const auto& g : humanBodyGeometry(person(Posture::standing, H)))
    standing_top = std::max(standing_top, extentOf(g).max_z);
  for (const auto& g : humanBodyGeometry(person(Posture::sitting, H)))
    sitting_top = std::max(sitting_top, extentOf(g).max_z);
  EXPECT_NEAR(standing_top - sitting_top, (0.530 - 0.285) * H, 1e-6);
}

TEST(HumanBodyGeometryTest, EyeIsInsideTheHead) {
  // The head is the part containing the eye's height near the top of the body.
  for (const Posture posture : {Posture::standing, Posture::sitting}) {
    const HumanSpec h = person(posture, 1.70);
    const Eigen::Vector3d eye = humanFrames(h).X_W_eye.translation();
    const auto parts = humanBodyGeometry(h);
    const bool inside = std::any_of(parts.begin(), parts.end(), [&](const Geometry& g) {
      return g.shape.kind == Shape::Kind::sphere && (g.origin.translation() - eye).norm() < g.shape.radius;
    });
    EXPECT_TRUE(inside);
  }
}

}  // namespace
}  // namespace tandem::twin
