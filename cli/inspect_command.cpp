// tandem inspect MESH: the object knowledge of one mesh (Pandey et al. 2012,
// §III-A): its stable placements and grasps, as text, JSON or a picture
// sheet like the paper's Fig. 3.
#include "arguments.hpp"
#include "commands.hpp"

#include <tandem/planner/object/gripper_grasps.hpp>
#include <tandem/planner/object/human_hand_grasps.hpp>
#include <tandem/planner/object/object_knowledge.hpp>
#include <tandem/planner/object/stable_placements.hpp>
#include <tandem/twin/convex_hull.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/renderer.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace tandem::cli {

namespace {

// Picture sheet layout (px) and how much of it shows grasps.
constexpr int kTileWidth = 320;
constexpr int kTileHeight = 240;
constexpr int kSheetColumns = 4;
constexpr int kGraspTiles = 2;        // tiles of sample grasps after the placements
constexpr int kGraspsPerTile = 4;     // gripper models drawn in each
constexpr double kLineWidth = 0.002;  // m, the COM line's and facet outline's thickness

double parseNumber(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) { used = 0; }
  if (used == 0 || used != text.size() || !std::isfinite(v)) {
    throw UsageError{flag + " expects a number, got '" + text + "'"};
  }
  return v;
}

Eigen::Vector3d parseCom(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ',');) parts.push_back(p);
  if (parts.size() != 3 || text.back() == ',') {
    throw UsageError{"--com expects X,Y,Z in metres (object frame), got '" + text + "'"};
  }
  return {parseNumber("--com", parts[0]), parseNumber("--com", parts[1]), parseNumber("--com", parts[2])};
}

/// The volume centroid of the convex hull (object frame, m), for an open mesh
/// whose own volume is meaningless; the vertex mean for a flat one.
Eigen::Vector3d hullCentroid(const twin::TriangleMesh& mesh) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) mean += v;
  mean /= static_cast<double>(std::max<std::size_t>(1, mesh.vertices.size()));
  const twin::ConvexHull hull = twin::computeConvexHull(mesh.vertices);
  if (!(hull.volume > 0.0)) return mean;
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& f : hull.faces) {
    const auto poly = hull.facePolygon(f);
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      // Tetrahedron (mean, poly[0], poly[i], poly[i+1]); positive for an
      // outward, counter-clockwise face.
      const double v = (poly[0] - mean).dot((poly[i] - mean).cross(poly[i + 1] - mean)) / 6.0;
      volume += v;
      moment += v * (mean + poly[0] + poly[i] + poly[i + 1]) / 4.0;
    }
  }
  return volume > 0.0 ? Eigen::Vector3d(moment / volume) : mean;
}

twin::MeshPtr boxMesh(const Eigen::Vector3d& size) {
  return std::make_shared<const twin::TriangleMesh>(twin::tessellate(twin::Shape::box(size)));
}

/// A thin box from a to b (m), for lines.
twin::DrawItem segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const twin::Rgba& rgba) {
  const Eigen::Vector3d d = b - a;
  twin::DrawItem item;
  item.mesh = boxMesh({kLineWidth, kLineWidth, d.norm()});
  item.X_W_item.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  item.X_W_item.translation() = (a + b) / 2.0;
  item.rgba = rgba;
  return item;
}

struct Sheet {
  twin::MeshPtr object;
  double radius{0.1};  // m, of the object's bounding sphere, frames the camera
};

twin::Camera tileCamera(const Eigen::Vector3d& target, double radius) {
  // From the front-right and above, far enough for the bounding sphere to fit
  // the 60° vertical field of view with a margin.
  const double distance = std::max(0.05, 2.6 * radius);
  const Eigen::Vector3d dir = Eigen::Vector3d(1.0, -0.8, 0.7).normalized();
  return twin::lookAt(target + distance * dir, target, kTileWidth, kTileHeight);
}

