#pragma once
// What the renderer draws: triangle meshes with poses, colours and ids.
#include <tandem/twin/mesh.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tandem::twin {

struct DrawItem {
  MeshPtr mesh;  ///< in the item's frame, scale already applied
  Pose X_W_item{Pose::Identity()};
  Rgba rgba{0.7f, 0.7f, 0.7f, 1.0f};
  std::uint32_t id{0};  ///< written to the id buffer; 0 is the background
  std::string name;     ///< "robot/<link>", "object/<name>", ...
};

using DrawList = std::vector<DrawItem>;

}  // namespace tandem::twin
