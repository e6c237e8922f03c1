// Malformed grids: each is rejected with a UsageError naming the file, the line and the key, and saying what
// is wrong (with the nearest valid name for a typo).
#include <gtest/gtest.h>

#include <regex>

#include "grid_fixture.h"
#include "harness/api/errors.h"

namespace grid_test {
namespace {

struct Malformed {
  std::string name;
  std::string yaml;
  std::string expected;  // regex searched in the message
  std::optional<std::string> budget_override = std::nullopt;
};

const char* kHead = "name: bad\nbudget: smoke\n";  // lines 1-2

// One test over all cases: each ctest entry is a process, and this binary links the whole harness.
const std::vector<Malformed> kCases = {
    Malformed{"UnknownParameterTypo",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid:\n  seq.pose_nose_sigma: [0, 0.1]\n",
              R"(^exp/test\.yaml:5: grid\.seq\.pose_nose_sigma: unknown parameter \(did you mean 'seq\.pose_noise_sigma'\?\))"},
    Malformed{"UnknownParameterNoSuggestion",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can, zzz.qqq: 1}\n",
              R"(^exp/test\.yaml:3: fixed\.zzz\.qqq: unknown parameter$)"},
    Malformed{"KeyOfAMethodNotInTheGrid",
              std::string(kHead) + "fixed: {method: random, task: RS-Can}\ngrid:\n  rl.batch_size: [64]\n",
              R"(^exp/test\.yaml:5: grid\.rl\.batch_size: declared only by e2e, psl, which this grid does not run)"},
    Malformed{"WrongTypeFloatForInt",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid:\n  rl.batch_size: [64,\n    1.5]\n",
              R"(^exp/test\.yaml:6: grid\.rl\.batch_size: expected an int, got the float 1\.5)"},
    Malformed{"QuotedStringForBool",
              std::string(kHead) + "fixed:\n  method: psl\n  task: RS-Can\n  psl.use_llm: \"true\"\n",
              R"(^exp/test\.yaml:6: fixed\.psl\.use_llm: expected a bool, got the quoted string "true")"},
    Malformed{"QuotedNumberForFloat",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid: {seq.pose_noise_sigma: ['0.1']}\n",
              R"(^exp/test\.yaml:4: grid\.seq\.pose_noise_sigma: expected a float, got the quoted string "0\.1")"},
    Malformed{"OutOfRange",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid:\n  seq.pose_noise_sigma:\n    - 0.1\n    - 1.5\n",
              R"(^exp/test\.yaml:7: grid\.seq\.pose_noise_sigma: 1\.5 is out of range \[0, 1\])"},
    Malformed{"NotOneOfTheChoices",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can, psl.obs: rgb_wirst}\n",
              R"(^exp/test\.yaml:3: fixed\.psl\.obs: 'rgb_wirst' is not one of state, rgb_wrist, rgb_global \(did you mean 'rgb_wrist'\?\))"},
    Malformed{"UnknownTask",
              std::string(kHead) + "grid:\n  method: [psl]\n  task: [RS-Can, RS-Lfit]\n",
              R"(^exp/test\.yaml:5: grid\.task: unknown task 'RS-Lfit' \(did you mean 'RS-Lift'\?\))"},
    Malformed{"UnknownMethod",
              std::string(kHead) + "grid:\n  method: [psl, e2ee]\n  task: [RS-Can]\n",
              R"(^exp/test\.yaml:4: grid\.method: unknown method 'e2ee' \(did you mean 'e2e'\?\); registered: e2e, psl, random, saycan)"},
    Malformed{"EmptyAxis",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid:\n  seq.pose_noise_sigma: []\n",
              R"(^exp/test\.yaml:5: grid\.seq\.pose_noise_sigma: empty axis)"},
    Malformed{"DuplicatedAxisKey",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid:\n  psl.obs: [state]\n  psl.obs: [rgb_wrist]\n",
              R"(^exp/test\.yaml:6: grid\.psl\.obs: duplicated key \(first at line 5\))"},
    Malformed{"DuplicatedAxisValueBySpelling",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid:\n  seq.pose_noise_sigma: [0.1, 0.5,\n     1e-1]\n",
              R"(^exp/test\.yaml:6: grid\.seq\.pose_noise_sigma: duplicated value 0\.1 \(also at line 5\))"},
    Malformed{"KeyOnBothGridAndFixed",
              std::string(kHead) + "grid:\n  method: [psl]\n  task: [RS-Can]\nfixed:\n  task: RS-Lift\n",
              R"(^exp/test\.yaml:7: fixed\.task: also set as grid\.task at line 5)"},
    Malformed{"KeyOnBothGridAndZip",
              std::string(kHead) + "grid: {method: [psl], task: [RS-Can]}\nzip:\n  task: [RS-Lift]\n  psl.obs: [state]\n",
              R"(^exp/test\.yaml:5: zip\.task: also set as grid\.task at line 3)"},
    Malformed{"ZipLengthsDiffer",
              std::string(kHead) + "fixed: {method: psl}\nzip:\n  task: [RS-Can, RS-Lift]\n  psl.obs: [state]\n",
              R"(^exp/test\.yaml:6: zip\.psl\.obs: has 1 values but task has 2)"},
    Malformed{"ZipRepeatsAPosition",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\nzip:\n  rl.batch_size: [64, 128, 64]\n  psl.use_llm: [true, true, true]\n",
              R"(^exp/test\.yaml:5: zip\.rl\.batch_size: zip position 3 repeats position 1 \(also at line 5\))"},
    Malformed{"YamlSyntaxError",
              std::string(kHead) + "grid:\n  method: [psl, e2e\n  task: [RS-Can]\n",
              R"(^exp/test\.yaml:\d+:\d+: YAML syntax error: )"},
    Malformed{"MissingName",
              "budget: smoke\nfixed: {method: psl, task: RS-Can}\n",
              R"(^exp/test\.yaml:1: name: missing)"},
    Malformed{"UnknownTopLevelKey",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\nexclued: []\n",
              R"(^exp/test\.yaml:4: exclued: unknown top-level key \(did you mean 'exclude'\?\))"},
    Malformed{"UnknownBudgetPreset",
              "name: bad\nbudget: quik\nfixed: {method: psl, task: RS-Can}\n",
              R"(^exp/test\.yaml:2: budget: unknown budget preset 'quik' \(did you mean 'quick'\?\); presets in exp/budgets\.yaml: paper, quick, smoke)"},
    Malformed{"UnknownBudgetOverride",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\n",
              R"(^--budget: unknown budget preset 'papr' \(did you mean 'paper'\?\))", "papr"},
    Malformed{"UnknownBudgetKeyTypo",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can, train_epsiodes: 10}\n",
              R"(^exp/test\.yaml:3: fixed\.train_epsiodes: unknown key \(did you mean 'train_episodes'\?\))"},
    Malformed{"BudgetKeyOutOfRange",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\nmethods:\n  psl: {eval_every: 0}\n",
              R"(^exp/test\.yaml:5: methods\.psl\.eval_every: 0 is below the minimum 1)"},
    Malformed{"BudgetKeyAsAxis",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid: {train_episodes: [1, 2]}\n",
              R"(^exp/test\.yaml:4: grid\.train_episodes: a budget key cannot be an axis)"},
    Malformed{"MissingMethod",
              std::string(kHead) + "grid: {task: [RS-Can]}\n",
              R"(^exp/test\.yaml:1: method: missing)"},
    Malformed{"MissingTask",
              std::string(kHead) + "grid: {method: [psl]}\n",
              R"(^exp/test\.yaml:1: task: missing)"},
    Malformed{"PerMethodKeyTheMethodDoesNotDeclare",
              std::string(kHead) + "grid: {method: [psl, e2e], task: [RS-Can]}\nmethods:\n  e2e:\n    psl.obs: state\n",
              R"(^exp/test\.yaml:6: methods\.e2e\.psl\.obs: method 'e2e' does not declare this parameter \(declared by psl\))"},
    Malformed{"PerMethodForAMethodNotInTheGrid",
              std::string(kHead) + "grid: {method: [psl], task: [RS-Can]}\nmethods:\n  saycan: {seq.pose_noise_sigma: 0.1}\n",
              R"(^exp/test\.yaml:5: methods\.saycan: is not a method of this grid; methods here: psl)"},
    Malformed{"PerMethodOverrideOfAnAxis",
              std::string(kHead) + "grid: {method: [psl], task: [RS-Can], psl.obs: [state, rgb_wrist]}\nmethods:\n  psl: {psl.obs: state}\n",
              R"(^exp/test\.yaml:5: methods\.psl\.psl\.obs: is also the axis grid\.psl\.obs \(line 3\))"},
    Malformed{"ExcludeOnAKeyThatIsNotAnAxis",
              std::string(kHead) + "grid: {method: [psl], task: [RS-Can, RS-Lift]}\nexclude:\n  - {tsak: RS-Can}\n",
              R"(^exp/test\.yaml:5: exclude\[0\]\.tsak: not an axis of this grid \(did you mean 'task'\?\))"},
    Malformed{"ExcludeValueNotOnTheAxis",
              std::string(kHead) + "grid: {method: [psl], task: [RS-Can, RS-Lift]}\nexclude:\n  - {task: RS-Door}\n",
              R"(^exp/test\.yaml:5: exclude\[0\]\.task: RS-Door is not a value of grid\.task \(values: RS-Can, RS-Lift\))"},
    Malformed{"EverythingExcluded",
              std::string(kHead) + "grid: {method: [psl], task: [RS-Can]}\nexclude:\n  - {task: RS-Can}\n",
              R"(^exp/test\.yaml:1: exclude: every combination is excluded)"},
    Malformed{"AxisIsAScalar",
              std::string(kHead) + "fixed: {method: psl}\ngrid:\n  task: RS-Can\n",
              R"(^exp/test\.yaml:5: grid\.task: an axis must be a list of values)"},
    Malformed{"FixedIsAList",
              std::string(kHead) + "fixed:\n  method: psl\n  task: [RS-Can]\n",
              R"(^exp/test\.yaml:5: fixed\.task: a fixed value must be a single value)"},
    Malformed{"NestedMapInsteadOfDottedKey",
              std::string(kHead) + "fixed: {method: psl, task: RS-Can}\ngrid:\n  seq: {pose_noise_sigma: [0.1]}\n",
              R"(^exp/test\.yaml:5: grid\.seq: nested maps are not supported; write dotted keys)"},
    Malformed{"NegativeSeed",
              std::string(kHead) + "grid: {method: [psl], task: [RS-Can], seed: [0, -1]}\n",
              R"(^exp/test\.yaml:3: grid\.seed: -1 is below the minimum 0)"},
    Malformed{"BadSeedOption",
              std::string(kHead) + "grid: {method: [psl], task: [RS-Can], seed: {cout: 3}}\n",
              R"(^exp/test\.yaml:3: grid\.seed\.cout: unknown seed option \(did you mean 'count'\?\))"},
    Malformed{"MissingValue",
              std::string(kHead) + "fixed:\n  method: psl\n  task: RS-Can\n  rl.batch_size:\n",
              R"(^exp/test\.yaml:6: fixed\.rl\.batch_size: missing value)"},
    Malformed{"BadGridName",
              "name: my grid\nbudget: smoke\nfixed: {method: psl, task: RS-Can}\n",
              R"(^exp/test\.yaml:1: name: 'my grid' is not a valid grid name)"},
    Malformed{"MissingBudget",
              "name: nob\nfixed: {method: psl, task: RS-Can}\n",
              R"(^exp/test\.yaml:1: budget: missing: name a preset \(paper, quick, smoke\) or pass --budget)"},
};

TEST(MalformedGrid, EachIsRejectedWithFileLineAndKey) {
  ASSERT_GE(kCases.size(), 15u);
  for (const Malformed& m : kCases) {
    SCOPED_TRACE(m.name);
    try {
      harness::Grid g = Load(m.yaml, m.budget_override);
      ADD_FAILURE() << "accepted; " << g.cells.size() << " cells";
    } catch (const harness::UsageError& e) {
      RecordProperty(m.name, e.what());  // visible with --gtest_output=xml
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(m.expected))) << "message: " << e.what();
    }
  }
}

TEST(MalformedGridFile, MissingFileIsAUsageError) {
  EXPECT_THROW(harness::LoadGrid("/nonexistent/grid.yaml", std::nullopt, "/nonexistent/budgets.yaml", Schema()),
               harness::UsageError);
}

}  // namespace
}  // namespace grid_test