twin::DrawItem groundPlane(double radius) {
  twin::DrawItem plane;
  plane.mesh = boxMesh({3.0 * radius, 3.0 * radius, 0.002});
  plane.X_W_item.translation() = Eigen::Vector3d(0.0, 0.0, -0.001);
  plane.rgba = {0.6f, 0.6f, 0.6f, 1.0f};
  return plane;
}

/// The object resting on its contact facet (plane frame = world), translucent
/// so that the facet (blue) and the vertical line through the COM (magenta)
/// show through it.
twin::ColorImage placementTile(twin::Renderer& renderer, const Sheet& sheet, const planner::StablePlacement& p) {
  twin::DrawList items{groundPlane(sheet.radius)};
  twin::DrawItem object;
  object.mesh = sheet.object;
  object.X_W_item = p.X_plane_object;
  object.rgba = {0.8f, 0.45f, 0.2f, 0.55f};
  items.push_back(object);
  if (p.footprint.size() >= 3) {
    auto facet = std::make_shared<twin::TriangleMesh>();
    for (const auto& q : p.footprint) facet->vertices.emplace_back(q.x(), q.y(), 0.0005);
    for (int i = 1; i + 1 < static_cast<int>(p.footprint.size()); ++i) facet->triangles.emplace_back(0, i, i + 1);
    twin::DrawItem f;
    f.mesh = facet;
    f.rgba = {0.15f, 0.3f, 0.95f, 1.0f};
    items.push_back(f);
  }
  const double top = std::max(2.0 * p.com_height, p.com_height + 0.5 * sheet.radius);
  items.push_back(segment({0.0, 0.0, 0.0}, {0.0, 0.0, top}, {0.9f, 0.1f, 0.9f, 1.0f}));
  return renderer.renderColor(items, tileCamera({0.0, 0.0, p.com_height}, sheet.radius));
}

/// The object in its own frame with a few grasps' palm and fingers around it.
twin::ColorImage graspTile(twin::Renderer& renderer, const Sheet& sheet, const planner::GripperGeometry& gripper,
                           const std::vector<planner::GripperGrasp>& grasps, const Eigen::Vector3d& com) {
  twin::DrawList items;
  twin::DrawItem object;
  object.mesh = sheet.object;
  object.rgba = {0.8f, 0.45f, 0.2f, 1.0f};
  items.push_back(object);
  const twin::Rgba colours[] = {
      {0.2f, 0.7f, 0.3f, 1.0f}, {0.2f, 0.4f, 0.9f, 1.0f}, {0.9f, 0.8f, 0.2f, 1.0f}, {0.6f, 0.3f, 0.8f, 1.0f}};
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const auto& g = grasps[i];
    const double opening = std::min(gripper.max_opening, g.width + 0.005);
    for (const auto& box : planner::gripperBoxes(gripper, g.X_object_tool, opening)) {
      twin::DrawItem b;
      b.mesh = boxMesh(2.0 * box.half_size);
      b.X_W_item = box.X_object_box;
      b.rgba = colours[i % std::size(colours)];
      items.push_back(b);
    }
  }
  return renderer.renderColor(items, tileCamera(com, 1.3 * sheet.radius));
}

/// The best simultaneous pair: the gripper (green) and the human hand (skin)
/// on the object at once, as in the paper's Fig. 3(c).
twin::ColorImage pairTile(twin::Renderer& renderer, const Sheet& sheet, const planner::KnowledgeParams& params,
                          const planner::ObjectKnowledge& k, const Eigen::Vector3d& com) {
  twin::DrawList items;
  twin::DrawItem object;
  object.mesh = sheet.object;
  object.rgba = {0.8f, 0.45f, 0.2f, 1.0f};
  items.push_back(object);
  const auto& pair = k.simultaneous.front();
  const auto& g = k.grasps[pair.gripper];
  const double opening = std::min(params.gripper.max_opening, g.width + params.simultaneous.gripper_clearance);
  const auto add = [&](const std::vector<planner::OrientedBox>& boxes, const twin::Rgba& rgba) {
    for (const auto& box : boxes) {
      twin::DrawItem b;
      b.mesh = boxMesh(2.0 * box.half_size);
      b.X_W_item = box.X_object_box;
      b.rgba = rgba;
      items.push_back(b);
    }
  };
  add(planner::gripperBoxes(params.gripper, g.X_object_tool, opening), {0.2f, 0.7f, 0.3f, 1.0f});
  add(planner::handBoxes(params.hand, k.hand_grasps[pair.hand], params.simultaneous.hand_clearance),
      {0.95f, 0.75f, 0.6f, 1.0f});
  return renderer.renderColor(items, tileCamera(com, 1.5 * sheet.radius));
}

