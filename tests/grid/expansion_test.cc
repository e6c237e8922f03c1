// Grid expansion: product, zip, exclude, fixed, per-method overrides, seeds, budgets.
#include <gtest/gtest.h>

#include <set>

#include "grid_fixture.h"

namespace grid_test {
namespace {

std::vector<std::string> Describe(const harness::Grid& grid) {
  std::vector<std::string> out;
  for (const harness::Cell& c : grid.cells) out.push_back(c.method + "/" + c.task + "/" + std::to_string(c.seed));
  return out;
}

TEST(GridExpansion, ProductOfAxesFirstAxisSlowest) {
  harness::Grid g = Load(R"(
name: product
budget: smoke
grid:
  method: [psl, e2e]
  task: [RS-Can, RS-Lift]
  seed: [0, 1]
)");
  EXPECT_EQ(Describe(g), (std::vector<std::string>{"psl/RS-Can/0", "psl/RS-Can/1", "psl/RS-Lift/0", "psl/RS-Lift/1",
                                                   "e2e/RS-Can/0", "e2e/RS-Can/1", "e2e/RS-Lift/0", "e2e/RS-Lift/1"}));
  for (size_t i = 0; i < g.cells.size(); ++i) EXPECT_EQ(g.cells[i].index, static_cast<int>(i));
  EXPECT_EQ(g.name, "product");
  EXPECT_EQ(g.budget_name, "smoke");
  EXPECT_EQ(g.cells[0].experiment, "product");
}

TEST(GridExpansion, ParameterAxisSetsTheParameterAndDefaultsFillTheRest) {
  harness::Grid g = Load(R"(
name: noise
budget: smoke
fixed: {method: psl, task: RS-Can, seed: 0}
grid:
  seq.pose_noise_sigma: [0, 0.01, 0.025, 0.1, 0.5]
)");
  ASSERT_EQ(g.cells.size(), 5u);
  std::vector<double> sigmas;
  for (const auto& c : g.cells) sigmas.push_back(c.params.GetFloat("seq.pose_noise_sigma"));
  EXPECT_EQ(sigmas, (std::vector<double>{0, 0.01, 0.025, 0.1, 0.5}));
  EXPECT_EQ(g.cells[0].params.GetString("psl.obs"), "state");
  EXPECT_EQ(g.cells[0].params.GetInt("rl.batch_size"), 256);
  EXPECT_EQ(g.cells[0].params.values().size(), 6u);  // every declared key of psl (psl.late too)
}

TEST(GridExpansion, ZipAdvancesTogether) {
  harness::Grid g = Load(R"(
name: zipped
budget: smoke
fixed: {method: psl, seed: 0}
zip:
  task: [RS-Can, RS-Lift, RS-Door]
  psl.obs: [state, rgb_wrist, rgb_global]
)");
  ASSERT_EQ(g.cells.size(), 3u);
  EXPECT_EQ(g.cells[1].task, "RS-Lift");
  EXPECT_EQ(g.cells[1].params.GetString("psl.obs"), "rgb_wrist");
  EXPECT_EQ(g.cells[2].params.GetString("psl.obs"), "rgb_global");
  EXPECT_EQ(g.axes, (std::vector<std::string>{"task", "psl.obs"}));
}

// A zip key may repeat a value when the positions differ in another key (one arm changes one thing each).
TEST(GridExpansion, ZipKeyMayRepeatAValueAcrossDistinctPositions) {
  harness::Grid g = Load(R"(
name: arms
budget: smoke
fixed: {method: psl, task: RS-Can, seed: 0}
zip:
  psl.use_llm: [false, true, false]
  seq.pose_noise_sigma: [0.0, 0.0, 0.1]
)");
  ASSERT_EQ(g.cells.size(), 3u);
  EXPECT_FALSE(g.cells[0].params.GetBool("psl.use_llm"));
  EXPECT_TRUE(g.cells[1].params.GetBool("psl.use_llm"));
  EXPECT_DOUBLE_EQ(g.cells[2].params.GetFloat("seq.pose_noise_sigma"), 0.1);
  EXPECT_NE(g.cells[0].id, g.cells[2].id);
}

TEST(GridExpansion, SeveralZipGroupsMultiplyWithTheAxes) {
  harness::Grid g = Load(R"(
name: zips
budget: smoke
grid: {method: [psl], seed: [0, 1]}
zip:
  - {task: [RS-Can, RS-Lift], psl.obs: [state, rgb_wrist]}
  - {seq.pose_noise_sigma: [0, 0.1], psl.stage_termination: [condition, timeout]}
)");
  EXPECT_EQ(g.cells.size(), 2u * 2u * 2u);
}

TEST(GridExpansion, ExcludeSkipsMatchingCombinations) {
  harness::Grid g = Load(R"(
name: excl
budget: smoke
grid:
  method: [psl, e2e]
  task: [RS-Can, RS-Lift, RS-Door]
  seed: [0]
exclude:
  - {method: e2e, task: RS-Door}
  - {method: psl, task: [RS-Can, RS-Lift]}
)");
  EXPECT_EQ(Describe(g), (std::vector<std::string>{"psl/RS-Door/0", "e2e/RS-Can/0", "e2e/RS-Lift/0"}));
}

TEST(GridExpansion, ExcludeComparesConvertedValues) {
  harness::Grid g = Load(R"(
name: excl2
budget: smoke
fixed: {method: psl, task: RS-Can, seed: 0}
grid: {seq.pose_noise_sigma: [0, 0.1, 0.5]}
exclude: [{seq.pose_noise_sigma: 1e-1}]
)");
  ASSERT_EQ(g.cells.size(), 2u);
  EXPECT_EQ(g.cells[1].params.GetFloat("seq.pose_noise_sigma"), 0.5);
}

TEST(GridExpansion, FixedAppliesOnlyToMethodsThatDeclareTheKey) {
  harness::Grid g = Load(R"(
name: fixedkeys
budget: smoke
grid: {method: [psl, e2e, random], task: [RS-Can], seed: [0]}
fixed:
  psl.obs: rgb_wrist
  rl.batch_size: 64
)");
  ASSERT_EQ(g.cells.size(), 3u);
  EXPECT_EQ(g.cells[0].params.GetString("psl.obs"), "rgb_wrist");
  EXPECT_EQ(g.cells[0].params.GetInt("rl.batch_size"), 64);
  EXPECT_EQ(g.cells[1].params.GetInt("rl.batch_size"), 64);
  EXPECT_FALSE(g.cells[1].params.Has("psl.obs"));
  EXPECT_TRUE(g.cells[2].params.values().empty());
}

TEST(GridExpansion, PerMethodOverridesBeatFixed) {
  harness::Grid g = Load(R"(
name: permethod
budget: quick
grid: {method: [psl, e2e], task: [RS-Can], seed: [0]}
fixed: {rl.batch_size: 64}
methods:
  e2e: {rl.batch_size: 128, e2e.action_repeat: 1, eval_episodes: 50}
)");
  ASSERT_EQ(g.cells.size(), 2u);
  EXPECT_EQ(g.cells[0].params.GetInt("rl.batch_size"), 64);
  EXPECT_EQ(g.cells[0].budget.eval_episodes, 10);
  EXPECT_EQ(g.cells[1].params.GetInt("rl.batch_size"), 128);
  EXPECT_EQ(g.cells[1].params.GetInt("e2e.action_repeat"), 1);
  EXPECT_EQ(g.cells[1].budget.eval_episodes, 50);
}

TEST(GridExpansion, AxisKeyUnusedByAMethodMergesItsDuplicates) {
  // e2e does not declare seq.pose_noise_sigma: its cells are the same for every sigma and appear once.
  harness::Grid g = Load(R"(
name: merge
budget: smoke
grid:
  method: [psl, e2e]
  seq.pose_noise_sigma: [0, 0.1, 0.5]
fixed: {task: RS-Can, seed: 0}
)");
  EXPECT_EQ(Describe(g), (std::vector<std::string>{"psl/RS-Can/0", "psl/RS-Can/0", "psl/RS-Can/0", "e2e/RS-Can/0"}));
  EXPECT_EQ(g.merged_duplicates, 2);
  std::set<std::string> ids;
  for (const auto& c : g.cells) ids.insert(c.id);
  EXPECT_EQ(ids.size(), g.cells.size());
}

TEST(GridExpansion, SeedsFromTheBudget) {
  const char* yaml = R"(
name: seeds
budget: quick
grid: {method: [psl], task: [RS-Can], seed: budget}
)";
  EXPECT_EQ(Describe(Load(yaml)), (std::vector<std::string>{"psl/RS-Can/0", "psl/RS-Can/1", "psl/RS-Can/2"}));
  EXPECT_EQ(Load(yaml, "paper").cells.size(), 7u);
  EXPECT_EQ(Load(yaml, "smoke").cells.size(), 1u);
  EXPECT_EQ(Load(yaml).axes, (std::vector<std::string>{"method", "task", "seed"}));
}

TEST(GridExpansion, NoSeedMeansBudgetSeeds) {
  harness::Grid g = Load("name: noseed\nbudget: quick\nfixed: {method: random, task: RS-Lift}\n");
  EXPECT_EQ(Describe(g), (std::vector<std::string>{"random/RS-Lift/0", "random/RS-Lift/1", "random/RS-Lift/2"}));
}

TEST(GridExpansion, SeedCountAndStart) {
  harness::Grid g = Load(R"(
name: seedcount
budget: quick
grid: {method: [random], task: [RS-Lift], seed: {count: 2, start: 10}}
)");
  EXPECT_EQ(Describe(g), (std::vector<std::string>{"random/RS-Lift/10", "random/RS-Lift/11"}));
}

TEST(GridExpansion, PerMethodSeedsBudgetKey) {
  harness::Grid g = Load(R"(
name: seedsper
budget: quick
grid: {method: [psl, random], task: [RS-Lift], seed: budget}
methods: {random: {seeds: 1}}
)");
  EXPECT_EQ(Describe(g), (std::vector<std::string>{"psl/RS-Lift/0", "psl/RS-Lift/1", "psl/RS-Lift/2", "random/RS-Lift/0"}));
}

TEST(GridExpansion, ExcludeOnBudgetSeeds) {
  harness::Grid g = Load(R"(
name: seedexcl
budget: quick
grid: {method: [psl], task: [RS-Lift, RS-Can], seed: budget}
exclude: [{task: RS-Can, seed: [1, 2]}]
)");
  EXPECT_EQ(Describe(g), (std::vector<std::string>{"psl/RS-Lift/0", "psl/RS-Lift/1", "psl/RS-Lift/2", "psl/RS-Can/0"}));
}

TEST(GridExpansion, ExcludeOnSeedsWhenNoSeedIsGiven) {
  harness::Grid g = Load("name: s\nbudget: quick\nfixed: {method: random, task: RS-Lift}\nexclude: [{seed: 0}]\n");
  EXPECT_EQ(Describe(g), (std::vector<std::string>{"random/RS-Lift/1", "random/RS-Lift/2"}));
}

TEST(GridExpansion, BudgetValuesAndFixedBudgetKeys) {
  harness::Grid g = Load(R"(
name: budgets
budget: quick
fixed: {method: psl, task: RS-Can, seed: 0, train_episodes: 500, cell_timeout_s: 90}
)");
  const methods::Budget& b = g.cells.at(0).budget;
  EXPECT_EQ(b.name, "quick");
  EXPECT_EQ(b.train_episodes, 500);
  EXPECT_EQ(b.eval_every, 50);
  EXPECT_EQ(b.eval_episodes, 10);
  EXPECT_EQ(b.seeds, 3);
  EXPECT_DOUBLE_EQ(b.cell_timeout_s, 90.0);
}

TEST(GridExpansion, BudgetOverrideReplacesPresetAndGridBudgetKeys) {
  harness::Grid g = Load(R"(
name: override
budget: paper
fixed: {method: psl, task: RS-Can, seed: 0, train_episodes: 500}
methods: {psl: {eval_episodes: 50}}
)", "smoke");
  EXPECT_EQ(g.budget_name, "smoke");
  const methods::Budget& b = g.cells.at(0).budget;
  EXPECT_EQ(b.name, "smoke");
  EXPECT_EQ(b.train_episodes, 2);
  EXPECT_EQ(b.eval_episodes, 2);
}

// `make reproduce-table2` passes --budget quick to a quick grid whose per-method train_episodes cut its cost: the
// grid must expand as written, to the same ids as without --budget.
TEST(GridExpansion, BudgetOverrideNamingTheGridsOwnPresetKeepsItsBudgetKeys) {
  const char* yaml = R"(
name: own
budget: quick
fixed: {task: RS-Can, seed: 0, train_episodes: 2000}
grid: {method: [psl, random]}
methods: {psl: {train_episodes: 1000}}
)";
  const harness::Grid as_written = Load(yaml);
  const harness::Grid named = Load(yaml, "quick");
  ASSERT_EQ(named.cells.size(), 2u);
  EXPECT_EQ(named.cells.at(0).budget.train_episodes, 1000);
  EXPECT_EQ(named.cells.at(1).budget.train_episodes, 2000);
  for (size_t i = 0; i < named.cells.size(); ++i) EXPECT_EQ(named.cells[i].id, as_written.cells[i].id);
  const harness::Grid other = Load(yaml, "paper");
  EXPECT_EQ(other.cells.at(0).budget.train_episodes, 10000);
  EXPECT_NE(other.cells.at(0).id, as_written.cells.at(0).id);
}

