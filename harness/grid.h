// Grids: a YAML file in experiments/ expands into cells (method x task x seed x parameter axes).
// Owner: the grid module (grid.cc, cell_id.cc, budgets.cc). Used by the scheduler, worker, status, table and plots.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/params.h"
#include "methods/method.h"

namespace harness {

// Bumped whenever the meaning of a resolved config changes; part of every cell id.
constexpr int kConfigSchemaVersion = 1;

// One fully resolved unit of work.
//   config = {"schema": 1, "method": "psl", "task": "RS-Can", "seed": 0,
//             "params": {"seq.pose_noise_sigma": 0.01, ...every declared key of the method...},
//             "budget": {"name": "quick", "train_episodes": ..., "eval_every": ..., ...}}
// id = hex sha256 of config.dump() (nlohmann's dump sorts keys; floats print in shortest round-trip form;
// values are converted to their declared type first, so `0.10`, `0.1` and `1e-1` give the same id).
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
  std::vector<Cell> cells;    // in expansion order; cell.index == position
};

// Filters from `--filter method=psl,task=RS-*` (glob on method, task, seed or any dotted key).
struct CellFilter {
  std::vector<std::pair<std::string, std::string>> terms;  // key, glob pattern
};
CellFilter ParseCellFilter(const std::string& text);  // throws UsageError on bad syntax
bool Matches(const CellFilter& filter, const Cell& cell);

// Loads, validates and expands a grid. Throws harness::UsageError (harness/cli.h) with a message of the form
// "experiments/x.yaml:12: grid.seq.pose_nose_sigma: unknown parameter (did you mean 'seq.pose_noise_sigma'?)".
// budgets_path defaults to experiments/budgets.yaml next to the grid.
Grid LoadGrid(const std::string& path, const std::optional<std::string>& budget_override = std::nullopt,
              const std::optional<std::string>& budgets_path = std::nullopt);

// Rebuilds a Cell from a stored config JSON (worker side); throws if the config no longer validates.
Cell CellFromConfig(const nlohmann::json& config, const std::string& experiment);

// sha256 hex of the canonical dump of `config`.
std::string CellId(const nlohmann::json& config);

}  // namespace harness
