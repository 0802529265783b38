// The run journal: every step's rows, committed as the run goes; bad files;
// resuming an interrupted run without repeating its completed steps.
#include "driver_doubles.hpp"

#include <tandem/behaviors/journal.hpp>
#include <tandem/behaviors/journal_recorder.hpp>
#include <tandem/behaviors/sequencer.hpp>
#include <tandem/twin/loaders.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace tb = tandem::behaviors;
namespace tt = tandem::twin;
namespace fs = std::filesystem;

namespace {

tt::Scenario demoTwoSteps() {
  tt::Scenario s = tt::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/make_accessible_three.yaml", {});
  s.sequence.resize(2);  // mug, then bottle, for alice
  s.expectations = {};
  return s;
}

/// A fresh journal path under the test's temporary directory.
std::string freshPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "tandem_journal_tests";
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".sqlite");
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p.string();
}

tb::JournalRun runInfo(const tt::Scenario& s, const std::string& hash) {
  tb::JournalRun r;
  r.scenario_path = s.source_path;
  r.scenario_hash = hash;
  r.seed = s.seed;
  r.target = "twin";
  return r;
}

}  // namespace

TEST(Journal, EveryStepIsRecordedAndCommittedBeforeTheNextBegins) {
  const tt::Scenario s = demoTwoSteps();
  const std::string path = freshPath("every_step");
  tb::RunJournal journal(path, tb::RunJournal::Mode::create);
  const std::int64_t run = journal.beginRun(runInfo(s, "h1"));
  tandem_test::ForwardingDriver driver(s.scene);
  tb::Sequencer seq(s, driver);

  // A second connection sees step 1 complete, with its world, when step 2 starts.
  std::vector<tb::JournalStep> seen_at_step_2;
  tb::SequencerCallbacks inner;
  inner.on_step_start = [&](int index, const tt::StepSpec&) {
    if (index == 2) seen_at_step_2 = tb::RunJournal(path, tb::RunJournal::Mode::open_existing).steps(run);
  };
  const tb::RunReport r = seq.run(tb::journaled(journal, run, inner));
  journal.finishRun(run, r.success);
  ASSERT_TRUE(r.success);

  ASSERT_EQ(seen_at_step_2.size(), 2u);  // step 1 done, step 2 just started
  EXPECT_EQ(seen_at_step_2[0].state, tb::StepState::succeeded);
  EXPECT_FALSE(seen_at_step_2[0].world.empty());
  EXPECT_EQ(seen_at_step_2[1].state, tb::StepState::started);
  EXPECT_TRUE(fs::exists(path + "-wal"));  // WAL mode

  const auto runs = journal.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, "succeeded");
  EXPECT_EQ(runs[0].scenario_hash, "h1");
  EXPECT_EQ(runs[0].seed, s.seed);
  EXPECT_FALSE(runs[0].finished_at.empty());
  const auto steps = journal.steps(run);
  ASSERT_EQ(steps.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const tb::JournalStep& js = steps[i];
    EXPECT_EQ(js.index, static_cast<int>(i) + 1);
    EXPECT_EQ(js.task, "make_accessible");
    EXPECT_EQ(js.object, s.sequence[i].object);
    EXPECT_EQ(js.state, tb::StepState::succeeded);
    EXPECT_EQ(js.attempts, 1);
    const auto plan = nlohmann::json::parse(js.plan);
    EXPECT_EQ(plan["plan"]["support"], r.steps[i].plan->support);
    EXPECT_NEAR(plan["plan"]["place_pose"]["xyz"][0].get<double>(), r.steps[i].plan->X_W_place.translation().x(), 1e-9);
    const auto exec = nlohmann::json::parse(js.execution);
    EXPECT_EQ(exec["ok"], true);
    EXPECT_NEAR(exec["settle_motion"].get<double>(), *r.steps[i].settle_motion, 1e-12);
    const auto world = nlohmann::json::parse(js.world);
    for (const auto& [name, X] : r.steps[i].world_after) {
      EXPECT_NEAR(world["objects"][name]["xyz"][2].get<double>(), X.translation().z(), 1e-12) << name;
    }
  }
}

TEST(Journal, ABadFileIsRejectedWithAClearMessage) {
  const std::string garbage = freshPath("garbage");
  std::ofstream(garbage) << "this is not a database, just text that is long enough to have a header page\n";
  try {
    tb::RunJournal j(garbage, tb::RunJournal::Mode::open_existing);
    FAIL() << "expected a JournalError";
  } catch (const tb::JournalError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(garbage + ": not a tandem run journal", 0), 0u) << e.what();
  }
  // create mode must not overwrite someone else's file either.
  EXPECT_THROW(tb::RunJournal(garbage, tb::RunJournal::Mode::create), tb::JournalError);

  const std::string missing = freshPath("missing");
  try {
    tb::RunJournal j(missing, tb::RunJournal::Mode::open_existing);
    FAIL() << "expected a JournalError";
  } catch (const tb::JournalError& e) { EXPECT_EQ(std::string(e.what()), missing + ": no such journal file"); }
  EXPECT_FALSE(fs::exists(missing));

  const std::string empty = freshPath("empty");
  std::ofstream(empty).close();  // an empty file is an empty SQLite database, not a journal
  EXPECT_THROW(tb::RunJournal(empty, tb::RunJournal::Mode::open_existing), tb::JournalError);
}

