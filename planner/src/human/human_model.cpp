#include <tandem/planner/human/human_model.hpp>

#include "body_boxes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tandem::planner {

namespace {

using Eigen::Vector3d;

void require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw std::invalid_argument("HumanModelParams: " + field + " must be " + expected);
}

void validate(const HumanModelParams& p) {
  require(p.fov.horizontal > 0 && p.fov.horizontal <= 2 * M_PI, "fov.horizontal", "in (0, 2π] rad");
  require(p.fov.vertical > 0 && p.fov.vertical <= M_PI, "fov.vertical", "in (0, π] rad");
  const MotionRanges& r = p.ranges;
  require(r.head_yaw >= 0 && r.head_yaw <= M_PI, "ranges.head_yaw", "in [0, π] rad");
  require(r.head_pitch_down >= 0 && r.head_pitch_up >= 0, "ranges.head_pitch_down/up", ">= 0 rad");
  require(r.torso_yaw >= 0 && r.torso_yaw <= M_PI, "ranges.torso_yaw", "in [0, π] rad");
  require(r.torso_lean >= 0 && r.torso_lean < M_PI / 2, "ranges.torso_lean", "in [0, π/2) rad");
  require(r.torso_yaw_steps >= 1, "ranges.torso_yaw_steps", ">= 1");
  require(r.torso_lean_steps >= 1, "ranges.torso_lean_steps", ">= 1");
  require(r.turn_steps >= 4, "ranges.turn_steps", ">= 4");
  require(p.walking.radius >= 0, "walking.radius", ">= 0 m");
  require(p.walking.spacing > 0, "walking.spacing", "> 0 m");
  require(p.walking.clearance >= 0, "walking.clearance", ">= 0 m");
}

// Hip height above the floor for a posture, as twin::humanBodyGeometry takes
// it: the trochanter standing, the seat (knee height) seated.
double hipHeight(const twin::HumanSpec& h, const twin::Anthropometry& t) {
  return h.posture == twin::Posture::standing ? t.hip_height * h.stature : t.knee_height * h.stature;
}

// A point of the upper body (human frame) after the torso turns by `yaw`
// about the vertical through the pelvis and leans forward by `lean` about the
// hip axis at height `hip`.
Vector3d moveTorso(const Vector3d& p, double yaw, double lean, double hip) {
  const Vector3d h(0.0, 0.0, hip);
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) * Eigen::AngleAxisd(lean, Vector3d::UnitY())).toRotationMatrix();
  return h + R * (p - h);
}

}  // namespace

