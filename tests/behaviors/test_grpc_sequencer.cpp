// The demo sequence run through the protocol ends in the same world as run
// against the in-process twin: the sequencer cannot tell the drivers apart.
#include <tandem_test/served_twin.hpp>

#include <tandem/behaviors/sequencer.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <gtest/gtest.h>

namespace tandem::hw {
namespace {

/// Runs make_accessible_three through `driver`; the observed object poses
/// after the run.
std::map<std::string, twin::Pose> runDemo(const twin::Scenario& scenario, Driver& driver) {
  behaviors::Sequencer sequencer(scenario, driver);
  const behaviors::RunReport report = sequencer.run();
  EXPECT_TRUE(report.success);
  const ObserveResult o = driver.observe();
  EXPECT_TRUE(o.status.ok()) << o.status.message;
  return o.observation.objects;
}

TEST(GrpcSequencerTest, MakeAccessibleThreeEndsInTheSameWorldThroughTheProtocol) {
  const twin::Scenario scenario = tandem_test::demoScenario();
  TwinDriver local(scenario.scene);
  TwinServerOptions so = tandem_test::servedTwinOptions();
  so.time_scale = 0.0;  // as fast as it simulates
  tandem_test::ServedTwin remote(scenario.scene, so);
  const auto expected = runDemo(scenario, local);
  const auto actual = runDemo(scenario, remote);
  ASSERT_EQ(actual.size(), expected.size());
  ASSERT_EQ(expected.size(), 3u);
  for (const auto& object : scenario.scene.objects) {  // every object was moved
    EXPECT_GT((expected.at(object.name).translation() - object.pose.translation()).norm(), 0.05) << object.name;
  }
  for (const auto& [name, X] : expected) {
    ASSERT_EQ(actual.count(name), 1u) << name;
    EXPECT_LT((actual.at(name).translation() - X.translation()).norm(), 0.001) << name;
    EXPECT_LT(Eigen::AngleAxisd(actual.at(name).linear().transpose() * X.linear()).angle(), 0.01) << name;
  }
}

}  // namespace
}  // namespace tandem::hw
