// Grids: a YAML file in experiments/ expands into cells (method x task x seed x parameter axes).
// Owner: the grid module (harness/grid/). Used by the scheduler, worker, status, table and plots. The grid
// schema, with a full example, is in harness/README.md (section "Grids").
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/grid/budgets.h"
#include "harness/api/params.h"
#include "methods/method.h"

namespace harness {

// Bumped whenever the meaning of a resolved config changes; part of every cell id.
constexpr int kConfigSchemaVersion = 1;

// One fully resolved unit of work.
//   config = {"schema": 1, "method": "psl", "task": "RS-Can", "seed": 0,
//             "params": {"seq.pose_noise_sigma": 0.01, ...every declared key of the method...},
//             "budget": {"name": "quick", "train_episodes": ..., "eval_every": ..., ...every budget key...}}
// id = hex sha256 of config.dump() (nlohmann's dump sorts keys; floats print in shortest round-trip form;
// values are converted to their declared type first, so `0.10`, `0.1` and `1e-1` give the same id).
// The experiment name is not part of the config: the same cell reached from two grids has one id.
struct Cell {
  std::string id;             // 64 hex chars
  int index = 0;              // position in the grid's expansion order (Slurm array index)
  std::string experiment;     // grid name
  std::string method;
  std::string task;
  uint64_t seed = 0;
  ParamSet params;            // every declared parameter of the method, defaults filled in
  methods::Budget budget;
  nlohmann::json config;      // canonical resolved config (see above)
};

struct Grid {
  std::string path;           // file it was loaded from
  std::string name;
  std::string description;
  std::string budget_name;    // after --budget override
  std::string yaml_text;      // the file's text, stored with the experiment
  std::vector<std::string> axes;  // keys that vary, in file order (grid: axes, then zip: keys; "seed" when
                                  // seeds come from `seed: budget`/{count: N} or no seed is given)
  std::vector<Cell> cells;    // in expansion order; cell.index == position; ids are unique
  int merged_duplicates = 0;  // combinations that resolved to an earlier cell (e.g. a method that does not
                              // declare an axis's key) and were dropped
  // Per method of the grid, every declared parameter at its default: `table` stands a paper row that names no
  // value of a swept key beside the cells at that key's default.
  std::map<std::string, ParamSet> method_defaults;
};

// What a grid is validated against: the methods and tasks that exist. The default is the real registries;
// tests pass a fixture.
struct GridSchema {
  std::vector<methods::MethodInfo> methods;
  std::vector<std::string> tasks;
  // Why a task name's '@' options are invalid ("" = valid; envs::TaskOptionError); unset: names with options are
  // unknown tasks.
  std::function<std::string(const std::string&)> task_options;
  const methods::MethodInfo* FindMethod(const std::string& name) const;
  std::vector<std::string> MethodNames() const;
  // "" when `name` is a task (a registered name, optionally with valid options), else the error message.
  std::string TaskError(const std::string& name) const;
};
// methods::Methods() and envs::TaskNames().
GridSchema RegistrySchema();

// Filters from `--filter method=psl,task=RS-*` (glob on method, task, seed, any dotted key or budget key).
// Terms with different keys must all match; several terms with the same key match if any does.
// A pattern may list alternatives with '|': `task=RS-Can|RS-Lift`.
struct CellFilter {
  std::vector<std::pair<std::string, std::string>> terms;  // key, glob pattern
};
CellFilter ParseCellFilter(const std::string& text);  // throws UsageError on bad syntax
bool Matches(const CellFilter& filter, const Cell& cell);
// Throws UsageError when a filter key is found in no cell of `grid` (a typo would otherwise select nothing).
void CheckFilterKeys(const CellFilter& filter, const Grid& grid);

// Loads, validates and expands a grid. Throws harness::UsageError (harness/cli.h) with a message of the form
// "experiments/x.yaml:12: grid.seq.pose_nose_sigma: unknown parameter (did you mean 'seq.pose_noise_sigma'?)".
// budgets_path defaults to budgets.yaml next to the grid. budget_override (`--budget`) replaces the grid's
// whole budget: its preset and the budget keys it sets under `fixed:` or per method.
Grid LoadGrid(const std::string& path, const std::optional<std::string>& budget_override = std::nullopt,
              const std::optional<std::string>& budgets_path = std::nullopt);
Grid LoadGrid(const std::string& path, const std::optional<std::string>& budget_override,
              const std::optional<std::string>& budgets_path, const GridSchema& schema);
// Same, from text already in memory; `path` is only used in messages and Grid::path.
Grid LoadGridText(const std::string& yaml_text, const std::string& path, const BudgetPresets& budgets,
                  const GridSchema& schema, const std::optional<std::string>& budget_override = std::nullopt);

// Rebuilds a Cell from a stored config JSON (worker side); throws UsageError if the config no longer
// validates (unknown method or task, a parameter added, removed or out of range, a budget key missing).
// The returned cell's index is 0.
Cell CellFromConfig(const nlohmann::json& config, const std::string& experiment);
Cell CellFromConfig(const nlohmann::json& config, const std::string& experiment, const GridSchema& schema);

// A parameter value as a cell config's JSON holds it.
nlohmann::json ParamValueToJson(const ParamValue& value);

// A stored config's `params` with the keys added later (ParamSpec::added_later among `specs`) that it leaves out at
// their default filled in: every value the cell ran with. For readers of raw configs (the table legend).
nlohmann::json CompleteParams(const nlohmann::json& params, const std::vector<ParamSpec>& specs);

// sha256 hex of the canonical dump of `config`.
std::string CellId(const nlohmann::json& config);

// The canonical config of a resolved cell (fills nothing in: `params` must hold every declared key). A key of
// `specs` added later (ParamSpec::added_later) is left out while it holds its default.
nlohmann::json CellConfig(const std::string& method, const std::string& task, uint64_t seed, const ParamSet& params,
                          const methods::Budget& budget, const std::vector<ParamSpec>& specs);

}  // namespace harness
