// tandem mightability SCENARIO --agent NAME [--json] [--png FILE]: the agent's
// Mightability maps (Pandey et al. 2012, §III-E): how many cells it sees and
// reaches at each effort level, and optionally a picture of them.
#include "arguments.hpp"
#include "cameras.hpp"
#include "commands.hpp"

#include <tandem/planner/human/mightability_map.hpp>
#include <tandem/planner/kinematics/kinematic_chain.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/renderer.hpp>
#include <tandem/twin/world.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <iostream>
#include <memory>

namespace tandem::cli {

namespace {

namespace tp = tandem::planner;

// Colours by effort level, least first: green, teal, yellow, orange, red.
const std::array<twin::Rgba, tp::kEffortLevelCount> kLevelColours{
    twin::Rgba{0.10f, 0.75f, 0.25f, 1.0f}, twin::Rgba{0.10f, 0.65f, 0.75f, 1.0f}, twin::Rgba{0.95f, 0.85f, 0.10f, 1.0f},
    twin::Rgba{0.95f, 0.50f, 0.10f, 1.0f}, twin::Rgba{0.85f, 0.15f, 0.15f, 1.0f}};

// One mesh per level: a small cube at every other cell along each axis (an
// eighth of the cells, so the scene stays visible through them).
twin::DrawList cellCubes(const tp::MightabilityMap& map, tp::Ability ability) {
  const tp::GridSpec& g = map.grid();
  const twin::TriangleMesh cube = twin::tessellate(twin::Shape::box(Eigen::Vector3d::Constant(0.4 * g.resolution)));
  std::array<twin::TriangleMesh, tp::kEffortLevelCount> meshes;
  const auto& cells = map.cells(ability);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cells[c] == tp::MightabilityMap::kNever) continue;
    const auto ijk = g.ijk(c);
    if (ijk[0] % 2 || ijk[1] % 2 || ijk[2] % 2) continue;
    twin::TriangleMesh& m = meshes[cells[c]];
    const auto base = static_cast<int>(m.vertices.size());
    for (const auto& v : cube.vertices) m.vertices.push_back(v + g.centre(c));
    for (const auto& t : cube.triangles) m.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
  twin::DrawList items;
  for (std::size_t L = 0; L < meshes.size(); ++L) {
    if (meshes[L].vertices.empty()) continue;
    twin::DrawItem item;
    item.mesh = std::make_shared<const twin::TriangleMesh>(std::move(meshes[L]));
    item.rgba = kLevelColours[L];
    item.id = 9000u + static_cast<std::uint32_t>(L);
    item.name = "mightability/" + std::string(tp::effortName(ability, static_cast<tp::EffortLevel>(L)));
    items.push_back(std::move(item));
  }
  return items;
}

// Colour swatches, least effort first, down the image's left edge.
void drawLegend(twin::ColorImage& image, tp::Ability ability) {
  const int size = std::max(8, image.height / 30);
  int row = 0;
  for (const tp::EffortLevel L : tp::levelsOf(ability)) {
    const twin::Rgba& c = kLevelColours[static_cast<std::size_t>(L)];
    for (int y = size * (2 * row + 1); y < size * (2 * row + 2) && y < image.height; ++y) {
      for (int x = size; x < 2 * size && x < image.width; ++x) {
        auto* px = &image.rgb[3 * (static_cast<std::size_t>(y) * image.width + x)];
        for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(255.0f * c[k]);
      }
    }
    ++row;
  }
}

nlohmann::json countsJson(const tp::MightabilityMap& map, tp::Ability ability) {
  nlohmann::json j = nlohmann::json::object();
  for (const tp::EffortLevel L : tp::levelsOf(ability)) {
    j[std::string(tp::effortName(ability, L))] = map.count(ability, L);
  }
  return j;
}

}  // namespace

