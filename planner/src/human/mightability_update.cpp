// The incremental update of a MightabilityMap after objects moved: only the
// see cells whose segments from some eye can cross a moved object's old or
// new box are evaluated again, and only against the eyes concerned.
#include "mightability_impl.hpp"

#include <algorithm>

namespace tandem::planner {

namespace {

using Eigen::Vector3d;

constexpr int kBlock = 4;  // cells per block edge, for the coarse test

}  // namespace

// The cell's least level after objects moved, given its level before and
// the eyes whose segments may have changed (`affected`, a bit per eye). An
// unaffected eye keeps its outcome, so below the old level only the affected
// eyes can now see the cell; at it, the cell keeps its level when the eye
// that saw it is unaffected; else everything from there on is evaluated again.
std::uint8_t MightabilityMap::Impl::evalSeeAfterMove(const twin::World& world, std::size_t cell, const Vector3d& c,
                                                     const std::uint64_t* affected_bits) {
  if (static_never[cell]) return kNever;
  const std::size_t old_level = see[cell] == kNever ? kEffortLevelCount : see[cell];
  const double half = 0.5 * grid.resolution;
  const std::size_t stamp = ++generation;
  for (std::size_t L = 0; L < kEffortLevelCount; ++L) {
    if (L == old_level) {
      const std::uint32_t w = witness[cell];
      if (!(affected_bits[w / 64] >> (w % 64) & 1u)) return static_cast<std::uint8_t>(L);
    }
    for (const detail::SeeSample& ss : see_samples[L]) {
      const auto e = static_cast<std::size_t>(ss.eye);
      if (L < old_level && !(affected_bits[e / 64] >> (e % 64) & 1u)) continue;
      if (!ss.window.contains(c - eyes[e])) continue;
      if (memo_stamp[e] != stamp) {
        memo_stamp[e] = stamp;
        memo_clear[e] = sight->clear(world, eyes[e], c, half, stats) ? 1 : 0;
      }
      if (memo_clear[e]) {
        witness[cell] = static_cast<std::uint32_t>(e);
        return static_cast<std::uint8_t>(L);
      }
    }
  }
  return kNever;
}

MightabilityMap::Impl::WalkGrid MightabilityMap::Impl::walkGrid() const {
  WalkGrid w;
  w.is_walk.assign(eyes.size(), 0);
  const WalkingRange& range = model->params().walking;
  w.spacing = range.spacing;
  w.n = static_cast<int>(std::floor(range.radius / range.spacing));
  w.here = model->spec().pose.translation();
  w.here.z() = 0.0;
  w.index.assign(static_cast<std::size_t>((2 * w.n + 1) * (2 * w.n + 1)), -1);
  w.usable = true;
  bool first = true;
  for (std::size_t e = 0; e < eyes.size(); ++e) {
    if (eye_level[e] != static_cast<std::uint8_t>(EffortLevel::displacement)) continue;
    if (first) w.z = eyes[e].z();
    first = false;
    const double fu = (eyes[e].x() - w.here.x()) / w.spacing;
    const double fv = (eyes[e].y() - w.here.y()) / w.spacing;
    const long u = std::lround(fu);
    const long v = std::lround(fv);
    // Every walking eye must sit on the grid at one height, else the
    // projection argument does not hold: fall back to the cone test.
    if (eyes[e].z() != w.z || std::abs(fu - u) > 1e-6 || std::abs(fv - v) > 1e-6 || std::abs(u) > w.n ||
        std::abs(v) > w.n) {
      w.usable = false;
      return w;
    }
    w.is_walk[e] = 1;
    w.index[static_cast<std::size_t>((u + w.n) + (2 * w.n + 1) * (v + w.n))] = static_cast<int>(e);
  }
  return w;
}

namespace {

// The rays from an eye that can cross a box: the cone through the box's
// bounding sphere, beyond the sphere's near side.
struct ShadowCone {
  Vector3d eye;
  Vector3d axis{Vector3d::UnitX()};
  double sin_a{1.0};
  double cos_a{0.0};
  double near{0.0};        // m: closer points cannot be behind the box
  bool everywhere{false};  // the eye is inside the sphere

  ShadowCone(const Vector3d& e, const detail::BodyBox& b) : eye(e) {
    const Vector3d m = 0.5 * (b.lo + b.hi);
    const double r = 0.5 * (b.hi - b.lo).norm() + 1e-6;
    const Vector3d to_m = m - e;
    const double d = to_m.norm();
    everywhere = d <= r;
    if (everywhere) return;
    axis = to_m / d;
    sin_a = r / d;
    cos_a = std::sqrt(std::max(0.0, 1.0 - sin_a * sin_a));
    near = d - r;
  }

