#include <tandem/behaviors/task_config.hpp>

#include <tandem/planner/human/effort_level.hpp>
#include <tandem/twin/input_error.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace tandem::behaviors {

namespace {

using R = planner::TaskRequest;

/// One parameter name of a task: what it takes and where it lands on the
/// request. A number or whole number within [min, max] (SI units), true or
/// false (a flag), or the name of a see-effort level (none … displacement).
struct ParamField {
  enum class Type { number, whole_number, flag, see_effort };
  Type type{Type::number};
  double min{0.0}, max{0.0};
  std::function<void(R&, double)> set_number;
  std::function<void(R&, bool)> set_flag;
  std::function<void(R&, planner::EffortLevel)> set_effort;
};

ParamField number(std::function<void(R&, double)> set, double min, double max) {
  return {ParamField::Type::number, min, max, std::move(set), {}, {}};
}
/// Counted in whole numbers: a fraction is a mistake, not rounded.
ParamField wholeNumber(std::function<void(R&, double)> set, double min, double max) {
  return {ParamField::Type::whole_number, min, max, std::move(set), {}, {}};
}
ParamField flag(std::function<void(R&, bool)> set) {
  return {ParamField::Type::flag, 0.0, 0.0, {}, std::move(set), {}};
}
ParamField seeEffort(std::function<void(R&, planner::EffortLevel)> set) {
  return {ParamField::Type::see_effort, 0.0, 0.0, {}, {}, std::move(set)};
}

using Fields = std::map<std::string, ParamField>;

// make_accessible's counts take any number and truncate it (they predate the
// whole-number check of the other tasks).
const Fields& makeAccessibleFields() {
  static const Fields fields = {
      {"grid_step", number([](R& r, double v) { r.make_accessible.grid_step = v; }, 0.005, 1.0)},
      {"edge_margin", number([](R& r, double v) { r.make_accessible.edge_margin = v; }, 0.0, 0.5)},
      {"min_clearance", number([](R& r, double v) { r.make_accessible.min_clearance = v; }, 0.0, 1.0)},
      {"max_upright_error", number([](R& r, double v) { r.make_accessible.max_upright_error = v; }, 0.0, M_PI)},
      {"yaw_step", number([](R& r, double v) { r.make_accessible.yaw_step = v; }, 0.01, 2 * M_PI)},
      {"drop_height", number([](R& r, double v) { r.make_accessible.drop_height = v; }, 0.0, 0.05)},
      {"max_triplets",
       number([](R& r, double v) { r.make_accessible.max_triplets = static_cast<std::size_t>(v); }, 1, 1e5)},
      {"max_settle_motion", number([](R& r, double v) { r.make_accessible.max_settle_motion = v; }, 0.0, 0.5)},
      {"approach_distance", number([](R& r, double v) { r.make_accessible.motion.approach_distance = v; }, 0.0, 0.5)},
      {"lift_height", number([](R& r, double v) { r.make_accessible.motion.lift_height = v; }, 0.0, 0.5)},
      {"velocity_scale", number([](R& r, double v) { r.make_accessible.motion.velocity_scale = v; }, 0.01, 1.0)},
      {"max_grasps",
       number([](R& r, double v) { r.make_accessible.motion.max_grasps = static_cast<std::size_t>(v); }, 1, 1e4)},
  };
  return fields;
}

const Fields& pregraspRotateFields() {
  constexpr double kDeg = M_PI / 180.0;
  static const Fields fields = {
      {"angle_step", number([](R& r, double v) { r.pregrasp_rotate.angle_step = v; }, 1.0 * kDeg, 90.0 * kDeg)},
      {"angle_min", number([](R& r, double v) { r.pregrasp_rotate.angle_min = v; }, -M_PI, 0.0)},
      {"angle_max", number([](R& r, double v) { r.pregrasp_rotate.angle_max = v; }, 0.0, M_PI)},
      {"cost_joint", wholeNumber([](R& r, double v) { r.pregrasp_rotate.cost_joint = static_cast<int>(v); }, 0, 7)},
      {"handle_min_radius", number([](R& r, double v) { r.pregrasp_rotate.handle_min_radius = v; }, 0.0, 1.0)},
      {"handle_half_angle", number([](R& r, double v) { r.pregrasp_rotate.handle_half_angle = v; }, 0.0, M_PI)},
      {"pivot_step", number([](R& r, double v) { r.pregrasp_rotate.pivot_step = v; }, 0.1 * kDeg, 10.0 * kDeg)},
      {"pivot_velocity_scale", number([](R& r, double v) { r.pregrasp_rotate.pivot_velocity_scale = v; }, 0.01, 1.0)},
      {"lift_off_height", number([](R& r, double v) { r.pregrasp_rotate.lift_off_height = v; }, 0.005, 0.2)},
      {"approach_distance", number([](R& r, double v) { r.pregrasp_rotate.motion.approach_distance = v; }, 0.0, 0.5)},
      {"velocity_scale", number([](R& r, double v) { r.pregrasp_rotate.motion.velocity_scale = v; }, 0.01, 1.0)},
  };
  return fields;
}

const Fields& placeFields() {
  constexpr double kFar = 100.0;  // m: region bounds beyond any scene
  static const Fields fields = {
      {"grid_step", number([](R& r, double v) { r.place.grid_step = v; }, 0.005, 1.0)},
      {"edge_margin", number([](R& r, double v) { r.place.edge_margin = v; }, 0.0, 0.5)},
      {"min_clearance", number([](R& r, double v) { r.place.min_clearance = v; }, 0.0, 1.0)},
      {"max_upright_error", number([](R& r, double v) { r.place.max_upright_error = v; }, 0.0, M_PI)},
      {"yaw_step", number([](R& r, double v) { r.place.yaw_step = v; }, 0.01, 2 * M_PI)},
      {"drop_height", number([](R& r, double v) { r.place.drop_height = v; }, 0.0, 0.05)},
      {"relax_upright", flag([](R& r, bool v) { r.place.relax_upright = v; })},
      {"region_min_x", number([](R& r, double v) { r.place.region_min_x = v; }, -kFar, kFar)},
      {"region_min_y", number([](R& r, double v) { r.place.region_min_y = v; }, -kFar, kFar)},
      {"region_max_x", number([](R& r, double v) { r.place.region_max_x = v; }, -kFar, kFar)},
      {"region_max_y", number([](R& r, double v) { r.place.region_max_y = v; }, -kFar, kFar)},
      {"approach_distance", number([](R& r, double v) { r.place.motion.approach_distance = v; }, 0.0, 0.5)},
      {"lift_height", number([](R& r, double v) { r.place.motion.lift_height = v; }, 0.0, 0.5)},
      {"velocity_scale", number([](R& r, double v) { r.place.motion.velocity_scale = v; }, 0.01, 1.0)},
      {"max_grasps",
       wholeNumber([](R& r, double v) { r.place.motion.max_grasps = static_cast<std::size_t>(v); }, 1, 1e4)},
  };
  return fields;
}

/// hide: `effort` is the level up to which the human must not see the
/// object, by its name (none, head, torso, whole_body, displacement).
const Fields& hideFields() {
  static const Fields fields = {
      {"effort", seeEffort([](R& r, planner::EffortLevel v) { r.hide.effort = v; })},
      {"grid_step", number([](R& r, double v) { r.hide.grid_step = v; }, 0.005, 1.0)},
      {"edge_margin", number([](R& r, double v) { r.hide.edge_margin = v; }, 0.0, 0.5)},
      {"min_clearance", number([](R& r, double v) { r.hide.min_clearance = v; }, 0.0, 1.0)},
      {"max_upright_error", number([](R& r, double v) { r.hide.max_upright_error = v; }, 0.0, M_PI)},
      {"yaw_step", number([](R& r, double v) { r.hide.yaw_step = v; }, 0.01, 2 * M_PI)},
      {"drop_height", number([](R& r, double v) { r.hide.drop_height = v; }, 0.0, 0.05)},
      {"max_visible_fraction", number([](R& r, double v) { r.hide.max_visible_fraction = v; }, 0.0, 1.0)},
      {"approach_distance", number([](R& r, double v) { r.hide.motion.approach_distance = v; }, 0.0, 0.5)},
      {"lift_height", number([](R& r, double v) { r.hide.motion.lift_height = v; }, 0.0, 0.5)},
      {"velocity_scale", number([](R& r, double v) { r.hide.motion.velocity_scale = v; }, 0.01, 1.0)},
      {"max_grasps",
       wholeNumber([](R& r, double v) { r.hide.motion.max_grasps = static_cast<std::size_t>(v); }, 1, 1e4)},
  };
  return fields;
}

/// The hold's parameters (show's; give's hold), on the ShowParams `hold` picks.
Fields holdFields(planner::ShowParams& (*hold)(R&)) {
  return {
      {"use_visibility", flag([hold](R& r, bool v) { hold(r).use_visibility = v; })},
      {"max_front_angle", number([hold](R& r, double v) { hold(r).max_front_angle = v; }, 0.0, M_PI)},
      {"max_top_angle", number([hold](R& r, double v) { hold(r).max_top_angle = v; }, 0.0, M_PI)},
      {"max_wrist_angle", number([hold](R& r, double v) { hold(r).max_wrist_angle = v; }, 0.0, M_PI)},
      {"min_visible_fraction", number([hold](R& r, double v) { hold(r).min_visible_fraction = v; }, 0.0, 1.0)},
      {"grid_step", number([hold](R& r, double v) { hold(r).grid_step = v; }, 0.01, 0.5)},
      {"hold_distance", number([hold](R& r, double v) { hold(r).hold_distance = v; }, 0.1, 2.0)},
      {"min_distance", number([hold](R& r, double v) { hold(r).min_distance = v; }, 0.1, 2.0)},
      {"max_distance", number([hold](R& r, double v) { hold(r).max_distance = v; }, 0.1, 2.0)},
      {"half_width", number([hold](R& r, double v) { hold(r).half_width = v; }, 0.0, 1.0)},
      {"below_eye", number([hold](R& r, double v) { hold(r).below_eye = v; }, 0.0, 1.5)},
      {"above_eye", number([hold](R& r, double v) { hold(r).above_eye = v; }, 0.0, 1.0)},
      {"robot_reach", number([hold](R& r, double v) { hold(r).robot_reach = v; }, 0.1, 3.0)},
      {"max_places", wholeNumber([hold](R& r, double v) { hold(r).max_places = static_cast<std::size_t>(v); }, 1, 1e4)},
      {"max_orientations",
       wholeNumber([hold](R& r, double v) { hold(r).max_orientations = static_cast<std::size_t>(v); }, 1, 1e4)},
      {"max_feasible",
       wholeNumber([hold](R& r, double v) { hold(r).max_feasible = static_cast<std::size_t>(v); }, 1, 1e3)},
      {"approach_distance", number([hold](R& r, double v) { hold(r).motion.approach_distance = v; }, 0.0, 0.5)},
      {"lift_height", number([hold](R& r, double v) { hold(r).motion.lift_height = v; }, 0.0, 0.5)},
      {"velocity_scale", number([hold](R& r, double v) { hold(r).motion.velocity_scale = v; }, 0.01, 1.0)},
  };
}

const Fields& showFields() {
  static const Fields fields = holdFields([](R& r) -> planner::ShowParams& { return r.show; });
  return fields;
}

const Fields& giveFields() {
  static const Fields fields = [] {
    auto f = holdFields([](R& r) -> planner::ShowParams& { return r.give.hold; });
    f.emplace("use_simultaneous", flag([](R& r, bool v) { r.give.use_simultaneous = v; }));
    f.emplace("max_hand_approach_angle", number([](R& r, double v) { r.give.max_hand_approach_angle = v; }, 0.0, M_PI));
    return f;
  }();
  return fields;
}

const Fields& fieldsOf(const std::string& task) {
  if (task == "pregrasp_rotate") return pregraspRotateFields();
  if (task == "place") return placeFields();
  if (task == "hide") return hideFields();
  if (task == "show") return showFields();
  if (task == "give") return giveFields();
  return makeAccessibleFields();
}

/// The value as the file wrote it, for a message: a number bare, a word quoted.
std::string spelled(const twin::StepParam& p) {
  if (p.kind == twin::StepParam::Kind::word) return "\"" + p.text + "\"";
  if (!p.text.empty()) return p.text;
  if (p.kind == twin::StepParam::Kind::boolean) return p.value != 0.0 ? "true" : "false";
  std::ostringstream out;
  out << p.value;
  return out.str();
}

bool isWholeNumber(const twin::StepParam& p, double min, double max) {
  return p.kind == twin::StepParam::Kind::number && p.value == std::floor(p.value) && p.value >= min && p.value <= max;
}

/// The see-effort level named `word`, by the planner's names (effort_level.hpp).
std::optional<planner::EffortLevel> seeEffortNamed(const std::string& word) {
  for (const planner::EffortLevel level : planner::levelsOf(planner::Ability::see)) {
    if (planner::effortName(planner::Ability::see, level) == word) return level;
  }
  return std::nullopt;
}

/// "none, head, torso, whole_body or displacement".
std::string seeEffortNames() {
  const std::vector<planner::EffortLevel> levels = planner::levelsOf(planner::Ability::see);
  std::string names;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    names += i == 0 ? "" : i + 1 == levels.size() ? " or " : ", ";
    names += planner::effortName(planner::Ability::see, levels[i]);
  }
  return names;
}

