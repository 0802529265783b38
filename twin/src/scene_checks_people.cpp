// The support-against-person part of checkScene's penetration check.
//
// A seated person's thighs and shins go under a table, which the twin models
// as a solid block (no legs, no knee space), and their chair may stand under
// it too: that overlap is the model's, not a mistake in the scene. So a
// seated person's body is checked against the supports without the parts
// that end within 0.1 × stature above the seat (the chair's seat, the shins,
// and the thighs, 0.07 × stature thick: human_body.cpp), i.e. with the torso,
// neck, head, arms and backrest; a standing person's whole body is. The parts
// are placed, as supports, in a scratch World of the supports alone (World
// bodies are whole people, so a part cannot be queried in the real one).
#include "scene_checks_parts.hpp"

#include <tandem/twin/human_body.hpp>

#include <algorithm>
#include <limits>

namespace tandem::twin::scene_checks {

namespace {

/// m, in the person's frame: the highest point of a body part.
double highestZ(const Geometry& part) {
  double z = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : tessellate(part.shape, 8).vertices) z = std::max(z, (part.origin * v).z());
  return z;
}

}  // namespace

std::vector<SupportPersonOverlap> supportPersonOverlaps(const World& world) {
  const Scene& scene = world.scene();
  if (scene.supports.empty() || scene.humans.empty()) return {};
  constexpr double kLap = 0.1;  // × stature: the parts ending this close above the seat are the lap
  Scene scratch;
  scratch.robot = scene.robot;
  scratch.supports = scene.supports;
  struct Part {
    std::string body;   ///< in the scratch world
    std::string human;  ///< the person's name
  };
  std::vector<Part> parts;
  for (const HumanSpec& h : scene.humans) {
    const double lap_top = h.posture == Posture::sitting ? humanFrames(h).seat_height + kLap * h.stature
                                                         : -std::numeric_limits<double>::infinity();
    const std::vector<Geometry> body = humanBodyGeometry(h);
    for (std::size_t k = 0; k < body.size(); ++k) {
      if (highestZ(body[k]) <= lap_top) continue;
      SupportSpec s;
      s.name = "person " + h.name + " part " + std::to_string(k);
      s.geometry = body[k];
      s.pose = world.humanPose(h.name);
      scratch.supports.push_back(s);
      parts.push_back({supportBody(s.name), h.name});
    }
  }
  const World checker(scratch);
  std::vector<SupportPersonOverlap> out;
  for (const SupportSpec& s : scene.supports) {
    for (const HumanSpec& h : scene.humans) {
      double deepest = 0.0;
      for (const Part& p : parts) {
        if (p.human == h.name) deepest = std::min(deepest, checker.distance(supportBody(s.name), p.body, kQueryReach));
      }
      if (deepest < 0.0) out.push_back({supportBody(s.name), humanBody(h.name), deepest});
    }
  }
  return out;
}

}  // namespace tandem::twin::scene_checks
