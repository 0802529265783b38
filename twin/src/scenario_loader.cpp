// loadScenario: the scenario YAML (scenarios/README.md) into plain structs.
//
// Everything is read and checked into a local Scenario that is returned only
// when the whole file is valid; the first mistake throws one InputError with
// the file, the line and the key path. The scene, the sequence and the
// expectations are read by the parts in scenario_loader_parts.hpp.
#include <filesystem>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>

#include "scenario_loader_parts.hpp"
#include "yaml_reader.hpp"

namespace tandem::twin {

Scenario loadScenario(const std::string& path, const AssetResolver& resolver) {
  const yaml::Value root = yaml::loadFile(path);
  if (root.isNull()) throw InputError(path, 0, "", "the scenario file is empty");
  const yaml::MapReader top(root,
                            {"name", "seed", "robot", "humans", "supports", "objects", "sequence", "expectations"});
  Scenario s;
  s.source_path = path;
  s.name = top.required("name").asName();
  if (auto v = top.optional("seed")) s.seed = v->asUnsigned();
  scenario_loader::SceneReader scene(std::filesystem::path(path).parent_path().string(), resolver);
  s.scene.robot = scene.robot(top.required("robot"));
  if (auto v = top.optional("humans")) {
    for (const auto& h : v->asSequence(true)) s.scene.humans.push_back(scene.human(h));
  }
  if (auto v = top.optional("supports")) {
    for (const auto& sp : v->asSequence(true)) s.scene.supports.push_back(scene.support(sp));
  }
  if (auto v = top.optional("objects")) {
    for (const auto& o : v->asSequence(true)) s.scene.objects.push_back(scene.object(o));
  }
  const yaml::Value seq = top.required("sequence");
  for (const auto& st : seq.asSequence()) s.sequence.push_back(scenario_loader::step(st, s.scene));
  if (s.sequence.empty()) seq.fail("expected at least one step");
  if (auto v = top.optional("expectations")) s.expectations = scenario_loader::expectations(*v, s.scene);
  return s;
}

}  // namespace tandem::twin
