#pragma once
// Task parameters with the paper's defaults; a scenario step may override
// any of them by name (behaviors maps the names onto these fields).
#include <tandem/planner/human/alignment.hpp>
#include <tandem/planner/human/effort_level.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace tandem::planner {

/// Motion parameters shared by every pick-and-place task.
struct MotionParams {
  double approach_distance{0.10};  ///< m: pre-grasp / retreat offset along the tool's approach axis
  double lift_height{0.08};        ///< m: vertical lift after the grasp and before the placement
  double velocity_scale{0.5};      ///< fraction of each joint's velocity limit
  double grasp_margin{-0.002};     ///< m: contact tolerance at the grasp (pads touch the object)
  std::size_t max_grasps{16};      ///< grasps kept after the IK-at-pick stage
  /// Fraction of each joint's acceleration limit (the Panda's are Franka's
  /// published ones, see time_parametrization.hpp).
  double acceleration_scale{0.5};
  /// m: clearance the free-space paths (approach, carry, return) keep from
  /// everything, so that the motion between two checked states (at most
  /// JointPathOptions::max_check_step apart per joint) cannot reach an
  /// obstacle; an end that is itself closer is planned at contact (0).
  double path_clearance{0.01};
  int path_max_iterations{3000};      ///< RRTConnect iterations per free-space path
  int collision_free_ik_attempts{4};  ///< IK solver calls per configuration before a collision rejects it
};

/// make_accessible (Pandey et al. 2012, §IV): on a support, visible and
/// reachable by the human with the least effort, top kept upright.
struct MakeAccessibleParams {
  double grid_step{0.04};                         ///< m: spacing of candidate places on support tops
  double edge_margin{0.02};                       ///< m: footprint to the support's edge
  double min_clearance{0.05};                     ///< m: surface distance to every other object
  double max_upright_error{10.0 * M_PI / 180.0};  ///< rad: top vector vs world up
  double yaw_step{M_PI / 4.0};                    ///< rad: turns of each stable placement about the vertical
  double drop_height{0.002};                      ///< m: the object is released this far above the top
  std::size_t max_triplets{60};                   ///< ⟨place, orientation⟩ pairs tried with IK, best first
  /// m: how far the released object may move while physics settles it at
  /// its placement (the `settle` stage); the sequencer's postcondition default.
  double max_settle_motion{0.01};
  MotionParams motion;
};

/// place (Pandey et al. 2012, §IV, "place: on a named support or region"):
/// put the object on the support the step names, optionally inside an
/// axis-aligned region of its top (world xy, m), top kept upright. No human
/// is involved, so the hierarchy has one level ("none").
struct PlaceParams {
  double grid_step{0.04};                         ///< m: spacing of candidate places on the support's top
  double edge_margin{0.02};                       ///< m: footprint to the support's edge
  double min_clearance{0.03};                     ///< m: surface distance to every other object
  double max_upright_error{10.0 * M_PI / 180.0};  ///< rad: top vector vs world up
  double yaw_step{M_PI / 4.0};                    ///< rad: turns of each stable placement about the vertical
  double drop_height{0.002};                      ///< m: the object is released this far above the top
  /// true: the `upright` constraint may be dropped when no upright placement
  /// fits (the plan's `relaxed` then lists it).
  bool relax_upright{false};
  /// The region (world xy, m) the footprint must lie in; ±infinity = the whole top.
  double region_min_x{-std::numeric_limits<double>::infinity()}, region_min_y{-std::numeric_limits<double>::infinity()};
  double region_max_x{std::numeric_limits<double>::infinity()}, region_max_y{std::numeric_limits<double>::infinity()};
  MotionParams motion;
};