HumanModel::HumanModel(const twin::World& world, const std::string& human, const HumanModelParams& params)
    : params_(params) {
  validate(params_);
  const twin::HumanSpec* spec = world.scene().findHuman(human);
  if (!spec) throw std::invalid_argument("HumanModel: unknown human '" + human + "'");
  spec_ = *spec;
  spec_.pose = world.humanPose(human);
  const twin::Anthropometry& t = params_.anthropometry;
  const MotionRanges& r = params_.ranges;
  frames_ = twin::humanFrames(spec_, t);
  twin::HumanSpec standing = spec_;
  standing.posture = twin::Posture::standing;
  standing_ = twin::humanFrames(standing, t);

  const twin::Pose& X_WH = spec_.pose;
  const Vector3d x_axis = X_WH.linear().col(0);
  const double body_yaw = std::atan2(x_axis.y(), x_axis.x());
  const double head_lo = std::min(-spec_.eye_pitch, -r.head_pitch_down);
  const double head_hi = std::max(-spec_.eye_pitch, r.head_pitch_up);
  const double H = spec_.stature;
  const double half_width = 0.5 * t.shoulder_width * H;

  // Frames in the human frame, for the torso motions.
  const twin::Pose X_HW = X_WH.inverse();
  const Vector3d eye_h = X_HW * frames_.X_W_eye.translation();
  const std::array<Vector3d, 2> shoulders_h{X_HW * frames_.shoulders[0], X_HW * frames_.shoulders[1]};
  const Vector3d stand_eye_h = X_HW * standing_.X_W_eye.translation();
  const std::array<Vector3d, 2> stand_sh_h{X_HW * standing_.shoulders[0], X_HW * standing_.shoulders[1]};
  const double hip = hipHeight(spec_, t);
  const double stand_hip = hipHeight(standing, t);

  for (std::size_t k = 0; k < kEffortLevelCount; ++k) levels_[k].level = kEffortLevels[k];
  EffortSamples& none = levels_[0];
  EffortSamples& head = levels_[1];
  EffortSamples& torso = levels_[2];
  EffortSamples& whole = levels_[3];
  EffortSamples& walk = levels_[4];

  const Vector3d eye = frames_.X_W_eye.translation();
  none.eyes.push_back({eye, body_yaw, body_yaw, false, -spec_.eye_pitch, -spec_.eye_pitch});
  head.eyes.push_back({eye, body_yaw - r.head_yaw, body_yaw + r.head_yaw, false, head_lo, head_hi});
  head.shoulders.push_back({frames_.shoulders[0], 0.0});
  head.shoulders.push_back({frames_.shoulders[1], 0.0});

  // Torso: yaw in {−max … +max} × lean in {0 … max}, except (0, 0) (the head level).
  for (int i = -r.torso_yaw_steps; i <= r.torso_yaw_steps; ++i) {
    const double yaw = r.torso_yaw * i / r.torso_yaw_steps;
    for (int j = 0; j <= r.torso_lean_steps; ++j) {
      if (i == 0 && j == 0) continue;
      const double lean = r.torso_lean * j / r.torso_lean_steps;
      const double heading = body_yaw + yaw;
      torso.eyes.push_back({X_WH * moveTorso(eye_h, yaw, lean, hip), heading - r.head_yaw, heading + r.head_yaw, false,
                            head_lo, head_hi});
      for (const Vector3d& s : shoulders_h) torso.shoulders.push_back({X_WH * moveTorso(s, yaw, lean, hip), 0.0});
    }
  }

  // Whole body: stand up (when seated) and turn in place; then lean at each heading.
  whole.eyes.push_back({standing_.X_W_eye.translation(), 0.0, 0.0, true, head_lo, head_hi});
  const Vector3d axis_sh = X_WH * Vector3d(0.0, 0.0, 0.5 * (stand_sh_h[0].z() + stand_sh_h[1].z()));
  whole.shoulders.push_back({axis_sh, half_width});
  const int headings = r.turn_steps / 2;
  for (int k = 0; k < headings; ++k) {
    const double yaw = 2.0 * M_PI * k / headings;
    whole.eyes.push_back({X_WH * moveTorso(stand_eye_h, yaw, r.torso_lean, stand_hip), body_yaw + yaw - r.head_yaw,
                          body_yaw + yaw + r.head_yaw, false, head_lo, head_hi});
    for (const Vector3d& s : stand_sh_h)
      whole.shoulders.push_back({X_WH * moveTorso(s, yaw, r.torso_lean, stand_hip), 0.0});
  }

  // Displacement: free floor points within the walking radius (not the current spot).
  std::vector<detail::BodyBox> footprints;
  const std::string own = twin::humanBody(spec_.name);
  for (const detail::BodyBox& b : detail::bodyBoxes(world)) {
    if (b.name == own || b.name == "floor" || b.name.rfind("object/", 0) == 0) continue;
    if (b.lo.z() >= H) continue;
    footprints.push_back(b);
  }
  const WalkingRange& w = params_.walking;
  const int n = static_cast<int>(std::floor(w.radius / w.spacing));
  const Vector3d here(X_WH.translation().x(), X_WH.translation().y(), 0.0);
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      if (i == 0 && j == 0) continue;
      const Vector3d p = here + Vector3d(i * w.spacing, j * w.spacing, 0.0);
      if ((p - here).norm() > w.radius + 1e-12) continue;
      bool free = true;
      for (const auto& b : footprints) {
        if (p.x() > b.lo.x() - w.clearance && p.x() < b.hi.x() + w.clearance && p.y() > b.lo.y() - w.clearance &&
            p.y() < b.hi.y() + w.clearance) {
          free = false;
          break;
        }
      }
      if (free) walk_.push_back(p);
    }
  }
  std::stable_sort(walk_.begin(), walk_.end(),
                   [&](const Vector3d& a, const Vector3d& b) { return (a - here).norm() < (b - here).norm(); });
  const double stand_eye_z = standing_.X_W_eye.translation().z();
  for (const Vector3d& p : walk_) {
    walk.eyes.push_back({p + Vector3d(0.0, 0.0, stand_eye_z), 0.0, 0.0, true, head_lo, head_hi});
    walk.shoulders.push_back({p + Vector3d(0.0, 0.0, axis_sh.z()), half_width});
  }
}

ViewWindow HumanModel::window(const EyeSample& s) const {
  ViewWindow w;
  const double half_v = 0.5 * params_.fov.vertical;
  const double lo = std::max(-M_PI / 2, s.pitch_min - half_v);
  const double hi = std::min(M_PI / 2, s.pitch_max + half_v);
  w.cos_lo = std::cos(lo);
  w.sin_lo = std::sin(lo);
  w.cos_hi = std::cos(hi);
  w.sin_hi = std::sin(hi);
  const double half = 0.5 * (s.yaw_max - s.yaw_min) + 0.5 * params_.fov.horizontal;
  w.any_heading = s.any_yaw || half >= M_PI;
  if (!w.any_heading) {
    const double centre = 0.5 * (s.yaw_min + s.yaw_max);
    w.cos_c = std::cos(centre);
    w.sin_c = std::sin(centre);
    w.cos_half = std::cos(half);
  }
  return w;
}

bool HumanModel::inReach(const ShoulderSample& s, const Eigen::Vector3d& p) const {
  const Vector3d d = p - s.centre;
  const double arm2 = frames_.arm_length * frames_.arm_length;
  if (s.radius == 0.0) return d.squaredNorm() <= arm2;
  const double rho = std::sqrt(d.x() * d.x() + d.y() * d.y()) - s.radius;
  return rho * rho + d.z() * d.z() <= arm2;
}

}  // namespace tandem::planner
