// `collect`: merges the shards of a cluster results directory (shard.h) into the main store. Idempotent: rows
// are upserts on the tables' keys (cell id + curve episodes, + phase and episode index, + metric key and step)
// that change a stored row only when its values differ, so a second merge changes nothing. The cell's status
// is its latest attempt's: a finished attempt gives its own status; a live one (fresh heartbeat, Slurm task
// still running) stays `running` and its shard is not opened; the shard of an attempt whose worker died
// mid-run is merged as `interrupted` (its curve is incomplete; the next run resumes it from the checkpoint),
// never as done; a shard that SQLite cannot read (e.g. truncated) is reported and not merged.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "harness/store/store.h"

namespace harness {

struct MergeOptions {
  double stale_after_s = 120;   // a running attempt whose heartbeat is this old belongs to a dead worker
  // Whether the Slurm job with this $SLURM_JOB_ID runs now (false when it is pending or gone); empty when the
  // queue cannot be asked: then the heartbeat alone decides.
  std::function<bool(const std::string& slurm_job)> slurm_job_running;
};

// A shard that could not be merged.
struct ShardProblem {
  std::string cell_id;
  int64_t attempt = 0;
  std::string path;
  std::string what;             // why it was not merged
  bool latest = false;          // the cell's latest attempt, and the cell is not done in the store
};

struct MergeReport {
  int cells_with_shards = 0;    // cells that had at least one attempt in the directory
  int attempts_read = 0;        // shards opened and merged
  int64_t rows_changed = 0;     // curve, episode and metric rows inserted or updated
  int cells_changed = 0;        // cells rows whose status or attempt data changed
  int running = 0;              // cells whose latest attempt is live
  int killed = 0;               // cells whose latest attempt died mid-run (merged as interrupted)
  std::vector<ShardProblem> problems;
};

// Merges the shards in `dir` of every cell in `cell_ids` that has a row in `store` (register the grid first).
MergeReport MergeShards(Store& store, const std::string& dir, const std::vector<std::string>& cell_ids,
                        const MergeOptions& options);

}  // namespace harness
