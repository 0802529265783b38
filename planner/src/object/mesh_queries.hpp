#pragma once
// Private to the planner: mesh queries shared by the grasp generators (the
// robot's parallel gripper and the human hand). A bounding-volume hierarchy
// for ray casts and box overlap tests, and a library-independent uniform
// draw so seeded streams are identical on every standard library.
#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/twin/mesh.hpp>

#include <array>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace tandem::planner::detail {

/// A uniform double in [0, 1) from the top 53 bits of one draw, so the
/// stream does not depend on the standard library's distributions.
[[nodiscard]] inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Axis-aligned bounding-volume hierarchy over a mesh's triangles (object
/// frame, m). Holds a reference to `mesh`, which must outlive it.
class TriangleBvh {
 public:
  explicit TriangleBvh(const twin::TriangleMesh& mesh);

  /// Triangle t's three corners (object frame, m).
  [[nodiscard]] std::array<Eigen::Vector3d, 3> corners(int t) const {
    const Eigen::Vector3i& tri = mesh_.triangles[static_cast<std::size_t>(t)];
    return {mesh_.vertices[static_cast<std::size_t>(tri[0])], mesh_.vertices[static_cast<std::size_t>(tri[1])],
            mesh_.vertices[static_cast<std::size_t>(tri[2])]};
  }

  /// The nearest triangle hit by origin + t·dir with t > t_min, skipping
  /// triangle `skip`; returns {t, triangle} or {inf, -1}.
  [[nodiscard]] std::pair<double, int> raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min,
                                               int skip) const;

  /// Whether any triangle overlaps the oriented box (closed sets).
  [[nodiscard]] bool overlaps(const OrientedBox& box) const;

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int first{0};  // leaf: first index into order_
    int count{0};  // leaf: number of triangles; inner node: 0
    int left{-1};  // inner node: children
    int right{-1};
  };

  int build(int begin, int end);
  static bool slab(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o, const Eigen::Vector3d& inv, double t_max);
  [[nodiscard]] double rayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, int t) const;

  const twin::TriangleMesh& mesh_;
  std::vector<int> order_;
  std::vector<Eigen::Vector3d> centroids_;
  std::vector<Eigen::AlignedBox3d> boxes_;
  std::vector<Node> nodes_;
};

/// Whether the box [-h, h] (its own frame) and the triangle (v0, v1, v2)
/// given in the box frame overlap, closed sets, by the separating axis
/// theorem (13 axes). The workhorse of boxTriangleOverlap and
/// TriangleBvh::overlaps.
[[nodiscard]] bool boxTriangleOverlapInBoxFrame(const Eigen::Vector3d& h, const Eigen::Vector3d& v0,
                                                const Eigen::Vector3d& v1, const Eigen::Vector3d& v2);

/// Unit outward normal of triangle t (counter-clockwise from outside), or
/// zero for a degenerate one.
[[nodiscard]] Eigen::Vector3d triangleNormal(const TriangleBvh& bvh, int t);

/// A pair of opposite contacts through the object: the sampled surface point
/// and the first surface hit straight through along its inward normal.
struct AntipodalContact {
  Eigen::Vector3d centre;  ///< midway between the contacts (object frame, m)
  Eigen::Vector3d axis;    ///< unit, from the sampled contact through the object
  double width{0.0};       ///< m between the contacts
  double quality{0.0};     ///< in [0, 1]: 1 when the far normal is exactly opposite
};

/// `samples` area-weighted surface points (seeded; three draws each, whether
/// kept or not), each kept when its far contact lies inside the friction
/// cone atan(friction). Widths are not filtered. Empty for a mesh of zero area.
[[nodiscard]] std::vector<AntipodalContact> sampleAntipodalContacts(const TriangleBvh& bvh,
                                                                    const twin::TriangleMesh& mesh, int samples,
                                                                    double friction, std::uint64_t seed);

/// Where the pads of a hand at X_object_tool touch the object when they
/// close from `opening` (m between the pads): rays along ∓y_T from both open
/// pads' faces, on the pads' centre line (x_T = 0), one row every
/// `depth_step` (m) over the pad (pad_length, capped at finger_length, back
/// from the fingertips).
struct PadContact {
  bool on_object{false};  ///< some row meets the object from both pads, and no pad starts inside it
  bool antipodal{false};  ///< both first touches lie within the friction cone of ±y_T
  double width{0.0};      ///< m between the two first touches (where the closed pads stop)
  double depth{0.0};      ///< m of pad alongside the object: rows met from both pads × row spacing
  double quality{0.0};    ///< in [0, 1], the worse touch's: 1 = its normal on ±y_T
};

[[nodiscard]] PadContact padContact(const TriangleBvh& bvh, const GripperGeometry& gripper,
                                    const twin::Pose& X_object_tool, double opening, double friction,
                                    double depth_step);

/// The k-th of `count` hand frames rolled about the contact's axis: y along
/// the axis, z the approach, x = y × z, origin at the centre. Rolls start from
/// the approach closest to top-down (−z of the object), or −x when the axis
/// is vertical.
[[nodiscard]] twin::Pose rolledFrame(const AntipodalContact& contact, int k, int count);

}  // namespace tandem::planner::detail
