// Twin-first dry runs, postconditions after real execution, and divergence
// warnings from execution feedback.
#include "driver_doubles.hpp"

#include <tandem/behaviors/divergence.hpp>
#include <tandem/behaviors/dry_run.hpp>
#include <tandem/behaviors/report.hpp>
#include <tandem/behaviors/sequencer.hpp>
#include <tandem/twin/loaders.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace tb = tandem::behaviors;
namespace tt = tandem::twin;

namespace {

using tandem_test::demoFirstStep;

tb::SequencerOptions twinFirst() {
  tb::SequencerOptions o;
  o.twin_first = true;
  return o;
}

/// The first step's plan, made on a belief synced from a fresh twin.
struct PlannedStep {
  tt::Scenario scenario = demoFirstStep();
  tandem::hw::TwinDriver driver{scenario.scene};
  tt::World belief{scenario.scene};
  tandem::planner::Plan plan;
  PlannedStep() {
    belief.sync(driver.observe().observation);
    tandem::planner::Planner planner(scenario.scene);
    tandem::planner::TaskRequest request;
    request.task = "make_accessible";
    request.object = "mug";
    request.human = "alice";
    request.seed = scenario.seed;
    auto result = planner.plan(request, belief);
    if (!result.ok()) throw std::runtime_error("no plan: " + result.reason);
    plan = *result.plan;
  }
};

}  // namespace

TEST(TwinFirst, DryRunPassesAndIsRecorded) {
  const tt::Scenario s = demoFirstStep();
  tandem_test::ForwardingDriver driver(s.scene);
  tb::Sequencer seq(s, driver, twinFirst());
  const tb::RunReport r = seq.run();
  const tb::StepReport& step = r.steps[0];
  EXPECT_EQ(step.status, tb::StepStatus::succeeded) << step.reason;
  ASSERT_TRUE(step.dry_run.has_value());
  EXPECT_TRUE(step.dry_run->passed) << step.dry_run->violation;
  EXPECT_GT(step.dry_run->ms, 0.0);
  ASSERT_TRUE(step.dry_run->settle_motion.has_value());
  EXPECT_LT(*step.dry_run->settle_motion, 0.01);
  EXPECT_LT(*step.dry_run->position_error, 0.01);
  EXPECT_EQ(step.dry_run->rested_on, step.plan->support);
  // The clone predicted the real outcome to within a millimetre.
  EXPECT_LT(
      std::abs(*step.dry_run->position_error -
               (driver.simulatedWorld().objectPose("mug").translation() - step.plan->X_W_place.translation()).norm()),
      1e-3);
  const auto j = nlohmann::json::parse(tb::reportJson(r));
  EXPECT_EQ(j["steps"][0]["dry_run"]["passed"], true);
  EXPECT_GT(j["steps"][0]["dry_run"]["ms"].get<double>(), 0.0);
}

TEST(TwinFirst, DryRunNamesTheViolatedPostcondition) {
  PlannedStep p;
  const tb::DryRunReport ok = tb::dryRun(p.belief, p.plan);
  EXPECT_TRUE(ok.passed) << ok.violation;

  tandem::planner::Plan elsewhere = p.plan;  // claims a pose 5 cm from where the actions put it
  elsewhere.X_W_place.translation().y() += 0.05;
  const tb::DryRunReport off = tb::dryRun(p.belief, elsewhere);
  EXPECT_FALSE(off.passed);
  EXPECT_EQ(off.violation.rfind("position: 'mug' rests ", 0), 0u) << off.violation;
  EXPECT_NEAR(*off.position_error, 0.05, 0.005);

  tandem::planner::Plan wrong_support = p.plan;
  wrong_support.support = wrong_support.support == "support/box" ? "support/table" : "support/box";
  const tb::DryRunReport unsupported = tb::dryRun(p.belief, wrong_support);
  EXPECT_EQ(unsupported.violation.rfind("on_support:", 0), 0u) << unsupported.violation;

  tandem::planner::Plan kept = p.plan;  // never opens the gripper
  kept.actions.erase(std::remove_if(kept.actions.begin(), kept.actions.end(),
                                    [](const tt::PlanAction& a) {
                                      const auto* g = std::get_if<tt::GripperCommand>(&a.command);
                                      return g && g->kind == tt::GripperCommand::Kind::open;
                                    }),
                     kept.actions.end());
  const tb::DryRunReport held = tb::dryRun(p.belief, kept);
  EXPECT_FALSE(held.passed);
  EXPECT_FALSE(held.violation.empty());

  // The belief was never touched by any of these dry runs.
  EXPECT_TRUE(p.belief.objectPose("mug").isApprox(p.driver.observe().observation.objects.at("mug"), 1e-12));
}

TEST(TwinFirst, ASlipOnReleaseIsObservedNotAssumed) {
  const tt::Scenario s = demoFirstStep();
  tandem_test::SlipOnReleaseDriver driver(s.scene, Eigen::Vector3d(-0.05, 0.0, 0.0));
  tb::Sequencer seq(s, driver, twinFirst());
  const tb::RunReport r = seq.run();
  const tb::StepReport& step = r.steps[0];
  EXPECT_EQ(driver.slipped, 1);
  ASSERT_TRUE(step.dry_run.has_value());
  EXPECT_TRUE(step.dry_run->passed) << step.dry_run->violation;  // the twin cannot know the real slip
  EXPECT_EQ(step.status, tb::StepStatus::failed);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(step.reason.rfind("postcondition settle_motion: 'mug' moved ", 0), 0u) << step.reason;
  // The report and the belief hold the observed pose, 5 cm from the planned one.
  const Eigen::Vector3d seen = step.world_after.at("mug").translation();
  EXPECT_NEAR((seen - step.plan->X_W_place.translation()).norm(), 0.05, 0.005)
      << "seen " << seen.transpose() << " planned " << step.plan->X_W_place.translation().transpose() << " support "
      << step.plan->support;
  EXPECT_LT((seq.belief().objectPose("mug").translation() - seen).norm(), 1e-9);
  EXPECT_LT((driver.simulatedWorld().objectPose("mug").translation() - seen).norm(), 1e-6);
}

