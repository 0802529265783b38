#pragma once
// Mightability maps (Pandey et al. 2012, §III-E and Fig. 4; their ref. [14]):
// a 3D grid over the workspace that stores, for one agent and each ability
// (see, reach), the least effort level at which the agent covers each cell.
// Storing the least level per cell makes the level sets nested; the human
// model makes that true of the geometry too (a level's samples include all
// lower levels').
#include <tandem/planner/human/effort_level.hpp>
#include <tandem/planner/human/human_model.hpp>
#include <tandem/planner/kinematics/kinematic_chain.hpp>
#include <tandem/twin/world.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

namespace tandem::planner {

/// A regular grid of cubic cells. Cell (i, j, k) spans
/// origin + resolution·[i, i+1] × [j, j+1] × [k, k+1] (world, m); its index is
/// i + size[0]·(j + size[1]·k).
struct GridSpec {
  Eigen::Vector3d origin{Eigen::Vector3d::Zero()};  ///< world, m: the min corner
  double resolution{0.05};                          ///< m, cell edge
  std::array<int, 3> size{0, 0, 0};                 ///< cells along x, y, z

  [[nodiscard]] std::size_t cellCount() const {
    return static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]) * static_cast<std::size_t>(size[2]);
  }
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(size[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k);
  }
  [[nodiscard]] std::array<int, 3> ijk(std::size_t cell) const;
  /// World centre of a cell, m.
  [[nodiscard]] Eigen::Vector3d centre(std::size_t cell) const;
  /// The cell containing p (world), or nullopt outside the grid.
  [[nodiscard]] std::optional<std::size_t> cellAt(const Eigen::Vector3d& p) const;
};

/// The world box holding every support, object, human (standing eye height
/// included) and robot link at the current state, grown by `margin` (m) and
/// cut at the floor (z ≥ 0).
[[nodiscard]] Eigen::AlignedBox3d sceneBounds(const twin::World& world, double margin = 0.3);
/// Cells of edge `resolution` (m) covering `box`. Throws std::invalid_argument
/// for a resolution ≤ 0 or an empty box.
[[nodiscard]] GridSpec gridOver(const Eigen::AlignedBox3d& box, double resolution);
/// Exactly `size` cubic cells from the box's min corner, their edge the
/// smallest that covers it (the cells overhang its max side). Throws std::invalid_argument for a size < 1 or an empty box.
[[nodiscard]] GridSpec gridWithSize(const Eigen::AlignedBox3d& box, const std::array<int, 3>& size);

struct RobotWorkspaceOptions {
  int samples{200000};      ///< FK samples of the arm chain, uniform within the joint limits
  std::uint64_t seed{1};    ///< all randomness
  double resolution{0.05};  ///< m, voxel edge in the chain's base frame
};

/// The cells of space the robot's tool frame reaches: seeded forward-
/// kinematics samples of the arm chain binned into base-frame voxels. Built
/// once per robot (about 0.1 s for 200k samples) and kept by the caller;
/// immutable afterwards, so one can serve every map.
class RobotWorkspace {
 public:
  /// Throws std::invalid_argument for samples < 1 or a resolution ≤ 0.
  RobotWorkspace(const KinematicChain& chain, const RobotWorkspaceOptions& options = {});
  /// True when the tool reaches the voxel containing p_base (chain base frame, m).
  [[nodiscard]] bool reaches(const Eigen::Vector3d& p_base) const;
  [[nodiscard]] const std::string& baseLink() const { return base_link_; }
  [[nodiscard]] std::size_t voxelCount() const { return voxels_.size(); }
  [[nodiscard]] const RobotWorkspaceOptions& options() const { return options_; }

 private:
  RobotWorkspaceOptions options_;
  std::string base_link_;
  std::unordered_set<std::int64_t> voxels_;
};

struct MightabilityOptions {
  /// The grid: `bounds` (world) or, unset, sceneBounds(world, bounds_margin);
  /// cells of edge `resolution`, or exactly `size` cells when set.
  std::optional<Eigen::AlignedBox3d> bounds;
  double bounds_margin{0.3};  ///< m
  double resolution{0.05};    ///< m
  std::optional<std::array<int, 3>> size;
  /// The robot blocks the agent's view only when true: by default its arm is
  /// taken to move out of the way (as the planner assumes for a placement).
  bool robot_occludes{false};
  /// More bodies that never block a view (named as twin::objectBody() etc.),
  /// e.g. the object about to be moved.
  std::set<std::string> ignore;
  /// m: the solid bodies' hulls are shrunk by this before a ray is declared
  /// blocked without a ray cast (it must exceed Bullet's ray-test error).
  double solid_shrink{0.002};
};

