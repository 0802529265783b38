#pragma once
// The human model with effort ranges (Pandey et al. 2012, §III-E; DESIGN.md
// "Effort level"): for each effort level, the eye positions with the view
// directions they allow, and the shoulder positions, that the level adds.
#include <tandem/planner/human/effort_level.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/world.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <vector>

namespace tandem::planner {

/// The eye's field of view, full angles in rad, as a rectangle in heading and
/// elevation about the line of sight. The human binocular field (the part both
/// eyes see) spans about 120° horizontally, as human-factors references give
/// it (MIL-STD-1472 visual field figures; NASA-STD-3000 Vol. I §3.3); of the
/// roughly 50° up / 70° down vertical field we take ±45°, a usable rather
/// than extreme field.
struct FieldOfView {
  double horizontal{120.0 * M_PI / 180.0};  ///< rad, full angle
  double vertical{90.0 * M_PI / 180.0};     ///< rad, full angle
};

/// Ranges of motion, in rad, about the neck and the hips. Head yaw ±70° and
/// pitch 60° down / 60° up are rounded-down values of the neck's range of
/// motion in NASA-STD-3000 Vol. I §3.3 (joint motion: neck rotation about
/// ±70–75°, flexion and extension about 60° each, 5th–95th percentile); the
/// torso's ±40° yaw and 30° forward lean are comfortable parts of the trunk
/// ranges there (rotation, flexion) rather than their extremes.
struct MotionRanges {
  double head_yaw{70.0 * M_PI / 180.0};         ///< rad, either side
  double head_pitch_down{60.0 * M_PI / 180.0};  ///< rad below horizontal
  double head_pitch_up{60.0 * M_PI / 180.0};    ///< rad above horizontal
  double torso_yaw{40.0 * M_PI / 180.0};        ///< rad, either side
  double torso_lean{30.0 * M_PI / 180.0};       ///< rad, forward, about the hip
  int torso_yaw_steps{2};                       ///< samples per side of the yaw range (≥ 1)
  int torso_lean_steps{2};                      ///< samples of the lean range beyond 0 (≥ 1)
  int turn_steps{16};                           ///< headings sampled when turning in place (≥ 4)
};

/// Walking for the displacement level: standing positions on free floor.
struct WalkingRange {
  double radius{1.5};    ///< m, from the human's floor position
  double spacing{0.25};  ///< m, grid step of the sampled floor points
  /// m kept between a standing position and any body's floor footprint (the
  /// world box of every support, robot link and other human reaching below
  /// the person's stature): about half the shoulder width.
  double clearance{0.25};
};

struct HumanModelParams {
  twin::Anthropometry anthropometry;
  FieldOfView fov;
  MotionRanges ranges;
  WalkingRange walking;
};

/// An eye position and the gaze directions allowed there: the gaze yaw (world
/// heading of the line of sight, rad, about +z from +x) within
/// [yaw_min, yaw_max] (or any heading when `any_yaw`), and the gaze elevation
/// (rad, positive up) within [pitch_min, pitch_max]. A point p is in view when
/// some allowed gaze has p within the field of view (a rectangle in heading
/// and elevation around the gaze).
struct EyeSample {
  Eigen::Vector3d eye{Eigen::Vector3d::Zero()};  ///< world, m
  double yaw_min{0.0};
  double yaw_max{0.0};
  bool any_yaw{false};
  double pitch_min{0.0};
  double pitch_max{0.0};
};

/// The directions an EyeSample allows, as a test without trigonometry: a
/// direction d (world, from the eye) is in the window when its heading is
/// within `half` of the centre heading (cos test) and its elevation within
/// [lo, hi] (sine tests). Built by HumanModel::window().
struct ViewWindow {
  double cos_c{1.0};
  double sin_c{0.0};
  double cos_half{-1.0};  ///< −1: any heading
  bool any_heading{true};
  double cos_lo{0.0};
  double sin_lo{-1.0};
  double cos_hi{0.0};
  double sin_hi{1.0};

