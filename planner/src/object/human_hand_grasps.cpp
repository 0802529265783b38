// Human-hand grasp synthesis: the gripper's antipodal sampling (one contact
// sampled, the other by a ray straight through the object), each pair tried
// as a power grasp and as a pinch at several rolls, the hand's three envelope
// boxes checked against the mesh through the shared BVH.
#include <tandem/planner/object/human_hand_grasps.hpp>

#include "mesh_queries.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace tandem::planner {

namespace {

using detail::TriangleBvh;

// Stature (m) of the default hand: 0.189 m hand length / 0.1085 (see the
// header for the sources).
constexpr double kReferenceStature = 0.189 / 0.1085;

void checkArguments(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com, const HumanHandGeometry& h,
                    const HandGraspOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("computeHumanHandGrasps: " + what); };
  if (!com.allFinite()) fail("the centre of mass is not finite");
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= mesh.vertices.size())
        fail("a triangle indexes a missing vertex");
    }
  }
  if (!(h.hand_breadth > 0.0) || !(h.palm_length > 0.0) || !(h.palm_thickness > 0.0) || !(h.finger_length > 0.0) ||
      !(h.finger_thickness > 0.0) || !(h.pad_width > 0.0) || h.pad_reach < 0.0) {
    fail("hand sizes must be positive (pad_reach >= 0)");
  }
  if (h.power_min_aperture < 0.0 || h.power_min_aperture > h.power_max_aperture || h.pinch_min_aperture < 0.0 ||
      h.pinch_min_aperture > h.pinch_max_aperture) {
    fail("apertures must satisfy 0 <= min <= max for power and pinch");
  }
  if (!(o.friction > 0.0)) fail("friction must be positive");
  if (o.surface_samples < 0 || o.approaches_per_axis < 1 || o.max_grasps < 0) {
    fail("surface_samples and max_grasps must be >= 0, approaches_per_axis >= 1");
  }
  if (o.clearance < 0.0 || !(o.com_distance_scale > 0.0) || o.antipodal_weight < 0.0 || o.antipodal_weight > 1.0) {
    fail("clearance must be >= 0, com_distance_scale > 0, antipodal_weight in [0, 1]");
  }
}

// Whether `grasp`'s envelope misses every triangle. The fingers go first:
// they reach around the object and so collide most often.
bool envelopeFree(const TriangleBvh& bvh, const HumanHandGeometry& hand, const HandGrasp& grasp, double clearance) {
  const auto boxes = handBoxes(hand, grasp, clearance);
  return !bvh.overlaps(boxes[1]) && !bvh.overlaps(boxes[2]) && !bvh.overlaps(boxes[0]);
}

}  // namespace

HumanHandGeometry HumanHandGeometry::fromStature(double stature_m) {
  if (!(stature_m >= 0.5 && stature_m <= 2.5)) {
    throw std::invalid_argument("HumanHandGeometry::fromStature: stature must be in [0.5, 2.5] m, got " +
                                std::to_string(stature_m));
  }
  const double s = stature_m / kReferenceStature;
  HumanHandGeometry h;
  for (double* v : {&h.hand_length, &h.hand_breadth, &h.palm_length, &h.palm_thickness, &h.finger_length,
                    &h.finger_thickness, &h.pad_width, &h.pad_reach, &h.power_max_aperture, &h.power_min_aperture,
                    &h.pinch_max_aperture, &h.pinch_min_aperture}) {
    *v *= s;
  }
  return h;
}

