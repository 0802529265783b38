#pragma once
// Grasping-posture optimization for pre-grasp rotation, after L. Chang and
// N. Pollard, "Posture optimization for pre-grasp interaction planning"
// (../shared/papers/chang-pollard-pregrasp-posture-optimization.txt):
//
//  * the grasping posture (§III-C) is the arm configuration together with the
//    object's rotation angle about the vertical at lift-off: N+1 dimensions.
//    The object is held by one fixed handle grasp and its pivot stays on the
//    support, so the tool pose is fixed by (angle, grasp);
//  * the global selection is the earlier method ([3] of the paper): sample the
//    object angle (every 10° by default), sweep the redundancy parameter of
//    the analytic IK for each admissible handle grasp, score every posture,
//    keep the best;
//  * the local refinement (§IV-A) is a gradient search in the 2-D subspace
//    (redundancy parameter, object angle). Every subspace point is mapped to a
//    full posture by the analytic IK, choosing the solution nearest the
//    previous posture, so every visited posture satisfies the grasp
//    constraint exactly (no projected steps in the full space, which the
//    paper found to drift). Step halving makes the cost never increase;
//  * the cost (§IV-B) is the multi-joint payload margin (cost = −margin, kg)
//    or the static torque magnitude of one chosen joint (N·m).
//
// For a Panda-class arm the redundancy parameter is q7 (panda_ik.hpp). All
// frames are the arm chain's base frame unless named otherwise. Thread-safe:
// every function works on its own RobotData.
#include <tandem/planner/kinematics/dynamics.hpp>
#include <tandem/planner/kinematics/panda_ik.hpp>

#include <cstddef>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace tandem::planner {

/// The object stands on its support and may only turn about the vertical
/// (−gravity, PregraspOptions::gravity) through a pivot.
struct PivotSetup {
  twin::Pose X_base_object{twin::Pose::Identity()};     ///< object pose at rotation angle 0, chain base frame
  Eigen::Vector3d pivot_base{Eigen::Vector3d::Zero()};  ///< a point on the vertical rotation axis, chain base frame, m
  std::vector<twin::Pose> handle_grasps;  ///< admissible X_object_tool grasps (tool = the model's tool frame)
  double object_mass{1.0};                ///< kg
  Eigen::Vector3d com_object{Eigen::Vector3d::Zero()};  ///< m, object frame
};

enum class PostureCostKind {
  payload_margin,  ///< cost = −(payload capacity at the object's COM − object mass), kg
  joint_torque,    ///< cost = |τ_j| of PostureCost::joint with the object held, N·m
};
[[nodiscard]] const char* toString(PostureCostKind kind);

struct PostureCost {
  PostureCostKind kind{PostureCostKind::payload_margin};
  int joint{-1};  ///< q index (0-based) of the joint for joint_torque; ignored otherwise
};

/// Direct grasping (no rotation) is angle_min = angle_max = 0.
struct PregraspOptions {
  double angle_step{10.0 * std::numbers::pi / 180.0};  ///< rad, spacing of the sampled object angles (> 0)
  double angle_min{-std::numbers::pi};                 ///< rad, the object angle range [angle_min, angle_max]
  double angle_max{std::numbers::pi};                  ///< rad; a full turn samples −π but not +π twice
  double redundancy_step{0.05};                        ///< rad, spacing of the redundancy sweep (> 0)
  PostureCost cost;
  int max_steps{100};            ///< accepted gradient steps at most (≥ 0; 0 = no refinement)
  double initial_step{0.1};      ///< rad, first trial step length in the 2-D subspace (> 0)
  double max_step{0.4};          ///< rad, the step length never grows beyond this
  double min_step{1e-4};         ///< rad, the search stops when halving goes below this
  double difference_step{1e-5};  ///< rad, finite-difference step of the IK map (> 0)
  /// Cost units (kg or N·m): the search stops after an accepted step that
  /// improves the cost by less than this.
  double min_improvement{1e-4};
  /// rad: the IK solution nearest the previous posture must be within this of
  /// it in every joint, else the subspace point is rejected (branch continuity).
  double max_joint_jump{0.35};
  /// The best postures of this many sampled angles are refined (≥ 1); the
  /// lowest refined cost wins. With more than one, `initial` is the start of
  /// the winning refinement.
  int refine_candidates{1};
  Eigen::Vector3d gravity{standardGravity()};  ///< m/s², chain base frame; the vertical is −gravity
};

