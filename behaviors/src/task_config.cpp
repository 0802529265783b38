#include <tandem/behaviors/task_config.hpp>

#include <tandem/twin/input_error.hpp>

#include <cmath>
#include <functional>
#include <map>

namespace tandem::behaviors {

namespace {

struct ParamField {
  std::function<void(planner::TaskRequest&, double)> set;
  double min, max;  // accepted range, SI units
};

const std::map<std::string, ParamField>& makeAccessibleFields() {
  using R = planner::TaskRequest;
  static const std::map<std::string, ParamField> fields = {
      {"grid_step", {[](R& r, double v) { r.make_accessible.grid_step = v; }, 0.005, 1.0}},
      {"edge_margin", {[](R& r, double v) { r.make_accessible.edge_margin = v; }, 0.0, 0.5}},
      {"min_clearance", {[](R& r, double v) { r.make_accessible.min_clearance = v; }, 0.0, 1.0}},
      {"max_upright_error", {[](R& r, double v) { r.make_accessible.max_upright_error = v; }, 0.0, M_PI}},
      {"yaw_step", {[](R& r, double v) { r.make_accessible.yaw_step = v; }, 0.01, 2 * M_PI}},
      {"drop_height", {[](R& r, double v) { r.make_accessible.drop_height = v; }, 0.0, 0.05}},
      {"max_triplets", {[](R& r, double v) { r.make_accessible.max_triplets = static_cast<std::size_t>(v); }, 1, 1e5}},
      {"max_settle_motion", {[](R& r, double v) { r.make_accessible.max_settle_motion = v; }, 0.0, 0.5}},
      {"approach_distance", {[](R& r, double v) { r.make_accessible.motion.approach_distance = v; }, 0.0, 0.5}},
      {"lift_height", {[](R& r, double v) { r.make_accessible.motion.lift_height = v; }, 0.0, 0.5}},
      {"velocity_scale", {[](R& r, double v) { r.make_accessible.motion.velocity_scale = v; }, 0.01, 1.0}},
      {"max_grasps",
       {[](R& r, double v) { r.make_accessible.motion.max_grasps = static_cast<std::size_t>(v); }, 1, 1e4}},
  };
  return fields;
}

const std::map<std::string, ParamField>& pregraspRotateFields() {
  using R = planner::TaskRequest;
  constexpr double kDeg = M_PI / 180.0;
  static const std::map<std::string, ParamField> fields = {
      {"angle_step", {[](R& r, double v) { r.pregrasp_rotate.angle_step = v; }, 1.0 * kDeg, 90.0 * kDeg}},
      {"angle_min", {[](R& r, double v) { r.pregrasp_rotate.angle_min = v; }, -M_PI, 0.0}},
      {"angle_max", {[](R& r, double v) { r.pregrasp_rotate.angle_max = v; }, 0.0, M_PI}},
      {"cost_joint", {[](R& r, double v) { r.pregrasp_rotate.cost_joint = static_cast<int>(v); }, 0, 7}},
      {"handle_min_radius", {[](R& r, double v) { r.pregrasp_rotate.handle_min_radius = v; }, 0.0, 1.0}},
      {"handle_half_angle", {[](R& r, double v) { r.pregrasp_rotate.handle_half_angle = v; }, 0.0, M_PI}},
      {"pivot_step", {[](R& r, double v) { r.pregrasp_rotate.pivot_step = v; }, 0.1 * kDeg, 10.0 * kDeg}},
      {"pivot_velocity_scale", {[](R& r, double v) { r.pregrasp_rotate.pivot_velocity_scale = v; }, 0.01, 1.0}},
      {"lift_off_height", {[](R& r, double v) { r.pregrasp_rotate.lift_off_height = v; }, 0.005, 0.2}},
      {"approach_distance", {[](R& r, double v) { r.pregrasp_rotate.motion.approach_distance = v; }, 0.0, 0.5}},
      {"velocity_scale", {[](R& r, double v) { r.pregrasp_rotate.motion.velocity_scale = v; }, 0.01, 1.0}},
  };
  return fields;
}

const std::map<std::string, ParamField>& placeFields() {
  using R = planner::TaskRequest;
  constexpr double kFar = 100.0;  // m: region bounds beyond any scene
  static const std::map<std::string, ParamField> fields = {
      {"grid_step", {[](R& r, double v) { r.place.grid_step = v; }, 0.005, 1.0}},
      {"edge_margin", {[](R& r, double v) { r.place.edge_margin = v; }, 0.0, 0.5}},
      {"min_clearance", {[](R& r, double v) { r.place.min_clearance = v; }, 0.0, 1.0}},
      {"max_upright_error", {[](R& r, double v) { r.place.max_upright_error = v; }, 0.0, M_PI}},
      {"yaw_step", {[](R& r, double v) { r.place.yaw_step = v; }, 0.01, 2 * M_PI}},
      {"drop_height", {[](R& r, double v) { r.place.drop_height = v; }, 0.0, 0.05}},
      {"relax_upright", {[](R& r, double v) { r.place.relax_upright = v != 0.0; }, 0, 1}},
      {"region_min_x", {[](R& r, double v) { r.place.region_min_x = v; }, -kFar, kFar}},
      {"region_min_y", {[](R& r, double v) { r.place.region_min_y = v; }, -kFar, kFar}},
      {"region_max_x", {[](R& r, double v) { r.place.region_max_x = v; }, -kFar, kFar}},
      {"region_max_y", {[](R& r, double v) { r.place.region_max_y = v; }, -kFar, kFar}},
      {"approach_distance", {[](R& r, double v) { r.place.motion.approach_distance = v; }, 0.0, 0.5}},
      {"lift_height", {[](R& r, double v) { r.place.motion.lift_height = v; }, 0.0, 0.5}},
      {"velocity_scale", {[](R& r, double v) { r.place.motion.velocity_scale = v; }, 0.01, 1.0}},
      {"max_grasps", {[](R& r, double v) { r.place.motion.max_grasps = static_cast<std::size_t>(v); }, 1, 1e4}},
  };
  return fields;
}

/// hide: `effort` is the level up to which the human must not see the
/// object, as a whole number (the step params are numbers): 0 none, 1 head,
/// 2 torso, 3 whole_body, 4 displacement (effort_level.hpp).
const std::map<std::string, ParamField>& hideFields() {
  using R = planner::TaskRequest;
  static const std::map<std::string, ParamField> fields = {
      {"effort",
       {[](R& r, double v) { r.hide.effort = static_cast<planner::EffortLevel>(static_cast<int>(v)); }, 0,
        static_cast<double>(planner::kEffortLevelCount - 1)}},
      {"grid_step", {[](R& r, double v) { r.hide.grid_step = v; }, 0.005, 1.0}},
      {"edge_margin", {[](R& r, double v) { r.hide.edge_margin = v; }, 0.0, 0.5}},
      {"min_clearance", {[](R& r, double v) { r.hide.min_clearance = v; }, 0.0, 1.0}},
      {"max_upright_error", {[](R& r, double v) { r.hide.max_upright_error = v; }, 0.0, M_PI}},
      {"yaw_step", {[](R& r, double v) { r.hide.yaw_step = v; }, 0.01, 2 * M_PI}},
      {"drop_height", {[](R& r, double v) { r.hide.drop_height = v; }, 0.0, 0.05}},
      {"max_visible_fraction", {[](R& r, double v) { r.hide.max_visible_fraction = v; }, 0.0, 1.0}},
      {"approach_distance", {[](R& r, double v) { r.hide.motion.approach_distance = v; }, 0.0, 0.5}},
      {"lift_height", {[](R& r, double v) { r.hide.motion.lift_height = v; }, 0.0, 0.5}},
      {"velocity_scale", {[](R& r, double v) { r.hide.motion.velocity_scale = v; }, 0.01, 1.0}},
      {"max_grasps", {[](R& r, double v) { r.hide.motion.max_grasps = static_cast<std::size_t>(v); }, 1, 1e4}},
  };
  return fields;
}

/// The hold's parameters (show's; give's hold), on the ShowParams `hold` picks.
std::map<std::string, ParamField> holdFields(planner::ShowParams& (*hold)(planner::TaskRequest&)) {
  using R = planner::TaskRequest;
  return {
      {"use_visibility", {[hold](R& r, double v) { hold(r).use_visibility = v != 0.0; }, 0, 1}},
      {"max_front_angle", {[hold](R& r, double v) { hold(r).max_front_angle = v; }, 0.0, M_PI}},
      {"max_top_angle", {[hold](R& r, double v) { hold(r).max_top_angle = v; }, 0.0, M_PI}},
      {"max_wrist_angle", {[hold](R& r, double v) { hold(r).max_wrist_angle = v; }, 0.0, M_PI}},
      {"min_visible_fraction", {[hold](R& r, double v) { hold(r).min_visible_fraction = v; }, 0.0, 1.0}},
      {"grid_step", {[hold](R& r, double v) { hold(r).grid_step = v; }, 0.01, 0.5}},
      {"hold_distance", {[hold](R& r, double v) { hold(r).hold_distance = v; }, 0.1, 2.0}},
      {"min_distance", {[hold](R& r, double v) { hold(r).min_distance = v; }, 0.1, 2.0}},
      {"max_distance", {[hold](R& r, double v) { hold(r).max_distance = v; }, 0.1, 2.0}},
      {"half_width", {[hold](R& r, double v) { hold(r).half_width = v; }, 0.0, 1.0}},
      {"below_eye", {[hold](R& r, double v) { hold(r).below_eye = v; }, 0.0, 1.5}},
      {"above_eye", {[hold](R& r, double v) { hold(r).above_eye = v; }, 0.0, 1.0}},
      {"robot_reach", {[hold](R& r, double v) { hold(r).robot_reach = v; }, 0.1, 3.0}},
      {"max_places", {[hold](R& r, double v) { hold(r).max_places = static_cast<std::size_t>(v); }, 1, 1e4}},
      {"max_orientations",
       {[hold](R& r, double v) { hold(r).max_orientations = static_cast<std::size_t>(v); }, 1, 1e4}},
      {"max_feasible", {[hold](R& r, double v) { hold(r).max_feasible = static_cast<std::size_t>(v); }, 1, 1e3}},
      {"approach_distance", {[hold](R& r, double v) { hold(r).motion.approach_distance = v; }, 0.0, 0.5}},
      {"lift_height", {[hold](R& r, double v) { hold(r).motion.lift_height = v; }, 0.0, 0.5}},
      {"velocity_scale", {[hold](R& r, double v) { hold(r).motion.velocity_scale = v; }, 0.01, 1.0}},
  };
}

const std::map<std::string, ParamField>& showFields() {
  static const std::map<std::string, ParamField> fields =
      holdFields([](planner::TaskRequest& r) -> planner::ShowParams& { return r.show; });
  return fields;
}

const std::map<std::string, ParamField>& giveFields() {
  using R = planner::TaskRequest;
  static const std::map<std::string, ParamField> fields = [] {
    auto f = holdFields([](R& r) -> planner::ShowParams& { return r.give.hold; });
    f.emplace("use_simultaneous", ParamField{[](R& r, double v) { r.give.use_simultaneous = v != 0.0; }, 0, 1});
    f.emplace("max_hand_approach_angle",
              ParamField{[](R& r, double v) { r.give.max_hand_approach_angle = v; }, 0.0, M_PI});
    return f;
  }();
  return fields;
}

/// Parameters counted in whole numbers (a fraction is a mistake, not rounded).
bool wholeNumber(const std::string& name) {
  return name == "cost_joint" || name == "max_triplets" || name == "max_grasps" || name == "relax_upright" ||
         name == "use_visibility" || name == "use_simultaneous" || name == "max_places" || name == "max_orientations" ||
         name == "max_feasible" || name == "effort";
}

/// Tasks whose whole-number parameters are checked (make_accessible's predate the check).
bool checksWholeNumbers(const std::string& task) {
  return task == "pregrasp_rotate" || task == "place" || task == "show" || task == "give" || task == "hide";
}

const std::map<std::string, ParamField>& fieldsOf(const std::string& task) {
  if (task == "pregrasp_rotate") return pregraspRotateFields();
  if (task == "place") return placeFields();
  if (task == "hide") return hideFields();
  if (task == "show") return showFields();
  if (task == "give") return giveFields();
  return makeAccessibleFields();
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
    auto it = fields.find(name);
    if (it == fields.end()) {
      std::string known;
      for (const auto& [k, f] : fields) known += (known.empty() ? "" : ", ") + k;
      throw twin::InputError(scenario.source_path, param.line, where + name,
                             "unknown parameter for task '" + step.task + "'; expected one of: " + known);
    }
    if (!(param.value >= it->second.min && param.value <= it->second.max)) {
      throw twin::InputError(scenario.source_path, param.line, where + name,
                             "expected a value in [" + std::to_string(it->second.min) + ", " +
                                 std::to_string(it->second.max) + "], got " + std::to_string(param.value));
    }
    if (checksWholeNumbers(step.task) && wholeNumber(name) && param.value != std::floor(param.value)) {
      throw twin::InputError(scenario.source_path, param.line, where + name,
                             "expected a whole number, got " + std::to_string(param.value));
    }
    it->second.set(r, param.value);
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
