// The model behind `psl-harness table`: the paper's layout (methods as rows, tasks or one ablation axis as
// columns) filled with our per-seed results and the paper's printed numbers. Pure: it reads nothing itself.
// Owner: results.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/grid/grid.h"
#include "harness/report/paper.h"
#include "harness/report/setting.h"
#include "harness/report/stored_cells.h"

namespace harness {

// Mean and spread of one number per seed.
struct SeedSummary {
  int n = 0;         // seeds with a value
  double mean = 0;
  double std = 0;    // sample standard deviation (n - 1); 0 when n < 2
};
SeedSummary Summarize(const std::vector<double>& values);

// One (row, column) of the table.
struct TableEntry {
  int expected = 0;            // cells of the grid that fall here (0: the project does not run this)
  int finished = 0;            // of those, stored with at least one evaluation point
  int failed = 0;              // of those, stored with status "failed" and no evaluation point
  int done_empty = 0;          // of those, stored as "done" but with no evaluation point (a method or resume bug)
  SeedSummary final_success;   // FinalSuccess of each finished cell (the headline)
  SeedSummary max_success;     // maximum over each finished cell's evaluation points (what the official code logs)
  std::optional<PaperNumber> paper;
  int64_t eval_episodes = 0;                // evaluation episodes of the finished cells, pooled over seeds
  std::map<std::string, double> failures;   // reason -> fail.<reason> count over the finished cells
  std::vector<std::string> finished_ids;    // the finished cells, in grid order (seeds ascending)
};

struct TableRow {
  std::string label;                           // the paper's row name when it prints this row, else ours
  std::string method;
  std::map<std::string, std::string> setting;  // row-defining parameter values (normalized text)
};

struct ResultTable {
  std::string grid_name;
  std::string description;
  methods::Budget budget;                       // of the grid's cells (after --budget)
  bool budget_differs = false;                  // the cells' training or evaluation schedules differ (per method)
  std::string column_key;                       // "task", or the parameter key whose values are the columns
  std::vector<std::string> columns;
  std::vector<TableRow> rows;
  std::vector<std::vector<TableEntry>> entries; // [row][column]
  std::vector<std::string> paper_titles;        // one per paper table shown
  std::vector<std::string> notes;               // stale or unmatched cells, dropped paper numbers
  std::vector<MethodSetting> settings;          // per method of the grid, from its cells' configs (row order)
};

// A parameter value as comparable text: numbers in shortest round-trip form ("0.1", "0"), others as is.
// A cell's headline number: the mean success rate of its last kFinalPoints evaluation points (all of them when
// it has fewer; a planner has one), so one noisy evaluation of 10 episodes does not decide it.
constexpr size_t kFinalPoints = 3;
double FinalSuccess(const std::vector<StoredPoint>& curve);

std::string NormalizeText(const std::string& text);
std::string NormalizeValue(const ParamValue& value);

// Lays out the table. Columns are the grid's tasks (plus the paper's), unless the grid has one task that is
// also the paper's only task and sweeps a parameter: then that parameter's values are the columns (Table 3).
// Rows are methods plus the values of the other swept parameters. Paper rows or columns the grid does not
// run stay in the table with no results of ours. `settings` describe each method from the recorded configs of
// its stored cells (the grid's own config for a cell not stored yet: the same text, as the id is its hash).
ResultTable BuildTable(const Grid& grid, const std::vector<StoredCell>& stored, const std::vector<PaperTable>& paper);

}  // namespace harness
