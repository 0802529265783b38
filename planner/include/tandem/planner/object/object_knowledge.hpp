#pragma once
// What the planner knows about one object, computed once per mesh and
// parameter set (Pandey et al. 2012, §III-A): its grasps per hand type (the
// robot's gripper and a human hand), the simultaneous compatible pairs of
// those, its stable placements on a plane and its orientations in space.
// Pure data.
#include <tandem/planner/object/fingertip_grasps.hpp>
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/planner/object/human_hand_grasps.hpp>
#include <tandem/planner/object/simultaneous_grasps.hpp>
#include <tandem/planner/object/space_orientations.hpp>
#include <tandem/planner/object/stable_placements.hpp>
#include <tandem/twin/scene.hpp>

#include <type_traits>
#include <vector>

namespace tandem::planner {

/// Every parameter of computeObjectKnowledge, in one place, so the cache key
/// and the computation cannot disagree about what they depend on.
struct KnowledgeParams {
  GripperGeometry gripper;
  GraspOptions grasps;
  StablePlacementOptions placements;
  HumanHandGeometry hand;  ///< an adult's hand (1.74 m stature)
  HandGraspOptions hand_grasps;
  SimultaneousOptions simultaneous;
  /// rad: the target spacing of the orientations in space
  /// (sampleSpaceOrientations); 0.35 rad (20°) gives 442 samples, a third of
  /// the show task's 60° top-up tolerance.
  double space_orientation_resolution{0.35};
};

struct ObjectKnowledge {
  std::vector<GripperGrasp> grasps;  ///< the robot gripper's full-depth grasps, best first
  /// The gripper's fingertip grasps (computeFingertipGrasps), best first.
  /// Tasks that put the object down rank them after every full-depth grasp
  /// (graspForPick); simultaneous pairs and holds use the full-depth ones.
  std::vector<GripperGrasp> fingertip_grasps;
  std::vector<StablePlacement> placements;  ///< most stable first
  std::vector<HandGrasp> hand_grasps;       ///< the human hand's, best first
  /// Pairs of indices into `grasps` and `hand_grasps`, best first.
  std::vector<SimultaneousPair> simultaneous;
  /// Orientations to hold the object in space (unit quaternions, w >= 0).
  std::vector<Eigen::Quaterniond> space_orientations;
};

/// The i-th gripper grasp a pick may use, full-depth ones first: i <
/// grasps.size() indexes grasps, the rest fingertip_grasps. Throws
/// std::out_of_range past both.
[[nodiscard]] inline const GripperGrasp& graspForPick(const ObjectKnowledge& k, std::size_t i) {
  return i < k.grasps.size() ? k.grasps[i] : k.fingertip_grasps.at(i - k.grasps.size());
}

/// How many grasps graspForPick indexes.
[[nodiscard]] inline std::size_t pickGraspCount(const ObjectKnowledge& k) {
  return k.grasps.size() + k.fingertip_grasps.size();
}

/// Wall-clock time (ms) of each set in computeObjectKnowledge.
struct KnowledgeTimings {
  double placements_ms{0.0};
  double gripper_grasps_ms{0.0};  ///< full-depth and fingertip
  double hand_grasps_ms{0.0};
  double simultaneous_ms{0.0};
  double space_orientations_ms{0.0};
};

/// Throws std::invalid_argument if the object has no mesh, and whatever the
/// individual computations throw for bad options. `timings` (may be null)
/// receives the time of each set.
[[nodiscard]] ObjectKnowledge computeObjectKnowledge(const twin::ObjectSpec& object, const KnowledgeParams& params,
                                                     KnowledgeTimings* timings = nullptr);

[[nodiscard]] ObjectKnowledge computeObjectKnowledge(const twin::ObjectSpec& object, const GripperGeometry& gripper,
                                                     const GraspOptions& grasp_options,
                                                     const StablePlacementOptions& placement_options);

// --- field lists ---------------------------------------------------------
// One place that names every field of each struct, in a fixed order. The
// cache hashes (parameters) and serialises (results) through these, so
// adding a field is one line here. `v` is called as v(field) for each field;
// T is the struct, const or not.
template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, KnowledgeParams>
void forEachField(V& v, T& p) {
  v(p.gripper);
  v(p.grasps);
  v(p.placements);
  v(p.hand);
  v(p.hand_grasps);
  v(p.simultaneous);
  v(p.space_orientation_resolution);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, ObjectKnowledge>
void forEachField(V& v, T& k) {
  v(k.grasps);
  v(k.fingertip_grasps);
  v(k.placements);
  v(k.hand_grasps);
  v(k.simultaneous);
  v(k.space_orientations);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, GripperGeometry>
void forEachField(V& v, T& g) {
  v(g.max_opening);
  v(g.min_opening);
  v(g.finger_length);
  v(g.finger_width);
  v(g.finger_thickness);
  v(g.tcp_to_tip);
  v(g.pad_length);
  v(g.palm_size);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, GraspOptions>
void forEachField(V& v, T& o) {
  v(o.friction);
  v(o.surface_samples);
  v(o.approaches_per_axis);
  v(o.seed);
  v(o.max_grasps);
  v(o.clearance);
  v(o.antipodal_weight);
  v(o.com_distance_scale);
  v(o.dedup_distance);
  v(o.dedup_angle);
  v(o.fingertip_clearance);
  v(o.fingertip_min_depth);
  v(o.depth_step);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, StablePlacementOptions>
void forEachField(V& v, T& o) {
  v(o.com_margin);
  v(o.coplanar_tolerance);
  v(o.coplanar_distance);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, GripperGrasp>
void forEachField(V& v, T& g) {
  v(g.X_object_tool);
  v(g.width);
  v(g.score);
  v(g.com_distance);
  v(g.antipodal_quality);
  v(g.depth);
  v(g.fingertip);
  v(g.support_normal);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, StablePlacement>
void forEachField(V& v, T& p) {
  v(p.contact_normal);
  v(p.X_plane_object);
  v(p.footprint);
  v(p.stability);
  v(p.facet);
  v(p.com_height);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, HumanHandGeometry>
void forEachField(V& v, T& h) {
  v(h.hand_length);
  v(h.hand_breadth);
  v(h.palm_length);
  v(h.palm_thickness);
  v(h.finger_length);
  v(h.finger_thickness);
  v(h.pad_width);
  v(h.pad_reach);
  v(h.power_max_aperture);
  v(h.power_min_aperture);
  v(h.pinch_max_aperture);
  v(h.pinch_min_aperture);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, HandGraspOptions>
void forEachField(V& v, T& o) {
  v(o.friction);
  v(o.surface_samples);
  v(o.approaches_per_axis);
  v(o.seed);
  v(o.max_grasps);
  v(o.clearance);
  v(o.antipodal_weight);
  v(o.com_distance_scale);
  v(o.dedup_distance);
  v(o.dedup_angle);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, SimultaneousOptions>
void forEachField(V& v, T& o) {
  v(o.min_clearance);
  v(o.max_pairs);
  v(o.gripper_clearance);
  v(o.hand_clearance);
  v(o.room_scale);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, HandGrasp>
void forEachField(V& v, T& g) {
  v(g.X_object_hand);
  v(g.kind);
  v(g.aperture);
  v(g.score);
  v(g.palm_distance);
  v(g.com_distance);
  v(g.antipodal_quality);
}

template <class V, class T>
requires std::is_same_v<std::remove_const_t<T>, SimultaneousPair>
void forEachField(V& v, T& p) {
  v(p.gripper);
  v(p.hand);
  v(p.clearance);
  v(p.score);
}

}  // namespace tandem::planner
