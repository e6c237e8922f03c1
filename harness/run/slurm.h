// The Slurm back end: one sbatch array script for the cells to run (task i runs cell i of the submission with
// `psl-harness worker --shard-dir DIR --cell ID`, writing a shard, store/shard.h), submitting it, and reading
// the queue (squeue) and the accounting (sacct) back for `status` and `collect`.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/grid/grid.h"

namespace harness {

struct SlurmOptions {
  std::string results_dir;      // absolute; shared by the submitting host and every node
  std::string worker_binary;    // absolute path of psl-harness, visible on every node
  std::string partition;        // "" = the cluster's default
  std::string account;          // "" = the user's default
  int max_parallel = 0;         // array tasks running at once (`%N`); 0 = no limit
  int gpus_per_cell = 0;        // --gres=gpu:G per task; 0 = none
  std::string mem = "4G";       // --mem per task (Slurm's syntax: 4G, 8000M)
  std::vector<std::string> extra_args;  // each one more `#SBATCH` line, e.g. --qos=low
  double timeout_s = -1;        // per-attempt limit, s; < 0: each cell's budget.cell_timeout_s; 0: none
  double stale_after_s = 120;   // passed to the workers
};

// Seconds from the end of a cell's own time limit to Slurm's, for start-up, the checkpoint and the signal.
constexpr double kSlurmTimeMarginS = 300;
// Seconds before Slurm's time limit at which the batch script gets SIGUSR1 (`--signal=B:USR1@...`).
constexpr int kSlurmSignalLeadS = 120;

// "0-16" or "0-16%4" for n tasks.
std::string ArraySpec(size_t n_tasks, int max_parallel);
// cpus-per-task: the largest rl.threads among the cells (1 when none declares it).
int CpusPerTask(const std::vector<const Cell*>& cells);
// Slurm's --time in minutes: the largest per-attempt limit plus the margin; nullopt when some cell has none
// (then the partition's limit applies, and the task requeues itself near it).
std::optional<int> TimeLimitMinutes(const std::vector<const Cell*>& cells, double timeout_s);

// The batch script; task i runs cells[i].
std::string BatchScript(const Grid& grid, const std::vector<const Cell*>& cells, const SlurmOptions& options);

// Runs `sbatch --parsable SCRIPT` and returns the job id; throws with sbatch's message when it fails.
std::string SubmitBatch(const std::string& script_path);

// One array task as squeue shows it.
struct SlurmTaskState {
  std::string array_job;        // %F: the array's job id (what sbatch printed)
  int64_t task_id = -1;         // %K
  std::string job_id;           // %A: the task's own job id ($SLURM_JOB_ID inside it)
  std::string state;            // PENDING, RUNNING, COMPLETING, REQUEUED, ...
  std::string reason;           // why pending (Resources, Priority, ...), "None" otherwise
};
// This user's array tasks of `array_jobs` in the queue; nullopt (with `error` set) when squeue fails.
std::optional<std::vector<SlurmTaskState>> QueueStates(const std::vector<std::string>& array_jobs, std::string* error);
// Final states of the tasks of `array_jobs` from sacct ("12_3" -> "COMPLETED"); nullopt (with `error` set) when
// sacct cannot answer, e.g. a cluster without accounting storage.
std::optional<std::map<std::string, std::string>> AccountingStates(const std::vector<std::string>& array_jobs,
                                                                   std::string* error);

// ---- `run --backend slurm`, `collect` and `status` on top of the store (scheduler_slurm.cc) ----

class Store;
struct MergeReport;
struct Selection;
struct SchedulerOptions;

// The array tasks ever submitted for an experiment (slurm_jobs + slurm_tasks), with their queue state.
struct SubmittedTask {
  std::string array_job;
  int64_t task_id = 0;
  std::string cell_id;
  std::string results_dir;
  std::optional<SlurmTaskState> queue;  // set while squeue lists it
};
struct SubmittedTasks {
  std::vector<SubmittedTask> tasks;
  std::vector<std::string> array_jobs;  // in submission order
  bool queue_known = false;             // squeue answered (else `queue_error` says why)
  std::string queue_error;
};
SubmittedTasks LoadSubmittedTasks(Store& store, const std::string& experiment, bool ask_queue);

// The results directories an experiment's jobs used, oldest first, plus `extra` when not "" (deduplicated).
std::vector<std::string> ResultsDirsOf(Store& store, const std::string& experiment, const std::string& extra);

// Merges the shards of `cell_ids` from every directory in `dirs`; a running attempt is live while its Slurm job
// runs (asked from squeue when `submitted.queue_known`) and its heartbeat is fresh.
MergeReport CollectShards(Store& store, const std::vector<std::string>& dirs, const std::vector<std::string>& cell_ids,
                          const SubmittedTasks& submitted, double stale_after_s);

// What `run --backend slurm` submits: the selected cells less those whose tasks are still in the queue.
struct SlurmPlan {
  std::vector<const Cell*> cells;       // task order
  std::vector<std::string> reasons;     // why each runs (Selected::reason)
  int queued = 0;                       // skipped: a task of an earlier submission is pending or running
};
SlurmPlan PlanSlurm(const Selection& selection, const SubmittedTasks& submitted);

// Resets forced cells (store rows, shards, checkpoints), writes the cell files and the script under
// results_dir, submits it and records the job; returns the job id.
std::string SubmitSlurm(Store& store, const Grid& grid, const SlurmPlan& plan, const SlurmOptions& options,
                        std::string* script_path);

}  // namespace harness