std::vector<OrientedBox> handBoxes(const HumanHandGeometry& h, const HandGrasp& grasp, double clearance) {
  const double opening = grasp.aperture + clearance;
  const double pd = grasp.palm_distance;
  std::vector<OrientedBox> boxes(3);
  auto place = [&](OrientedBox& b, const Eigen::Vector3d& centre_H, const Eigen::Vector3d& size) {
    b.X_object_box = grasp.X_object_hand * Eigen::Translation3d(centre_H);
    b.half_size = 0.5 * size;
  };
  place(boxes[0], {0.0, 0.0, -pd - 0.5 * h.palm_thickness}, {h.hand_breadth, h.palm_length, h.palm_thickness});
  const double y = 0.5 * opening + 0.5 * h.finger_thickness;
  if (grasp.kind == HandGrasp::Kind::power) {
    // Fingers side by side across the breadth, thumb one pad wide, both from
    // the palm face to the centre plane: a box bound on a wrap that reaches
    // the object's equator.
    place(boxes[1], {0.0, y, -0.5 * pd}, {h.hand_breadth, h.finger_thickness, pd});
    place(boxes[2], {0.0, -y, -0.5 * pd}, {h.pad_width, h.finger_thickness, pd});
  } else {
    const double span = pd + h.pad_reach;  // = finger_length: pad tips back to the palm
    place(boxes[1], {0.0, y, h.pad_reach - 0.5 * span}, {h.pad_width, h.finger_thickness, span});
    place(boxes[2], {0.0, -y, h.pad_reach - 0.5 * span}, {h.pad_width, h.finger_thickness, span});
  }
  return boxes;
}

std::vector<HandGrasp> computeHumanHandGrasps(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                                              const HumanHandGeometry& hand, const HandGraspOptions& options) {
  checkArguments(mesh, com, hand, options);
  if (mesh.empty() || options.surface_samples == 0 || options.max_grasps == 0) return {};
  const TriangleBvh bvh(mesh);
  const double c = options.clearance;
  Eigen::AlignedBox3d bounds;
  for (const auto& v : mesh.vertices) bounds.extend(v);
  const double t_min = 1e-9 * bounds.diagonal().norm();  // m: ignores the ray's own start surface

  std::vector<HandGrasp> candidates;
  for (const auto& contact :
       detail::sampleAntipodalContacts(bvh, mesh, options.surface_samples, options.friction, options.seed)) {
    const double width = contact.width;
    const bool power_ok = width >= hand.power_min_aperture && width + c <= hand.power_max_aperture;
    const bool pinch_ok = width >= hand.pinch_min_aperture && width + c <= hand.pinch_max_aperture;
    if (!power_ok && !pinch_ok) continue;

    const double com_distance = (contact.centre - com).norm();
    const double score = options.antipodal_weight * contact.quality +
                         (1.0 - options.antipodal_weight) / (1.0 + com_distance / options.com_distance_scale);
    for (int k = 0; k < options.approaches_per_axis; ++k) {
      HandGrasp g;
      g.X_object_hand = detail::rolledFrame(contact, k, options.approaches_per_axis);
      g.aperture = width;
      g.score = score;
      g.com_distance = com_distance;
      g.antipodal_quality = contact.quality;
      if (power_ok) {
        // The palm rests on the object behind the centre: its depth there
        // along −z_H, which the fingers must be long enough to wrap.
        const double depth = bvh.raycast(contact.centre, -g.X_object_hand.linear().col(2), t_min, -1).first;
        if (std::isfinite(depth) && depth + c <= hand.finger_length) {
          g.kind = HandGrasp::Kind::power;
          g.palm_distance = depth + c;
          if (envelopeFree(bvh, hand, g, c)) candidates.push_back(g);
        }
      }
      if (pinch_ok) {
        g.kind = HandGrasp::Kind::pinch;
        g.palm_distance = hand.finger_length - hand.pad_reach;
        if (envelopeFree(bvh, hand, g, c)) candidates.push_back(g);
      }
    }
  }

  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const HandGrasp& l, const HandGrasp& r) { return l.score > r.score; });
  // The hand is not symmetric (thumb on one side), so neither axis is sign-free.
  const double cos_dedup = std::cos(options.dedup_angle);
  std::vector<HandGrasp> kept;
  int count[2] = {0, 0};  // kept per kind: power, pinch
  for (const auto& g : candidates) {
    int& n = count[g.kind == HandGrasp::Kind::power ? 0 : 1];
    if (n >= options.max_grasps) continue;
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const HandGrasp& k) {
      return k.kind == g.kind &&
             (k.X_object_hand.translation() - g.X_object_hand.translation()).norm() < options.dedup_distance &&
             k.X_object_hand.linear().col(1).dot(g.X_object_hand.linear().col(1)) > cos_dedup &&
             k.X_object_hand.linear().col(2).dot(g.X_object_hand.linear().col(2)) > cos_dedup;
    });
    if (!duplicate) {
      kept.push_back(g);
      ++n;
    }
  }
  return kept;
}

}  // namespace tandem::planner
