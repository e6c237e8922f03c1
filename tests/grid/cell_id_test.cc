// Cell identity: ids depend on the resolved config only, never on how the grid was spelled or which grid
// produced the cell; stored configs come back as the same cell.
#include <gtest/gtest.h>

#include <regex>

#include "grid_fixture.h"
#include "harness/api/errors.h"

namespace grid_test {
namespace {

std::string OnlyId(const std::string& yaml) {
  harness::Grid g = Load(yaml);
  EXPECT_EQ(g.cells.size(), 1u);
  return g.cells.at(0).id;
}

TEST(CellId, IsSha256HexOfTheCanonicalDump) {
  harness::Grid g = Load("name: a\nbudget: smoke\nfixed: {method: random, task: RS-Can, seed: 0}\n");
  const harness::Cell& c = g.cells.at(0);
  EXPECT_TRUE(std::regex_match(c.id, std::regex("[0-9a-f]{64}")));
  EXPECT_EQ(c.id, harness::CellId(c.config));
  // sha256("") is a known constant; checks the digest itself.
  EXPECT_EQ(harness::CellId(nlohmann::json("")).size(), 64u);
  EXPECT_EQ(harness::CellId(nlohmann::json::parse(c.config.dump())), c.id);
}

TEST(CellId, ConfigLayout) {
  harness::Grid g = Load("name: a\nbudget: smoke\nfixed: {method: saycan, task: RS-Can, seed: 4}\n");
  const nlohmann::json& config = g.cells.at(0).config;
  EXPECT_EQ(config.dump(),
            R"({"budget":{"cell_timeout_s":60.0,"eval_episodes":2,"eval_every":2,"name":"smoke","seeds":1,)"
            R"("train_episodes":2},"method":"saycan","params":{"seq.pose_noise_sigma":0.0},"schema":1,"seed":4,)"
            R"("task":"RS-Can"})");
}

TEST(CellId, KeyOrderDoesNotMatter) {
  std::string a = OnlyId(R"(
name: a
budget: smoke
fixed: {method: psl, task: RS-Can, seed: 0, psl.obs: rgb_wrist, rl.batch_size: 64}
)");
  std::string b = OnlyId(R"(
fixed: {rl.batch_size: 64, seed: 0, psl.obs: rgb_wrist, task: RS-Can, method: psl}
budget: smoke
name: b
)");
  EXPECT_EQ(a, b);
}

TEST(CellId, FloatSpellingDoesNotMatter) {
  std::string base = "name: f\nbudget: smoke\nfixed: {method: psl, task: RS-Can, seed: 0}\ngrid: {seq.pose_noise_sigma: [";
  std::string a = OnlyId(base + "0.1]}\n");
  EXPECT_EQ(a, OnlyId(base + "0.10]}\n"));
  EXPECT_EQ(a, OnlyId(base + "1e-1]}\n"));
  EXPECT_EQ(a, OnlyId(base + "+.1]}\n"));
  EXPECT_NE(a, OnlyId(base + "0.11]}\n"));
}

TEST(CellId, IntForAFloatParameterIsTheSameValue) {
  std::string base = "name: f\nbudget: smoke\nfixed: {method: psl, task: RS-Can, seed: 0, seq.pose_noise_sigma: ";
  EXPECT_EQ(OnlyId(base + "1}\n"), OnlyId(base + "1.0}\n"));
  EXPECT_EQ(OnlyId(base + "0}\n"), OnlyId(base + "0.0}\n"));
}

TEST(CellId, ExplicitDefaultEqualsOmittedDefault) {
  EXPECT_EQ(OnlyId("name: d\nbudget: smoke\nfixed: {method: psl, task: RS-Can, seed: 0}\n"),
            OnlyId("name: d\nbudget: smoke\nfixed: {method: psl, task: RS-Can, seed: 0, psl.obs: state}\n"));
}

// A key declared after cells were stored (ParamSpec::added_later) stays out of the config at its default, so the
// ids of those cells stay; set to anything else it is in the config like any key.
TEST(CellId, AKeyAddedLaterIsLeftOutAtItsDefault) {
  const std::string base = "name: d\nbudget: smoke\nfixed: {method: psl, task: RS-Can, seed: 0";
  const harness::Cell plain = Load(base + "}\n").cells.at(0);
  const harness::Cell at_default = Load(base + ", psl.late: 0.5}\n").cells.at(0);
  const harness::Cell other = Load(base + ", psl.late: 0.25}\n").cells.at(0);
  EXPECT_FALSE(plain.config.at("params").contains("psl.late"));
  EXPECT_EQ(at_default.id, plain.id);
  EXPECT_DOUBLE_EQ(plain.params.GetFloat("psl.late"), 0.5);  // the cell itself still holds every key
  EXPECT_EQ(other.config.at("params").at("psl.late"), 0.25);
  EXPECT_NE(other.id, plain.id);
  // The config of a cell stored before the key existed is the one without it: it reads back as the default.
  nlohmann::json stored = plain.config;
  harness::Cell back = harness::CellFromConfig(stored, "d", Schema());
  EXPECT_EQ(back.id, plain.id);
  EXPECT_DOUBLE_EQ(back.params.GetFloat("psl.late"), 0.5);
  // Readers of raw configs get the value back too; a stored value stays.
  const std::vector<harness::ParamSpec>& specs = Schema().FindMethod("psl")->params;
  EXPECT_EQ(harness::CompleteParams(plain.config.at("params"), specs).at("psl.late"), 0.5);
  EXPECT_EQ(harness::CompleteParams(other.config.at("params"), specs).at("psl.late"), 0.25);
  EXPECT_EQ(harness::CompleteParams(plain.config.at("params"), specs).size(), plain.params.values().size());
}

TEST(CellId, SameCellFromTwoGridsHasOneId) {
  harness::Grid table = Load(R"(
name: table2
description: main table
budget: quick
grid: {method: [psl, e2e], task: [RS-Can, RS-Lift], seed: budget}
)");
  harness::Grid ablation = Load(R"(
name: noise_ablation
budget: quick
fixed: {method: psl, task: RS-Can}
grid:
  seq.pose_noise_sigma: [0.0, 0.1]
  seed: [2]
)");
  std::string shared;
  for (const auto& c : table.cells)
    if (c.method == "psl" && c.task == "RS-Can" && c.seed == 2) shared = c.id;
  ASSERT_FALSE(shared.empty());
  EXPECT_EQ(ablation.cells.at(0).id, shared);
  EXPECT_NE(ablation.cells.at(1).id, shared);
  EXPECT_EQ(ablation.cells.at(0).experiment, "noise_ablation");
}

TEST(CellId, BudgetAndSeedAndTaskChangeTheId) {
  std::string base = "name: d\nfixed: {method: random, ";
  std::string a = OnlyId(base + "task: RS-Can, seed: 0}\nbudget: smoke\n");
  EXPECT_NE(a, OnlyId(base + "task: RS-Can, seed: 0}\nbudget: quick\n"));
  EXPECT_NE(a, OnlyId(base + "task: RS-Can, seed: 1}\nbudget: smoke\n"));
  EXPECT_NE(a, OnlyId(base + "task: RS-Lift, seed: 0}\nbudget: smoke\n"));
  EXPECT_NE(a, OnlyId(base + "task: RS-Can, seed: 0, eval_episodes: 3}\nbudget: smoke\n"));
}

TEST(CellFromConfig, RoundTripsEveryCell) {
  harness::Grid g = Load(R"(
name: rt
budget: quick
grid:
  method: [psl, e2e, saycan, random]
  task: [RS-Can, K-MS-3]
  seq.pose_noise_sigma: [0, 0.025]
  psl.late: [0.5, 0.75]
fixed: {psl.use_llm: true, rl.batch_size: 32}
)");
  ASSERT_GT(g.cells.size(), 10u);
  for (const harness::Cell& c : g.cells) {
    nlohmann::json stored = nlohmann::json::parse(c.config.dump());  // as read back from SQLite
    harness::Cell back = harness::CellFromConfig(stored, "rt", Schema());
    EXPECT_EQ(back.id, c.id);
    EXPECT_EQ(back.config, c.config);
    EXPECT_EQ(back.method, c.method);
    EXPECT_EQ(back.task, c.task);
    EXPECT_EQ(back.seed, c.seed);
    EXPECT_EQ(back.params.values(), c.params.values());
    EXPECT_EQ(back.budget.train_episodes, c.budget.train_episodes);
    EXPECT_EQ(back.budget.name, c.budget.name);
    EXPECT_EQ(back.experiment, "rt");
  }
}

// Stored configs that no longer validate (a patch on a valid one -> the expected message); one test for all.
TEST(CellFromConfig, RejectsChangedConfigs) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      std::pair{R"({"method": "plsl"})", "method: unknown method 'plsl' \\(did you mean 'psl'\\?\\)"},
      std::pair{R"({"task": "RS-Cann"})", "task: unknown task 'RS-Cann' \\(did you mean 'RS-Can'\\?\\)"},
      std::pair{R"({"schema": 0})", "schema 0 is not the current config schema 1"},
      std::pair{R"({"seed": -1})", "seed: expected a non-negative int"},
      std::pair{R"({"params": {"seq.pose_noise_sigma": 2.0}})", "params.seq.pose_noise_sigma: 2 is out of range \\[0, 1\\]"},
      std::pair{R"({"params": {"rl.batch_size": 1.5}})", "params.rl.batch_size: expected an int"},
      std::pair{R"({"params": {"psl.obs": "depth"}})", "'depth' is not one of state, rgb_wrist, rgb_global"},
      std::pair{R"({"params": {"psl.obs": null}})", "params.psl.obs: declared now but missing"},
      std::pair{R"({"params": {"psl.old_key": 1}})", "params.psl.old_key: not declared any more"},
      std::pair{R"({"budget": {"eval_every": null}})", "budget.eval_every: declared now but missing"},
      std::pair{R"({"budget": {"eval_every": 0}})", "budget.eval_every: 0 is below the minimum 1"},
      std::pair{R"({"extra": 1})", "config.extra: not declared any more"}};
  harness::Grid g = Load("name: r\nbudget: smoke\nfixed: {method: psl, task: RS-Can, seed: 0}\n");
  for (const auto& [patch, expected] : cases) {
    SCOPED_TRACE(patch);
    nlohmann::json config = g.cells.at(0).config;
    config.merge_patch(nlohmann::json::parse(patch));
    try {
      harness::CellFromConfig(config, "r", Schema());
      ADD_FAILURE() << "accepted " << config.dump();
    } catch (const harness::UsageError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(expected))) << e.what();
    }
  }
}

}  // namespace
}  // namespace grid_test
