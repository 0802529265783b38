#include <tandem/behaviors/expectations.hpp>

#include "eye_expectations.hpp"
#include "pose_expectations.hpp"

#include <tandem/twin/human_body.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tandem::behaviors {

namespace {

std::string metres(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v << " m";
  return s.str();
}

std::string degrees(double rad) {
  std::ostringstream s;
  s.precision(3);
  s << rad * 180.0 / M_PI << " deg";
  return s.str();
}

/// Every pregrasp_rotate of the object (its own steps and inserted ones).
std::vector<PivotOutcome> pivotsOf(const std::string& object, const RunReport& report) {
  std::vector<PivotOutcome> all;
  for (const auto& s : report.steps) {
    if (s.object != object) continue;
    if (s.pregrasp_inserted && s.pregrasp_inserted->outcome) all.push_back(*s.pregrasp_inserted->outcome);
    if (s.pivot) all.push_back(*s.pivot);
  }
  return all;
}

void checkPivots(const twin::ObjectExpectation& e, const RunReport& report, std::vector<ExpectationResult>& results) {
  const std::vector<PivotOutcome> pivots = pivotsOf(e.object, report);
  auto add = [&](const char* check, auto measure, double limit, auto format) {
    if (pivots.empty()) {
      results.push_back({e.object, check, false, "no pregrasp_rotate of this object ran"});
      return;
    }
    double worst = 0.0;
    for (const auto& p : pivots) worst = std::max(worst, measure(p));
    results.push_back(
        {e.object, check, worst <= limit,
         "worst over " + std::to_string(pivots.size()) + " pivot(s) " + format(worst) + ", limit " + format(limit)});
  };
  if (e.max_turn_error) {
    add(
        "max_turn_error",
        [](const PivotOutcome& p) { return std::abs(std::remainder(p.observed_angle - p.planned_angle, 2 * M_PI)); },
        *e.max_turn_error, degrees);
  }
  if (e.max_pivot_motion) {
    add(
        "max_pivot_motion", [](const PivotOutcome& p) { return p.pivot_motion; }, *e.max_pivot_motion, metres);
  }
  if (e.max_tilt)
    add(
        "max_tilt", [](const PivotOutcome& p) { return p.tilt; }, *e.max_tilt, degrees);
}

}  // namespace

std::vector<ExpectationResult> checkExpectations(const twin::Expectations& expected, const twin::World& world,
                                                 const RunReport& report) {
  std::vector<ExpectationResult> results;
  if (expected.success) {
    results.push_back({"", "success", report.success == *expected.success,
                       std::string("run ") + (report.success ? "succeeded" : "failed") + ", expected " +
                           (*expected.success ? "success" : "failure")});
  }
  const twin::Scene& scene = world.scene();
  detail::EyeViews views(world);  // renders only when an expectation needs the eye's view
  for (const auto& e : expected.objects) {
    const twin::ObjectSpec* obj = scene.findObject(e.object);
    if (!obj) {
      results.push_back({e.object, "object", false, "no such object in the scene"});
      continue;
    }
    if (!e.on_support.empty()) {
      const auto top = world.restingOn(e.object, kRestingTolerance);
      const bool any = e.on_support == "any";
      const bool passed = top && (any || top->body == twin::supportBody(e.on_support));
      results.push_back({e.object, "on_support", passed,
                         top ? "rests on " + top->body
                             : "rests on no support (bottom at z = " + metres(world.objectBottomZ(e.object)) + ")"});
    }
    if (!e.reachable_by.empty()) {
      const twin::HumanSpec* h = scene.findHuman(e.reachable_by);
      if (!h) {
        results.push_back({e.object, "reachable_by", false, "no human '" + e.reachable_by + "'"});
      } else {
        twin::HumanSpec spec = *h;
        spec.pose = world.humanPose(h->name);
        const twin::HumanFrames f = twin::humanFrames(spec);
        const Eigen::Vector3d com = world.objectPose(e.object) * obj->com;
        const double d = std::min((f.shoulders[0] - com).norm(), (f.shoulders[1] - com).norm());
        results.push_back({e.object, "reachable_by", d <= f.arm_length,
                           "nearest shoulder " + metres(d) + ", arm length " + metres(f.arm_length)});
      }
    }
    if (e.min_clearance) {
      double nearest = 1.0;
      std::string nearest_name;
      for (const auto& other : scene.objects) {
        if (other.name == e.object) continue;
        const double d = world.distance(twin::objectBody(e.object), twin::objectBody(other.name), 1.0);
        if (d < nearest) {
          nearest = d;
          nearest_name = other.name;
        }
      }
      results.push_back({e.object, "min_clearance", nearest >= *e.min_clearance,
                         "nearest object " + (nearest_name.empty() ? std::string("none within 1 m") : nearest_name) +
                             " at " + metres(nearest) + ", limit " + metres(*e.min_clearance)});
    }
    if (e.max_settle_motion) {
      std::optional<double> motion;
      for (const auto& s : report.steps) {
        if (s.object == e.object && s.settle_motion) motion = s.settle_motion;
      }
      results.push_back({e.object, "max_settle_motion", motion && *motion <= *e.max_settle_motion,
                         motion ? "moved " + metres(*motion) + " after release, limit " + metres(*e.max_settle_motion)
                                : std::string("no step placed this object")});
    }
    if (e.max_turn_error || e.max_pivot_motion || e.max_tilt) checkPivots(e, report, results);
    if (!e.faces_eye.empty()) detail::checkFacesEye(e, world, views, results);
    if (!e.hidden_from.empty()) detail::checkHiddenFrom(e, world, views, results);
    detail::checkPoseAndHold(e, world, results);
  }
  return results;
}

}  // namespace tandem::behaviors
