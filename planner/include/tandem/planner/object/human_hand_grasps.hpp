#pragma once
// Grasps by a simplified human hand (the anthropomorphic hand's G_ah of
// Pandey et al. 2012, §III-A, Fig. 3(a)): antipodal contact pairs sampled on
// the object as for the gripper, taken as a power grasp (palm on the object,
// fingers wrapped around it) or a pinch (thumb and index pads), the hand's
// envelope boxes checked against the object's triangles, scored and sorted.
// The robot needs them to reason about hand-over (give, §III-D): where the
// person can take hold of the object while the robot still holds it.
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/twin/mesh.hpp>

#include <cstdint>
#include <vector>

namespace tandem::planner {

/// A human hand as three envelope boxes in the hand frame H:
///   - z_H: the approach, from the palm towards the object;
///   - y_H: the closing axis, from the thumb (at −y_H) to the opposing
///     fingers (at +y_H); for a power grasp this is the palm's length
///     (wrist → knuckles), the object lying across the palm;
///   - x_H = y_H × z_H (right-handed), across the hand's breadth.
/// The origin is the grasp centre: midway between the two contacts.
///
/// Sizes (m) follow adult anthropometry. Hand length (wrist crease to the
/// tip of the middle finger) is about 0.1085 × stature: Zafar et al., "Correlation
/// between height and hand size", J. Med. Sci. (Peshawar) 25(4), 2017, report
/// male means of 173.7 cm stature and 18.85 cm hand length. Hand breadth
/// (across the metacarpal heads) is about 0.445 × hand length: Ibeachu et al.,
/// Asian J. Med. Sci. 3(8):146–150, 2011, report a male hand index
/// (breadth / length) of 45.2 % from 19.02 cm × 8.58 cm; the British adult male
/// median breadth of 85 mm (Pheasant, "Bodyspace", as tabulated by CityU
/// Hong Kong's online anthropometry, dimension 29) agrees. The remaining
/// proportions (palm length, finger and pad sizes, palm thickness) are round
/// fractions of hand length chosen for an envelope, not measured values.
struct HumanHandGeometry {
  double hand_length{0.189};       ///< m, wrist crease to the middle fingertip
  double hand_breadth{0.084};      ///< m, across the metacarpal heads (x_H)
  double palm_length{0.107};       ///< m, wrist crease to the knuckles (y_H in a power grasp)
  double palm_thickness{0.03};     ///< m, back of the hand to the palm (z_H)
  double finger_length{0.082};     ///< m, knuckle to fingertip; bounds how far fingers reach (z_H)
  double finger_thickness{0.018};  ///< m, one finger's depth (y_H)
  double pad_width{0.019};         ///< m, a fingertip's breadth (x_H), for the pinch pads
  /// m: a pinch's pads reach this far past the grasp centre along z_H.
  double pad_reach{0.008};
  double power_max_aperture{0.10};   ///< m, the widest object a power grasp encloses
  double power_min_aperture{0.015};  ///< m, thinner than this the fingers cannot wrap
  double pinch_max_aperture{0.08};   ///< m, the widest thumb–index span
  double pinch_min_aperture{0.002};  ///< m

  /// The hand of a person `stature_m` (m) tall, every size scaled from the
  /// default 1.742 m adult (hand length 0.1085 × stature). Throws
  /// std::invalid_argument unless 0.5 ≤ stature_m ≤ 2.5.
  [[nodiscard]] static HumanHandGeometry fromStature(double stature_m);
};

struct HandGraspOptions {
  double friction{0.5};        ///< Coulomb μ of skin on the object; cone half-angle atan μ
  int surface_samples{400};    ///< contact candidates sampled on the surface, area-weighted
  int approaches_per_axis{8};  ///< rolls about each closing axis, evenly spaced over 2π
  std::uint64_t seed{1};       ///< seeds std::mt19937_64; same seed, same grasps
  /// The best this many of each kind are kept, so far-from-COM pinches
  /// (a bottle's cap) are not crowded out by power grasps.
  int max_grasps{200};
  /// m: the hand opens this much wider than the object, the palm stands this
  /// far off it, and the boxes are checked for collision so.
  double clearance{0.004};
  /// Weight of antipodal quality against COM closeness in the score, [0, 1].
  double antipodal_weight{0.3};
  /// m: COM closeness is 1 / (1 + com_distance / com_distance_scale).
  double com_distance_scale{0.05};
  /// Near-duplicates (same kind, centres within dedup_distance m, closing
  /// axes and approaches within dedup_angle rad) of better grasps are dropped.
  double dedup_distance{0.004};
  double dedup_angle{0.2};
};

struct HandGrasp {
  enum class Kind { power, pinch };
  twin::Pose X_object_hand{twin::Pose::Identity()};  ///< the hand frame H in the object frame
  Kind kind{Kind::power};
  double aperture{0.0};  ///< m, the distance between the two contacts
  double score{0.0};     ///< in [0, 1], higher is better
  /// m, from the origin back (−z_H) to the palm's front face. Power: the
  /// object's depth behind the centre plus clearance (the palm touches);
  /// pinch: the finger length behind the pad tips.
  double palm_distance{0.0};
  double com_distance{0.0};       ///< m, from the grasp centre to the centre of mass
  double antipodal_quality{0.0};  ///< in [0, 1]: 1 = both contact normals on the closing axis
};

/// The hand's envelope for `grasp` in the object frame, opened to
/// aperture + clearance (m): [palm, fingers at +y_H, thumb at −y_H]. Power:
/// the palm box spans the hand breadth × palm length; fingers and thumb are
/// slabs reaching from the palm face to the centre plane (z_H = 0). Pinch:
/// index and thumb are pad-wide rods from z_H = pad_reach back to the palm.
[[nodiscard]] std::vector<OrientedBox> handBoxes(const HumanHandGeometry& hand, const HandGrasp& grasp,
                                                 double clearance);

/// Power and pinch grasps for `mesh` (object frame, m; closed, wound
/// counter-clockwise from outside) with centre of mass `com` (object frame,
/// m), sorted by score descending. Deterministic for a given options.seed.
/// Empty if nothing fits. Throws std::invalid_argument on bad sizes, counts,
/// friction, or triangles indexing missing vertices.
[[nodiscard]] std::vector<HandGrasp> computeHumanHandGrasps(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                                                            const HumanHandGeometry& hand,
                                                            const HandGraspOptions& options = {});

}  // namespace tandem::planner
