#include "driver_doubles.hpp"

#include <tandem/behaviors/report.hpp>
#include <tandem/behaviors/sequencer.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace tb = tandem::behaviors;

namespace {

tb::RunReport sampleReport() {
  tb::RunReport r;
  r.scenario = "sample";
  r.seed = 9;
  r.success = true;
  tb::StepReport s;
  s.index = 1;
  s.task = "make_accessible";
  s.object = "mug";
  s.agent = "alice";
  s.status = tb::StepStatus::succeeded;
  tandem::planner::Plan p;
  p.support = "support/table";
  p.X_W_place =
      tandem::twin::makePose({0.7, -0.2, 0.742}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
  s.plan = p;
  tandem::planner::StageReport st("places_PL");
  st.in = 10;
  st.out = 4;
  st.ms = 1.5;
  st.reject("out of the human's reach", 6);
  s.stages.push_back(st);
  s.plan_ms = 12.5;
  s.execute_ms = 30.0;
  s.world_after["mug"] = p.X_W_place;
  r.steps.push_back(s);
  r.world_initial["mug"] = tandem::twin::makePose({0.4, -0.3, 0.741});
  r.humans["alice"] = {{1.1, 0, 1.17}, {Eigen::Vector3d(1.2, -0.22, 0.97), Eigen::Vector3d(1.2, 0.22, 0.97)}, 0.656};
  r.supports["table"] = {0.74, tandem::twin::makePose({0.35, 0, 0.37}), Eigen::Vector3d(1.0, 1.2, 0.74)};
  return r;
}

}  // namespace

TEST(Report, JsonHoldsTheDocumentedKeys) {
  const nlohmann::json j = nlohmann::json::parse(tb::reportJson(sampleReport()));
  EXPECT_EQ(j["scenario"], "sample");
  EXPECT_EQ(j["seed"], 9);
  EXPECT_EQ(j["success"], true);
  const auto& step = j["steps"][0];
  EXPECT_EQ(step["index"], 1);
  EXPECT_EQ(step["status"], "succeeded");
  EXPECT_EQ(step["plan"]["support"], "support/table");
  EXPECT_NEAR(step["plan"]["place_pose"]["xyz"][0].get<double>(), 0.7, 1e-12);
  // quat_wxyz of a 0.5 rad turn about z.
  EXPECT_NEAR(step["plan"]["place_pose"]["quat_wxyz"][0].get<double>(), std::cos(0.25), 1e-12);
  EXPECT_NEAR(step["plan"]["place_pose"]["quat_wxyz"][3].get<double>(), std::sin(0.25), 1e-12);
  EXPECT_EQ(step["stages"][0]["name"], "places_PL");
  EXPECT_EQ(step["stages"][0]["in"], 10);
  EXPECT_EQ(step["stages"][0]["out"], 4);
  EXPECT_EQ(step["stages"][0]["rejections"]["out of the human's reach"], 6);
  EXPECT_DOUBLE_EQ(step["plan_ms"].get<double>(), 12.5);
  EXPECT_TRUE(step["world_after"]["objects"].contains("mug"));
  EXPECT_TRUE(j["world_initial"]["objects"].contains("mug"));
  EXPECT_NEAR(j["humans"]["alice"]["arm_length"].get<double>(), 0.656, 1e-12);
  EXPECT_EQ(j["humans"]["alice"]["shoulders_xyz"].size(), 2u);
  EXPECT_NEAR(j["supports"]["table"]["top_z"].get<double>(), 0.74, 1e-12);
  EXPECT_NEAR(j["supports"]["table"]["box"][1].get<double>(), 1.2, 1e-12);
}

TEST(Report, JsonHoldsTheHumanPerspectiveFieldsAndWorldAxes) {
  tb::RunReport r = sampleReport();
  tandem::planner::Plan& p = *r.steps[0].plan;
  p.effort_see = "head";
  p.effort_reach = "arm";
  p.visibility_score = 0.031;
  p.visible_fraction = 0.75;
  p.front_angle = 0.25;
  p.top_angle = 0.5;
  p.grasp_index = 7;
  p.grasp_center_offset = 0.012;
  r.object_axes["mug"] = {Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0, 0, 3)};  // any length
  const nlohmann::json j = nlohmann::json::parse(tb::reportJson(r));
  const auto& plan = j["steps"][0]["plan"];
  EXPECT_EQ(plan["effort"]["see"], "head");
  EXPECT_EQ(plan["effort"]["reach"], "arm");
  EXPECT_NEAR(plan["visibility_score"].get<double>(), 0.031, 1e-12);
  EXPECT_NEAR(plan["visible_fraction"].get<double>(), 0.75, 1e-12);
  EXPECT_NEAR(plan["front_angle_deg"].get<double>(), 0.25 * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(plan["top_angle_deg"].get<double>(), 0.5 * 180.0 / M_PI, 1e-9);
  EXPECT_EQ(plan["grasp"]["id"], 7);
  EXPECT_NEAR(plan["grasp"]["center_offset_m"].get<double>(), 0.012, 1e-12);
  // The mug after the step is turned 0.5 rad about z: its front (x) is
  // (cos 0.5, sin 0.5, 0) in the world and its top stays up, both unit.
  const auto& mug = j["steps"][0]["world_after"]["objects"]["mug"];
  EXPECT_NEAR(mug["front_world"][0].get<double>(), std::cos(0.5), 1e-12);
  EXPECT_NEAR(mug["front_world"][1].get<double>(), std::sin(0.5), 1e-12);
  EXPECT_NEAR(mug["top_world"][2].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["world_initial"]["objects"]["mug"]["front_world"][0].get<double>(), 1.0, 1e-12);
}

TEST(Report, UnmeasuredHumanPerspectiveFieldsAreNull) {
  const nlohmann::json j = nlohmann::json::parse(tb::reportJson(sampleReport()));
  const auto& plan = j["steps"][0]["plan"];
  EXPECT_TRUE(plan["effort"]["see"].is_null());
  EXPECT_TRUE(plan["effort"]["reach"].is_null());
  EXPECT_TRUE(plan["visibility_score"].is_null());
  EXPECT_TRUE(plan["front_angle_deg"].is_null());
  EXPECT_TRUE(plan["grasp"]["id"].is_null());
  EXPECT_FALSE(j["steps"][0]["world_after"]["objects"]["mug"].contains("front_world"));  // no axes known
}

TEST(Report, WritesJsonAndHtmlIntoTheDirectory) {
  const auto dir = std::filesystem::temp_directory_path() / "tandem_report_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  tb::writeReport(dir.string(), sampleReport());
  EXPECT_TRUE(std::filesystem::exists(dir / "report.json"));
  std::ifstream html(dir / "report.html");
  const std::string text((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("places_PL"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "report.json.tmp"));
}

TEST(Report, AMissingDirectoryThrowsAndLeavesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "tandem_no_such_dir" / "deeper";
  std::filesystem::remove_all(dir.parent_path());
  EXPECT_THROW(tb::writeReport(dir.string(), sampleReport()), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// steps[].plan.status: how each planned step's planning ended (success,
// infeasible, precondition, unavailable); null for a step never planned.
TEST(PlanStatusReport, AnEmptySearchIsInfeasibleAndTheStepsItStoppedHaveNoPlan) {
  tandem::twin::Scenario s = tandem_test::demoFirstStep();
  // A give with no hold point within the robot's reach: the search finds nothing.
  s.sequence[0].task = "give";
  s.sequence[0].params["robot_reach"] = {0.1, 0};
  tandem::twin::StepSpec later;
  later.task = "make_accessible";
  later.object = "mug";
  later.agent = "alice";
  s.sequence.push_back(later);
  tandem_test::ForwardingDriver driver(s.scene);
  tb::Sequencer seq(s, driver);
  const tb::RunReport r = seq.run();
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].status, tb::StepStatus::failed);
  EXPECT_EQ(r.steps[0].plan_status, tandem::planner::PlanStatus::infeasible);
  EXPECT_EQ(r.steps[1].status, tb::StepStatus::skipped);
  EXPECT_FALSE(r.steps[1].plan_status.has_value());

  const nlohmann::json j = nlohmann::json::parse(tb::reportJson(r));
  EXPECT_EQ(j["steps"][0]["plan"], nlohmann::json({{"status", "infeasible"}}));
  EXPECT_FALSE(j["steps"][0]["stages"].empty());  // the stages say why
  EXPECT_TRUE(j["steps"][1]["plan"].is_null());
}

TEST(PlanStatusReport, ASuccessfulPlanSaysSoBesideItsPlan) {
  const tandem::twin::Scenario s = tandem_test::demoFirstStep();
  tandem_test::ForwardingDriver driver(s.scene);
  tb::Sequencer seq(s, driver);
  const tb::RunReport r = seq.run();
  ASSERT_EQ(r.steps.size(), 1u);
  ASSERT_EQ(r.steps[0].status, tb::StepStatus::succeeded) << r.steps[0].reason;
  EXPECT_EQ(r.steps[0].plan_status, tandem::planner::PlanStatus::success);
  const nlohmann::json j = nlohmann::json::parse(tb::reportJson(r));
  EXPECT_EQ(j["steps"][0]["plan"]["status"], "success");
  EXPECT_EQ(j["steps"][0]["plan"]["support"], r.steps[0].plan->support);
}

TEST(PlanStatusReport, EveryStatusHasItsReportWord) {
  EXPECT_STREQ(tandem::planner::toString(tandem::planner::PlanStatus::success), "success");
  EXPECT_STREQ(tandem::planner::toString(tandem::planner::PlanStatus::infeasible), "infeasible");
  EXPECT_STREQ(tandem::planner::toString(tandem::planner::PlanStatus::precondition), "precondition");
  EXPECT_STREQ(tandem::planner::toString(tandem::planner::PlanStatus::unavailable), "unavailable");
}
