// The worker: runs exactly one cell in this process (`psl-harness worker --db PATH --cell ID`, or
// `--experiment NAME --index I` so a cell can be one task of a Slurm array). Everything it needs comes from the
// database, nothing from the launcher's memory. With `--shard-dir DIR --cell ID` (a task of
// `run --backend slurm`) it reads the cell from DIR/cells/ID.json and writes its own shard instead
// (store/shard.h), so no database is shared between nodes. SIGTERM/SIGINT set Recorder::StopRequested; a method that
// returns after that leaves the cell `interrupted`, to be resumed from its checkpoint by the next run.
#pragma once

#include <cstdint>
#include <string>

namespace harness {

// Worker exit codes; the launcher reads them. A crash (signal) or any other code means "failed".
constexpr int kWorkerDone = 0;          // the cell is done (now or already before)
constexpr int kWorkerFailed = 1;        // the method threw; cells.error says why
constexpr int kWorkerUsage = 2;         // no such cell / experiment index, or the schema is not current
constexpr int kWorkerInterrupted = 3;   // stopped by a signal; resume later
constexpr int kWorkerBusy = 4;          // another live process holds the cell; nothing was done

struct WorkerOptions {
  std::string db_path;
  std::string cell_id;          // either this ...
  std::string experiment;       // ... or experiment + index
  int64_t index = -1;
  double stale_after_s = 120;       // = kDefaultStaleAfterS (store/cells.h)   // a running row whose heartbeat is older than this is taken over
  double heartbeat_every_s = 5;
  std::string shard_dir;        // cluster results directory (store/shard.h); "" = use db_path
  double timeout_s = -1;        // shard mode: per-attempt limit, s; < 0: the cell's budget.cell_timeout_s; 0: none
};

// Runs the cell and returns one of the exit codes above.
int RunWorker(const WorkerOptions& options);

// The shard mode of RunWorker (shard_worker.cc): options.shard_dir and options.cell_id are set.
int RunShardWorker(const WorkerOptions& options);

// `git describe --always --dirty` of the source tree this binary was built from, or "unknown".
std::string CodeVersion();

}  // namespace harness
