#pragma once
// Cluttered tables for tests and benchmarks: the demo scene
// (scenarios/make_accessible_three.yaml: the Panda, alice seated across the
// table) with the table lengthened to 1.0 × 1.8 m, the box support removed,
// and n objects, mugs, bottles and small boxes in turn, standing upright on a
// grid 12 cm apart (world frame, metres):
//   * rows at x = 0.26, 0.38, 0.50, 0.62, between the robot (base at x = 0.10)
//     and the person's side of the table (its edge at x = 0.85);
//   * columns at y = 0, ±0.12, ±0.24, … ±0.84;
//   * the first object, the mug "mug_0", at (0.38, 0), its eight grid
//     neighbours left free: the Franka hand is 20 cm across its closing axis,
//     so a mug boxed in by bottles 12 cm away has no grasp at all;
//   * the other slots filled nearest the mug first (ties: lower x, then lower
//     y), so the first objects are the same in every scene and more objects
//     only add clutter farther out. 1 + 51 = 52 slots.
// The sequence makes mug_0 accessible to alice. Deterministic: no randomness.
#include <tandem_test/scene_fixtures.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tandem_test {

inline constexpr int kMaxClutterObjects = 52;

/// The slot centres (x, y) in fill order.
inline std::vector<Eigen::Vector2d> clutterSlots() {
  const Eigen::Vector2d centre(0.38, 0.0);
  constexpr double kFreeRadius = 0.2;  // m: the eight neighbours at 12 and 17 cm stay free
  std::vector<Eigen::Vector2d> slots;
  for (int row = 0; row < 4; ++row) {
    for (int col = -7; col <= 7; ++col) {
      const Eigen::Vector2d xy(0.26 + 0.12 * row, 0.12 * col);
      const double d = (xy - centre).norm();
      if (d < 1e-9 || d > kFreeRadius) slots.push_back(xy);
    }
  }
  std::stable_sort(slots.begin(), slots.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double da = (a - centre).norm();
    const double db = (b - centre).norm();
    if (std::abs(da - db) > 1e-9) return da < db;
    if (a.x() != b.x()) return a.x() < b.x();
    return a.y() < b.y();
  });
  return slots;
}

/// The demo scenario with `n` objects (1 ≤ n ≤ kMaxClutterObjects) on the
/// lengthened table, as the file comment says.
inline tandem::twin::Scenario clutteredScenario(int n) {
  if (n < 1 || n > kMaxClutterObjects) throw std::invalid_argument("clutteredScenario: n out of range");
  tandem::twin::Scenario s = demoScenario();
  s.name = "clutter_" + std::to_string(n);
  const std::vector<tandem::twin::ObjectSpec> kinds = s.scene.objects;  // mug, bottle, small_box
  s.scene.objects.clear();
  s.scene.supports.erase(std::remove_if(s.scene.supports.begin(), s.scene.supports.end(),
                                        [](const tandem::twin::SupportSpec& sp) { return sp.name != "table"; }),
                         s.scene.supports.end());
  tandem::twin::SupportSpec& table = s.scene.supports.front();
  table.geometry.shape.box_size.y() = 1.8;
  const std::vector<Eigen::Vector2d> slots = clutterSlots();
  for (int k = 0; k < n; ++k) {
    tandem::twin::ObjectSpec o = kinds[static_cast<std::size_t>(k) % kinds.size()];
    o.name += "_" + std::to_string(k);
    const Eigen::Vector2d& xy = slots[static_cast<std::size_t>(k)];
    o.pose = tandem::twin::makePose({xy.x(), xy.y(), 0.741});
    s.scene.objects.push_back(o);
  }
  s.sequence.resize(1);
  s.sequence.front().object = s.scene.objects.front().name;
  s.expectations = {};
  return s;
}

}  // namespace tandem_test
