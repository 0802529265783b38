// tandem visibility SCENARIO --agent NAME --object OBJ [--json] [--png FILE]:
// how well a person sees an object at its pose in the scenario (Pandey et al.
// 2012, §III-F and §III-I): the visibility score, the visible fraction and
// the front and top alignment angles, from the person's eye.
#include "arguments.hpp"
#include "commands.hpp"

#include <tandem/planner/human/alignment.hpp>
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/renderer.hpp>
#include <tandem/twin/world.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <stdexcept>

namespace tandem::cli {

namespace {

constexpr int kPngWidth = 640;                         // px of --png (same field of view as the scored image)
constexpr int kPngHeight = 480;                        // px
const twin::Rgba kHighlight{1.0f, 0.85f, 0.0f, 1.0f};  // the scored object in --png

std::string names(const std::vector<std::string>& list) {
  std::string out;
  for (const auto& n : list) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? std::string("(none)") : out;
}

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

double millisecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int visibilityCommand(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--agent", "--object", "--png", "--asset-path"}, {"--json"}, {"--asset-path"});
  if (args.positional().size() != 1) throw UsageError{"expects exactly one SCENARIO file"};
  const auto agent = args.value("--agent");
  const auto object = args.value("--object");
  if (!agent) throw UsageError{"--agent HUMAN is required"};
  if (!object) throw UsageError{"--object OBJECT is required"};

  const twin::Scenario scenario =
      twin::loadScenario(args.positional()[0], twin::AssetResolver::fromEnvironment(args.values("--asset-path")));
  const twin::Scene& scene = scenario.scene;
  const twin::HumanSpec* human = scene.findHuman(*agent);
  if (!human) {
    std::vector<std::string> humans;
    for (const auto& h : scene.humans) humans.push_back(h.name);
    throw twin::InputError(
        scenario.source_path, 0, "--agent",
        "no human named '" + *agent + "' (only a human has an eye); expected one of: " + names(humans));
  }
  const twin::ObjectSpec* spec = scene.findObject(*object);
  if (!spec) {
    std::vector<std::string> objects;
    for (const auto& o : scene.objects) objects.push_back(o.name);
    throw twin::InputError(scenario.source_path, 0, "--object",
                           "no object named '" + *object + "'; expected one of: " + names(objects));
  }

  const twin::World world(scene);
  twin::HumanSpec now = *human;
  now.pose = world.humanPose(*agent);
  const planner::VisibilityParams params;
  const twin::Camera eye = planner::eyeCamera(now, params);
  const twin::Pose X_W_object = world.objectPose(*object);
  const planner::VisibilityTarget target = planner::visibilityTarget(scene, *object);

  // setup_ms: the EGL context and the first scoring (mesh uploads); ms: one
  // scoring of the object's pose after that, as a planner pays per call.
  const auto t_setup = std::chrono::steady_clock::now();
  planner::VisibilityScorer scorer(world.drawList());
  (void)scorer.score(target, X_W_object, eye);
  const double setup_ms = millisecondsSince(t_setup);
  const auto t_score = std::chrono::steady_clock::now();
  const planner::VisibilityScore vs = scorer.score(target, X_W_object, eye);
  const double ms = millisecondsSince(t_score);
  const planner::AlignmentAngles angles = planner::objectAlignment(*spec, X_W_object, eye.X_W_camera);

  if (const auto png = args.value("--png")) {
    twin::DrawList items = world.drawList();
    for (auto& item : items) {
      if (item.id == target.draw_id) item.rgba = kHighlight;
    }
    twin::Camera picture = eye;
    picture.width = kPngWidth;
    picture.height = kPngHeight;
    twin::Renderer renderer;
    const twin::ColorImage image = renderer.renderColor(items, picture);
    try {
      twin::writePng(*png, image);
    } catch (const std::runtime_error& e) { throw twin::InputError(*png, 0, "--png", e.what()); }
  }

  if (args.has("--json")) {
    nlohmann::json j;
    j["score"] = vs.score;
    j["visible_fraction"] = vs.visible_fraction;
    j["front_angle_deg"] = degrees(angles.front_angle);
    j["top_angle_deg"] = degrees(angles.top_angle);
    j["ms"] = ms;
    j["setup_ms"] = setup_ms;
    j["object_pixels"] = vs.object_pixels;
    j["alone_pixels"] = vs.alone_pixels;
    j["fov_pixels"] = vs.fov_pixels;
    j["image"] = {{"width", eye.width}, {"height", eye.height}, {"vertical_fov_deg", degrees(eye.vertical_fov)}};
    j["agent"] = *agent;
    j["object"] = *object;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s seen by %s (%dx%d px, %.0f° vertical field of view)\n", object->c_str(), agent->c_str(), eye.width,
                eye.height, degrees(eye.vertical_fov));
    std::printf("score %.6f (%lld of %lld px)\n", vs.score, static_cast<long long>(vs.object_pixels),
                static_cast<long long>(vs.fov_pixels));
    std::printf("visible_fraction %.4f (%lld of %lld px unoccluded)\n", vs.visible_fraction,
                static_cast<long long>(vs.object_pixels), static_cast<long long>(vs.alone_pixels));
    std::printf("front_angle_deg %.2f\ntop_angle_deg %.2f\n", degrees(angles.front_angle), degrees(angles.top_angle));
    std::printf("ms %.3f (setup %.1f ms)\n", ms, setup_ms);
  }
  return 0;
}

}  // namespace tandem::cli
