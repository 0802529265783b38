#pragma once
// Parallel-jaw grasps for any triangle mesh (the robot gripper's G_rg of
// Pandey et al. 2012, §III-A, Fig. 3(a)): antipodal contact pairs within the
// friction cones, rolled about the grasp axis, filtered by a box model of the
// hand against the object's triangles, ranked by antipodal quality and
// closeness to the centre of mass.
#include <tandem/twin/mesh.hpp>

#include <cstdint>
#include <vector>

namespace tandem::planner {

/// A parallel-jaw hand as three boxes, in the tool (TCP) frame T:
///   - z_T: the approach direction, from the palm towards the object;
///   - y_T: the closing axis (the fingers move along ±y_T);
///   - x_T = y_T × z_T (right-handed), along the finger width.
/// The TCP is the point the hand grasps: midway between the finger pads,
/// `tcp_to_tip` behind the fingertips. Each finger is a box of
/// finger_width (x) × finger_thickness (y) × finger_length (z) whose inner
/// face is at y = ±opening/2 and which spans z ∈ [tcp_to_tip − finger_length,
/// tcp_to_tip]. The palm is a box of palm_size (x, y, z) centred on the
/// z axis, its front face at z = tcp_to_tip − finger_length. The pads, the
/// part of each finger's inner face that grips, run pad_length back from the
/// fingertips (the Planner takes it from the scenario's gripper
/// finger_depth). Defaults approximate a Franka Emika hand (m).
struct GripperGeometry {
  double max_opening{0.08};                    ///< m, the widest finger gap
  double min_opening{0.005};                   ///< m, objects thinner than this are not graspable
  double finger_length{0.05};                  ///< m, along z_T
  double finger_width{0.02};                   ///< m, along x_T
  double finger_thickness{0.01};               ///< m, along y_T
  double tcp_to_tip{0.01};                     ///< m, from the TCP forward to the fingertips
  double pad_length{0.045};                    ///< m, along z_T back from the fingertips (capped at finger_length)
  Eigen::Vector3d palm_size{0.06, 0.2, 0.06};  ///< m, full extents along x_T, y_T, z_T
};

struct GraspOptions {
  double friction{0.5};        ///< Coulomb μ; the cone half-angle is atan μ
  int surface_samples{500};    ///< contact candidates sampled on the surface, area-weighted
  int approaches_per_axis{8};  ///< rolls about each grasp axis, evenly spaced over 2π
  std::uint64_t seed{1};       ///< seeds std::mt19937_64; same seed, same grasps
  int max_grasps{200};         ///< the best this many are kept
  /// m: the fingers open this much wider than the object (width + clearance
  /// ≤ max_opening) and are checked for collision opened so.
  double clearance{0.005};
  /// Weight of antipodal quality against COM closeness in the score, [0, 1].
  double antipodal_weight{0.3};
  /// m: COM closeness is 1 / (1 + com_distance / com_distance_scale).
  double com_distance_scale{0.02};
  /// Near-duplicates are dropped: a grasp whose centre lies within
  /// dedup_distance (m) of a better one with axes within dedup_angle (rad).
  double dedup_distance{0.004};
  double dedup_angle{0.2};
  /// Fingertip grasps (computeFingertipGrasps): m, how far above the plane
  /// of the resting facet the hand's lowest point (usually the fingertips)
  /// stops, so the fingers clear the support the object stands on.
  double fingertip_clearance{0.005};
  /// m: a fingertip grasp needs at least this much pad alongside the object
  /// on both sides (GripperGrasp::depth); shallower ones are dropped.
  double fingertip_min_depth{0.01};
  /// m: the pads are probed for the object every depth_step along z_T.
  double depth_step{0.002};
};

struct GripperGrasp {
  twin::Pose X_object_tool{twin::Pose::Identity()};  ///< the TCP frame T in the object frame
  double width{0.0};                                 ///< m, the distance between the two contacts
  double score{0.0};                                 ///< in [0, 1], higher is better
  double com_distance{0.0};                          ///< m, from the TCP to the centre of mass
  double antipodal_quality{0.0};                     ///< in [0, 1]: 1 = both contact normals on the grasp axis
  /// m: the length of pad (along z_T, from the fingertips back over
  /// pad_length) that lies alongside the object on both sides, probed on the
  /// pads' centre line every GraspOptions::depth_step.
  double depth{0.0};
  /// false: a full-depth grasp (the TCP at the contacts, the fingers as deep
  /// as the object lets them); true: a fingertip grasp, its TCP backed off
  /// along the approach so the hand clears the support of one resting facet.
  bool fingertip{false};
  /// A fingertip grasp's resting facet: its outward unit normal in the object
  /// frame (it points down, -z, when the object rests on it); zero for a
  /// full-depth grasp.
  Eigen::Vector3d support_normal{Eigen::Vector3d::Zero()};
};

/// Grasps for `mesh` (object frame, m; closed and wound counter-clockwise
/// from outside) with centre of mass `com` (object frame, m), sorted by score
/// descending. Deterministic for a given options.seed. Empty if nothing fits.
/// Bad meshes: contacts are sampled on triangles and paired by a ray cast,
/// so an empty mesh, a point cloud (no triangles) or a flat sheet gives no
/// grasps, zero-area triangles are never sampled or hit, and an open mesh is
/// grasped only where both contacts exist (no hull is substituted).
/// Each grasp's depth is measured; none is a fingertip grasp.
/// Throws std::invalid_argument on non-positive sizes, counts or friction.
[[nodiscard]] std::vector<GripperGrasp> computeGripperGrasps(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                                                             const GripperGeometry& gripper,
                                                             const GraspOptions& options = {});

/// An oriented box: centre and axes in the object frame, half extents (m).
struct OrientedBox {
  twin::Pose X_object_box{twin::Pose::Identity()};
  Eigen::Vector3d half_size{Eigen::Vector3d::Zero()};
};

/// The hand's palm and two fingers, opened to `opening` (m), placed at
/// X_object_tool: [palm, finger at +y_T, finger at −y_T].
[[nodiscard]] std::vector<OrientedBox> gripperBoxes(const GripperGeometry& gripper, const twin::Pose& X_object_tool,
                                                    double opening);

/// Whether the box and the triangle (a, b, c) overlap, closed sets (touching
/// counts), by the separating axis theorem (13 axes).
[[nodiscard]] bool boxTriangleOverlap(const OrientedBox& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c);

}  // namespace tandem::planner
