// Budgets: how much work one cell does (episodes, evaluations, seeds, wall-clock limit). The keys are fixed
// here, in C++, because each maps onto a field of methods::Budget; experiments/budgets.yaml only names presets
// (smoke, quick, paper) that give every key a value. Grids pick a preset with `budget:` and may refine keys
// under `fixed:` or per method. Owner: the grid module.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/api/param_table.h"
#include "harness/api/params.h"
#include "methods/method.h"

namespace harness {

// The one declaration of every budget key: a ParamTable over methods::Budget (every field but `name`), keys
// without a prefix, in a fixed order.
const ParamTable<methods::Budget>& BudgetTable();
// The defaults `psl-harness params budget` shows. Every preset sets every key, so no cell ever gets them; they
// are methods::Budget{} except eval_every and eval_episodes (1, not 0, so that each lies in its key's range).
methods::Budget ShownBudgetDefaults();
// Every budget key as a ParamSpec (int or float, inclusive minimum, doc), in the table's order.
const std::vector<ParamSpec>& BudgetKeys();
// nullptr when `name` is not a budget key.
const ParamSpec* FindBudgetKey(const std::string& name);
// Names of all budget keys, in declaration order.
std::vector<std::string> BudgetKeyNames();

// Reads or writes one key of `budget`; `value` must already have the key's declared type.
void SetBudgetValue(const std::string& key, const ParamValue& value, methods::Budget* budget);
ParamValue GetBudgetValue(const methods::Budget& budget, const std::string& key);

// {"name": ..., <every budget key>: value}; the "budget" part of a cell config.
nlohmann::json BudgetToJson(const methods::Budget& budget);

// The presets of one budgets file.
struct BudgetPresets {
  std::string path;                                // file they came from
  std::map<std::string, methods::Budget> presets;  // name -> budget (name field filled in)
  std::map<std::string, std::string> docs;         // name -> one-line description
};

// Loads and validates a budgets file: every preset must set every budget key, with its declared type and
// range. Throws UsageError "FILE:LINE: KEY: what is wrong".
BudgetPresets LoadBudgets(const std::string& path);
BudgetPresets ParseBudgets(const std::string& yaml_text, const std::string& path);

// budgets.yaml next to the grid file `grid_path`, else the project's experiments/budgets.yaml; throws UsageError if neither exists.
std::string DefaultBudgetsPath(const std::string& grid_path);

}  // namespace harness
