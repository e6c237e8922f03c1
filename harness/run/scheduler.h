// The local scheduler: which cells of a grid need to run, and a pool of worker processes that runs them, one
// process per cell (`psl-harness worker --db PATH --cell ID`), so a crash in one cell fails only that cell.
#pragma once

#include <string>
#include <vector>

#include "harness/grid/grid.h"
#include "harness/store/cells.h"
#include "harness/store/store.h"

namespace harness {

struct SchedulerOptions {
  std::string db_path;
  int jobs = 1;                 // worker processes at once
  bool rerun_failed = false;    // also rerun cells that failed before
  bool force = false;           // rerun every selected cell from scratch (rows and checkpoint deleted)
  int retries = 0;              // extra attempts per cell within this run after a failure
  double timeout_s = -1;        // per-attempt wall-clock limit; < 0: the cell's budget.cell_timeout_s; 0: none
  double stale_after_s = kDefaultStaleAfterS;   // a running row whose heartbeat is this old belongs to a dead process
  double grace_s = 10;          // after SIGTERM, how long a cell may take to reach a checkpoint before SIGKILL
  std::string worker_binary;    // psl-harness itself (default: /proc/self/exe)
};

// Why a selected cell runs.
struct Selected {
  const Cell* cell = nullptr;
  std::string reason;           // new | pending | interrupted | stale (dead running row) | failed | forced
};

struct Selection {
  std::vector<Selected> to_run;
  int done = 0;                 // skipped: done (use --force)
  int failed = 0;               // skipped: failed (use --rerun-failed)
  int running_elsewhere = 0;    // skipped: held by a live process now
};

// Decides what runs. `store` may be null (no database yet: every cell is new).
Selection SelectCells(Store* store, const std::vector<const Cell*>& cells, const SchedulerOptions& options);

struct RunSummary {
  int started = 0;              // worker processes launched (retries included)
  int done = 0;
  int failed = 0;
  int interrupted = 0;
  int busy = 0;                 // a worker found its cell held by another live process
  bool stopped = false;         // SIGINT/SIGTERM arrived
};

// Runs the selection in a local pool with live progress on stderr. Before starting, forced cells are reset
// (ResetCellResults + checkpoint removed). SIGINT/SIGTERM: nothing new starts, running cells get SIGTERM and
// `grace_s` to reach a checkpoint, then SIGKILL; a second signal kills at once.
RunSummary RunLocal(Store& store, const Selection& selection, const SchedulerOptions& options);

}  // namespace harness
