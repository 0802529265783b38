// pregrasp_rotate as a sequence step and as an automatic insertion before a
// transport step: parameters, the run on the twin, and what the report says.
#include <tandem/behaviors/report.hpp>
#include <tandem/behaviors/sequencer.hpp>
#include <tandem/behaviors/task_config.hpp>
#include <tandem/hw/twin_driver.hpp>
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem_test/bad_step_param.hpp>
#include <tandem_test/scene_fixtures.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tandem::behaviors {
namespace {

constexpr double kDeg = M_PI / 180.0;

twin::Scenario kettleScenario(const std::string& file = "scenarios/pregrasp_kettle.yaml") {
  return twin::loadScenario(tandem_test::sourcePath(file), twin::AssetResolver{});
}

TEST(PregraspParams, MapOntoThePregraspRotateRequest) {
  twin::Scenario s = kettleScenario();
  ASSERT_EQ(s.sequence[0].task, "pregrasp_rotate");
  s.sequence[0].params["angle_step"] = {15.0 * kDeg, 40};
  s.sequence[0].params["angle_min"] = {-90.0 * kDeg, 41};
  s.sequence[0].params["cost_joint"] = {2.0, 42};
  s.sequence[0].params["pivot_velocity_scale"] = {0.1, 43};
  s.sequence[0].params["lift_off_height"] = {0.05, 44};
  const planner::TaskRequest r = makeTaskRequest(s, 0);
  EXPECT_EQ(r.task, "pregrasp_rotate");
  EXPECT_EQ(r.object, "kettle");
  EXPECT_NEAR(r.pregrasp_rotate.angle_step, 15.0 * kDeg, 1e-12);
  EXPECT_NEAR(r.pregrasp_rotate.angle_min, -90.0 * kDeg, 1e-12);
  EXPECT_NEAR(r.pregrasp_rotate.angle_max, M_PI, 1e-12);  // default kept
  EXPECT_EQ(r.pregrasp_rotate.cost_joint, 2);
  EXPECT_NEAR(r.pregrasp_rotate.pivot_velocity_scale, 0.1, 1e-12);
  EXPECT_NEAR(r.pregrasp_rotate.lift_off_height, 0.05, 1e-12);
}

TEST(PregraspParams, OutOfRangeNamesTheKeyAndTheRange) {
  tandem_test::expectBadStepParam(kettleScenario(), 0, "pivot_velocity_scale", 2.0,
                                  "expected a value in [0.010000, 1.000000], got 2.000000");
}

TEST(PregraspParams, FractionalJointNumberIsRejected) {
  tandem_test::expectBadStepParam(kettleScenario(), 0, "cost_joint", 2.5, "expected a whole number");
}

TEST(PregraspParams, MakeAccessibleNameIsUnknownToPregraspRotate) {
  tandem_test::expectBadStepParam(kettleScenario(), 0, "grid_step", 0.05,
                                  "unknown parameter for task 'pregrasp_rotate'; expected one of: angle_max");
}

TEST(PregraspLoader, TransportStepKeepsItsPregraspOption) {
  const twin::Scenario s = kettleScenario("scenarios/pregrasp_kettle_auto.yaml");
  ASSERT_EQ(s.sequence.size(), 1u);
  ASSERT_TRUE(s.sequence[0].pregrasp.has_value());
  EXPECT_TRUE(s.sequence[0].pregrasp->automatic);
  EXPECT_NEAR(s.sequence[0].pregrasp->min_payload_margin_kg, 5.0, 1e-12);
  ASSERT_EQ(s.expectations.objects.size(), 1u);
  EXPECT_NEAR(*s.expectations.objects[0].max_turn_error, 3.0 * kDeg, 1e-12);
  EXPECT_NEAR(*s.expectations.objects[0].max_pivot_motion, 0.01, 1e-12);
  EXPECT_NEAR(*s.expectations.objects[0].max_tilt, 3.0 * kDeg, 1e-12);
}

TEST(PregraspInsertion, WithoutTheOptionTheDirectPlanKeepsItsLowMargin) {
  twin::Scenario s = kettleScenario("scenarios/pregrasp_kettle_auto.yaml");
  s.sequence[0].pregrasp.reset();
  hw::TwinDriver driver(s.scene);
  Sequencer seq(s, driver);
  const RunReport report = seq.run();
  ASSERT_EQ(report.steps.size(), 1u);
  const StepReport& step = report.steps[0];
  EXPECT_EQ(step.status, StepStatus::succeeded) << step.reason;
  EXPECT_FALSE(step.pregrasp_inserted.has_value());
  ASSERT_TRUE(step.plan.has_value());
  ASSERT_TRUE(step.plan->payload_margin_kg.has_value());
  EXPECT_LT(*step.plan->payload_margin_kg, 5.0);
  EXPECT_GT(*step.plan->payload_margin_kg, 0.0);
}

TEST(PregraspInsertion, LowDirectMarginInsertsTheRotationAndTheStepSucceeds) {
  const twin::Scenario s = kettleScenario("scenarios/pregrasp_kettle_auto.yaml");
  hw::TwinDriver driver(s.scene);
  Sequencer seq(s, driver);
  const twin::Pose before = driver.observe().observation.objects.at("kettle");
  const RunReport report = seq.run();
  ASSERT_EQ(report.steps.size(), 1u);
  const StepReport& step = report.steps[0];
  EXPECT_EQ(step.status, StepStatus::succeeded) << step.reason;
  ASSERT_TRUE(step.pregrasp_inserted.has_value());
  const PregraspInsertionReport& ins = *step.pregrasp_inserted;
  EXPECT_TRUE(ins.succeeded) << ins.reason;
  EXPECT_EQ(ins.why.rfind("direct payload margin ", 0), 0u) << ins.why;
  EXPECT_NE(ins.why.find("< min_payload_margin_kg 5.000 kg"), std::string::npos) << ins.why;
  ASSERT_TRUE(ins.direct_payload_margin_kg.has_value());
  EXPECT_LT(*ins.direct_payload_margin_kg, 5.0);
  ASSERT_TRUE(ins.plan.has_value());
  ASSERT_TRUE(ins.outcome.has_value());
  // The twin turned the kettle by the planned angle, on its pivot, upright.
  EXPECT_GT(std::abs(ins.outcome->planned_angle), 5.0 * kDeg);
  EXPECT_NEAR(ins.outcome->observed_angle, ins.outcome->planned_angle, 3.0 * kDeg);
  EXPECT_LE(ins.outcome->pivot_motion, 0.01);
  EXPECT_LE(ins.outcome->tilt, 3.0 * kDeg);
  ASSERT_TRUE(ins.plan->payload_margin_kg.has_value());
  EXPECT_GT(*ins.plan->payload_margin_kg, *ins.direct_payload_margin_kg);
  EXPECT_FALSE(ins.plan->limiting_joint.empty());
  // Then the transport step ran from the turned kettle, with a better margin.
  ASSERT_TRUE(step.plan.has_value());
  EXPECT_EQ(step.plan->task, "make_accessible");
  ASSERT_TRUE(step.plan->payload_margin_kg.has_value());
  EXPECT_GT(*step.plan->payload_margin_kg, *ins.direct_payload_margin_kg);
  EXPECT_GT((step.world_after.at("kettle").translation() - before.translation()).norm(), 0.05);
  EXPECT_TRUE(report.success);
  EXPECT_TRUE(report.expectations_met);
  // The report says so.
  const nlohmann::json j = nlohmann::json::parse(reportJson(report));
  const auto& jp = j["steps"][0]["pregrasp_inserted"];
  EXPECT_EQ(jp["succeeded"], true);
  EXPECT_EQ(jp["why"].get<std::string>(), ins.why);
  EXPECT_NEAR(jp["pivot"]["observed_angle_deg"].get<double>(), ins.outcome->observed_angle / kDeg, 1e-9);
  EXPECT_NEAR(jp["plan"]["object_angle_deg"].get<double>(), ins.plan->object_angle / kDeg, 1e-9);
  EXPECT_EQ(jp["plan"]["status"], "success");
}

TEST(PregraspInsertion, HandleFacingAwayFailsDirectlyAndTheInsertedRotationSaysWhyItCannotHelp) {
  const twin::Scenario s = twin::loadScenario(
      std::string(TANDEM_TEST_DATA_DIR) + "/scenarios/pregrasp_handle_away.yaml", twin::AssetResolver{});
  hw::TwinDriver driver(s.scene);
  Sequencer seq(s, driver);
  const twin::Pose before = driver.observe().observation.objects.at("kettle");
  const RunReport report = seq.run();
  ASSERT_EQ(report.steps.size(), 1u);
  const StepReport& step = report.steps[0];
  EXPECT_EQ(step.status, StepStatus::failed);
  ASSERT_TRUE(step.pregrasp_inserted.has_value());
  const PregraspInsertionReport& ins = *step.pregrasp_inserted;
  EXPECT_FALSE(ins.succeeded);
  // The direct plan emptied at the grasps of the kettle where it stands (the
  // hierarchy's ik_pick stage, Fig. 6 block 2), not at a place or a path, the
  // same way at three effort levels: the cause is named once, led by them.
  EXPECT_EQ(ins.why.rfind("direct grasping failed: at arm, torso and displacement effort: "
                          "every grasp of the kettle where it stands ",
                          0),
            0u)
      << ins.why;
  EXPECT_NE(ins.why.find("has no IK at the grasp"), std::string::npos) << ins.why;
  EXPECT_NE(ins.reason.find("unreachable handle"), std::string::npos) << ins.reason;
  EXPECT_EQ(step.reason.rfind("inserted pregrasp_rotate (direct grasping failed: ", 0), 0u) << step.reason;
  // Nothing moved: the rotation was never executed.
  EXPECT_LE((driver.observe().observation.objects.at("kettle").translation() - before.translation()).norm(), 1e-3);
  EXPECT_FALSE(report.success);
}

/// The signed turn (rad) about world z from orientation A to B.
double yawChange(const twin::Pose& A, const twin::Pose& B) {
  const Eigen::Matrix3d R = B.linear() * A.linear().transpose();
  return std::atan2(R(1, 0), R(0, 0));
}

// The handle faces away (kettle_sweep.yaml turned 180°): the plan turns the
// kettle by a turning grasp first. The twin executes it with physics; the
// kettle's yaw after the turning pivot and release is the planned θ*, then
// it is held by its handle and lifted off the table.
TEST(PregraspTurning, TwinTurnsTheKettleByTheTurningGraspThenLiftsItByTheHandle) {
  twin::Scenario s = kettleScenario("scenarios/kettle_sweep.yaml");
  twin::ObjectSpec& kettle = s.scene.objects.at(0);
  ASSERT_EQ(kettle.name, "kettle");
  const Eigen::Vector3d com_W = kettle.pose * kettle.com;
  kettle.pose = Eigen::Translation3d(com_W) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()) *
                Eigen::Translation3d(-com_W) * kettle.pose;
  hw::TwinDriver driver(s.scene);
  planner::Planner planner(s.scene);
  planner::TaskRequest request;
  request.task = "pregrasp_rotate";
  request.object = "kettle";
  request.seed = s.seed;
  const planner::PlanResult result = planner.plan(request, twin::World(s.scene));
  ASSERT_TRUE(result.ok()) << result.reason;
  const planner::Plan& plan = *result.plan;
  ASSERT_FALSE(plan.turning_grasps.empty());
  ASSERT_GT(std::abs(plan.turned_angle), 90.0 * kDeg);

