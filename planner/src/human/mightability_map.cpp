#include <tandem/planner/human/mightability_map.hpp>

#include "mightability_impl.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace tandem::planner {

namespace {

using Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace

void MightabilityMap::Impl::buildHumanSamples() {
  eyes.clear();
  eye_level.clear();
  for (auto& v : see_samples) v.clear();
  for (std::size_t L = 0; L < kEffortLevelCount; ++L) {
    for (const EyeSample& s : model->levels()[L].eyes) {
      int idx = -1;
      for (std::size_t e = 0; e < eyes.size(); ++e) {
        if (eyes[e] == s.eye) idx = static_cast<int>(e);
      }
      if (idx < 0) {
        idx = static_cast<int>(eyes.size());
        eyes.push_back(s.eye);
        eye_level.push_back(static_cast<std::uint8_t>(L));
      }
      see_samples[L].push_back({&s, idx, model->window(s)});
    }
  }
  generation = 0;
  memo_stamp.assign(eyes.size(), 0);
  memo_clear.assign(eyes.size(), 0);
  hint.fill(0);
}

void MightabilityMap::Impl::buildStaticNever() {
  static_never.assign(grid.cellCount(), 0);
  const double h = 0.5 * grid.resolution;
  for (const detail::Occluder* o : sight->supports()) {
    // Only valid when every eye is outside the support (a ray from outside
    // must cross its surface before reaching a cell inside it).
    bool eye_inside = false;
    for (const Vector3d& e : eyes) {
      eye_inside = eye_inside || ((e.array() >= o->lo.array()).all() && (e.array() <= o->hi.array()).all());
    }
    if (eye_inside) continue;
    std::array<int, 3> from{};
    std::array<int, 3> to{};
    for (int a = 0; a < 3; ++a) {
      from[a] =
          std::clamp(static_cast<int>(std::floor((o->lo[a] - grid.origin[a]) / grid.resolution)), 0, grid.size[a]);
      to[a] = std::clamp(static_cast<int>(std::ceil((o->hi[a] - grid.origin[a]) / grid.resolution)), 0, grid.size[a]);
    }
    for (int k = from[2]; k < to[2]; ++k) {
      for (int j = from[1]; j < to[1]; ++j) {
        for (int i = from[0]; i < to[0]; ++i) {
          const std::size_t c = grid.index(i, j, k);
          if (static_never[c]) continue;
          const Vector3d x = grid.origin + grid.resolution * Vector3d(i + 0.5, j + 0.5, k + 0.5);
          for (const detail::Polytope& p : o->solids) {
            bool inside = true;
            for (int q = 0; q < 8 && inside; ++q) {
              inside = p.contains(x + h * Vector3d(q & 1 ? 1 : -1, q & 2 ? 1 : -1, q & 4 ? 1 : -1));
            }
            if (inside) static_never[c] = 1;
          }
        }
      }
    }
  }
}

std::uint8_t MightabilityMap::Impl::evalSee(const twin::World& world, std::size_t cell, const Vector3d& c) {
  if (static_never[cell]) return kNever;
  const double half = 0.5 * grid.resolution;
  const std::size_t stamp = ++generation;
  for (std::size_t L = 0; L < kEffortLevelCount; ++L) {
    const std::vector<detail::SeeSample>& samples = see_samples[L];
    const std::size_t n = samples.size();
    // Start from the sample that saw the previous cell: neighbours tend to
    // share it, and the outcome does not depend on the order.
    std::size_t s = n > 0 ? hint[L] % n : 0;
    for (std::size_t k = 0; k < n; ++k, s = s + 1 == n ? 0 : s + 1) {
      const detail::SeeSample& ss = samples[s];
      const auto e = static_cast<std::size_t>(ss.eye);
      if (!ss.window.contains(c - eyes[e])) continue;
      if (memo_stamp[e] != stamp) {
        memo_stamp[e] = stamp;
        memo_clear[e] = sight->clear(world, eyes[e], c, half, stats) ? 1 : 0;
      }
      if (memo_clear[e]) {
        hint[L] = s;
        witness[cell] = static_cast<std::uint32_t>(e);
        return static_cast<std::uint8_t>(L);
      }
    }
  }
  return kNever;
}

void MightabilityMap::Impl::buildReach() {
  reach.assign(grid.cellCount(), kNever);
  if (workspace) {
    for (std::size_t c = 0; c < grid.cellCount(); ++c) {
      if (workspace->reaches(X_base_W * grid.centre(c))) reach[c] = static_cast<std::uint8_t>(EffortLevel::arm_or_head);
    }
    return;
  }
  // Per column, the shoulder samples that can reach it at all, so a cell
  // tests only those; for a ring, its squared horizontal distance from the
  // column, as HumanModel::inReach computes it (so the outcome is the same).
  const double arm = model->armLength();
  const double arm2 = arm * arm;
  const double column_r = std::sqrt(0.5) * grid.resolution;
  struct Candidate {
    const ShoulderSample* s;
    double rho2;  // m², ring samples only
  };
  std::array<std::vector<Candidate>, kEffortLevelCount> cand;
  for (int j = 0; j < grid.size[1]; ++j) {
    for (int i = 0; i < grid.size[0]; ++i) {
      const std::size_t c0 = grid.index(i, j, 0);
      const Vector3d x0 = grid.centre(c0);
      for (std::size_t L = 0; L < kEffortLevelCount; ++L) {
        cand[L].clear();
        for (const ShoulderSample& s : model->levels()[L].shoulders) {
          const double dx = x0.x() - s.centre.x();
          const double dy = x0.y() - s.centre.y();
          const double rho = std::sqrt(dx * dx + dy * dy);
          if (std::abs(rho - s.radius) <= arm + column_r) {
            const double q = rho - s.radius;
            cand[L].push_back({&s, q * q});
          }
        }
      }
      for (int k = 0; k < grid.size[2]; ++k) {
        const std::size_t c = grid.index(i, j, k);
        const Vector3d x(x0.x(), x0.y(), grid.origin.z() + grid.resolution * (k + 0.5));
        for (std::size_t L = 0; L < kEffortLevelCount && reach[c] == kNever; ++L) {
          for (const Candidate& cs : cand[L]) {
            const double dz = x.z() - cs.s->centre.z();
            if (cs.s->radius == 0.0 ? model->inReach(*cs.s, x) : cs.rho2 + dz * dz <= arm2) {
              reach[c] = static_cast<std::uint8_t>(L);
              break;
            }
          }
        }
      }
    }
  }
}

void MightabilityMap::Impl::buildAll(const twin::World& world) {
  recordState(world);
  if (workspace) X_base_W = world.linkPose(workspace->baseLink()).inverse();
  see.assign(grid.cellCount(), kNever);
  witness.assign(grid.cellCount(), 0);
  if (!human.empty()) {
    model.emplace(world, human, params);
    buildHumanSamples();
    sight = std::make_unique<detail::SightLines>(world, ignoreSet(world), options.solid_shrink);
    buildStaticNever();
    for (int k = 0; k < grid.size[2]; ++k) {
      for (int j = 0; j < grid.size[1]; ++j) {
        for (int i = 0; i < grid.size[0]; ++i) {
          const std::size_t c = grid.index(i, j, k);
          see[c] = evalSee(world, c, grid.origin + grid.resolution * Vector3d(i + 0.5, j + 0.5, k + 0.5));
        }
      }
    }
    stats.cells_evaluated = grid.cellCount();
  }
  buildReach();
}

MightabilityMap::MightabilityMap(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MightabilityMap::MightabilityMap(MightabilityMap&&) noexcept = default;
MightabilityMap& MightabilityMap::operator=(MightabilityMap&&) noexcept = default;
MightabilityMap::~MightabilityMap() = default;

namespace {

GridSpec gridFor(const twin::World& world, const MightabilityOptions& o) {
  if (!(o.bounds_margin >= 0.0)) throw std::invalid_argument("MightabilityOptions: bounds_margin must be >= 0 m");
  if (!(o.solid_shrink > 0.0)) throw std::invalid_argument("MightabilityOptions: solid_shrink must be > 0 m");
  const Eigen::AlignedBox3d box = o.bounds ? *o.bounds : sceneBounds(world, o.bounds_margin);
  return o.size ? gridWithSize(box, *o.size) : gridOver(box, o.resolution);
}

}  // namespace

MightabilityMap MightabilityMap::forHuman(const twin::World& world, const std::string& human,
                                          const HumanModelParams& params, const MightabilityOptions& options) {
  if (!world.scene().findHuman(human)) throw std::invalid_argument("MightabilityMap: unknown human '" + human + "'");
  const auto t0 = Clock::now();
  auto impl = std::make_unique<Impl>();
  impl->grid = gridFor(world, options);
  impl->options = options;
  impl->params = params;
  impl->human = human;
  impl->buildAll(world);
  impl->stats.full_rebuild = true;
  impl->stats.ms = msSince(t0);
  return MightabilityMap(std::move(impl));
}

MightabilityMap MightabilityMap::forRobot(const twin::World& world, const RobotWorkspace& workspace,
                                          const MightabilityOptions& options) {
  const auto t0 = Clock::now();
  auto impl = std::make_unique<Impl>();
  impl->grid = gridFor(world, options);
  impl->options = options;
  impl->workspace = &workspace;
  impl->buildAll(world);
  impl->stats.full_rebuild = true;
  impl->stats.ms = msSince(t0);
  return MightabilityMap(std::move(impl));
}

const GridSpec& MightabilityMap::grid() const { return impl_->grid; }
bool MightabilityMap::isHuman() const { return !impl_->human.empty(); }
const MightabilityStats& MightabilityMap::stats() const { return impl_->stats; }

const std::vector<std::uint8_t>& MightabilityMap::cells(Ability ability) const {
  return ability == Ability::see ? impl_->see : impl_->reach;
}

std::optional<EffortLevel> MightabilityMap::least(Ability ability, std::size_t cell) const {
  const std::vector<std::uint8_t>& v = cells(ability);
  if (cell >= v.size()) throw std::out_of_range("MightabilityMap: cell index out of the grid");
  if (v[cell] == kNever) return std::nullopt;
  return static_cast<EffortLevel>(v[cell]);
}

std::optional<EffortLevel> MightabilityMap::leastAt(Ability ability, const Eigen::Vector3d& p) const {
  const auto cell = impl_->grid.cellAt(p);
  if (!cell) return std::nullopt;
  return least(ability, *cell);
}

std::size_t MightabilityMap::count(Ability ability, EffortLevel level) const {
  const auto limit = static_cast<std::uint8_t>(level);
  std::size_t n = 0;
  for (const std::uint8_t v : cells(ability)) n += (v != kNever && v <= limit) ? 1 : 0;
  return n;
}

const HumanModel& MightabilityMap::human() const {
  if (!impl_->model) throw std::logic_error("MightabilityMap: the robot's map has no human model");
  return *impl_->model;
}

MightabilityStats MightabilityMap::update(const twin::World& world) {
  const auto t0 = Clock::now();
  Impl& m = *impl_;
  m.stats = {};
  // The robot's links matter only to the robot's map or when they block
  // views (an object it carries is followed through its pose below).
  const bool robot_matters = m.workspace != nullptr || m.options.robot_occludes;
  bool agents_moved = robot_matters && world.jointPositions() != m.joints;
  for (const auto& h : world.scene().humans) {
    agents_moved = agents_moved || world.humanPose(h.name).matrix() != m.human_poses.at(h.name).matrix();
  }
  if (agents_moved) {
    m.buildAll(world);
    m.stats.full_rebuild = true;
    m.stats.ms = msSince(t0);
    return m.stats;
  }
  m.joints = world.jointPositions();
  std::vector<std::pair<detail::BodyBox, detail::BodyBox>> moved;
  for (const auto& o : world.scene().objects) {
    const twin::Pose X = world.objectPose(o.name);
    if (X.matrix() == m.object_poses.at(o.name).matrix()) continue;
    const std::string body = twin::objectBody(o.name);
    m.object_poses[o.name] = X;
    const detail::BodyBox now = detail::objectBox(world, o);
    if (m.model && !m.sight->ignore().count(body)) moved.emplace_back(m.object_bounds.at(body), now);
    m.object_bounds[body] = now;
  }
  if (!moved.empty()) m.stats.cells_evaluated = m.updateObjects(world, moved);
  m.stats.ms = msSince(t0);
  return m.stats;
}

}  // namespace tandem::planner
