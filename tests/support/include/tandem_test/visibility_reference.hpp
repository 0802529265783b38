#pragma once
// A slow reference for the rendered visibility scores, kept to cross-check
// the renderer in tests: one ray per pixel centre of the eye camera, cast
// against the triangles of the draw list (Möller–Trumbore), so it sees
// exactly the geometry the renderer rasterises. About 10^4 rays × every
// triangle whose item's box the ray meets: milliseconds to seconds per pose.
// Test support only (tandem_test_support_human); planning uses VisibilityScorer.
#include <tandem/planner/human/visibility_score.hpp>

namespace tandem_test {

/// VisibilityScore of `object` at X_W_object (world) among `scene` (the item
/// with the object's draw_id left out), by ray casting through the pixel
/// centres of `eye`. Hits nearer than the camera's near plane or beyond its
/// far plane (measured along the viewing axis, as the depth buffer does) do
/// not count. Throws std::invalid_argument for a target without a mesh or a
/// zero draw_id.
[[nodiscard]] tandem::planner::VisibilityScore rayCastVisibility(const tandem::twin::DrawList& scene,
                                                                 const tandem::planner::VisibilityTarget& object,
                                                                 const tandem::twin::Pose& X_W_object,
                                                                 const tandem::twin::Camera& eye);

}  // namespace tandem_test
