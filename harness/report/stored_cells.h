// Read-only access to one experiment's stored results, for reports (`psl-harness table`). Uses only the public
// schema: experiment_cells (grid membership; the grid's own cell ids count too), cells (identity, status, config
// JSON), curve, episodes (evaluation episode counts) and metrics (fail.* sums). Owner: results.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace harness {

// One evaluation point of a stored cell.
struct StoredPoint {
  int64_t episodes = 0;       // training episodes completed at this evaluation
  double success_rate = 0;    // [0, 1]
};

// One stored cell of an experiment.
struct StoredCell {
  std::string id;
  std::string method;
  std::string task;
  uint64_t seed = 0;
  std::string status;               // pending | running | done | failed | interrupted
  std::string budget;               // config.budget.name
  nlohmann::json config;            // canonical config as stored
  std::vector<StoredPoint> curve;   // ascending in episodes
  int64_t eval_episodes = 0;        // evaluation episodes stored (all evaluation points)
  std::map<std::string, double> failures;  // reason -> sum of the cell's `fail.<reason>` metrics (planners: one
                                           // per failed evaluation episode)
};

// Every cell stored under `experiment` (any budget), and every stored cell whose id is in `grid_ids` (the ids the
// grid expands to: a cell another grid ran is the same cell), with its curve. Throws UsageError when the database
// does not exist or lacks the tables.
std::vector<StoredCell> LoadStoredCells(const std::string& db_path, const std::string& experiment,
                                        const std::vector<std::string>& grid_ids = {});

}  // namespace harness