/// pregrasp_rotate (Chang & Pollard, ../shared/papers/chang-pollard-pregrasp-
/// posture-optimization.txt, §III-C and §IV): hold the object's handle, pivot
/// it on its support about the vertical through its centre of mass to the
/// grasping posture with the best cost, check the lift-off there, set it down
/// and let go, so that the next (transport) step grasps it in that posture.
struct PregraspRotateParams {
  // The grasping-posture search (pregrasp_posture.hpp, PregraspOptions).
  double angle_step{10.0 * M_PI / 180.0};  ///< rad between sampled object angles (global selection)
  double angle_min{-M_PI};                 ///< rad: the object angles searched, from the current one
  double angle_max{M_PI};
  /// 0: the multi-joint payload margin; N ≥ 1: the torque of joint N alone (1-based).
  int cost_joint{0};
  // Which gripper grasps are on the handle: at least handle_min_radius from
  // the pivot axis, within handle_half_angle of the side opposite the
  // object's front (V_F), seen from above.
  double handle_min_radius{0.12};                 ///< m
  double handle_half_angle{60.0 * M_PI / 180.0};  ///< rad
  // The motion.
  double pivot_step{M_PI / 180.0};   ///< rad of object angle between pivot IK points
  double pivot_velocity_scale{0.2};  ///< fraction of the joint velocity limits while pivoting
  double lift_off_height{0.03};      ///< m: the vertical lift-off checked at the grasping posture
  /// Grasping postures (best per sampled angle, best first) refined and
  /// tried with the motion before a turning grasp is tried, and the angles
  /// θ* a turning grasp may turn the object to (12: the payload and joint-2
  /// kettle sweeps, scenarios/kettle_sweep.yaml, need up to that many).
  std::size_t max_candidates{12};
  // Turning grasps (Chang & Pollard §III-B-1): when no handle grasp can start
  // the pivot where the object stands, another grasp turns it first.
  std::size_t max_turns{3};            ///< turns (regrasps) of the turning grasp at most, each an equal share
  std::size_t max_turning_grasps{12};  ///< turning grasps tried per turn, best score first
  MotionParams motion;                 ///< approach distance, speeds, clearances
};

/// show (Pandey et al. 2012, §IV "Show an object", §V Fig. 7): hold the
/// object up in space in front of the human, not placed: its front towards
/// the eye and its top up within Φ = θ = 60°, the robot's wrist within ±75°
/// (§IV), the object visible with the arm drawn (visible fraction in the
/// show band, 0.9–1.1), the best of max_feasible by visibility
/// score (§IV: "ranking the orientations based on their visibility scores").
/// The hold points are a grid in a box in the human's eye frame (the paper
/// takes them from the Mightability see map; the box keeps them where a
/// person looks at a shown object, eye to chest height) whose points the
/// human sees at the level and the robot may reach.
struct ShowParams {
  /// false: no visibility render (Fig. 7(d)-(e): the plan may then hide the
  /// object behind the arm); the chosen plan is still scored for the report.
  bool use_visibility{true};
  double max_front_angle{60.0 * M_PI / 180.0};  ///< rad: Φ of the object (§IV)
  double max_top_angle{60.0 * M_PI / 180.0};    ///< rad: θ of the object (§IV)
  double max_wrist_angle{75.0 * M_PI / 180.0};  ///< rad: Φ and θ of the wrist (§IV, ±75°)
  double min_visible_fraction{0.9};             ///< the show band's lower end
  double grid_step{0.05};                       ///< m: spacing of the hold points
  /// m: the preferred eye-to-object distance; points are ranked by their angle
  /// off the eye's optical axis (rad) plus their distance from this (m, 1 m ~ 1 rad).
  double hold_distance{0.55};
  double min_distance{0.35};  ///< m: hold points at least this far in front of the eye (eye x)
  double max_distance{0.80};  ///< m: and at most this far
  double half_width{0.30};    ///< m: to either side of the eye (eye y)
  double below_eye{0.45};     ///< m: down to this far below the eye (about chest height)
  double above_eye{0.05};     ///< m: up to this far above it
  /// m: hold points farther than this from the arm's base link are out of the
  /// robot's reach (Franka Emika Panda datasheet: 855 mm maximum reach).
  double robot_reach{0.855};
  std::size_t max_places{10};  ///< hold points tried per effort level, best ranked first
  /// Orientations in space tried per hold point, the best aligned (Φ + θ
  /// least) first; bounds the search when nothing is feasible.
  std::size_t max_orientations{10};
  std::size_t max_feasible{5};  ///< feasible candidates ranked by visibility score (best of K)
  MotionParams motion;
};