  const twin::Pose start = driver.observe().observation.objects.at("kettle");
  const double table_z = start.translation().z();
  std::size_t turns_released = 0;
  bool lifted = false;
  for (const auto& action : plan.actions) {
    const hw::Status st = std::holds_alternative<twin::JointTrajectory>(action.command)
                              ? driver.execute(std::get<twin::JointTrajectory>(action.command))
                              : driver.gripper(std::get<twin::GripperCommand>(action.command));
    ASSERT_TRUE(st.ok()) << action.name << ": " << st.message;
    const auto obs = driver.observe().observation;
    const twin::Pose now = obs.objects.at("kettle");
    if (action.name == "turn_retreat" && ++turns_released == plan.turning_grasps.size()) {
      // Tolerance: the turning grasp holds the kettle about 12 cm from its
      // pivot; the grasp spring's lag (≈ 1 mm) and the table's friction
      // (≈ 1 mm, see tests/hw/test_twin_pivot.cpp) are under 1°, and the
      // release lets it settle; 3° as for the handle pivot (−68.27° observed
      // for −68.36° planned there).
      EXPECT_NEAR(yawChange(start, now), plan.turned_angle, 3.0 * kDeg);
      EXPECT_FALSE(obs.held_object.has_value());
      EXPECT_LE((now * kettle.com - start * kettle.com).head<2>().norm(), 0.01) << "the turn moved the pivot";
      EXPECT_TRUE(driver.simulatedWorld().restingOn("kettle").has_value());
    }
    if (action.name == "lift_off") {
      lifted = true;
      EXPECT_EQ(obs.held_object, std::optional<std::string>("kettle"));
      EXPECT_NEAR(now.translation().z() - table_z, request.pregrasp_rotate.lift_off_height, 0.01);
      EXPECT_FALSE(driver.simulatedWorld().restingOn("kettle").has_value()) << "not lifted off the table";
      EXPECT_NEAR(std::remainder(yawChange(start, now) - plan.object_angle, 2 * M_PI), 0.0, 3.0 * kDeg);
      // Held by its handle: the gripper's TCP is at the plan's handle grasp
      // on the kettle as it is now (within the grasp spring's few mm), and
      // that grasp is out on the handle, > 11 cm from the pivot axis.
      const twin::Pose X_W_tcp =
          driver.simulatedWorld().linkPose(s.scene.robot.arm_tip_link) * s.scene.robot.tool_offset;
      const twin::Pose X_W_grasp = now * plan.X_object_tool;
      EXPECT_LT((X_W_tcp.translation() - X_W_grasp.translation()).norm(), 0.005);
      EXPECT_GT((X_W_grasp.translation() - now * kettle.com).head<2>().norm(), 0.11);
    }
  }
  EXPECT_EQ(turns_released, plan.turning_grasps.size());
  EXPECT_TRUE(lifted);
}

