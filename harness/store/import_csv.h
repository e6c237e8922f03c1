// `psl-harness import DIR`: loads a folder written by `psl-harness export GRID` into a store, so that `table`,
// `status` and `plot` read it as they read the store it came from (format: harness/README.md, "Results as CSV").
// Reading checks everything before the store is touched; writing is one transaction, idempotent, and never
// replaces a cell the store has finished (or is running) with different results.
#pragma once

#include <string>
#include <vector>

#include "harness/grid/grid.h"
#include "harness/store/results_csv.h"

namespace harness {

// A results folder, read and checked.
struct ResultsFolder {
  std::string dir;
  std::string grid;                 // manifest: the grid name (experiment)
  std::string budget;               // manifest: the budget it ran at
  DbRow experiment;                 // ExperimentFile() columns
  std::vector<CellResults> cells;   // in cells.csv order
  // Cells whose config this build no longer accepts (a parameter added or removed since they ran), each as
  // "cells.csv:LINE: cell ID (code version V): why". They are imported all the same; `table` notes them as
  // stale, as it would in the store they came from.
  std::vector<std::string> stale;
};

// Reads and checks every file of `dir`. Throws UsageError "DIR/FILE:LINE: what is wrong" for a missing file or
// column, a field count that is not the header's, a truncated file (a quote never closed, no final newline, fewer
// rows than the manifest counts), an unknown format version, a value of the wrong type (naming the column), a
// reference to a cell that cells.csv lacks, a repeated key, and a cell whose id is not its config's sha256.
ResultsFolder ReadResultsFolder(const std::string& dir);
// Same, with the methods and tasks of `schema` (tests).
ResultsFolder ReadResultsFolder(const std::string& dir, const GridSchema& schema);

struct ImportSummary {
  int added = 0;        // cells the store did not have
  int replaced = 0;     // cells the store had unfinished (pending, failed, interrupted) and the folder has done
  int unchanged = 0;    // cells the store already had exactly so
  bool experiment_added = false;
};

// Writes the folder into `store` (schema current) in one transaction. A cell the store has done or running
// with other results, or unfinished while the folder's is not done either, is a conflict: UsageError listing
// every conflicting cell and its first difference, and nothing is written.
ImportSummary ImportResults(Store& store, const ResultsFolder& folder);

}  // namespace harness
