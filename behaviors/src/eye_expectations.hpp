#pragma once
// The expectations measured from a human's eye on the world after a run:
// faces_eye (alignment Φ/θ and the rendered visible fraction) and
// hidden_from (the rendered visible fraction and, optionally, the human's
// Mightability see map). Private to behaviors (expectations.cpp).
#include <tandem/behaviors/run_report.hpp>
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/twin/scenario.hpp>
#include <tandem/twin/world.hpp>

#include <memory>
#include <string>
#include <vector>

namespace tandem::behaviors::detail {

/// Renders the eye views of one expectations check: the scorer (an EGL
/// context) is made on first use and draws world.drawList() (the robot and
/// a held object included). `world` must outlive it.
class EyeViews {
 public:
  explicit EyeViews(const twin::World& world);
  ~EyeViews();

  /// The visibility of `object` at its world pose from `human`'s eye at the
  /// human's world pose. Throws std::runtime_error when no EGL context can be
  /// made.
  [[nodiscard]] planner::VisibilityScore visibility(const twin::ObjectSpec& object, const twin::HumanSpec& human);

 private:
  const twin::World& world_;
  std::unique_ptr<planner::VisibilityScorer> scorer_;
};

/// Appends the faces_eye result of `e` (which names a human) to `results`.
void checkFacesEye(const twin::ObjectExpectation& e, const twin::World& world, EyeViews& views,
                   std::vector<ExpectationResult>& results);

/// Appends the hidden_from result of `e` (which names a human) to `results`.
void checkHiddenFrom(const twin::ObjectExpectation& e, const twin::World& world, EyeViews& views,
                     std::vector<ExpectationResult>& results);

}  // namespace tandem::behaviors::detail