int mightabilityCommand(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--agent", "--png", "--ability", "--asset-path"}, {"--json"}, {"--asset-path"});
  if (args.positional().size() != 1) throw UsageError{"expects exactly one SCENARIO file"};
  const auto agent = args.value("--agent");
  if (!agent) throw UsageError{"--agent NAME is required (a human of the scenario, or 'robot')"};
  const std::string ability_name = args.value("--ability").value_or("see");
  if (ability_name != "see" && ability_name != "reach") throw UsageError{"--ability expects 'see' or 'reach'"};
  const tp::Ability png_ability = ability_name == "see" ? tp::Ability::see : tp::Ability::reach;

  const twin::Scenario scenario =
      twin::loadScenario(args.positional()[0], twin::AssetResolver::fromEnvironment(args.values("--asset-path")));
  const twin::World world(scenario.scene);
  const twin::RobotSpec& robot = scenario.scene.robot;
  const bool is_robot = *agent == "robot" || (robot.description && *agent == robot.description->name);
  if (!is_robot && !scenario.scene.findHuman(*agent)) {
    std::string names = "'robot'";
    for (const auto& h : scenario.scene.humans) names += ", '" + h.name + "'";
    throw twin::InputError(scenario.source_path, 0, "--agent",
                           "no agent named '" + *agent + "'; expected one of: " + names);
  }

  std::unique_ptr<tp::KinematicChain> chain;
  std::unique_ptr<tp::RobotWorkspace> workspace;
  std::optional<tp::MightabilityMap> map;
  if (is_robot) {
    chain = std::make_unique<tp::KinematicChain>(*robot.description, robot.arm_base_link, robot.arm_tip_link,
                                                 robot.tool_offset);
    workspace = std::make_unique<tp::RobotWorkspace>(*chain);
    map.emplace(tp::MightabilityMap::forRobot(world, *workspace));
  } else {
    map.emplace(tp::MightabilityMap::forHuman(world, *agent));
  }
  const tp::GridSpec& g = map->grid();

  if (args.has("--json")) {
    nlohmann::json j;
    j["scenario"] = scenario.source_path;
    j["agent"] = *agent;
    j["cells"]["see"] = countsJson(*map, tp::Ability::see);
    j["cells"]["reach"] = countsJson(*map, tp::Ability::reach);
    j["see_available"] = map->hasSee();
    j["grid"] = {{"size", {g.size[0], g.size[1], g.size[2]}},
                 {"resolution_m", g.resolution},
                 {"origin", {g.origin.x(), g.origin.y(), g.origin.z()}}};
    j["ms"] = map->stats().ms;
    j["rays_cast"] = map->stats().rays_cast;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s, agent %s: %d x %d x %d cells of %.3f m (%zu), built in %.1f ms\n", scenario.source_path.c_str(),
                agent->c_str(), g.size[0], g.size[1], g.size[2], g.resolution, g.cellCount(), map->stats().ms);
    for (const tp::Ability a : {tp::Ability::see, tp::Ability::reach}) {
      std::printf("  %-5s (cells covered at this effort or less):", std::string(tp::abilityName(a)).c_str());
      if (a == tp::Ability::see && !map->hasSee()) {
        std::printf(" none (the robot has no camera frame)\n");
        continue;
      }
      for (const tp::EffortLevel L : tp::levelsOf(a)) {
        std::printf(" %s %zu", std::string(tp::effortName(a, L)).c_str(), map->count(a, L));
      }
      std::printf("\n");
    }
  }

  if (const auto png = args.value("--png")) {
    twin::DrawList items = world.drawList();
    for (auto& item : cellCubes(*map, png_ability)) items.push_back(std::move(item));
    const twin::Camera camera = overviewCamera(world, 960, 720);
    twin::Renderer renderer;
    twin::ColorImage image = renderer.renderColor(items, camera);
    drawLegend(image, png_ability);
    twin::writePng(*png, image);
    std::fprintf(stderr, "tandem: wrote %s (%s map, legend top-left: least effort first;", png->c_str(),
                 ability_name.c_str());
    for (const tp::EffortLevel L : tp::levelsOf(png_ability)) {
      std::fprintf(stderr, " %s", std::string(tp::effortName(png_ability, L)).c_str());
    }
    std::fprintf(stderr, ")\n");
  }
  return 0;
}

}  // namespace tandem::cli