TEST(Journal, AChangedScenarioIsRefused) {
  const std::string path = freshPath("changed");
  tb::RunJournal journal(path, tb::RunJournal::Mode::create);
  tb::JournalRun info;
  info.scenario_path = "x.yaml";
  info.scenario_hash = tb::contentHash("name: a\n");
  const std::int64_t run = journal.beginRun(info);
  const auto recorded = journal.newestInterruptedRun();
  ASSERT_TRUE(recorded.has_value());
  EXPECT_EQ(recorded->id, run);
  EXPECT_NO_THROW(tb::requireSameScenario(journal, *recorded, tb::contentHash("name: a\n")));
  try {
    tb::requireSameScenario(journal, *recorded, tb::contentHash("name: b\n"));
    FAIL() << "expected a JournalError";
  } catch (const tb::JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("refusing to resume"), std::string::npos) << e.what();
  }
  EXPECT_NE(tb::contentHash("a"), tb::contentHash("b"));
  EXPECT_EQ(tb::contentHash(""), "cbf29ce484222325");  // the FNV-1a 64 offset basis
}

TEST(Journal, AnInterruptedRunResumesWithoutRepeatingCompletedSteps) {
  const tt::Scenario s = demoTwoSteps();
  const std::string hash = tb::contentHash("two steps");
  const std::string path = freshPath("resume");
  tandem_test::DisconnectingDriver driver(s.scene);
  tt::Pose mug_after_step_1;
  {
    tb::RunJournal journal(path, tb::RunJournal::Mode::create);
    const std::int64_t run = journal.beginRun(runInfo(s, hash));
    tb::Sequencer seq(s, driver);
    tb::SequencerCallbacks inner;
    inner.on_step_start = [&](int index, const tt::StepSpec&) {
      if (index == 2) driver.disconnectOnNextExecute();
    };
    const tb::RunReport r = seq.run(tb::journaled(journal, run, inner));
    journal.finishRun(run, r.success);
    ASSERT_EQ(r.steps[0].status, tb::StepStatus::succeeded) << r.steps[0].reason;
    ASSERT_EQ(r.steps[1].status, tb::StepStatus::failed);
    EXPECT_NE(r.steps[1].reason.find("disconnected"), std::string::npos) << r.steps[1].reason;
    mug_after_step_1 = r.steps[0].world_after.at("mug");
    const auto steps = journal.steps(run);
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_EQ(steps[1].state, tb::StepState::failed);
    EXPECT_NE(steps[1].execution.find("disconnected"), std::string::npos);
  }
  const int executes_before = driver.executes;
  driver.closed_on.clear();
  driver.reconnect();

  tb::RunJournal journal(path, tb::RunJournal::Mode::open_existing);
  const auto interrupted = journal.newestInterruptedRun();
  ASSERT_TRUE(interrupted.has_value());
  tb::requireSameScenario(journal, *interrupted, hash);
  const tb::ResumePoint point = tb::resumePoint(journal, *interrupted, s);
  ASSERT_EQ(point.first_step, 1u);
  EXPECT_TRUE(point.completed[0].world_after.at("mug").isApprox(mug_after_step_1, 1e-9));
  const std::int64_t run2 = journal.beginResumedRun(runInfo(s, hash), interrupted->id, 1);
  tb::Sequencer seq(s, driver);
  std::vector<int> started;
  tb::SequencerCallbacks inner;
  inner.on_step_start = [&](int index, const tt::StepSpec&) { started.push_back(index); };
  const tb::RunReport r = seq.run(tb::journaled(journal, run2, inner), point);
  journal.finishRun(run2, r.success);

  EXPECT_TRUE(r.success);
  EXPECT_EQ(started, std::vector<int>{2});
  EXPECT_EQ(driver.closed_on, std::vector<std::string>{"bottle"});  // step 1's grasp was not repeated
  EXPECT_GT(driver.executes, executes_before);
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].completed_in_run, interrupted->id);
  EXPECT_EQ(r.steps[1].status, tb::StepStatus::succeeded) << r.steps[1].reason;
  EXPECT_LT((driver.simulatedWorld().objectPose("mug").translation() - mug_after_step_1.translation()).norm(), 1e-3);

  const auto runs = journal.runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].status, "resumed");
  EXPECT_EQ(runs[1].status, "succeeded");
  EXPECT_EQ(runs[1].resumed_from, interrupted->id);
  const auto steps = journal.steps(run2);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].completed_in_run, interrupted->id);
  EXPECT_EQ(steps[1].state, tb::StepState::succeeded);
  EXPECT_FALSE(journal.newestInterruptedRun().has_value());  // nothing left to resume
}
