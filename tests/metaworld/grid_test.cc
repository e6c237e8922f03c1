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

}  // namespace
