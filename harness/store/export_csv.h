// `psl-harness export GRID`: the grid's current cells and everything the reports read about them, as a folder of
// plain CSV files small enough to commit (results/measured/<grid>/; format: harness/README.md, "Results as CSV").
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "harness/grid/grid.h"
#include "harness/store/store.h"

namespace harness {

struct ExportSummary {
  int cells = 0;                        // cells written (the grid's cells stored under its name)
  int not_stored = 0;                   // the grid's cells with no row under its name (never run)
  int running = 0;                      // of the written cells, running now: their results are partial
  std::map<std::string, int64_t> rows;  // file name -> data rows written
  std::map<std::string, int64_t> bytes; // file name -> size
};

// Writes manifest.csv, experiment.csv, cells.csv, curve.csv, eval_episodes.csv, train_intervals.csv and
// metrics.csv into `dir` (created; each file is written beside and then renamed over the old one; other
// files in `dir` stay). The same store gives the same bytes. Throws UsageError when none of the grid's cells is
// stored under its name.
ExportSummary ExportGridResults(Store& store, const Grid& grid, const std::string& dir);

}  // namespace harness