// The same plan as a sequence step: the report's plan says which turning
// grasps turned the kettle and by how much, and the step's pivot is the
// whole turn (turning grasp and handle pivot), measured on the twin.
TEST(PregraspTurning, StepReportNamesTheTurningGraspAndTheDegreesTurned) {
  twin::Scenario s = kettleScenario("scenarios/kettle_sweep.yaml");
  twin::ObjectSpec& kettle = s.scene.objects.at(0);
  const Eigen::Vector3d com_W = kettle.pose * kettle.com;
  kettle.pose = Eigen::Translation3d(com_W) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()) *
                Eigen::Translation3d(-com_W) * kettle.pose;
  hw::TwinDriver driver(s.scene);
  Sequencer seq(s, driver);
  const RunReport report = seq.run();
  ASSERT_EQ(report.steps.size(), 1u);
  const StepReport& step = report.steps[0];
  ASSERT_EQ(step.status, StepStatus::succeeded) << step.reason;
  ASSERT_TRUE(step.plan.has_value());
  ASSERT_FALSE(step.plan->turning_grasps.empty());
  ASSERT_TRUE(step.pivot.has_value());
  EXPECT_NEAR(std::remainder(step.pivot->observed_angle - step.pivot->planned_angle, 2 * M_PI), 0.0, 3.0 * kDeg);
  EXPECT_NEAR(step.pivot->planned_angle, step.plan->object_angle, 1e-12);
  const nlohmann::json j = nlohmann::json::parse(reportJson(report));
  const auto& jp = j["steps"][0]["plan"];
  EXPECT_NEAR(jp["turned_angle_deg"].get<double>(), step.plan->turned_angle / kDeg, 1e-9);
  EXPECT_EQ(jp["turning_grasps"].get<std::vector<std::size_t>>(), step.plan->turning_grasps);
  const auto& actions = jp["actions"];
  EXPECT_NE(std::find(actions.begin(), actions.end(), "turn"), actions.end());
}

}  // namespace
}  // namespace tandem::behaviors
