// Meta-World names in grids, against the real registries: a misspelt MW task stops the grid at load time
// (harness::UsageError, which psl-harness turns into exit status 2) naming the file, the line, the key and the
// nearest registered name.
#include <gtest/gtest.h>

#include <string>

#include "harness/api/errors.h"
#include "harness/grid/budgets.h"
#include "harness/grid/grid.h"

namespace {

const harness::BudgetPresets& Budgets() {
  static const harness::BudgetPresets budgets = harness::LoadBudgets(std::string(PSL_SOURCE_DIR) + "/experiments/budgets.yaml");
  return budgets;
}

std::string LoadError(const std::string& yaml) {
  try {
    harness::LoadGridText(yaml, "exp/mw.yaml", Budgets(), harness::RegistrySchema());
  } catch (const harness::UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(MetaWorldGrid, UnknownTaskIsRejectedAtLoadWithTheLineAndTheNearestName) {
  const std::string head = "name: mw\nbudget: smoke\ngrid:\n  method: [random]\n";
  EXPECT_EQ(LoadError(head + "  task: [MW-Assembly,\n    MW-Bin-Picking]\n"),
            "exp/mw.yaml:6: grid.task: unknown task 'MW-Bin-Picking' (did you mean 'MW-BinPick'?)");
  EXPECT_EQ(LoadError("name: mw\nbudget: smoke\nfixed: {method: scripted, task: MW-Hamer}\n"),
            "exp/mw.yaml:3: fixed.task: unknown task 'MW-Hamer' (did you mean 'MW-Hammer'?)");
}

// A fixed MT1 goal is a task option ("MW-Hammer@goal=7"): an index outside 0-49, a non-integer, an unknown option
// or a goal on a robosuite task stop the grid at load (exit 2), naming the file, line and key.
TEST(MetaWorldGrid, GoalOptionOutsideZeroToFortyNineIsRejectedAtLoad) {
  const std::string head = "name: mw\nbudget: smoke\ngrid:\n  method: [random]\n";
  EXPECT_EQ(LoadError(head + "  task: [MW-Hammer@goal=50]\n"),
            "exp/mw.yaml:5: grid.task: task 'MW-Hammer@goal=50': goal index 50 is outside 0-49 (Meta-World has 50 "
            "fixed goals per task)");
  EXPECT_EQ(LoadError(head + "  task: [MW-Hammer@goal=-1]\n"),
            "exp/mw.yaml:5: grid.task: task 'MW-Hammer@goal=-1': goal index -1 is outside 0-49 (Meta-World has 50 "
            "fixed goals per task)");
  EXPECT_EQ(LoadError(head + "  task: [MW-Hammer@goal=x]\n"),
            "exp/mw.yaml:5: grid.task: task 'MW-Hammer@goal=x': goal 'x' is not an integer (valid: 0-49)");
  EXPECT_EQ(LoadError(head + "  task: [MW-Hammer@seed=3]\n"),
            "exp/mw.yaml:5: grid.task: task 'MW-Hammer@seed=3': unknown option 'seed=3' (valid: goal=N, a Meta-World "
            "goal index 0-49)");
  EXPECT_EQ(LoadError(head + "  task: [RS-Can@goal=3]\n"),
            "exp/mw.yaml:5: grid.task: task 'RS-Can@goal=3': option 'goal' is for Meta-World (MW-*) tasks only");
  EXPECT_EQ(LoadError(head + "  task: [MW-Hamer@goal=3]\n"),
            "exp/mw.yaml:5: grid.task: unknown task 'MW-Hamer' (did you mean 'MW-Hammer'?)");
  EXPECT_EQ(LoadError(head + "  task: [MW-Hammer@goal=0, MW-Hammer@goal=49]\n"), "");
}

}  // namespace