  // True when some point within `slack` of q may lie on a ray of the cone
  // beyond `near` (a lower bound of the distance to the cone, so conservative).
  [[nodiscard]] bool near_to(const Vector3d& q, double slack) const {
    if (everywhere) return true;
    const Vector3d v = q - eye;
    const double len2 = v.squaredNorm();
    if (len2 <= slack * slack) return true;
    const double len = std::sqrt(len2);
    if (len + slack < near) return false;
    const double a = v.dot(axis);
    const double perp = std::sqrt(std::max(0.0, len2 - a * a));
    return perp * cos_a - a * sin_a <= slack;
  }
};

}  // namespace

std::size_t MightabilityMap::Impl::updateObjects(
    const twin::World& world, const std::vector<std::pair<detail::BodyBox, detail::BodyBox>>& moved) {
  sight->refresh(world);
  const std::array<int, 3> nb{(grid.size[0] + kBlock - 1) / kBlock, (grid.size[1] + kBlock - 1) / kBlock,
                              (grid.size[2] + kBlock - 1) / kBlock};
  // Per block, the highest level of a cell that depends on rays at all
  // (never counts as 255; cells inside supports do not depend on rays).
  std::vector<int> block_max(static_cast<std::size_t>(nb[0] * nb[1] * nb[2]), -1);
  for (int k = 0; k < grid.size[2]; ++k) {
    for (int j = 0; j < grid.size[1]; ++j) {
      const std::size_t row = static_cast<std::size_t>(nb[0] * (j / kBlock + nb[1] * (k / kBlock)));
      for (int i = 0; i < grid.size[0]; ++i) {
        const std::size_t c = grid.index(i, j, k);
        if (static_never[c]) continue;
        int& m = block_max[row + static_cast<std::size_t>(i / kBlock)];
        m = std::max(m, see[c] == kNever ? 255 : static_cast<int>(see[c]));
      }
    }
  }
  affected_words = (eyes.size() + 63) / 64;
  if (affected.size() != grid.cellCount() * affected_words) affected.assign(grid.cellCount() * affected_words, 0);
  std::vector<std::uint8_t> dirty(grid.cellCount(), 0);
  std::vector<std::size_t> dirty_list;
  const double block_r = std::sqrt(3.0) * 0.5 * kBlock * grid.resolution;
  constexpr int kSuper = 4;  // blocks per super-block edge
  const double super_r = kSuper * block_r;
  const std::array<int, 3> ns{(nb[0] + kSuper - 1) / kSuper, (nb[1] + kSuper - 1) / kSuper,
                              (nb[2] + kSuper - 1) / kSuper};
  // The walking eyes (all at the standing eye height, on the walking grid)
  // are handled per cell below: the eyes whose segment to a cell can cross
  // a box lie in the box's projection from the cell onto their plane.
  const WalkGrid walk = walkGrid();
  auto mark = [&](std::size_t c, std::size_t e) {
    affected[c * affected_words + e / 64] |= std::uint64_t{1} << (e % 64);
    if (!dirty[c]) {
      dirty[c] = 1;
      dirty_list.push_back(c);
    }
  };
  for (const auto& [before, after] : moved) {
    for (std::size_t e = 0; e < eyes.size(); ++e) {
      const int level = eye_level[e];
      if (walk.usable && walk.is_walk[e]) continue;
      const std::array<ShadowCone, 2> cones{ShadowCone(eyes[e], before), ShadowCone(eyes[e], after)};
      const std::array<const detail::BodyBox*, 2> boxes{&before, &after};
      auto near = [&](const Vector3d& q, double slack) {
        return cones[0].near_to(q, slack) || cones[1].near_to(q, slack);
      };
      const std::uint64_t bit = std::uint64_t{1} << (e % 64);
      for (int sz = 0; sz < ns[2]; ++sz) {
        for (int sy = 0; sy < ns[1]; ++sy) {
          for (int sx = 0; sx < ns[0]; ++sx) {
            const double edge = grid.resolution * kBlock * kSuper;
            if (!near(grid.origin + edge * Vector3d(sx + 0.5, sy + 0.5, sz + 0.5), super_r)) continue;
            for (int kz = sz * kSuper; kz < std::min(nb[2], (sz + 1) * kSuper); ++kz) {
              for (int ky = sy * kSuper; ky < std::min(nb[1], (sy + 1) * kSuper); ++ky) {
                for (int kx = sx * kSuper; kx < std::min(nb[0], (sx + 1) * kSuper); ++kx) {
                  const std::size_t blk = static_cast<std::size_t>(kx + nb[0] * (ky + nb[1] * kz));
                  if (block_max[blk] < level) continue;
                  const Vector3d bc = grid.origin + grid.resolution * kBlock * Vector3d(kx + 0.5, ky + 0.5, kz + 0.5);
                  if (!near(bc, block_r)) continue;
                  for (int k = kz * kBlock; k < std::min(grid.size[2], (kz + 1) * kBlock); ++k) {
                    for (int j = ky * kBlock; j < std::min(grid.size[1], (ky + 1) * kBlock); ++j) {
                      for (int i = kx * kBlock; i < std::min(grid.size[0], (kx + 1) * kBlock); ++i) {
                        const std::size_t c = grid.index(i, j, k);
                        if (static_never[c]) continue;
                        const int cl = see[c] == kNever ? 255 : see[c];
                        if (cl < level) continue;
                        std::uint64_t& word = affected[c * affected_words + e / 64];
                        if (word & bit) continue;
                        const Vector3d x = grid.origin + grid.resolution * Vector3d(i + 0.5, j + 0.5, k + 0.5);
                        // The whole segment eye → centre, as World::castRay sees it.
                        bool hits = false;
                        for (int q = 0; q < 2 && !hits; ++q) {
                          hits = cones[q].near_to(x, 0.0) &&
                                 detail::segmentHitsBox(eyes[e], x - eyes[e], 1.0, boxes[q]->lo, boxes[q]->hi);
                        }
                        if (hits) mark(c, e);
                      }
                    }
                  }
                }
              }
            }
          }
        }
      }
    }
  }
  if (walk.usable) {
    const auto walk_level = static_cast<std::uint8_t>(EffortLevel::displacement);
    // The box holding every walking eye: a segment from one of them to x lies
    // in the box of x and that one, so a moved box apart from it (by more
    // than rounding) cannot be crossed.
    Eigen::AlignedBox3d walk_box;
    for (std::size_t e = 0; e < eyes.size(); ++e) {
      if (walk.is_walk[e]) walk_box.extend(eyes[e]);
    }
    constexpr double kApart = 1e-9;  // m
    auto apart = [&](const Vector3d& x, const detail::BodyBox& b) {
      for (int a = 0; a < 3; ++a) {
        if (b.lo[a] > std::max(x[a], walk_box.max()[a]) + kApart) return true;
        if (b.hi[a] < std::min(x[a], walk_box.min()[a]) - kApart) return true;
      }
      return false;
    };
    for (int k = 0; k < grid.size[2]; ++k) {
      for (int j = 0; j < grid.size[1]; ++j) {
        for (int i = 0; i < grid.size[0]; ++i) {
          const std::size_t c = grid.index(i, j, k);
          if (static_never[c] || see[c] < walk_level) continue;  // kNever > walk_level
          const Vector3d x = grid.origin + grid.resolution * Vector3d(i + 0.5, j + 0.5, k + 0.5);
          for (const auto& [before, after] : moved) {
            for (const detail::BodyBox* b : {&before, &after}) {
              if (walk_box.isEmpty() || apart(x, *b)) continue;
              auto test = [&](std::size_t e) {
                if (affected[c * affected_words + e / 64] >> (e % 64) & 1u) return;
                if (detail::segmentHitsBox(eyes[e], x - eyes[e], 1.0, b->lo, b->hi)) mark(c, e);
              };
              const auto range = walk.candidates(x, *b);
              if (!range) {
                for (std::size_t e = 0; e < eyes.size(); ++e) {
                  if (walk.is_walk[e]) test(e);
                }
                continue;
              }
              for (int v = (*range)[2]; v <= (*range)[3]; ++v) {
                for (int u = (*range)[0]; u <= (*range)[1]; ++u) {
                  const int e = walk.at(u, v);
                  if (e >= 0) test(static_cast<std::size_t>(e));
                }
              }
            }
          }
        }
      }
    }
  }
  for (const std::size_t c : dirty_list) {
    std::uint64_t* bits = &affected[c * affected_words];
    see[c] = evalSeeAfterMove(world, c, grid.centre(c), bits);
    std::fill(bits, bits + affected_words, 0);
  }
  return dirty_list.size();
}

}  // namespace tandem::planner
