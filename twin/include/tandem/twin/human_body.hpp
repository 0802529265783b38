#pragma once
// A parametric human: segment lengths from stature, a seated or standing
// posture, the eye frame, the shoulders and a body made of primitives.
#include <tandem/twin/scene.hpp>

#include <array>
#include <vector>

namespace tandem::twin {

/// Segment lengths as fractions of stature H, from Drillis & Contini (1966)
/// as tabulated in D. A. Winter, "Biomechanics and Motor Control of Human
/// Movement", 4th ed., Fig. 4.1. Heights are above the floor when standing.
struct Anthropometry {
  double eye_height{0.936};       ///< × H
  double shoulder_height{0.818};  ///< × H
  double hip_height{0.530};       ///< × H (greater trochanter)
  double knee_height{0.285};      ///< × H
  double shoulder_width{0.259};   ///< × H, between the shoulder joints
  double hip_width{0.191};        ///< × H
  double upper_arm{0.186};        ///< × H
  double forearm{0.146};          ///< × H
  double hand{0.108};             ///< × H
  double thigh{0.245};            ///< × H
  double head_height{0.130};      ///< × H, chin to crown
};

/// The frames and sizes derived for one person.
struct HumanFrames {
  Pose X_W_eye{Pose::Identity()};            ///< between the eyes; x forward, z up
  std::array<Eigen::Vector3d, 2> shoulders;  ///< world, m: [left, right]
  double arm_length{0.0};                    ///< m, shoulder to the centre of the grasping hand
  double seat_height{0.0};                   ///< m above the floor; 0 when standing
};

[[nodiscard]] HumanFrames humanFrames(const HumanSpec& human, const Anthropometry& table = Anthropometry{});

/// Body primitives (head, torso, upper arms, thighs, legs, and a chair when
/// seated) in the human's frame: geometry[i].origin is X_human_shape.
[[nodiscard]] std::vector<Geometry> humanBodyGeometry(const HumanSpec& human,
                                                      const Anthropometry& table = Anthropometry{});

}  // namespace tandem::twin