void writeSheet(const std::string& path, const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                const planner::KnowledgeParams& params, const planner::ObjectKnowledge& k) {
  const planner::GripperGeometry& gripper = params.gripper;
  Sheet sheet;
  sheet.object = std::make_shared<const twin::TriangleMesh>(mesh);
  const Eigen::AlignedBox3d bounds = mesh.bounds();
  sheet.radius = std::max(0.01, 0.5 * bounds.diagonal().norm());

  twin::Renderer renderer;
  std::vector<twin::ColorImage> tiles;
  for (const auto& p : k.placements) tiles.push_back(placementTile(renderer, sheet, p));
  for (int t = 0; t < kGraspTiles; ++t) {
    // Spread the samples over the ranking: tile t shows grasps t, t + T, ...
    std::vector<planner::GripperGrasp> sample;
    for (std::size_t i = static_cast<std::size_t>(t);
         i < k.grasps.size() && sample.size() < static_cast<std::size_t>(kGraspsPerTile); i += kGraspTiles * 7) {
      sample.push_back(k.grasps[i]);
    }
    tiles.push_back(graspTile(renderer, sheet, gripper, sample, com));
  }
  if (!k.simultaneous.empty()) tiles.push_back(pairTile(renderer, sheet, params, k, com));
  const int columns = std::min<int>(kSheetColumns, static_cast<int>(tiles.size()));
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  twin::ColorImage out;
  out.width = columns * kTileWidth;
  out.height = rows * kTileHeight;
  out.rgb.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3, 255);
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    const int x0 = static_cast<int>(t) % columns * kTileWidth;
    const int y0 = static_cast<int>(t) / columns * kTileHeight;
    const auto& tile = tiles[t];
    for (int y = 0; y < tile.height; ++y) {
      std::copy_n(tile.rgb.begin() + static_cast<std::ptrdiff_t>(y) * tile.width * 3, tile.width * 3,
                  out.rgb.begin() + (static_cast<std::ptrdiff_t>(y0 + y) * out.width + x0) * 3);
    }
  }
  twin::writePng(path, out);
}

}  // namespace