TEST(TwinFirst, ASlipWithRetryReplansFromTheObservedPose) {
  tt::Scenario s = demoFirstStep();
  s.sequence[0].on_failure = tt::FailurePolicy::retry;
  s.sequence[0].retries = 1;
  tandem_test::SlipOnReleaseDriver driver(s.scene, Eigen::Vector3d(-0.05, 0.0, 0.0), 1);
  tb::Sequencer seq(s, driver, twinFirst());
  std::vector<Eigen::Vector3d> mug_at_plan, planned_place;
  tb::SequencerCallbacks cb;
  cb.on_step_planned = [&](const tb::StepReport& r) {
    if (!r.plan) return;
    mug_at_plan.push_back(seq.belief().objectPose("mug").translation());
    planned_place.push_back(r.plan->X_W_place.translation());
  };
  const tb::RunReport r = seq.run(cb);
  const tb::StepReport& step = r.steps[0];
  EXPECT_EQ(step.status, tb::StepStatus::succeeded) << step.reason;
  EXPECT_EQ(step.attempts, 2);
  ASSERT_EQ(step.attempt_failures.size(), 1u);
  EXPECT_NE(step.attempt_failures[0].find("settle_motion"), std::string::npos) << step.attempt_failures[0];
  ASSERT_EQ(mug_at_plan.size(), 2u);
  EXPECT_LT((mug_at_plan[0] - r.world_initial.at("mug").translation()).norm(), 1e-9);
  // The second plan started from where the mug was seen after the slip, not
  // where the first plan put it.
  EXPECT_NEAR((mug_at_plan[1] - planned_place[0]).norm(), 0.05, 0.005);
  EXPECT_LT((driver.simulatedWorld().objectPose("mug").translation() - step.plan->X_W_place.translation()).norm(),
            0.01);
  EXPECT_EQ(driver.closed_on, (std::vector<std::string>{"mug", "mug"}));
}

TEST(Divergence, SampleTrajectoryInterpolatesAndClamps) {
  tt::JointTrajectory t;
  t.joint_names = {"a", "b"};
  t.positions = {Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 3), Eigen::Vector2d(2, 3)};
  t.time_from_start = {0.0, 1.0, 3.0};
  EXPECT_TRUE(tb::sampleTrajectory(t, -1.0).isApprox(Eigen::Vector2d(0, 1)));
  EXPECT_TRUE(tb::sampleTrajectory(t, 0.25).isApprox(Eigen::Vector2d(0.25, 1.5)));
  EXPECT_TRUE(tb::sampleTrajectory(t, 2.0).isApprox(Eigen::Vector2d(1.5, 3)));
  EXPECT_TRUE(tb::sampleTrajectory(t, 9.0).isApprox(Eigen::Vector2d(2, 3)));
  tb::DivergenceMonitor m(0.05);
  m.observe(t, "carry", {0.5, {{"a", 0.5}, {"b", 2.04}}});
  EXPECT_NEAR(m.maxDivergence(), 0.04, 1e-12);
  EXPECT_FALSE(m.warning().has_value());
  m.observe(t, "carry", {2.0, {{"a", 1.4}, {"b", 3.0}}});
  ASSERT_TRUE(m.warning().has_value());
  EXPECT_EQ(m.warning()->joint, "a");
  EXPECT_NEAR(m.warning()->time, 2.0, 1e-12);
}

TEST(Divergence, OffsetFeedbackBecomesAWarning) {
  const tt::Scenario s = demoFirstStep();
  tandem_test::FeedbackOffsetDriver driver(s.scene, "panda_joint2", 0.08);
  tb::Sequencer seq(s, driver);
  const tb::RunReport r = seq.run();
  const tb::StepReport& step = r.steps[0];
  EXPECT_EQ(step.status, tb::StepStatus::succeeded) << step.reason;  // a warning, not a failure
  ASSERT_TRUE(step.divergence.has_value());
  EXPECT_EQ(step.divergence->joint, "panda_joint2");
  EXPECT_NEAR(step.divergence->max_divergence, 0.08, 1e-6);
  EXPECT_DOUBLE_EQ(step.divergence->tolerance, 0.05);
  EXPECT_FALSE(step.divergence->action.empty());
  const auto j = nlohmann::json::parse(tb::reportJson(r));
  ASSERT_EQ(j["steps"][0]["warnings"].size(), 1u);
  EXPECT_EQ(j["steps"][0]["warnings"][0]["kind"], "divergence");
  EXPECT_EQ(j["steps"][0]["warnings"][0]["joint"], "panda_joint2");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tandem_divergence_report";
  std::filesystem::create_directories(dir);
  tb::writeReport(dir.string(), r);
  std::ifstream html(dir / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("warning: joint panda_joint2 diverged 0.08"), std::string::npos);
}

TEST(Divergence, TheTwinFollowsItsPlanWithoutWarning) {
  const tt::Scenario s = demoFirstStep();
  tandem_test::ForwardingDriver driver(s.scene);
  tb::SequencerOptions o;
  o.divergence_tolerance = 1e-6;  // the twin is kinematic: feedback is the plan
  tb::Sequencer seq(s, driver, o);
  const tb::RunReport r = seq.run();
  EXPECT_EQ(r.steps[0].status, tb::StepStatus::succeeded) << r.steps[0].reason;
  EXPECT_FALSE(r.steps[0].divergence.has_value());
}
