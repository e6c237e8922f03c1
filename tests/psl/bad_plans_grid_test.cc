// Grids with psl plans against the real registries: experiments/bad_plans.yaml loads as the Fig. C.4 sweep, a bad
// psl.plan word or a corruption that does not fit the task exits 2 at grid load naming the key, and a recorded plan
// that names something the scene lacks is refused at grid load (naming the file, the stage, the label and what the
// scene has) or, when the grid check is bypassed (a stored cell config), fails the cell with the same reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "envs/registry.h"
#include "harness/api/errors.h"
#include "harness/api/recorder.h"
#include "harness/grid/budgets.h"
#include "harness/grid/grid.h"
#include "methods/method.h"
#include "methods/psl/learn_plan.h"
#include "tests/psl/plan_fixtures.h"

namespace methods::psl {
namespace {

namespace fs = std::filesystem;
const fs::path kRepo = PSL_SOURCE_DIR;

harness::Grid LoadText(const std::string& yaml) {
  const harness::BudgetPresets budgets = harness::LoadBudgets((kRepo / "experiments/budgets.yaml").string());
  return harness::LoadGridText(yaml, "exp/test.yaml", budgets, harness::RegistrySchema());
}

// The UsageError message of loading `yaml`, or "" when it loads.
std::string LoadError(const std::string& yaml) {
  try {
    LoadText(yaml);
  } catch (const harness::UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(BadPlansGrid, LoadsAsTheFigureC4Sweep) {
  const harness::Grid grid = harness::LoadGrid((kRepo / "experiments/bad_plans.yaml").string());
  std::map<std::string, int> psl_plans;
  std::set<std::string> ids;
  int e2e = 0;
  for (const harness::Cell& c : grid.cells) {
    ids.insert(c.id);
    if (c.method == "e2e") ++e2e;
    if (c.method == "psl") ++psl_plans[c.params.GetString("psl.plan")];
  }
  EXPECT_EQ(grid.cells.size(), 45u);  // 3 tasks x 3 seeds x (e2e + 4 psl plans)
  EXPECT_EQ(e2e, 9);
  EXPECT_EQ(psl_plans, (std::map<std::string, int>{{"llm", 9}, {"swap_stages", 9}, {"wrong_object", 9}, {"drop_stage", 9}}));
  // The correct-plan psl cells and the e2e cells are Table C.2's: one run fills both grids.
  int shared = 0;
  for (const harness::Cell& c : harness::LoadGrid((kRepo / "experiments/tableC2.yaml").string()).cells)
    if (c.method != "scripted") shared += static_cast<int>(ids.count(c.id));
  EXPECT_EQ(shared, 18);
}

TEST(BadPlansGrid, BadPlanValuesExitAtGridLoadNamingTheKey) {
  const std::string head = "name: t\nbudget: smoke\ngrid:\n  method: [psl]\n";
  EXPECT_EQ(LoadError(head + "  task: [MW-BinPick]\n  psl.plan: [llm, swap_stage]\n"),
            "exp/test.yaml:6: grid.psl.plan: 'swap_stage' is not one of llm, task, swap_stages, wrong_object, "
            "drop_stage (did you mean 'swap_stages'?)");
  const std::string one_stage = LoadError(head + "  task: [MW-BinPick, MW-Disassemble]\n  psl.plan: [swap_stages]\n");
  EXPECT_EQ(one_stage.rfind("exp/test.yaml:6: grid.psl.plan: psl on task MW-Disassemble: psl.plan=swap_stages needs "
                            "a plan of at least 2 stages", 0), 0u) << one_stage;
  EXPECT_NE(one_stage.find("MW-Disassemble.json"), std::string::npos) << one_stage;
  const std::string lone = LoadError(head + "  task: [RS-Lift]\nfixed: {psl.plan: wrong_object}\n");
  EXPECT_EQ(lone.rfind("exp/test.yaml:6: fixed.psl.plan: psl on task RS-Lift: psl.plan=wrong_object needs a second "
                       "object in the scene", 0), 0u) << lone;
}

TEST(BadPlansGrid, ARecordedPlanNamingWhatTheSceneLacksExitsAtGridLoad) {
  const fs::path store = testing::EditedStore("grid_load", "MW-BinPick", "blue bin", "purple bowl");
  const std::string error = LoadError("name: t\nbudget: smoke\ngrid:\n  method: [psl]\n  task: [MW-BinPick]\n"
                                      "fixed:\n  llm.store: " + store.string() + "\n");
  const std::string file = (store / "gpt-4" / "MW-BinPick.json").string();
  EXPECT_EQ(error, "exp/test.yaml:7: fixed.llm.store: psl on task MW-BinPick: the recorded answer " + file +
                       ": stage 2 of 2 ('purple bowl', place) names no object or region of task MW-BinPick; the scene "
                       "has objects cube ('cube in red bin', 'cube', 'small green cube', 'green cube'), red_bin ('red "
                       "bin'), blue_bin ('blue bin'); regions blue_bin ('blue bin')");
  // The same store on a task whose answer it does not hold: not recorded, also known at grid load.
  const std::string missing = LoadError("name: t\nbudget: smoke\ngrid:\n  method: [psl]\n  task: [MW-Hammer]\n"
                                        "fixed:\n  llm.store: " + store.string() + "\n");
  EXPECT_NE(missing.find("fixed.llm.store: psl on task MW-Hammer: psl: task MW-Hammer: the Plan module returned no "
                         "plan (llm_failed"), std::string::npos) << missing;
}

// A cell config that never went through the grid check (one stored in a results database before its recorded
// answer was edited) fails when it runs, with the same reason; the worker records it as the cell's error.
TEST(BadPlansGrid, ARecordedPlanNamingWhatTheSceneLacksFailsTheCellWhenItRuns) {
  const fs::path store = testing::EditedStore("run_time", "MW-Assembly", "green wrench", "blue spanner");
  CellContext ctx;
  ctx.task = "MW-Assembly";
  ctx.params = testing::PslDefaults();
  ctx.params.Set("llm.store", store.string());
  ctx.make_env = envs::MakeEnvFactory(ctx.task);
  ctx.budget.train_episodes = 2;
  struct NoRecorder final : harness::Recorder {
    void Curve(const harness::CurvePoint&) override {}
    void Episode(const harness::EpisodeRecord&) override {}
    void Metric(const std::string&, int64_t, double) override {}
    std::string CheckpointDir() const override { return ""; }
    bool StopRequested() const override { return false; }
  } recorder;
  try {
    FindMethod("psl")->make()->Run(ctx, recorder);
    FAIL() << "the cell ran with a plan naming a blue spanner";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the recorded answer " + (store / "gpt-4" / "MW-Assembly.json").string() +
                        ": stage 1 of 2 ('blue spanner', grasp) names no object or region of task MW-Assembly; the "
                        "scene has objects wrench ('green wrench', 'wrench', 'nut'), peg ("),
              std::string::npos) << what;
  }
}

TEST(BadPlansGrid, AStoredPlanNamingWhatTheSceneLacksNamesTheStageAndTheScene) {
  envs::TaskInfo task = testing::Task("MW-Hammer");
  task.plan[1].region = "anvil";
  const LearnPlan plan = ResolvePlan(task, PlanChoice::kTask, testing::PslDefaults(PlanChoice::kTask));
  EXPECT_EQ(plan.error_key, "psl.plan");
  EXPECT_EQ(plan.error.rfind("the stored plan of task MW-Hammer (psl.plan=task): task MW-Hammer: plan stage 2 of 2 "
                             "('anvil', push): the label matches no object or region label; the scene has objects "
                             "hammer ('red hammer', 'hammer', 'small red hammer handle'), nail (", 0), 0u)
      << plan.error;
}

}  // namespace
}  // namespace methods::psl
