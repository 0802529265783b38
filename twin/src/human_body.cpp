#include <tandem/twin/human_body.hpp>

namespace tandem::twin {

namespace {

// Seated, the hip joint sits at seat height and the trunk keeps its standing
// proportions; the seat is taken at knee height (a chair fitted to the person).
struct BodyHeights {
  double hip;       // m above the floor
  double shoulder;  // m
  double eye;       // m
  double seat;      // m, 0 when standing
};

BodyHeights bodyHeights(const HumanSpec& h, const Anthropometry& t) {
  const double H = h.stature;
  BodyHeights b{};
  if (h.posture == Posture::standing) {
    b.hip = t.hip_height * H;
    b.seat = 0.0;
  } else {
    b.seat = t.knee_height * H;
    b.hip = b.seat;
  }
  b.shoulder = b.hip + (t.shoulder_height - t.hip_height) * H;
  b.eye = b.hip + (t.eye_height - t.hip_height) * H;
  return b;
}

// Eyes sit forward of the shoulder plane by about half the head's depth.
constexpr double kEyeForwardFraction = 0.05;  // × H

Geometry part(const Shape& shape, const Eigen::Vector3d& xyz, const Rgba& rgba,
              const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Geometry g;
  g.shape = shape;
  g.origin = Pose::Identity();
  g.origin.linear() = R;
  g.origin.translation() = xyz;
  g.rgba = rgba;
  return g;
}

}  // namespace

HumanFrames humanFrames(const HumanSpec& human, const Anthropometry& t) {
  const double H = human.stature;
  const BodyHeights b = bodyHeights(human, t);
  HumanFrames f;
  Pose X_human_eye = Pose::Identity();
  X_human_eye.translation() = Eigen::Vector3d(kEyeForwardFraction * H, 0.0, b.eye);
  // Positive pitch turns the viewing axis (x) downwards: a rotation about +y.
  X_human_eye.linear() = Eigen::AngleAxisd(human.eye_pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  f.X_W_eye = human.pose * X_human_eye;
  const double half_width = 0.5 * t.shoulder_width * H;
  f.shoulders[0] = human.pose * Eigen::Vector3d(0.0, half_width, b.shoulder);  // left is +y
  f.shoulders[1] = human.pose * Eigen::Vector3d(0.0, -half_width, b.shoulder);
  f.arm_length = (t.upper_arm + t.forearm + 0.5 * t.hand) * H;
  f.seat_height = b.seat;
  return f;
}

std::vector<Geometry> humanBodyGeometry(const HumanSpec& human, const Anthropometry& t) {
  const double H = human.stature;
  const BodyHeights b = bodyHeights(human, t);
  const Rgba skin = human.rgba;
  const Rgba shirt{0.25f, 0.45f, 0.75f, 1.0f};
  const Rgba trousers{0.2f, 0.22f, 0.3f, 1.0f};
  const Rgba chair{0.35f, 0.35f, 0.38f, 1.0f};

  std::vector<Geometry> parts;
  const double head_r = 0.5 * t.head_height * H * 0.8;
  const double head_z = b.eye + 0.2 * head_r;
  parts.push_back(part(Shape::sphere(head_r), {0.0, 0.0, head_z}, skin));

  const double shoulder_w = t.shoulder_width * H;
  const double torso_depth = 0.12 * H;  // chest depth, about 0.2 m for 1.7 m
  const double torso_top = b.shoulder + 0.02 * H;
  const double torso_bottom = b.hip;
  parts.push_back(part(Shape::box({torso_depth, shoulder_w, torso_top - torso_bottom}),
                       {0.0, 0.0, 0.5 * (torso_top + torso_bottom)}, shirt));
  // Neck between torso and head.
  parts.push_back(part(Shape::cylinder(0.03 * H, head_z - torso_top), {0.0, 0.0, 0.5 * (head_z + torso_top)}, skin));

  // Upper arms hang at the sides; forearms rest forward (seated) or hang.
  const double arm_r = 0.025 * H;
  const double upper = t.upper_arm * H;
  const double fore = t.forearm * H;
  for (const double side : {1.0, -1.0}) {
    const double y = side * (0.5 * shoulder_w + arm_r);
    parts.push_back(part(Shape::cylinder(arm_r, upper), {0.0, y, b.shoulder - 0.5 * upper}, shirt));
    const double elbow_z = b.shoulder - upper;
    if (human.posture == Posture::sitting) {
      const Eigen::Matrix3d along_x = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      parts.push_back(part(Shape::cylinder(arm_r, fore), {0.5 * fore, y, elbow_z}, skin, along_x));
    } else {
      parts.push_back(part(Shape::cylinder(arm_r, fore), {0.0, y, elbow_z - 0.5 * fore}, skin));
    }
  }

  const double leg_w = 0.5 * t.hip_width * H;
  const double thigh = t.thigh * H;
  const double leg_r = 0.035 * H;
  for (const double side : {1.0, -1.0}) {
    const double y = side * 0.5 * leg_w;
    if (human.posture == Posture::sitting) {
      parts.push_back(part(Shape::box({thigh, leg_w, 2 * leg_r}), {0.5 * thigh, y, b.seat + leg_r}, trousers));
      parts.push_back(part(Shape::cylinder(leg_r, b.seat), {thigh, y, 0.5 * b.seat}, trousers));
    } else {
      parts.push_back(part(Shape::cylinder(leg_r, b.hip), {0.0, y, 0.5 * b.hip}, trousers));
    }
  }

  if (human.posture == Posture::sitting) {
    // Chair: a seat under the thighs and a backrest behind the torso.
    const double seat_t = 0.04;
    const double seat_d = 0.45;
    parts.push_back(part(Shape::box({seat_d, 0.45, seat_t}), {0.5 * seat_d - 0.15, 0.0, b.seat - 0.5 * seat_t}, chair));
    const double back_h = 0.45;
    parts.push_back(
        part(Shape::box({0.04, 0.45, back_h}), {-0.5 * torso_depth - 0.04, 0.0, b.seat + 0.5 * back_h}, chair));
  }

  return parts;
}

}  // namespace tandem::twin
