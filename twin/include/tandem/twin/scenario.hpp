#pragma once
// A scenario: a scene, a sequence of task steps, and what the run must achieve.
#include <tandem/twin/scene.hpp>

#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tandem::twin {

/// What a step does when it fails (scenarios/README.md, "on_failure"):
/// abort the run, skip to the next step, retry (re-observe, re-sync, replan,
/// re-execute) up to StepSpec::retries more times, or try the
/// StepSpec::fallback steps in order until one succeeds.
enum class FailurePolicy { abort, skip, retry, fallback };

/// A task parameter as written in the file, kept with its line and spelling
/// so the code that maps it onto a task's config (which alone knows what
/// each name takes) can report a bad key precisely.
struct StepParam {
  /// How the value is written: a number (an angle may be "30deg"), `true` or
  /// `false`, or a word such as `torso` (a name from a fixed set).
  enum class Kind { number, boolean, word };

  double value{0.0};  ///< number: SI units (angles in rad); boolean: 1 (true) or 0 (false); word: 0
  int line{0};        ///< line in the scenario file; 0 when not read from one
  Kind kind{Kind::number};
  std::string text{};  ///< as written in the file; a word's spelling; empty when built in code

  [[nodiscard]] static StepParam number(double value, int line) { return {value, line, Kind::number, {}}; }
  [[nodiscard]] static StepParam boolean(bool value, int line) {
    return {value ? 1.0 : 0.0, line, Kind::boolean, value ? "true" : "false"};
  }
  [[nodiscard]] static StepParam word(std::string text, int line) { return {0.0, line, Kind::word, std::move(text)}; }
};

/// The largest `retry: N` a scenario may ask for.
inline constexpr int kMaxRetries = 10;

/// A transport step's `pregrasp:` option (scenarios/README.md): insert a
/// pregrasp_rotate of the step's object before it when direct grasping fails,
/// or when the direct plan's payload margin is below the threshold.
struct PregraspInsertion {
  bool automatic{false};              ///< `auto`
  double min_payload_margin_kg{0.0};  ///< kg, ≥ 0; 0 = insert only when direct grasping fails
  int line{0};
};

struct StepSpec {
  std::string task;     ///< make_accessible, show, give, hide, place, pregrasp_rotate
  std::string object;   ///< an object of the scene
  std::string agent;    ///< a human of the scene; empty when the task has none
  std::string support;  ///< place: the named support; empty otherwise
  FailurePolicy on_failure{FailurePolicy::abort};
  int retries{0};  ///< retry: extra attempts after the first, in [1, kMaxRetries]
  /// fallback: steps tried in order when this one fails; the first that
  /// succeeds counts. Their own on_failure is abort (the next fallback) or retry.
  std::vector<StepSpec> fallback;
  std::map<std::string, StepParam> params;    ///< task parameter overrides (SI units)
  std::optional<PregraspInsertion> pregrasp;  ///< transport steps only
  int line{0};                                ///< line of the step in the scenario file
};

/// A human's effort to see (Pandey et al. 2012, §III-E), least first: the
/// levels an expectation can name (`hidden_effort`), spelled as the
/// planner's EffortLevel names for seeing.
enum class SeeEffort { none, head, torso, whole_body, displacement };

/// rad (60°): the paper's Φ and θ bounds for an object facing the eye (§III-F).
inline constexpr double kDefaultMaxFaceAngle = 60.0 * std::numbers::pi / 180.0;

/// What must hold for one object once the sequence has run.
struct ObjectExpectation {
  std::string object;
  std::string on_support;                   ///< a support or object name, "any", or empty (unchecked)
  std::string reachable_by;                 ///< a human: within arm length of a shoulder; empty = unchecked
  std::optional<double> min_clearance;      ///< m, surface distance to every other object
  std::optional<double> max_settle_motion;  ///< m, motion during the final settle
  /// rad: after each pregrasp_rotate of the object, its observed turn about
  /// the vertical must be within this of the planned object angle.
  std::optional<double> max_turn_error;
  /// m: the horizontal motion of its pivot point during each pregrasp_rotate.
  std::optional<double> max_pivot_motion;
  /// rad: its top vector's tilt from the vertical after each pregrasp_rotate (not tipped).
  std::optional<double> max_tilt;

  // --- from a human's eye, on the world after the run ---
  /// A human: the object's front within max_front_angle and its top within
  /// max_top_angle of that human's eye (Pandey et al. 2012, §III-F), and its
  /// visible fraction from the eye, rendered with everything drawn (robot
  /// included), at least min_visible_fraction. Empty = unchecked.
  std::string faces_eye;
  double max_front_angle{kDefaultMaxFaceAngle};  ///< rad, in [0, π]
  double max_top_angle{kDefaultMaxFaceAngle};    ///< rad, in [0, π]
  double min_visible_fraction{0.9};              ///< in [0, 1]
  /// A human: the visible fraction from that human's eye (rendered,
  /// everything drawn) at most max_visible_fraction. Empty = unchecked.
  std::string hidden_from;
  double max_visible_fraction{0.05};  ///< in [0, 1]
  /// With hidden_from: the object's centre-of-mass cell is also unseen, in
  /// the human's Mightability see map, at this effort level and below.
  std::optional<SeeEffort> hidden_effort;

  // --- the object's pose and hold after the run ---
  std::optional<double> max_top_tilt;  ///< rad: its top vector within this of world up (upright)
  std::optional<double> min_top_tilt;  ///< rad: its top vector at least this from world up (laid down)
  std::optional<bool> held;            ///< in the robot's gripper (true) or not (false)
  /// m: for a held object, |TCP − centre of mass| in the world (the TCP is
  /// robot.arm.tip_link with robot.arm.tool).
  std::optional<double> min_grasp_offset;
  std::optional<double> max_grasp_offset;
};

struct Expectations {
  std::optional<bool> success;
  std::vector<ObjectExpectation> objects;
};

struct Scenario {
  std::string name;
  std::string source_path;  ///< the file it was loaded from
  std::uint64_t seed{0};
  Scene scene;
  std::vector<StepSpec> sequence;
  Expectations expectations;
};

}  // namespace tandem::twin
