// The human's Mightability maps kept between plans (tasks.hpp KeptMaps).
#include "human_maps.hpp"

#include <sstream>

namespace tandem::planner::detail {

namespace {

// What a kept map takes as fixed: the scene's supports, its humans' specs
// and its objects' shapes (hexadecimal floats, so equal means bit-equal).
std::string staticsSignature(const twin::Scene& scene) {
  std::ostringstream out;
  out << std::hexfloat;
  auto pose = [&](const twin::Pose& X) {
    for (int k = 0; k < 16; ++k) out << X.matrix()(k) << ' ';
  };
  for (const twin::SupportSpec& s : scene.supports) {
    const twin::Shape& sh = s.geometry.shape;
    out << "S " << s.name << ' ' << static_cast<int>(sh.kind) << ' ' << sh.box_size.transpose() << ' ' << sh.radius
        << ' ' << sh.length << ' ' << sh.mesh.get() << ' ' << sh.mesh_scale.transpose() << ' ';
    pose(s.pose);
    pose(s.geometry.origin);
  }
  for (const twin::HumanSpec& h : scene.humans) {
    out << "H " << h.name << ' ' << static_cast<int>(h.posture) << ' ' << h.stature << ' ' << h.eye_pitch << ' ';
  }
  for (const twin::ObjectSpec& o : scene.objects) out << "O " << o.name << ' ' << o.mesh.get() << ' ';
  return out.str();
}

bool sameGrid(const GridSpec& a, const GridSpec& b) {
  return a.origin == b.origin && a.resolution == b.resolution && a.size == b.size;
}

}  // namespace

const MightabilityMap& humanMap(KeptMaps* kept_maps, const std::string& human, const std::string& object,
                                const twin::World& world, const MightabilityOptions& options,
                                std::optional<MightabilityMap>& fresh) {
  if (!kept_maps) {
    fresh.emplace(MightabilityMap::forHuman(world, human, {}, options));
    return *fresh;
  }
  const std::pair<std::string, std::string> key{human, object};
  const GridSpec grid = gridOver(sceneBounds(world, options.bounds_margin), options.resolution);
  std::string statics = staticsSignature(world.scene());
  auto& entries = kept_maps->entries;
  auto it = entries.find(key);
  if (it != entries.end() && it->second.statics == statics && sameGrid(it->second.map.grid(), grid)) {
    it->second.map.update(world);
    return it->second.map;
  }
  if (it != entries.end()) entries.erase(it);
  MightabilityMap map = MightabilityMap::forHuman(world, human, {}, options);
  return entries.emplace(key, KeptMaps::Entry{std::move(map), std::move(statics)}).first->second.map;
}

}  // namespace tandem::planner::detail