/// Throws the InputError for one parameter: its file, line and key path.
struct ParamRejection {
  const std::string& file;
  int line;
  std::string key;

  [[noreturn]] void operator()(const std::string& message) const { throw twin::InputError(file, line, key, message); }
};

/// Checks `p` against `field` and sets it on `r`, or `reject`s it. An old
/// spelling (a flag as 0 or 1, an effort as its number 0 to 4) is named with
/// the one to write instead.
void applyParam(const ParamField& field, const std::string& name, const twin::StepParam& p, R& r,
                const ParamRejection& reject) {
  using Kind = twin::StepParam::Kind;
  switch (field.type) {
    case ParamField::Type::flag: {
      if (p.kind == Kind::boolean) return field.set_flag(r, p.value != 0.0);
      std::string message = "expected true or false, got " + spelled(p);
      if (isWholeNumber(p, 0, 1)) message += " (write " + name + ": " + (p.value != 0.0 ? "true" : "false") + ")";
      return reject(message);
    }
    case ParamField::Type::see_effort: {
      if (p.kind == Kind::word) {
        if (const auto level = seeEffortNamed(p.text)) return field.set_effort(r, *level);
      }
      std::string message = "expected an effort to see: " + seeEffortNames() + ", got " + spelled(p);
      if (isWholeNumber(p, 0, static_cast<double>(planner::kEffortLevelCount - 1))) {
        const auto level = static_cast<planner::EffortLevel>(static_cast<int>(p.value));
        message += " (write " + name + ": " + std::string(planner::effortName(planner::Ability::see, level)) + ")";
      }
      return reject(message);
    }
    case ParamField::Type::number:
    case ParamField::Type::whole_number: break;
  }
  if (p.kind != Kind::number) return reject("expected a number, got " + spelled(p));
  if (!(p.value >= field.min && p.value <= field.max)) {
    return reject("expected a value in [" + std::to_string(field.min) + ", " + std::to_string(field.max) + "], got " +
                  std::to_string(p.value));
  }
  if (field.type == ParamField::Type::whole_number && p.value != std::floor(p.value)) {
    return reject("expected a whole number, got " + std::to_string(p.value));
  }
  field.set_number(r, p.value);
}

}  // namespace

