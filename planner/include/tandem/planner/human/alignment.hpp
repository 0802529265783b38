#pragma once
// Alignment of an object, or of the robot's wrist, from a human's eye
// (Pandey et al. 2012, §III-F "Alignment constraints on object's 'to place'
// orientations from human's perspective" and §III-G for the wrist).
//
// How the paper's definition is read here. The object (frame F_P, front V_F,
// top V_T) is completely aligned to the eye when (i) V_F points at the eye
// frame's origin and (ii) V_T is parallel to the eye's H_z. A deviation is
// "±Φ about V_T of F_P followed by ±θ about V_F". A turn about V_T moves only
// the front, and a turn about the (turned) front moves only the top, so:
//   * Φ, the front angle, is the angle between V_F and the line of sight back
//     to the eye (the unit vector from the object's origin to the eye's);
//   * θ, the top angle, is the angle between V_T and H_z as the person sees it
//     at the object: the part of H_z perpendicular to that line of sight
//     (when the object is not at eye height, V_F cannot point at the eye and
//     be perpendicular to H_z itself; then (i) and (ii) together mean this).
//     When the line of sight is parallel to H_z, H_z itself is used.
// For every orientation the paper's two turns produce from the aligned one,
// these angles are exactly |Φ| and |θ| (the unit tests check it). A turn
// outside that two-parameter family (tilting the front up or down about the
// object's side axis) raises both, so the bounds ±Φ_max, ±θ_max accept a
// neighbourhood of the paper's family rather than a set of measure zero.
#include <tandem/twin/scene.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace tandem::planner {

/// Allowed deviations of a frame's front and top from the human's eye
/// (alignment.hpp; Pandey et al. 2012, §III-F and §III-G), rad.
struct AlignmentBounds {
  double max_front_angle{60.0 * M_PI / 180.0};  ///< Φ bound: show's 60° (§V)
  double max_top_angle{60.0 * M_PI / 180.0};    ///< θ bound: show's 60° (§V)
};

/// The two deviation angles, rad, each in [0, π].
struct AlignmentAngles {
  double front_angle{0.0};  ///< Φ: V_F against the line of sight to the eye
  double top_angle{0.0};    ///< θ: V_T against the eye's up seen at the object
  /// |Φ| ≤ max_front_angle and |θ| ≤ max_top_angle.
  [[nodiscard]] bool within(const AlignmentBounds& bounds) const {
    return front_angle <= bounds.max_front_angle && top_angle <= bounds.max_top_angle;
  }
};

/// The angles of a frame at p_W (world, m) whose front and top are front_W
/// and top_W (world, any length > 0), seen from X_W_eye (x forward, z up).
/// Throws std::invalid_argument for a zero or non-finite vector, or when p_W
/// is the eye's origin.
[[nodiscard]] AlignmentAngles alignmentAngles(const Eigen::Vector3d& p_W, const Eigen::Vector3d& front_W,
                                              const Eigen::Vector3d& top_W, const twin::Pose& X_W_eye);

/// The object's alignment at X_W_object: its origin, and ObjectSpec::front
/// and ::top (object frame) turned into the world. Throws as alignmentAngles.
[[nodiscard]] AlignmentAngles objectAlignment(const twin::ObjectSpec& object, const twin::Pose& X_W_object,
                                              const twin::Pose& X_W_eye);

/// The wrist's own front and top, in the wrist (tool) frame. The defaults
/// follow the Panda's TCP frame (panda_hand_tcp): z is the approach axis,
/// out of the palm between the fingers, so the wrist's front points at the
/// person when the hand holds the object out towards them, palm behind it;
/// x is perpendicular to the fingers' closing direction (y).
struct WristAxes {
  Eigen::Vector3d front{Eigen::Vector3d::UnitZ()};
  Eigen::Vector3d top{Eigen::Vector3d::UnitX()};
};

/// The wrist's alignment (§III-G, "by the same rule" as the object's) at
/// X_W_wrist (world). Throws as alignmentAngles.
[[nodiscard]] AlignmentAngles wristAlignment(const twin::Pose& X_W_wrist, const twin::Pose& X_W_eye,
                                             const WristAxes& axes = {});

}  // namespace tandem::planner
