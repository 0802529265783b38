#include "eye_expectations.hpp"

#include <tandem/planner/human/alignment.hpp>
#include <tandem/planner/human/effort_level.hpp>
#include <tandem/planner/human/mightability_map.hpp>

#include <cstdio>
#include <exception>
#include <optional>

namespace tandem::behaviors::detail {

namespace {

double degrees(double rad) { return rad * 180.0 / M_PI; }

/// The scene's human at its pose in the world now (it may have moved).
twin::HumanSpec humanNow(const twin::World& world, const twin::HumanSpec& human) {
  twin::HumanSpec now = human;
  now.pose = world.humanPose(human.name);
  return now;
}

planner::EffortLevel levelOf(twin::SeeEffort effort) {
  switch (effort) {
    case twin::SeeEffort::none: return planner::EffortLevel::none;
    case twin::SeeEffort::head: return planner::EffortLevel::arm_or_head;
    case twin::SeeEffort::torso: return planner::EffortLevel::torso;
    case twin::SeeEffort::whole_body: return planner::EffortLevel::whole_body;
    case twin::SeeEffort::displacement: return planner::EffortLevel::displacement;
  }
  return planner::EffortLevel::none;
}

/// "visible 0.97" or, when the object is outside the eye's field of view,
/// "visible 0 (outside the field of view)".
std::string visibleText(const planner::VisibilityScore& vs) {
  char text[96];
  std::snprintf(text, sizeof text, "visible %.3f%s", vs.visible_fraction,
                vs.alone_pixels == 0 ? " (outside the field of view)" : "");
  return text;
}

/// The human named by an expectation, or a failed result.
const twin::HumanSpec* humanOf(const std::string& name, const twin::ObjectExpectation& e, const char* check,
                               const twin::World& world, std::vector<ExpectationResult>& results) {
  const twin::HumanSpec* h = world.scene().findHuman(name);
  if (!h) results.push_back({e.object, check, false, "no human '" + name + "'"});
  return h;
}

}  // namespace

EyeViews::EyeViews(const twin::World& world) : world_(world) {}
EyeViews::~EyeViews() = default;

planner::VisibilityScore EyeViews::visibility(const twin::ObjectSpec& object, const twin::HumanSpec& human) {
  if (!scorer_) scorer_ = std::make_unique<planner::VisibilityScorer>(world_.drawList());
  const twin::Camera eye = planner::eyeCamera(humanNow(world_, human));
  return scorer_->score(planner::visibilityTarget(world_.scene(), object.name), world_.objectPose(object.name), eye);
}

void checkFacesEye(const twin::ObjectExpectation& e, const twin::World& world, EyeViews& views,
                   std::vector<ExpectationResult>& results) {
  const twin::HumanSpec* h = humanOf(e.faces_eye, e, "faces_eye", world, results);
  if (!h) return;
  const twin::ObjectSpec& object = *world.scene().findObject(e.object);
  const twin::Pose X_W_eye = planner::eyeCamera(humanNow(world, *h)).X_W_camera;
  const twin::Pose X_W_object = world.objectPose(e.object);
  if ((X_W_object.translation() - X_W_eye.translation()).norm() <= 0.0) {
    results.push_back({e.object, "faces_eye", false, "the object is at " + h->name + "'s eye"});
    return;
  }
  const planner::AlignmentAngles a = planner::objectAlignment(object, X_W_object, X_W_eye);
  char text[192];
  std::snprintf(text, sizeof text, "front %.1f deg, top %.1f deg from %s's eye, limits %.0f/%.0f",
                degrees(a.front_angle), degrees(a.top_angle), h->name.c_str(), degrees(e.max_front_angle),
                degrees(e.max_top_angle));
  std::string detail = text;
  bool passed = a.front_angle <= e.max_front_angle && a.top_angle <= e.max_top_angle;
  try {
    const planner::VisibilityScore vs = views.visibility(object, *h);
    std::snprintf(text, sizeof text, ", min %.2f", e.min_visible_fraction);
    detail += "; " + visibleText(vs) + text;
    passed = passed && vs.visible_fraction >= e.min_visible_fraction;
  } catch (const std::exception& ex) {
    detail += std::string("; cannot render the eye view: ") + ex.what();
    passed = false;
  }
  results.push_back({e.object, "faces_eye", passed, detail});
}

void checkHiddenFrom(const twin::ObjectExpectation& e, const twin::World& world, EyeViews& views,
                     std::vector<ExpectationResult>& results) {
  const twin::HumanSpec* h = humanOf(e.hidden_from, e, "hidden_from", world, results);
  if (!h) return;
  const twin::ObjectSpec& object = *world.scene().findObject(e.object);
  std::string detail;
  bool passed = true;
  char text[192];
  try {
    const planner::VisibilityScore vs = views.visibility(object, *h);
    std::snprintf(text, sizeof text, " from %s's eye, max %.2f", h->name.c_str(), e.max_visible_fraction);
    detail = visibleText(vs) + text;
    passed = vs.visible_fraction <= e.max_visible_fraction;
  } catch (const std::exception& ex) {
    detail = std::string("cannot render the eye view: ") + ex.what();
    passed = false;
  }
  if (e.hidden_effort) {
    // As the planner's maps: the object does not hide its own cell, and the
    // robot's arm is taken to move out of the way.
    planner::MightabilityOptions options;
    options.ignore = {twin::objectBody(e.object)};
    const planner::MightabilityMap map = planner::MightabilityMap::forHuman(world, h->name, {}, options);
    const Eigen::Vector3d com = world.objectPose(e.object) * object.com;
    const std::optional<planner::EffortLevel> least = map.leastAt(planner::Ability::see, com);
    const planner::EffortLevel limit = levelOf(*e.hidden_effort);
    const bool unseen = !least || *least > limit;
    const std::string limit_name(planner::effortName(planner::Ability::see, limit));
    detail += "; centre-of-mass cell " +
              (least ? "first seen at " + std::string(planner::effortName(planner::Ability::see, *least)) + " effort"
                     : std::string("never seen")) +
              ", must stay unseen up to " + limit_name;
    passed = passed && unseen;
  }
  results.push_back({e.object, "hidden_from", passed, detail});
}

}  // namespace tandem::behaviors::detail