planner::TaskRequest makeTaskRequest(const twin::Scenario& scenario, const twin::StepSpec& step,
                                     const std::string& where_step, std::uint64_t seed) {
  planner::TaskRequest r;
  r.task = step.task;
  r.object = step.object;
  r.human = step.agent;
  r.support = step.support;
  r.seed = seed;
  const std::string where = where_step + ".params.";
  // make_accessible, pregrasp_rotate, place, hide, show and give have planners; other tasks take make_accessible's names.
  const auto& fields = fieldsOf(step.task);
  for (const auto& [name, param] : step.params) {
    const ParamRejection reject{scenario.source_path, param.line, where + name};
    auto it = fields.find(name);
    if (it == fields.end()) {
      std::string known;
      for (const auto& [k, f] : fields) known += (known.empty() ? "" : ", ") + k;
      reject("unknown parameter for task '" + step.task + "'; expected one of: " + known);
    }
    applyParam(it->second, name, param, r, reject);
  }
  if (step.task == "show" || step.task == "give") {
    // The box of hold points must not be empty: max_distance above min_distance.
    const auto l = step.params.find("min_distance"), h = step.params.find("max_distance");
    const planner::ShowParams& hold = step.task == "show" ? r.show : r.give.hold;
    if ((l != step.params.end() || h != step.params.end()) && !(hold.max_distance > hold.min_distance)) {
      const auto& at = h != step.params.end() ? *h : *l;
      throw twin::InputError(scenario.source_path, at.second.line, where + at.first,
                             "expected max_distance (" + std::to_string(hold.max_distance) + ") above min_distance (" +
                                 std::to_string(hold.min_distance) + ")");
    }
  }
  if (step.task == "place") {
    // The region must not be empty: each max above its min.
    for (const char axis : {'x', 'y'}) {
      const std::string lo = std::string("region_min_") + axis, hi = std::string("region_max_") + axis;
      const auto l = step.params.find(lo), h = step.params.find(hi);
      if (l != step.params.end() && h != step.params.end() && !(h->second.value > l->second.value)) {
        throw twin::InputError(scenario.source_path, h->second.line, where + hi,
                               "expected a value above " + lo + " (" + std::to_string(l->second.value) + "), got " +
                                   std::to_string(h->second.value));
      }
    }
  }
  return r;
}