/// give (Pandey et al. 2012, §IV "Give an object", §V Fig. 8): show's hold,
/// plus the human reaches the object with the least effort (the levels are
/// the reach levels, a point's effort the larger of its see and reach
/// efforts) and a simultaneous compatible grasp (§III-D): the robot's grasp
/// leaves room for a human hand grasp that comes from the person's side.
struct GiveParams {
  ShowParams hold;
  /// false: any grasp (Fig. 8(d): the most stable, near the centre); true:
  /// only grasps with a compatible human hand grasp, the most room first (Fig. 8(e)).
  bool use_simultaneous{true};
  /// rad: the human hand's approach within this of the direction from the
  /// person's nearest shoulder to the object (90°: from the person's side).
  double max_hand_approach_angle{90.0 * M_PI / 180.0};
};
}  // namespace tandem::planner

namespace tandem::planner {

/// A closed range [min, max] of a score.
struct ScoreBand {
  double min{0.0};
  double max{1.0};
  [[nodiscard]] bool contains(double value) const { return value >= min && value <= max; }
};

/// Accepted visible fractions (VisibilityScore::visible_fraction) per task:
/// the bands of the original LAAS implementation of Pandey et al. (2012), as
/// given with the visible-fraction bands. Bounds beyond [0, 1] make the ends inclusive under
/// rounding.
struct VisibleFractionBands {
  ScoreBand show{0.9, 1.1};
  ScoreBand give{0.9, 1.1};
  ScoreBand make_accessible{0.9, 1.0};
  ScoreBand hide{-0.1, 0.05};
};

/// hide (Pandey et al. 2012, §IV "Hide an object from the human": "place the
/// object somewhere on a support plane, so that the human cannot see it,
/// with a particular effort level. There will be no constraint about
/// maintaining the object upright or reachability by the human"): on any
/// support top where the human does not see it at `effort` or less. Any
/// orientation is allowed, but an upright one is preferred: the `upright`
/// constraint is relaxed (the plan's `relaxed` lists it) only when no upright
/// placement hides the object (§V, Fig. 10: "no orientation is allowing the
/// object to put upright to hide").
struct HideParams {
  /// The effort up to which the human must not see the object. Default
  /// `none`, the least: hidden from where the human looks now, as in Fig. 10
  /// (the paper leaves the level to the task); a higher level also hides it
  /// from the head's, torso's, ... reorientations (the levels nest).
  EffortLevel effort{EffortLevel::none};
  double grid_step{0.04};                         ///< m: spacing of candidate places on support tops
  double edge_margin{0.02};                       ///< m: footprint to the support's edge
  double min_clearance{0.03};                     ///< m: surface distance to every other object
  double max_upright_error{10.0 * M_PI / 180.0};  ///< rad: top vector vs world up, for `upright`
  double yaw_step{M_PI / 4.0};                    ///< rad: turns of each stable placement about the vertical
  double drop_height{0.002};                      ///< m: the object is released this far above the top
  /// The largest visible fraction from the human's eye (rendered, the
  /// Mightability map checks only the centre-of-mass cell): the hide band's
  /// maximum (VisibleFractionBands::hide).
  double max_visible_fraction{VisibleFractionBands{}.hide.max};
  MotionParams motion;
};

/// The human-perspective checks' defaults (Pandey et al. 2012, §V, "Show an
/// object": Φ = θ = 60° for the object, ±75° for the wrist).
struct HumanPerspectiveParams {
  VisibleFractionBands visible_fraction;
  AlignmentBounds object_alignment;
  AlignmentBounds wrist_alignment{75.0 * M_PI / 180.0, 75.0 * M_PI / 180.0};
};

}  // namespace tandem::planner
