// Loads the demo scenario through the installed libraries and plans its first step.
#include <tandem/behaviors/task_config.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO\n");
    return 2;
  }
  const tandem::twin::Scenario scenario = tandem::twin::loadScenario(argv[1], tandem::twin::AssetResolver{});
  tandem::hw::TwinDriver driver(scenario.scene);
  tandem::twin::World belief(scenario.scene);
  belief.sync(driver.observe().observation);
  tandem::planner::Planner planner(scenario.scene);
  const auto result = planner.plan(tandem::behaviors::makeTaskRequest(scenario, 0), belief);
  std::printf("consumer: %s %s: %s\n", scenario.name.c_str(), scenario.sequence[0].object.c_str(),
              result.ok() ? "planned" : result.reason.c_str());
  return result.ok() ? 0 : 1;
}
