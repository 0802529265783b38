// The expectations of a scenario file: what must hold for each object once
// the sequence has run (its support, reach, clearance, pre-grasp rotation,
// the view from a human's eye, its pose and hold).
#include <optional>
#include <string>

#include "scenario_loader_parts.hpp"

namespace tandem::twin::scenario_loader {
namespace {

using yaml::formatNumber;
using yaml::MapReader;
using yaml::Value;

double fraction(const Value& v) {
  const double x = v.asNumber();
  if (!(x >= 0.0 && x <= 1.0)) v.fail("expected a fraction in [0, 1], got " + formatNumber(x));
  return x;
}

SeeEffort seeEffort(const Value& v) {
  const std::string name = v.asString();
  if (name == "none") return SeeEffort::none;
  if (name == "head") return SeeEffort::head;
  if (name == "torso") return SeeEffort::torso;
  if (name == "whole_body") return SeeEffort::whole_body;
  if (name == "displacement") return SeeEffort::displacement;
  v.fail("expected an effort to see: none, head, torso, whole_body or displacement, got \"" + name + "\"");
}

// A key that only means something next to `owner` (e.g. max_front_angle
// with faces_eye): present without it is a mistake.
std::optional<Value> refinement(const MapReader& map, const char* key, const char* owner) {
  auto v = map.optional(key);
  if (v && !map.has(owner)) v->fail(std::string("refines ") + owner + ", which this expectation does not give");
  return v;
}

// faces_eye and hidden_from, with their refinements.
void eyeExpectations(const MapReader& map, const Scene& scene, ObjectExpectation& e) {
  if (auto h = map.optional("faces_eye")) e.faces_eye = sceneName(*h, scene, kHuman, "human");
  if (auto a = refinement(map, "max_front_angle", "faces_eye")) e.max_front_angle = angleInRange(*a);
  if (auto a = refinement(map, "max_top_angle", "faces_eye")) e.max_top_angle = angleInRange(*a);
  if (auto f = refinement(map, "min_visible_fraction", "faces_eye")) e.min_visible_fraction = fraction(*f);
  if (auto h = map.optional("hidden_from")) e.hidden_from = sceneName(*h, scene, kHuman, "human");
  if (auto f = refinement(map, "max_visible_fraction", "hidden_from")) e.max_visible_fraction = fraction(*f);
  if (auto l = refinement(map, "hidden_effort", "hidden_from")) e.hidden_effort = seeEffort(*l);
  if (!e.faces_eye.empty() && e.faces_eye == e.hidden_from) {
    map.optional("hidden_from")->fail("an object cannot both face " + e.faces_eye + "'s eye and be hidden from it");
  }
}

// max/min_top_tilt, held, min/max_grasp_offset.
void poseExpectations(const MapReader& map, ObjectExpectation& e) {
  if (auto t = map.optional("max_top_tilt")) e.max_top_tilt = angleInRange(*t);
  if (auto t = map.optional("min_top_tilt")) {
    e.min_top_tilt = angleInRange(*t);
    if (e.max_top_tilt && *e.min_top_tilt > *e.max_top_tilt) {
      t->fail("min_top_tilt " + formatNumber(*e.min_top_tilt) + " rad exceeds max_top_tilt " +
              formatNumber(*e.max_top_tilt) + " rad");
    }
  }
  if (auto h = map.optional("held")) e.held = h->asBool();
  if (auto m = map.optional("max_grasp_offset")) e.max_grasp_offset = nonNegative(*m);
  if (auto m = map.optional("min_grasp_offset")) {
    e.min_grasp_offset = nonNegative(*m);
    if (e.max_grasp_offset && *e.min_grasp_offset > *e.max_grasp_offset) {
      m->fail("min_grasp_offset " + formatNumber(*e.min_grasp_offset) + " m exceeds max_grasp_offset " +
              formatNumber(*e.max_grasp_offset) + " m");
    }
  }
  if (e.held == false && (e.min_grasp_offset || e.max_grasp_offset)) {
    map.optional(e.min_grasp_offset ? "min_grasp_offset" : "max_grasp_offset")
        ->fail("a grasp offset is measured on a held object, but this expectation says held: false");
  }
}

ObjectExpectation objectExpectation(const Value& v, const Scene& scene) {
  const MapReader map(v, {"object",
                          "on_support",
                          "reachable_by",
                          "min_clearance",
                          "max_settle_motion",
                          "max_turn_error",
                          "max_pivot_motion",
                          "max_tilt",
                          "faces_eye",
                          "max_front_angle",
                          "max_top_angle",
                          "min_visible_fraction",
                          "hidden_from",
                          "max_visible_fraction",
                          "hidden_effort",
                          "max_top_tilt",
                          "min_top_tilt",
                          "held",
                          "min_grasp_offset",
                          "max_grasp_offset"});
  ObjectExpectation e;
  e.object = sceneName(map.required("object"), scene, kObject, "object");
  if (auto s = map.optional("on_support")) {
    e.on_support = s->asName() == "any" ? "any" : sceneName(*s, scene, kObject | kSupport, "support or object");
    if (e.on_support == e.object) s->fail("an object cannot rest on itself");
  }
  if (auto r = map.optional("reachable_by")) { e.reachable_by = sceneName(*r, scene, kHuman, "human"); }
  if (auto c = map.optional("min_clearance")) e.min_clearance = nonNegative(*c);
  if (auto m = map.optional("max_settle_motion")) e.max_settle_motion = nonNegative(*m);
  if (auto t = map.optional("max_turn_error")) e.max_turn_error = angleInRange(*t);
  if (auto m = map.optional("max_pivot_motion")) e.max_pivot_motion = nonNegative(*m);
  if (auto t = map.optional("max_tilt")) e.max_tilt = angleInRange(*t);
  eyeExpectations(map, scene, e);
  poseExpectations(map, e);
  return e;
}

}  // namespace

Expectations expectations(const Value& v, const Scene& scene) {
  const MapReader map(v, {"success", "objects"});
  Expectations e;
  if (auto s = map.optional("success")) e.success = s->asBool();
  if (auto objs = map.optional("objects")) {
    for (const auto& item : objs->asSequence(true)) e.objects.push_back(objectExpectation(item, scene));
  }
  return e;
}

}  // namespace tandem::twin::scenario_loader