int inspectCommand(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--mass", "--com", "--png", "--asset-path"}, {"--json"}, {"--asset-path"});
  if (args.positional().size() != 1) throw UsageError{"expects exactly one MESH file"};
  double mass = 0.2;  // kg, the scene's default object mass
  if (auto m = args.value("--mass")) {
    mass = parseNumber("--mass", *m);
    if (!(mass > 0.0)) throw UsageError{"--mass expects a positive number of kg, got '" + *m + "'"};
  }
  std::optional<Eigen::Vector3d> com_arg;
  if (auto c = args.value("--com")) com_arg = parseCom(*c);

  const std::string& given = args.positional()[0];
  const std::string path =
      twin::AssetResolver::fromEnvironment(args.values("--asset-path")).resolve(given, "").value_or(given);
  const twin::TriangleMesh mesh = twin::loadMesh(path);  // InputError naming the file

  const twin::VolumeProperties volume = twin::volumeProperties(mesh);
  const bool closed = volume.volume > 0.0;
  const Eigen::Vector3d com = com_arg ? *com_arg : closed ? volume.centroid : hullCentroid(mesh);
  const std::string com_source = com_arg ? "--com" : closed ? "volume centroid" : "convex hull centroid (open mesh)";

  const planner::KnowledgeParams params;
  twin::ObjectSpec object;
  object.name = given;
  object.mesh = std::make_shared<const twin::TriangleMesh>(mesh);
  object.mass = mass;
  object.com = com;
  planner::KnowledgeTimings ms;
  const planner::ObjectKnowledge k = planner::computeObjectKnowledge(object, params, &ms);

  if (args.has("--json")) {
    nlohmann::json j;
    j["mesh"] = path;
    j["vertices"] = mesh.vertices.size();
    j["triangles"] = mesh.triangles.size();
    j["mass"] = mass;
    j["com"] = {com.x(), com.y(), com.z()};
    j["com_source"] = com_source;
    j["placements"] = nlohmann::json::array();
    for (const auto& p : k.placements) {
      const auto& n = p.contact_normal;
      j["placements"].push_back({{"normal", {n.x(), n.y(), n.z()}},
                                 {"stability", p.stability},
                                 {"facet", p.facet},
                                 {"com_height", p.com_height}});
    }
    j["grasps"] = {{"gripper", k.grasps.size()}, {"human_hand", k.hand_grasps.size()}};
    j["simultaneous_pairs"] = k.simultaneous.size();
    j["space_orientations"] = k.space_orientations.size();
    j["ms"] = {{"placements", ms.placements_ms},
               {"gripper_grasps", ms.gripper_grasps_ms},
               {"human_hand_grasps", ms.hand_grasps_ms},
               {"simultaneous_pairs", ms.simultaneous_ms},
               {"space_orientations", ms.space_orientations_ms}};
    std::cout << j.dump(2) << "\n";
  } else {
    const Eigen::AlignedBox3d bounds = mesh.bounds();
    const Eigen::Vector3d size = bounds.sizes();
    std::printf("%s: %zu vertices, %zu triangles, %.3f x %.3f x %.3f m%s\n", path.c_str(), mesh.vertices.size(),
                mesh.triangles.size(), size.x(), size.y(), size.z(), closed ? "" : " (open mesh)");
    std::printf("mass %.3f kg, centre of mass (%.4f, %.4f, %.4f) m from the %s\n", mass, com.x(), com.y(), com.z(),
                com_source.c_str());
    std::printf("stable placements: %zu (%.1f ms), most stable first\n", k.placements.size(), ms.placements_ms);
    for (std::size_t i = 0; i < k.placements.size(); ++i) {
      const auto& p = k.placements[i];
      std::printf("  %2zu. facet %d, normal (%+.3f, %+.3f, %+.3f), tipping angle %.1f deg, COM %.3f m up\n", i + 1,
                  p.facet, p.contact_normal.x(), p.contact_normal.y(), p.contact_normal.z(), p.stability * 180.0 / M_PI,
                  p.com_height);
    }
    std::printf("grasps: gripper %zu (%.1f ms), human hand %zu (%.1f ms)\n", k.grasps.size(), ms.gripper_grasps_ms,
                k.hand_grasps.size(), ms.hand_grasps_ms);
    if (!k.grasps.empty()) {
      std::printf("  best: width %.3f m, score %.3f, %.3f m from the COM\n", k.grasps.front().width,
                  k.grasps.front().score, k.grasps.front().com_distance);
    }
    std::printf("simultaneous grasp pairs: %zu (%.1f ms)\n", k.simultaneous.size(), ms.simultaneous_ms);
    std::printf("orientations in space: %zu (%.1f ms)\n", k.space_orientations.size(), ms.space_orientations_ms);
  }
  if (auto png = args.value("--png")) {
    writeSheet(*png, mesh, com, params, k);
    if (!args.has("--json")) std::printf("wrote %s\n", png->c_str());
  }
  return 0;
}

}  // namespace tandem::cli