planner::TaskRequest makeTaskRequest(const twin::Scenario& scenario, std::size_t index) {
  // One stream per step, all from the scenario's seed.
  return makeTaskRequest(scenario, scenario.sequence.at(index), "sequence[" + std::to_string(index) + "]",
                         scenario.seed + index);
}

std::vector<planner::TaskRequest> makeTaskRequests(const twin::Scenario& scenario) {
  std::vector<planner::TaskRequest> all;
  for (std::size_t i = 0; i < scenario.sequence.size(); ++i) all.push_back(makeTaskRequest(scenario, i));
  return all;
}

std::vector<planner::TaskRequest> makeFallbackRequests(const twin::Scenario& scenario, std::size_t index) {
  // Fallback k of step i draws from its own stream, clear of every step's.
  constexpr std::uint64_t kFallbackStream = 1000;
  const twin::StepSpec& step = scenario.sequence.at(index);
  std::vector<planner::TaskRequest> all;
  for (std::size_t k = 0; k < step.fallback.size(); ++k) {
    all.push_back(
        makeTaskRequest(scenario, step.fallback[k],
                        "sequence[" + std::to_string(index) + "].on_failure.fallback[" + std::to_string(k) + "]",
                        scenario.seed + index + kFallbackStream * (k + 1)));
  }
  return all;
}

}  // namespace tandem::behaviors
