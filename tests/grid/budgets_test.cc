// Budgets: the presets in experiments/budgets.yaml, strict preset parsing, and grids loaded from files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "grid_fixture.h"
#include "harness/api/errors.h"

namespace grid_test {
namespace {

const std::string kRepoBudgets = std::string(PSL_SOURCE_DIR) + "/experiments/budgets.yaml";

TEST(Budgets, RepositoryPresetsHaveTheAgreedNumbers) {
  harness::BudgetPresets b = harness::LoadBudgets(kRepoBudgets);
  ASSERT_TRUE(b.presets.count("smoke") && b.presets.count("quick") && b.presets.count("paper"));
  const methods::Budget& smoke = b.presets.at("smoke");
  EXPECT_EQ(smoke.name, "smoke");
  EXPECT_EQ(smoke.seeds, 1);
  EXPECT_LE(smoke.train_episodes, 5);
  EXPECT_LE(smoke.eval_episodes, 5);
  const methods::Budget& paper = b.presets.at("paper");
  EXPECT_EQ(paper.train_episodes, 10000);  // paper Sec. 4: "Each method is trained for 10K episodes"
  EXPECT_EQ(paper.seeds, 7);               // "we run 7 seeds on every task"
  EXPECT_EQ(paper.eval_episodes, 10);      // "average across 10 evaluations"
  for (const auto& [name, budget] : b.presets) EXPECT_FALSE(b.docs.at(name).empty()) << name;
}

TEST(Budgets, JsonHasEveryKey) {
  nlohmann::json j = harness::BudgetToJson(Budgets().presets.at("quick"));
  EXPECT_EQ(j.at("name"), "quick");
  for (const std::string& key : harness::BudgetKeyNames()) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j.at("cell_timeout_s").is_number_float());
  EXPECT_TRUE(j.at("train_episodes").is_number_integer());
}

TEST(Budgets, EveryFieldButTheNameIsOneDeclaredKey) {
  EXPECT_EQ(harness::BudgetTable().size() + 1, harness::AggregateFieldCount<methods::Budget>());  // + name
  EXPECT_EQ(harness::BudgetKeyNames(), harness::BudgetTable().Keys());
  ASSERT_EQ(harness::BudgetKeys().size(), harness::BudgetTable().size());
  const methods::Budget quick = Budgets().presets.at("quick");
  const methods::Budget back = harness::BudgetTable().Read(harness::BudgetTable().Values(quick));
  EXPECT_EQ(back.train_episodes, quick.train_episodes);
  EXPECT_EQ(back.eval_every, quick.eval_every);
  EXPECT_EQ(back.eval_episodes, quick.eval_episodes);
  EXPECT_EQ(back.seeds, quick.seeds);
  EXPECT_EQ(back.cell_timeout_s, quick.cell_timeout_s);
  EXPECT_EQ(harness::GetBudgetValue(quick, "seeds"), harness::ParamValue(quick.seeds));
  EXPECT_THROW(harness::GetBudgetValue(quick, "name"), std::logic_error);
}

void ExpectBudgetsError(const std::string& text, const std::string& pattern) {
  try {
    harness::ParseBudgets(text, "b.yaml");
    FAIL() << "accepted";
  } catch (const harness::UsageError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
  }
}

TEST(Budgets, PresetsAreStrict) {
  const std::string full = "train_episodes: 1, eval_every: 1, eval_episodes: 1, seeds: 1, cell_timeout_s: 0";
  EXPECT_NO_THROW(harness::ParseBudgets("a: {" + full + "}\n", "b.yaml"));
  ExpectBudgetsError("a: {train_episodes: 1}\n", R"(^b\.yaml:1: a: preset does not set 'eval_every')");
  ExpectBudgetsError("a: {" + full + ", eval_epsiodes: 3}\n",
                     R"(^b\.yaml:1: a\.eval_epsiodes: unknown budget key \(did you mean 'eval_episodes'\?\))");
  ExpectBudgetsError("a:\n  seeds: 1.5\n", R"(^b\.yaml:2: a\.seeds: expected an int)");
  ExpectBudgetsError("a: [1]\n", R"(^b\.yaml:1: a: a preset must be a map)");
  ExpectBudgetsError("a: {" + full + "}\na: {" + full + "}\n", R"(^b\.yaml:2: a: duplicated preset)");
}

// A grid file on disk, with budgets.yaml next to it (the default budgets path).
TEST(LoadGridFile, UsesBudgetsNextToTheGridAndNamesTheFileInErrors) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("grid_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "budgets.yaml") << "tiny: {doc: t, train_episodes: 1, eval_every: 1, eval_episodes: 1, seeds: 2, cell_timeout_s: 5}\n";
  std::ofstream(dir / "good.yaml") << "name: good\nbudget: tiny\nfixed: {method: random, task: RS-Can}\n";
  std::ofstream(dir / "bad.yaml") << "name: bad\nbudget: tiny\nfixed:\n  method: random\n  task: RS-Cam\n";
  harness::Grid g = harness::LoadGrid((dir / "good.yaml").string(), std::nullopt, std::nullopt, Schema());
  EXPECT_EQ(g.cells.size(), 2u);
  EXPECT_EQ(g.cells[0].budget.name, "tiny");
  try {
    harness::LoadGrid((dir / "bad.yaml").string(), std::nullopt, std::nullopt, Schema());
    FAIL();
  } catch (const harness::UsageError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "bad.yaml").string() + ":5: fixed.task: unknown task 'RS-Cam' (did you mean 'RS-Can'?)");
  }
  std::filesystem::remove_all(dir);
}

// A user's grid outside experiments/, with no budgets.yaml beside it, gets the project's presets.
TEST(LoadGridFile, GridWithoutBudgetsBesideItUsesTheProjectPresets) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("grid_nob_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "mine.yaml") << "name: mine\nbudget: smoke\nfixed: {method: random, task: RS-Can}\nseed: [0]\n";
  EXPECT_EQ(harness::DefaultBudgetsPath((dir / "mine.yaml").string()), kRepoBudgets);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace grid_test