/// Counters of one build or update, for benchmarks and reports.
struct MightabilityStats {
  std::size_t cells_evaluated{0};  ///< see cells evaluated (all on a build)
  std::size_t rays_cast{0};        ///< World::castRay calls
  std::size_t rays_clear{0};       ///< settled clear by the box prefilter
  std::size_t rays_blocked{0};     ///< settled blocked by a solid hull
  bool full_rebuild{false};        ///< update(): the agent or robot moved, so all was rebuilt
  double ms{0.0};                  ///< wall time
};

/// A Mightability map for one agent. Visibility of a cell = its centre is in
/// view of some eye sample of the level and the segment eye → centre is not
/// blocked before it enters the cell: the target cell's own contents never
/// hide it (an object is seen where it is). The agent's own body, the robot
/// (unless robot_occludes) and options.ignore never block. Every such
/// segment is decided as World::castRay decides it; a conservative prefilter
/// skips the ray casts whose outcome it already knows: a segment that misses
/// every body's box (which holds the body with its collision margin) is
/// clear, and one that enters a support's convex hull shrunk by
/// solid_shrink before the target cell is blocked (Bullet's ray test is far
/// more accurate than that). Cells wholly inside a support are never seen.
/// The tests check the map against ray casts alone, cell by cell.
///
/// Reach is kinematic: a human reaches a cell when its centre is within arm's
/// length of a shoulder sample; the robot when its tool reaches it
/// (RobotWorkspace). Objects do not change reach. The robot has no see map
/// (the scene names no camera frame): every cell is "never" for it.
class MightabilityMap {
 public:
  /// Throws std::invalid_argument for an unknown human or bad options.
  [[nodiscard]] static MightabilityMap forHuman(const twin::World& world, const std::string& human,
                                                const HumanModelParams& params = {},
                                                const MightabilityOptions& options = {});
  /// `workspace` must outlive the map.
  [[nodiscard]] static MightabilityMap forRobot(const twin::World& world, const RobotWorkspace& workspace,
                                                const MightabilityOptions& options = {});

  MightabilityMap(MightabilityMap&&) noexcept;
  MightabilityMap& operator=(MightabilityMap&&) noexcept;
  ~MightabilityMap();

  /// Stored per cell when the agent never covers it.
  static constexpr std::uint8_t kNever = 0xFF;

  [[nodiscard]] const GridSpec& grid() const;
  [[nodiscard]] bool isHuman() const;
  [[nodiscard]] bool hasSee() const { return isHuman(); }
  /// The least effort at which the agent sees/reaches `cell` (nullopt: never).
  [[nodiscard]] std::optional<EffortLevel> least(Ability ability, std::size_t cell) const;
  /// As least() for the cell containing p (world); nullopt outside the grid too.
  [[nodiscard]] std::optional<EffortLevel> leastAt(Ability ability, const Eigen::Vector3d& p) const;
  /// Cells covered at `level` or less (so counts grow with effort).
  [[nodiscard]] std::size_t count(Ability ability, EffortLevel level) const;
  /// The per-cell bytes (an EffortLevel value or kNever), grid().index order.
  [[nodiscard]] const std::vector<std::uint8_t>& cells(Ability ability) const;
  /// The human model (isHuman() only; throws std::logic_error otherwise).
  [[nodiscard]] const HumanModel& human() const;

  /// Brings the map up to date with `world` (the world it was built from, or
  /// a clone of it, in a later state), on the grid fixed at build time. When only objects moved, only the see
  /// cells whose rays from some eye (of a level the cell depends on) can
  /// cross a moved object's old or new box are recomputed; the result equals
  /// a full rebuild cell by cell. When the agent (or, for the robot's
  /// map or with robot_occludes, the robot) moved, it rebuilds everything.
  MightabilityStats update(const twin::World& world);
  /// The counters of the last build or update.
  [[nodiscard]] const MightabilityStats& stats() const;

  /// Opaque; defined in the implementation.
  struct Impl;

 private:
  explicit MightabilityMap(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace tandem::planner
