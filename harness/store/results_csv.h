// The committed-results format: one folder of CSV files per grid, written by `psl-harness export GRID` and read
// by `psl-harness import DIR` (export_csv.h, import_csv.h). The format, file by file and column by column, is in
// harness/README.md ("Results as CSV"). This header holds what both sides share: the files and their columns,
// and one cell's rows as the CSV holds them, read from or written to a store.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "harness/store/csv.h"
#include "harness/store/store.h"

namespace harness {

// Bumped when a file, a column or a column's meaning changes; written to manifest.csv, checked by import.
constexpr int kResultsFormatVersion = 1;

// Metric keys under this prefix hold the training-episode aggregates of a cell whose training episodes are
// not in the store (it was imported); export writes them to train_intervals.csv, not to metrics.csv.
inline constexpr char kTrainIntervalPrefix[] = "train_interval.";

enum class ColumnType { kInt, kReal, kText };

struct CsvColumn {
  std::string name;        // the CSV header and, for the store's own columns, the SQLite column name
  ColumnType type = ColumnType::kText;
  bool nullable = true;    // false: an empty field is an error
  bool membership = false; // cells.csv: a column of experiment_cells (cell_index, registered_at), not of cells
};

// One file of the folder. `columns` come after the `cell` column (the cell's row number in cells.csv) in
// every file but manifest.csv and experiment.csv.
struct ResultFile {
  std::string name;        // "curve.csv"
  std::vector<CsvColumn> columns;
  bool per_cell = true;    // starts with the `cell` column
};

const ResultFile& ManifestFile();        // key, value
const ResultFile& ExperimentFile();      // the experiments row
const ResultFile& CellsFile();           // the cells row and the grid membership of each cell
const ResultFile& CurveFile();           // curve points
const ResultFile& EvalEpisodesFile();    // evaluation episodes
const ResultFile& TrainIntervalsFile();  // training episodes, summed per evaluation interval
// metrics.csv is wide: `cell`, `step`, then one column per metric key (real; empty: no such row; nan: NULL).
inline constexpr char kMetricsFileName[] = "metrics.csv";

// A value of the store: NULL, an integer, a real or a text.
using DbValue = std::variant<std::monostate, int64_t, double, std::string>;
using DbRow = std::vector<DbValue>;

// The field that represents `value` in a column of `type` (reals in shortest round-trip form).
CsvField FormatValue(const DbValue& value);
// Parses a field of `column`; throws UsageError "WHERE: column COLUMN: what is wrong". For reals, "nan" is NULL.
DbValue ParseValue(const CsvField& field, const CsvColumn& column, const std::string& where);
// For messages: "NULL", "12", "0.25", the text.
std::string ValueText(const DbValue& value);

// One cell of one experiment as the CSV holds it.
struct CellResults {
  DbRow row;                      // the cells columns of CellsFile(), in file order
  DbRow membership;               // its membership columns (cell_index, registered_at)
  std::vector<DbRow> curve;       // CurveFile() columns, ascending episodes
  std::vector<DbRow> eval_episodes;    // EvalEpisodesFile() columns, ascending ep_index
  std::vector<DbRow> train_intervals;  // TrainIntervalsFile() columns, ascending episodes_from
  std::map<std::pair<std::string, int64_t>, DbValue> metrics;  // (key, step) -> value, no train_interval.* keys

  const DbValue& Field(const std::string& name) const;  // a cells column of `row`, by name
  const std::string& id() const;
  const std::string& status() const;
  bool operator==(const CellResults& other) const = default;
  // Equal but for the membership (two stores may have registered the grid at other times).
  bool SameCell(const CellResults& other) const;
};

// The first difference between two cells' results ("curve row 3 (episodes 600): success_rate 0.5 vs 0.6"),
// or "" when equal; for conflict messages.
std::string FirstDifference(const CellResults& ours, const CellResults& theirs);

// The experiments row of `name` (ExperimentFile() columns); nullopt when missing.
std::optional<DbRow> ReadExperimentRow(Store& store, const std::string& name);
// Inserts the experiments row unless the store has one of that name (the store's own stays as it is).
void AddExperimentRow(Store& store, const DbRow& row);

// Reads cell `id` and its membership in `experiment` from the store; nullopt when the cell is missing, an empty
// `membership` when the cell is not a member of `experiment`. Training episodes are summed per evaluation interval (eval_every of the cell's budget), or taken
// from train_interval.* metrics when the cell has no training episodes. Throws std::runtime_error on data the
// format cannot hold (an episode phase other than train or eval, a malformed config).
std::optional<CellResults> ReadCellResults(Store& store, const std::string& experiment, const std::string& id);

// Writes one cell into the store inside the caller's transaction: replaces the cells row and all its curve,
// episode and metric rows; adds its membership in `experiment` unless the store has one.
void WriteCellResults(Store& store, const std::string& experiment, const CellResults& cell);
// Adds the cell's membership in `experiment` unless the store has one (the store's own stays as it is).
void AddMembership(Store& store, const std::string& experiment, const CellResults& cell);

}  // namespace harness
