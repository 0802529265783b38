#pragma once
// How well a human sees an object, by rendering the object-id buffer from the
// human's eye (Pandey et al. 2012, §III-I):
//   * the visibility score VS = N_obj / N_FOV: the object's unoccluded pixels
//     over all pixels of the field-of-view image;
//   * the visible fraction: N_obj over the pixels the object covers when it is
//     drawn alone (1 = nothing hides it, 0 = fully hidden).
// Each candidate costs one id render over the object's screen rectangle only
// (the object drawn last also marks its own coverage in the stencil buffer,
// which gives the "alone" count), and a whole batch of candidates shares one
// framebuffer and one readback (twin::Renderer::countIds).
#include <tandem/twin/draw_list.hpp>
#include <tandem/twin/renderer.hpp>
#include <tandem/twin/scene.hpp>

#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace tandem::planner {

/// The eye image the scores are counted in.
struct VisibilityParams {
  int width{160};   ///< px; N_FOV = width × height
  int height{120};  ///< px
  /// rad, vertical field of view; the eye pictures of `tandem run/render`
  /// use the same 70°.
  double vertical_fov{70.0 * std::numbers::pi / 180.0};
  double near_plane{0.02};  ///< m; nearer surfaces are not seen
  double far_plane{30.0};   ///< m
};

/// The camera at the human's eye frame (twin::humanFrames: x forward, z up)
/// for `human` at human.pose, with the params' image size and field of view.
[[nodiscard]] twin::Camera eyeCamera(const twin::HumanSpec& human, const VisibilityParams& params = {});

/// The scores of one candidate pose.
struct VisibilityScore {
  double score{0.0};              ///< VS = object_pixels / fov_pixels, in [0, 1]
  double visible_fraction{0.0};   ///< object_pixels / alone_pixels; 0 when alone_pixels is 0
  std::int64_t object_pixels{0};  ///< N_obj: pixels where the object is the nearest surface
  std::int64_t alone_pixels{0};   ///< pixels the object covers when drawn alone
  std::int64_t fov_pixels{0};     ///< N_FOV = width × height of the eye camera
};

/// The object to score.
struct VisibilityTarget {
  twin::MeshPtr mesh;        ///< object frame, m
  std::uint32_t draw_id{0};  ///< its id in the scene's draw list; non-zero
};

/// The target for the scene's object `object`, with the id World::drawList()
/// gives it. Throws std::invalid_argument for an unknown object.
[[nodiscard]] VisibilityTarget visibilityTarget(const twin::Scene& scene, const std::string& object);

/// Scores candidate poses of one object against a fixed scene. Holds its own
/// twin::Renderer (an EGL context): not thread safe, make one per thread.
class VisibilityScorer {
 public:
  /// `scene`: everything drawn around the object, usually World::drawList().
  /// The item whose id is the target's draw_id is left out when scoring (the
  /// object is drawn at each candidate pose instead). Throws
  /// std::runtime_error when no EGL context can be made.
  explicit VisibilityScorer(twin::DrawList scene = {});
  ~VisibilityScorer();
  VisibilityScorer(VisibilityScorer&&) noexcept;
  VisibilityScorer& operator=(VisibilityScorer&&) noexcept;

  /// Replaces the scene (e.g. after the robot moved).
  void setScene(twin::DrawList scene);
  [[nodiscard]] const twin::DrawList& scene() const { return scene_; }

  /// One score per candidate X_W_object (world frame), seen through `eye`.
  /// Scene items wholly behind the object's farthest point, or beside its
  /// screen rectangle, are not drawn (they cannot change the counts). Throws
  /// std::invalid_argument for a target without a mesh, a zero draw_id or an
  /// invalid camera.
  [[nodiscard]] std::vector<VisibilityScore> score(const VisibilityTarget& object,
                                                   const std::vector<twin::Pose>& X_W_object, const twin::Camera& eye);
  /// One candidate; see the batched overload (which is cheaper per pose).
  [[nodiscard]] VisibilityScore score(const VisibilityTarget& object, const twin::Pose& X_W_object,
                                      const twin::Camera& eye);

 private:
  std::unique_ptr<twin::Renderer> renderer_;
  twin::DrawList scene_;
  std::vector<Eigen::AlignedBox3d> world_bounds_;  // per scene item, world frame
};

/// The screen rectangle (px, top row 0) that holds every pixel centre the box
/// (object frame) at X_W_object can cover in `camera`'s image, clipped to the
/// image: the whole image when the box crosses the near plane, empty when it
/// is wholly behind the camera or beyond the far plane.
[[nodiscard]] twin::PixelRect screenRect(const Eigen::AlignedBox3d& box, const twin::Pose& X_W_object,
                                         const twin::Camera& camera);

}  // namespace tandem::planner