TEST(GridExpansion, BudgetMayComeFromOverrideOnly) {
  harness::Grid g = Load("name: nobudget\nfixed: {method: random, task: RS-Can, seed: 0}\n", "quick");
  EXPECT_EQ(g.cells.at(0).budget.name, "quick");
}

TEST(GridExpansion, ConvertsValuesToTheirDeclaredTypes) {
  harness::Grid g = Load(R"(
name: types
budget: smoke
fixed: {method: psl, task: RS-Can, seed: 0, seq.pose_noise_sigma: 1, psl.use_llm: true, rl.batch_size: +32}
)");
  const harness::ParamSet& p = g.cells.at(0).params;
  EXPECT_TRUE(std::holds_alternative<double>(p.values().at("seq.pose_noise_sigma")));
  EXPECT_EQ(p.GetFloat("seq.pose_noise_sigma"), 1.0);
  EXPECT_TRUE(p.GetBool("psl.use_llm"));
  EXPECT_EQ(p.GetInt("rl.batch_size"), 32);
}

TEST(GridExpansion, KeepsTheFileText) {
  std::string text = "name: text\nbudget: smoke\nfixed: {method: random, task: RS-Can, seed: 0}\n";
  harness::Grid g = Load(text);
  EXPECT_EQ(g.yaml_text, text);
  EXPECT_EQ(g.path, "exp/test.yaml");
}

}  // namespace
}  // namespace grid_test