  [[nodiscard]] bool contains(const Eigen::Vector3d& d) const {
    const double h = std::sqrt(d.x() * d.x() + d.y() * d.y());
    if (d.z() * cos_lo - h * sin_lo < 0.0) return false;  // below the lowest elevation
    if (h * sin_hi - d.z() * cos_hi < 0.0) return false;  // above the highest
    return any_heading || d.x() * cos_c + d.y() * sin_c >= h * cos_half;
  }
};

/// Shoulder positions, as a ring: every point at `radius` (m) from `centre`
/// in the horizontal plane (radius 0: one point). Turning in place sweeps
/// both shoulders around the body axis, which is a ring.
struct ShoulderSample {
  Eigen::Vector3d centre{Eigen::Vector3d::Zero()};  ///< world, m
  double radius{0.0};                               ///< m, horizontal
};

/// What one effort level adds on top of the lower levels.
struct EffortSamples {
  EffortLevel level{EffortLevel::none};
  std::vector<EyeSample> eyes;            ///< for see
  std::vector<ShoulderSample> shoulders;  ///< for reach
};

/// One person's effort model at their current pose and posture.
///
///  - see none: the current eye and gaze; head: the same eye (a head turn
///    moves the eye by a few cm about the neck, neglected) with the head's
///    yaw and pitch ranges; torso: eyes and shoulders carried by torso yaw
///    and forward lean about the hip centre; whole_body: standing up (when
///    seated) and turning in place — the standing eye sees every heading, the
///    standing shoulders sweep rings, plus standing leans at each heading;
///    displacement: standing at each free floor point within the walking
///    radius, any heading.
///  - reach arm: the two current shoulders; then as above.
///
/// A point is seen (reached) at level L when some sample of a level ≤ L sees
/// (reaches) it, so the sets are nested by construction: a level's samples
/// are its own plus all lower levels'.
class HumanModel {
 public:
  /// `world` gives the floor footprints for walking (supports, robot links,
  /// other humans); objects do not block walking. Throws std::invalid_argument
  /// for an unknown human or parameters out of range (naming the field).
  HumanModel(const twin::World& world, const std::string& human, const HumanModelParams& params = {});

  [[nodiscard]] const twin::HumanSpec& spec() const { return spec_; }
  [[nodiscard]] const HumanModelParams& params() const { return params_; }
  /// The frames of the current posture.
  [[nodiscard]] const twin::HumanFrames& frames() const { return frames_; }
  /// The frames after standing up at the same place (== frames() when standing).
  [[nodiscard]] const twin::HumanFrames& standingFrames() const { return standing_; }
  /// m, shoulder to the centre of the grasping hand.
  [[nodiscard]] double armLength() const { return frames_.arm_length; }

  /// What each level adds, indexed by EffortLevel (none first).
  [[nodiscard]] const std::array<EffortSamples, kEffortLevelCount>& levels() const { return levels_; }
  /// The free floor points sampled for displacement (world, z = 0).
  [[nodiscard]] const std::vector<Eigen::Vector3d>& walkingPoints() const { return walk_; }

  /// True when `p` (world) is within the field of view of some gaze `s` allows.
  [[nodiscard]] bool inView(const EyeSample& s, const Eigen::Vector3d& p) const {
    return window(s).contains(p - s.eye);
  }
  /// The view directions `s` allows with this model's field of view.
  [[nodiscard]] ViewWindow window(const EyeSample& s) const;
  /// True when `p` is within arm's length of some shoulder of `s`.
  [[nodiscard]] bool inReach(const ShoulderSample& s, const Eigen::Vector3d& p) const;

 private:
  twin::HumanSpec spec_;
  HumanModelParams params_;
  twin::HumanFrames frames_;
  twin::HumanFrames standing_;
  std::array<EffortSamples, kEffortLevelCount> levels_;
  std::vector<Eigen::Vector3d> walk_;
};

}  // namespace tandem::planner