/// One grasping posture: (q, object_angle) with the object held by
/// handle_grasps[grasp_index].
struct GraspingPosture {
  double object_angle{0.0};       ///< rad about the vertical, from the initial pose
  double redundancy{0.0};         ///< the arm's redundancy parameter (q7 for Panda-class), rad
  std::size_t grasp_index{0};     ///< into PivotSetup::handle_grasps
  Eigen::VectorXd q;              ///< the full arm posture, dim dof
  double payload_margin_kg{0.0};  ///< payload capacity at the object's COM minus its mass, kg
  int limiting_joint{-1};         ///< q index of the joint that sets the margin
  double cost{0.0};               ///< lower is better (see PostureCostKind)
};

struct PregraspResult {
  std::optional<GraspingPosture> initial;  ///< the global selection's pick
  std::optional<GraspingPosture> refined;  ///< after the local gradient search
  std::vector<GraspingPosture> steps;      ///< every posture the gradient search accepted, in order
  std::string reason;                      ///< why nothing was found, when nothing was
};

/// Returns true to accept a posture (dim dof), e.g. collision-free; an empty
/// function accepts all.
using PostureFilter = std::function<bool(const Eigen::VectorXd&)>;

/// X_base_object after turning the object by `angle` (rad) about the
/// vertical (−gravity) through setup.pivot_base.
[[nodiscard]] twin::Pose rotatedObjectPose(const PivotSetup& setup, double angle,
                                           const Eigen::Vector3d& gravity = standardGravity());

/// The tool pose X_base_tool that holds handle_grasps[grasp_index] with the
/// object turned by `angle`. Throws std::invalid_argument on a bad index.
[[nodiscard]] twin::Pose graspTarget(const PivotSetup& setup, double angle, std::size_t grasp_index,
                                     const Eigen::Vector3d& gravity = standardGravity());

/// Scores q (dim dof) as a grasping posture at (angle, grasp_index), without
/// checking the grasp constraint. std::nullopt when the payload margin is not
/// bounded (the arm's own weight overloads a joint, or no joint is loaded).
/// Throws std::invalid_argument on bad options or setup (see
/// optimizePregraspPosture) or a wrong-sized q.
[[nodiscard]] std::optional<GraspingPosture> evaluateGraspingPosture(const PandaIk& ik, const PivotSetup& setup,
                                                                     const PregraspOptions& options, double angle,
                                                                     std::size_t grasp_index, const Eigen::VectorXd& q);

/// The global selection: the best posture (lowest cost) of each sampled angle
/// that has one, sorted by cost ascending (ties by angle). Empty when no
/// handle grasp is reachable (within the limits, admissible, bounded margin)
/// at any sampled angle. Throws as optimizePregraspPosture.
[[nodiscard]] std::vector<GraspingPosture> selectGraspingPostures(const PandaIk& ik, const PivotSetup& setup,
                                                                  const PregraspOptions& options,
                                                                  const PostureFilter& admissible = {});

/// The local refinement from `start` (a posture on the constraint manifold):
/// result.initial = start, result.steps the accepted postures, result.refined
/// the last of them (start when no step improved). The object angle stays in
/// [angle_min, angle_max], the redundancy parameter in its joint limits.
/// Throws as optimizePregraspPosture, and on a start whose grasp_index or q is
/// out of range.
[[nodiscard]] PregraspResult refinePregraspPosture(const PandaIk& ik, const PivotSetup& setup,
                                                   const PregraspOptions& options, const GraspingPosture& start,
                                                   const PostureFilter& admissible = {});

/// Global selection, then local refinement of the best refine_candidates
/// angles. When nothing is reachable, initial and refined are empty and
/// reason says why. Throws std::invalid_argument on bad options (a
/// non-positive step, angle_min > angle_max, a joint_torque joint out of
/// range, negative counts) or setup (negative or non-finite mass).
[[nodiscard]] PregraspResult optimizePregraspPosture(const PandaIk& ik, const PivotSetup& setup,
                                                     const PregraspOptions& options,
                                                     const PostureFilter& admissible = {});

}  // namespace tandem::planner
